#!/usr/bin/python3
"""Draw the standstill comparison of a `lash reproduce` run (docs/standstill.md).

Usage:
    /usr/bin/python3 lash_standstill_figure.py --run-dir OUT [--out OUT/figures] [--dpi 110]

Inputs: OUT/paper-experiment-encoders/baseline.csv, OUT/paper-simulation-encoders/baseline.csv and
OUT/<scenario>-standstill-<mode>/compensated.csv for mode in paper, dead_band, hysteresis, reference.
Output: standstill.png, four rows of panels: the regulation torque at rest (final 2 s) and its error,
the tracking torque and its error (last 10 s), before compensation and with each mode.

Exit status: 0 written; 2 missing input (nothing written); 1 failure while drawing.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lash_plotting import save_as  # noqa: E402
from lash_simulate_figures import read_columns  # noqa: E402

MODES = (("paper", "#ff7f0e"), ("dead_band", "#9467bd"), ("hysteresis", "#2ca02c"), ("reference", "#1f77b4"))
SCENARIOS = (("paper-experiment-encoders", "regulation (paper-experiment-encoders)", 2.0),
             ("paper-simulation-encoders", "tracking (paper-simulation-encoders)", 10.0))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run-dir", required=True)
    ap.add_argument("--out")
    ap.add_argument("--dpi", type=int, default=110)
    a = ap.parse_args(argv)
    data = {}
    try:
        for sc, _, _ in SCENARIOS:
            data[(sc, "baseline")] = read_columns(os.path.join(a.run_dir, sc, "baseline.csv"), ("t", "U", "e_s"))
            for m, _ in MODES:
                p = os.path.join(a.run_dir, f"{sc}-standstill-{m}", "compensated.csv")
                data[(sc, m)] = read_columns(p, ("t", "U", "e_s"))
    except (OSError, ValueError, StopIteration) as e:
        print(f"lash_standstill_figure: error: {e}", file=sys.stderr)
        return 2
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = a.out or os.path.join(a.run_dir, "figures")
    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(4, 1, figsize=(9, 12))
    for k, (sc, title, window) in enumerate(SCENARIOS):
        for run, colour, lw in [("baseline", "#d62728", 1.2)] + [(m, c, 0.7) for m, c in MODES]:
            d = data[(sc, run)]
            t_end = d["t"][-1]
            sel = [i for i, t in enumerate(d["t"]) if t >= t_end - window]
            t = [d["t"][i] for i in sel]
            label = "before compensation" if run == "baseline" else f"after, {run}"
            ax[2 * k].plot(t, [d["U"][i] for i in sel], color=colour, lw=lw, label=label)
            ax[2 * k + 1].plot(t, [d["e_s"][i] for i in sel], color=colour, lw=lw, label=label)
        ax[2 * k].set_title(title)
        ax[2 * k].set_ylabel(r"$U$ [N m]")
        ax[2 * k + 1].set_ylabel(r"$e_s$ [rad]")
    ax[3].set_xlabel("time [s]")
    for x in ax:
        x.grid(True, alpha=0.3)
        x.legend(loc="best", fontsize=7)
    fig.tight_layout()
    print(save_as(fig, os.path.join(out, "standstill.png"), a.dpi))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except SystemExit:
        raise
    except Exception as e:
        print(f"lash_standstill_figure: error: {e}", file=sys.stderr)
        sys.exit(1)
