#!/usr/bin/python3
"""The robustness numbers and figure of a regulation sweep (docs/robustness.md).

Usage:
    /usr/bin/python3 lash_robustness_report.py --db OUT/sweep.db [--figure docs/img/robustness.png]

A run counts as stable when it completed (did not diverge), its |e_s| envelope does not grow
(envelope_growth <= 1.05, or undefined) and its error over the final window stays below the initial
error (max |e_s| <= |e_s(0)| = pi/2 for the paper's experiment: the load did not run away). Prints, as
Markdown: the samples, the fraction stable for each run and for both, the fraction where the
compensated static error is below the baseline's (over all samples: an unstable compensated run counts
as not better), the worst cases with their parameters. Exit status: 0; 2 bad arguments or database.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lash_plotting import save_as  # noqa: E402
from lash_sweep_figures import load  # noqa: E402

GROWTH = 1.05
E0 = math.pi / 2


def stable(run):
    if not run or run.get("status") != "completed" or not run.get("metrics"):
        return False
    g = run.get("envelope_growth")
    if g is not None and g > GROWTH:
        return False
    return run["metrics"].get("max_abs_e_s", math.inf) <= E0


def static(run):
    return run["metrics"].get("static_error") if run and run.get("metrics") else None


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--db", required=True)
    ap.add_argument("--figure", default="")
    a = ap.parse_args(argv)
    try:
        meta, keys, rows = load(a.db)
    except ValueError as e:
        print(f"lash_robustness_report: error: {e}", file=sys.stderr)
        return 2
    n = len(rows)
    sb = [stable(r["baseline"]) for r in rows]
    sc = [stable(r["compensated"]) for r in rows]
    better = [c and static(r["compensated"]) is not None and (not b or static(r["compensated"]) < static(r["baseline"]))
              for r, b, c in zip(rows, sb, sc)]
    both = [b and c for b, c in zip(sb, sc)]
    better_both = [x for x, y in zip(better, both) if y]
    pct = lambda k, m: f"{100.0 * k / m:.1f} % ({k} of {m})" if m else "-"
    print(f"| samples | {n} |\n|---|---|")
    print(f"| diverged (a run left the state bounds) | {pct(sum(r['status'] == 'diverged' for r in rows), n)} |")
    print(f"| baseline stable | {pct(sum(sb), n)} |")
    print(f"| compensated stable | {pct(sum(sc), n)} |")
    print(f"| both stable | {pct(sum(both), n)} |")
    print(f"| compensated static error < baseline's (all samples) | {pct(sum(better), n)} |")
    print(f"| the same, among samples where both are stable | {pct(sum(better_both), len(better_both))} |")
    ok_c = [(static(r["compensated"]), r) for r, s in zip(rows, sc) if s]
    ok_b = [(static(r["baseline"]), r) for r, s in zip(rows, sb) if s]
    if ok_c:
        med = sorted(v for v, _ in ok_c)[len(ok_c) // 2]
        print(f"| compensated static error, median over its stable runs | {med:.4g} rad |")
    if ok_b:
        med = sorted(v for v, _ in ok_b)[len(ok_b) // 2]
        print(f"| baseline static error, median over its stable runs | {med:.4g} rad |")
    print()

    def params(r):
        return ", ".join(f"{k.split('.')[-1]} = {r['params'][k]:.4g}" for k in keys)

    if ok_c:
        v, r = max(ok_c, key=lambda t: t[0])
        print(f"- worst stable compensated static error: {v:.4g} rad (sample {r['idx']}: {params(r)}; baseline "
              f"{static(r['baseline']):.4g} rad)")
    ratio = [(static(r["compensated"]) / static(r["baseline"]), r) for r, y in zip(rows, both) if y and static(r["baseline"]) > 0]
    if ratio:
        v, r = max(ratio, key=lambda t: t[0])
        print(f"- worst ratio compensated / baseline static error (both stable): {v:.3g} (sample {r['idx']}: {params(r)})")
    unstable = [r for r, s in zip(rows, sc) if not s]
    if unstable:
        for k in keys:
            xs = sorted(r["params"][k] for r in rows)
            lo, hi = xs[len(xs) // 10], xs[len(xs) - 1 - len(xs) // 10]
            low = sum(r["params"][k] <= lo for r in unstable) / len(unstable)
            high = sum(r["params"][k] >= hi for r in unstable) / len(unstable)
            print(f"- {k}: of the unstable compensated samples, {100 * low:.0f} % lie in its lowest decile, "
                  f"{100 * high:.0f} % in its highest (10 % each if it did not matter)")
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
        pts = [(static(r["baseline"]), static(r["compensated"]), c) for r, c in zip(rows, sc)
               if static(r["baseline"]) and static(r["compensated"])]
        for flag, colour, label in ((True, "tab:blue", "compensated stable"), (False, "tab:red", "compensated unstable")):
            q = [(x, y) for x, y, f in pts if f == flag]
            if q:
                ax1.scatter([x for x, _ in q], [y for _, y in q], s=4, alpha=0.5, color=colour, label=f"{label} ({len(q)})")
        lo = min(min(x for x, _, _ in pts), min(y for _, y, _ in pts))
        hi = max(max(x for x, _, _ in pts), max(y for _, y, _ in pts))
        ax1.plot([lo, hi], [lo, hi], "k--", lw=0.8, label="equal")
        ax1.set_xscale("log")
        ax1.set_yscale("log")
        ax1.set_xlabel("baseline static error [rad]")
        ax1.set_ylabel("compensated static error [rad]")
        ax1.legend(fontsize=7, markerscale=3)
        ax1.set_title(f"{n} samples, +-30 % on j0, K, a0, a1, a2, Js", fontsize=9)
        a2 = [(r["params"]["plant.friction.a2"], static(r["compensated"]), c) for r, c in zip(rows, sc)
              if "plant.friction.a2" in r["params"] and static(r["compensated"])]
        for flag, colour in ((True, "tab:blue"), (False, "tab:red")):
            q = [(x, y) for x, y, f in a2 if f == flag]
            if q:
                ax2.scatter([x for x, _ in q], [y for _, y in q], s=4, alpha=0.5, color=colour)
        ax2.set_yscale("log")
        ax2.set_xlabel("plant.friction.a2 [N m s/rad] (the model keeps 16)")
        ax2.set_ylabel("compensated static error [rad]")
        ax2.set_title("the compensated loop against the viscous coefficient", fontsize=9)
        fig.tight_layout()
        os.makedirs(os.path.dirname(os.path.abspath(a.figure)), exist_ok=True)
        save_as(fig, a.figure, 110)
        print(f"\nwrote {a.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
