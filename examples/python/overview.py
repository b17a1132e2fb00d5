"""The overview figure of the README (docs/img/overview.png), from Python.

Runs the paper's two scenarios before (baseline: the same law with the observers off) and after
compensation with lash.simulate, and draws: the simulation's tracking error e_s, its input/output
loop (theta_sd, theta_s) over the last two periods, the experiment's output position and its control
torque. Prints the metrics behind the README's table (the numbers of `lash reproduce`).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/overview.py --out out/python
"""
import argparse
import os
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import lash  # noqa: E402

WINDOW = 20.0  # [s]: the last two periods of the 0.1 Hz sine (the metrics' hysteresis window)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=".", help="folder for overview.png")
    ap.add_argument("--preset", default=None, help="paper_literal | paper_corrected (default) | physical")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    sim = lash.Scenario.shipped("paper-simulation", preset=args.preset)
    exp = lash.Scenario.shipped("paper-experiment", preset=args.preset)
    jobs = [(sim, "baseline"), (sim, "compensated"), (exp, "baseline"), (exp, "compensated")]
    with ThreadPoolExecutor(2) as pool:  # simulate() releases the GIL: the runs go in parallel
        sb, sc, eb, ec = pool.map(lambda j: lash.simulate(*j), jobs)

    print("claim                              baseline      compensated")
    print("regulation static error [rad]      %-13.4g %.4g" % (eb.metrics["static_error"], ec.metrics["static_error"]))
    print("tracking max |e_s| [rad]           %-13.4g %.4g" % (sb.metrics["max_abs_e_s"], sc.metrics["max_abs_e_s"]))
    print("loop (theta_sd, theta_s) width [rad] %-11.4g %.4g" % (sb.metrics["hysteresis_width_desired"],
                                                                sc.metrics["hysteresis_width_desired"]))

    fig, axs = plt.subplots(2, 2, figsize=(11.0, 8.0), constrained_layout=True)
    a, b, c, d = axs[0, 0], axs[0, 1], axs[1, 0], axs[1, 1]
    before, after = dict(color="tab:red", lw=1.0, label="before"), dict(color="tab:blue", lw=1.0, label="after")

    a.plot(sb.t, sb.e_s, **before)
    a.plot(sc.t, sc.e_s, **after)
    a.axhline(0, color="0.6", lw=0.8)
    a.set(xlabel="t [s]", ylabel=r"$e_s$ [rad]", title="simulation: output error (Figs 6b, 7b)")

    for r, style, key in ((sb, before, "baseline"), (sc, after, "compensated")):
        w = r.t >= r.t[-1] - WINDOW
        label = "%s (width %.3g rad)" % (style["label"], r.metrics["hysteresis_width_desired"])
        b.plot(r.theta_sd[w], r.theta_s[w], color=style["color"], lw=1.2, label=label)
    b.set(xlabel=r"desired $\theta_s^d$ [rad]", ylabel=r"$\theta_s$ [rad]",
          title="simulation: input/output loop, last %g s (Fig. 10b)" % WINDOW)

    c.plot(eb.t, eb.theta_sd, color="0.4", ls="--", lw=1.0, label=r"desired $\theta_s^d$")
    c.plot(eb.t, eb.theta_s, color="tab:red", lw=1.0, label="before (static error %.3g rad)" % eb.metrics["static_error"])
    c.plot(ec.t, ec.theta_s, color="tab:blue", lw=1.0, label="after (static error %.3g rad)" % ec.metrics["static_error"])
    c.set(xlabel="t [s]", ylabel=r"$\theta_s$ [rad]", title="experiment scenario: output position (Fig. 12)")

    d.plot(eb.t, eb.U, **before)
    d.plot(ec.t, ec.U, **after)
    d.axhline(0, color="0.6", lw=0.8)
    d.set(xlabel="t [s]", ylabel="U [N m]", title="experiment scenario: control signal (Fig. 14)")
    for ax in (a, b, c, d):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("lash %s (Python) — Merzouki, Cadiou & M'Sirdi (2004): before vs after compensation" % lash.__version__)
    path = os.path.join(args.out, "overview.png")
    fig.savefig(path, dpi=110)
    print("wrote", path)
    # The paper's claim: compensation removes the static error and narrows the input/output loop.
    ok = ec.metrics["static_error"] < 0.05 < eb.metrics["static_error"] and \
        sc.metrics["hysteresis_width_desired"] < sb.metrics["hysteresis_width_desired"]
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
