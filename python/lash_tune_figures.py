#!/usr/bin/env python3
"""Before/after figure of `lash tune --out DIR`.

Usage: lash_tune_figures.py TUNE.csv OUT.png [--title T]

TUNE.csv (written by lash tune) has the columns t, e_s_before_compensated, e_s_before_baseline,
e_s_after_compensated, e_s_after_baseline, U_before_compensated, U_after_compensated: the nominal
plant's runs with the scenario's gains (before) and the tuned gains (after). Top: the load error e_s
of the four runs (symmetric-log scale, so a static error and a divergence show on one axis); bottom: the
compensated torque U before and after. Written to a temporary name and renamed. Needs numpy and
matplotlib (Agg backend).
"""
import argparse
import os
import sys


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    a = ap.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    with open(a.csv) as f:
        header = f.readline().strip().split(",")
        want = ["t", "e_s_before_compensated", "e_s_before_baseline", "e_s_after_compensated",
                "e_s_after_baseline", "U_before_compensated", "U_after_compensated"]
        if header != want:
            sys.exit(f"{a.csv}: unexpected header {header}")
        d = np.genfromtxt(f, delimiter=",")
    if d.ndim != 2 or d.shape[0] == 0:
        sys.exit(f"{a.csv}: no data")
    t = d[:, 0]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6.5), dpi=120, sharex=True)
    for col, label, c, ls in [(2, "before, baseline", "C7", "--"), (1, "before, compensated", "C1", "--"),
                              (4, "after, baseline", "C0", "-"), (3, "after, compensated", "C3", "-")]:
        ax1.plot(t, d[:, col], color=c, ls=ls, lw=1.1, label=label)
    ax1.set_yscale("symlog", linthresh=1e-3)
    ax1.set_ylabel("e_s [rad]")
    ax1.grid(True, alpha=0.3)
    ax1.legend(fontsize=8)
    ax1.set_title("lash tune" + (": " + a.title if a.title else "") + " (nominal plant)", fontsize=9)
    ax2.plot(t, d[:, 5], color="C1", ls="--", lw=1.0, label="before, compensated")
    ax2.plot(t, d[:, 6], color="C3", lw=1.0, label="after, compensated")
    ax2.set_ylabel("U [N m]")
    ax2.set_xlabel("t [s]")
    ax2.grid(True, alpha=0.3)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    tmp = a.png + ".tmp.png"
    fig.savefig(tmp)
    os.replace(tmp, a.png)


if __name__ == "__main__":
    main()
