#!/usr/bin/python3
"""Draw the overview figure of one `lash simulate` scenario: its runs overlaid.

Usage:
    /usr/bin/python3 lash_simulate_figures.py --run-dir OUT --scenario NAME [--out DIR] [--dpi 110]

Inputs (CSV with a header of column names; columns read by name):
    OUT/NAME/<run>.csv for every run present (baseline, compensated)
Output:
    DIR/overview.png (default DIR = OUT/NAME/figures): four panels against time:
    output and desired position, output error e_s, control torque U, the estimates mu_hat and j0_hat.

Exit status: 0 written; 2 usage / input error (nothing written); 1 failure while drawing.
"""

import argparse
import csv
import os
import sys

from lash_plotting import save_as

RUNS = (("baseline", "#d62728", "baseline"), ("compensated", "#1f77b4", "compensated"))
COLUMNS = ("t", "theta_sd", "theta_s", "e_s", "U", "mu_hat", "j0_hat")


def read_columns(path, names):
    """The named columns of a lash CSV as lists of floats (ValueError names a missing column)."""
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        idx = {}
        for n in names:
            if n not in header:
                raise ValueError(f"{path}: column {n!r} missing")
            idx[n] = header.index(n)
        out = {n: [] for n in names}
        for r in rows:
            for n in names:
                out[n].append(float(r[idx[n]]))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run-dir", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out")
    ap.add_argument("--dpi", type=int, default=110)
    a = ap.parse_args(argv)
    base = os.path.join(a.run_dir, a.scenario)
    runs = []
    try:
        for name, colour, label in RUNS:
            p = os.path.join(base, name + ".csv")
            if os.path.exists(p):
                runs.append((read_columns(p, COLUMNS), colour, label))
    except (OSError, ValueError, StopIteration) as e:
        print(f"lash_simulate_figures: error: {e}", file=sys.stderr)
        return 2
    if not runs:
        print(f"lash_simulate_figures: error: no run CSV in {base}", file=sys.stderr)
        return 2
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = a.out or os.path.join(base, "figures")
    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    d0 = runs[0][0]
    ax[0].plot(d0["t"], d0["theta_sd"], color="black", lw=1.0, ls="--", label="desired")
    for d, colour, label in runs:
        ax[0].plot(d["t"], d["theta_s"], color=colour, lw=1.0, label=label)
        ax[1].plot(d["t"], d["e_s"], color=colour, lw=1.0, label=label)
        ax[2].plot(d["t"], d["U"], color=colour, lw=0.6, label=label)
        if label == "compensated":
            ax[3].plot(d["t"], d["mu_hat"], color=colour, lw=1.0, label=r"$\hat\mu$")
            ax[3].plot(d["t"], d["j0_hat"], color="#2ca02c", lw=1.0, label=r"$\hat j_0$ [rad]")
    ax[0].set_ylabel(r"$\theta_s$ [rad]")
    ax[1].set_ylabel(r"$e_s$ [rad]")
    ax[2].set_ylabel(r"$U$ [N m]")
    ax[3].set_ylabel("estimates")
    ax[3].set_xlabel("time [s]")
    for x in ax:
        x.grid(True, alpha=0.3)
        if x.lines:
            x.legend(loc="best", fontsize=8)
    fig.suptitle(a.scenario)
    fig.tight_layout()
    print(save_as(fig, os.path.join(out, "overview.png"), a.dpi))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except SystemExit:
        raise
    except Exception as e:  # drawing failed
        print(f"lash_simulate_figures: error: {e}", file=sys.stderr)
        sys.exit(1)
