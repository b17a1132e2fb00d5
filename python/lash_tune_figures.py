#!/usr/bin/env python3
"""Before/after figure of `lash tune --out DIR`.

Usage: lash_tune_figures.py TUNE.csv OUT.png [--title T]

TUNE.csv (written by lash tune) has the columns t, e_s_before_compensated, e_s_before_baseline,
e_s_after_compensated, e_s_after_baseline, U_before_compensated, U_after_compensated: the nominal
plant's runs with the scenario's gains (before) and the tuned gains (after). Top: the load error e_s
of the four runs (symmetric-log scale, so a static error and a divergence show on one axis); bottom: the
compensated torque U before and after. Written through lash_plotting.save_as (no partial file);
exit status as lash_plotting (0 written, 1 failure, 2 bad input). Needs numpy and matplotlib (Agg).
"""
import argparse
import sys

from lash_plotting import EXIT_FAIL, EXIT_USAGE, import_pyplot, save_as, style_axes


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    a = ap.parse_args(argv)

    plt = import_pyplot("lash_tune_figures.py", 120)
    if plt is None:
        return EXIT_FAIL
    import numpy as np

    with open(a.csv) as f:
        header = f.readline().strip().split(",")
        want = ["t", "e_s_before_compensated", "e_s_before_baseline", "e_s_after_compensated",
                "e_s_after_baseline", "U_before_compensated", "U_after_compensated"]
        if header != want:
            print(f"{a.csv}: unexpected header {header}", file=sys.stderr)
            return EXIT_USAGE
        d = np.genfromtxt(f, delimiter=",")
    if d.ndim != 2 or d.shape[0] == 0:
        print(f"{a.csv}: no data", file=sys.stderr)
        return EXIT_USAGE
    t = d[:, 0]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for col, label, c, ls in [(2, "before, baseline", "C7", "--"), (1, "before, compensated", "C1", "--"),
                              (4, "after, baseline", "C0", "-"), (3, "after, compensated", "C3", "-")]:
        ax1.plot(t, d[:, col], color=c, ls=ls, lw=1.1, label=label)
    ax1.set_yscale("symlog", linthresh=1e-3)
    style_axes(ax1, "", "e_s [rad]")
    ax1.legend(fontsize=8)
    ax1.set_title("lash tune" + (": " + a.title if a.title else "") + " (nominal plant)", fontsize=9)
    ax2.plot(t, d[:, 5], color="C1", ls="--", lw=1.0, label="before, compensated")
    ax2.plot(t, d[:, 6], color="C3", lw=1.0, label="after, compensated")
    style_axes(ax2, "t [s]", "U [N m]")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    try:
        save_as(fig, a.png)
    finally:
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
