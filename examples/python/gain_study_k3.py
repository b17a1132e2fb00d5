"""A gain study: the regulation static error against the backlash-observer gain k3.

The paper's experiment (regulation from -pi/2 to 0, docs/model.md §7.2) simulated with k3 on a log
grid, in parallel threads (lash.simulate releases the GIL); the static error (mean |e_s| over the
final 2 s) of each run against k3, next to the baseline's, with the stable range of k3 from the
Routh-Hurwitz analysis of the linearised error system (lash.stability). Writes gain_study_k3.png and
gain_study_k3.csv.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/gain_study_k3.py --out out/python
"""
import argparse
import csv
import os
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lash  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=".", help="folder for gain_study_k3.png / .csv")
    ap.add_argument("--points", type=int, default=13, help="k3 values, log-spaced over [1e-3, 1e3]")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    base = lash.Scenario.shipped("paper-experiment")
    k3_nominal = base.get("controller.backlash_observer.k3")
    k3 = np.logspace(-3, 3, args.points)
    scenarios = [base.copy().set("controller.backlash_observer.k3", float(k)) for k in k3]
    with ThreadPoolExecutor(os.cpu_count() or 2) as pool:
        runs = list(pool.map(lash.simulate, scenarios))
    baseline = lash.simulate(base, mode="baseline").metrics["static_error"]
    limits = lash.stability(base, limits=["k3"]).limits["k3"]
    iv = limits["around_nominal"]

    rows = []
    print("       k3   static error [rad]   stable (linearised)   run")
    for k, r, s in zip(k3, runs, scenarios):
        stable = lash.stability(s).verdict
        e = r.metrics["static_error"]
        rows.append((k, e, stable, r.status))
        print("%9.3g   %-20.4g %-21s %s" % (k, e if e is not None else float("nan"), stable, r.status))
    with open(os.path.join(args.out, "gain_study_k3.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["k3", "static_error_rad", "verdict", "status"])
        w.writerows(rows)

    fig, ax = plt.subplots(figsize=(8.0, 5.0), constrained_layout=True)
    ok = [(k, e) for k, e, _, st in rows if st == "completed" and e is not None]
    ax.loglog([k for k, _ in ok], [e for _, e in ok], "o-", color="tab:blue", label="compensated")
    ax.axhline(baseline, color="tab:red", ls="--", label="baseline (observers off): %.3g rad" % baseline)
    ax.axvline(k3_nominal, color="0.5", ls=":", label="nominal k3 = %g" % k3_nominal)
    if iv is not None:
        ax.axvspan(max(iv["lo"], k3[0]), min(iv["hi"], k3[-1]), color="tab:green", alpha=0.08,
                   label="stable (Routh, linearised): [%g, %g%s" % (iv["lo"], iv["hi"], ")" if iv["hi_kind"] == "limit" else "+)"))
    ax.set(xlabel="k3 (backlash observer gain)", ylabel="static error, mean |e_s| over the final 2 s [rad]",
           title="paper experiment: static error against k3")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    png = os.path.join(args.out, "gain_study_k3.png")
    fig.savefig(png, dpi=110)
    print("wrote", png)
    # Every run of the study must have completed and the compensator beaten the baseline at the nominal gain.
    nominal = lash.simulate(base).metrics["static_error"]
    return 0 if all(st == "completed" for *_, st in rows) and nominal < baseline else 1


if __name__ == "__main__":
    raise SystemExit(main())
