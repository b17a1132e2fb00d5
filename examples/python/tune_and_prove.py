"""From a scenario to gains that are stable on the sampled loop and robust: tune, check, sweep.

The user's path for their own actuator, here on the paper's regulation with the bounded backlash
estimate (scenarios/paper-experiment-bounded.toml) run as a 1 kHz controller behind a 120 N m
amplifier: lash.tune finds the gains (overshoot limited to 10 % on every plant sample), lash.simulate
checks the tuned scenario against the paper's gains, and lash.sweep runs it on plants with every
mechanical and friction parameter off by up to +-20 % (the controller keeps the nominal model).
Writes tuned.toml, robustness.toml, robustness.db, tune_and_prove.csv (static error and overshoot of
every sample) and tune_and_prove.png.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/tune_and_prove.py --out out/python
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lash  # noqa: E402

SWEEP = """name = "tuned-robustness"
base = "tuned.toml"
samples = {samples}
seed = 2004
sampling = "latin"

[set]
# the controller keeps the nominal actuator's model: only the plant is perturbed
"controller.model.K" = {K}
"controller.model.Js" = {Js}
"controller.model.a0" = {a0}
"controller.model.a2" = {a2}
"controller.model.j0" = {j0}
{parameters}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=".", help="folder for the outputs")
    ap.add_argument("--evaluations", type=int, default=40, help="Nelder-Mead evaluations of lash.tune")
    ap.add_argument("--samples", type=int, default=100, help="plants of the robustness sweep")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    base = lash.Scenario.shipped("paper-experiment-bounded")
    base.set("simulation.sample_rate", 1000.0).set("sensors.torque_limit", 120.0)
    paper = lash.simulate(base, mode="compensated").metrics

    # 1. Tune: 4 plant samples at +-20 %, the sampled-loop check at 1 kHz, overshoot <= 10 %.
    r = lash.tune(base, samples=4, evaluations=args.evaluations, max_overshoot=10.0)
    tuned = r["tuned_scenario"]
    g = r["tuned"]["gains"]
    print("tuned gains: " + "  ".join("%s %.4g" % (k, g[k]) for k in ("KP1", "KD1", "KP2", "KD2", "k1", "k0", "k2", "k3")))
    print("  samples passing the sampled check: %d of %d, worst modulus margin %.3f"
          % (r["tuned"]["samples"]["sampled_stable"], r["tuned"]["samples"]["count"], r["tuned"]["samples"]["worst_modulus_margin"]))

    # 2. Check it against the paper's gains on the nominal plant.
    m = lash.simulate(tuned, mode="compensated").metrics
    print("paper's gains: overshoot %5.1f %%, static error %.2e rad" % (paper["overshoot"], paper["static_error"]))
    print("tuned gains:   overshoot %5.1f %%, static error %.2e rad" % (m["overshoot"], m["static_error"]))

    # 3. Prove it on perturbed plants: a sweep over the tuned scenario.
    tuned_path = os.path.join(args.out, "tuned.toml")
    with open(tuned_path, "w") as f:
        f.write(tuned.to_toml())
    keys = ["plant.K", "plant.Js", "plant.friction.a0", "plant.friction.a1", "plant.friction.a2", "plant.backlash.j0"]
    parameters = "".join('\n[parameters."%s"]\ndistribution = "relative"\npercent = 20\n' % k for k in keys)
    nominal = {k: tuned.get(p) for k, p in (("K", "plant.K"), ("Js", "plant.Js"), ("a0", "plant.friction.a0"),
                                            ("a2", "plant.friction.a2"), ("j0", "plant.backlash.j0"))}
    sweep_path = os.path.join(args.out, "robustness.toml")
    with open(sweep_path, "w") as f:
        f.write(SWEEP.format(samples=args.samples, parameters=parameters, **nominal))
    db = os.path.join(args.out, "robustness.db")
    if os.path.exists(db):
        os.remove(db)  # a new tuning is a new sweep
    lash.sweep(sweep_path, db)
    rows = lash.sweep_table(db)["samples"]
    comp = [s["compensated"] for s in rows]
    completed = [c for c in comp if c["status"] == "completed"]
    static = np.array([c["metrics"]["static_error"] for c in completed])
    overshoot = np.array([c["metrics"]["overshoot"] for c in completed])
    print("robustness: %d of %d plants complete; static error median %.2e, p95 %.2e rad; overshoot p95 %.1f %%"
          % (len(completed), len(rows), np.median(static), np.percentile(static, 95), np.percentile(overshoot, 95)))

    with open(os.path.join(args.out, "tune_and_prove.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["idx", "status", "static_error", "overshoot"] + keys)
        for s in rows:
            c = s["compensated"]
            mm = c.get("metrics") or {}
            w.writerow([s["idx"], c["status"], mm.get("static_error"), mm.get("overshoot")] + [s["parameters"][k] for k in keys])

    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].hist(np.log10(static), bins=20, color="C0")
    ax[0].axvline(np.log10(paper["static_error"]), color="C3", ls="--", label="paper's gains, nominal plant")
    ax[0].set_xlabel("log10 static error [rad]")
    ax[0].set_ylabel("plants")
    ax[0].legend()
    ax[1].hist(overshoot, bins=20, color="C1")
    ax[1].axvline(10.0, color="k", ls=":", label="tuning limit")
    ax[1].set_xlabel("overshoot [% of the step]")
    ax[1].legend()
    fig.suptitle("Tuned gains on %d plants at +-20 %%" % len(rows))
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "tune_and_prove.png"), dpi=110)


if __name__ == "__main__":
    main()
