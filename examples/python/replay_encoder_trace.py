"""Replay a logged encoder trace through the real-time compensator.

A bench log: the paper's experiment on a realistic bench (scenarios/paper-experiment-encoders.toml:
the compensator at 2 kHz on quantised, noisy, one-sample-delayed encoders, |U| <= 100 N m),
simulated and written as a CSV with one row per controller sample (what a data logger records:
time, encoder readings, reference, command). The log is read back with lash.read_log and replayed
through lash.RealtimeCompensator.run() (the sample loop runs in C++): the replayed commands equal the
logged ones exactly. The same trace is then replayed through two other configurations (observers
off; the backlash observer's k3 at 0.3 instead of 1), the kind of what-if a log allows, and plotted.
A replay is open loop: the readings do not respond to the replayed commands; it shows what another
compensator would have commanded, and estimated, on the same readings.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/replay_encoder_trace.py --out out/python
"""
import argparse
import os
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lash  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=".", help="folder for bench-log.csv and replay.png")
    ap.add_argument("--log", default=None, help="replay this log (a lash CSV) instead of simulating one")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    sc = lash.Scenario.shipped("paper-experiment-encoders")
    per_sample = round(sc.sample_period / sc.get("simulation.dt"))
    sc.set("simulation.decimation", per_sample)  # one row per controller sample
    path = args.log
    if path is None:
        path = os.path.join(args.out, "bench-log.csv")
        lash.simulate(sc).to_csv(path, significant_digits=0)  # 0: every number exactly
    log = lash.read_log(path)
    print("log %s: %d samples at %.4g kHz (%s)" % (path, len(log), 1e-3 / log.sample_period, log.layout))

    comp = lash.RealtimeCompensator.from_scenario(sc)
    t0 = time.perf_counter()
    out = comp.run(log.motor_position, log.load_position, log.reference)
    dt = time.perf_counter() - t0
    diff = np.max(np.abs(out.U - log.torque))
    print("replay: %d samples in %.3g ms (%.0f ns/sample); max |U_replayed - U_logged| = %g N m" %
          (len(out), 1e3 * dt, 1e9 * dt / len(out), diff))
    print("statuses:", out.status_counts())

    off = lash.RealtimeCompensator.from_scenario(sc, mode="baseline").run(log.motor_position, log.load_position, log.reference)
    params = comp.params
    params["law"]["backlash_observer"]["k3"] = 0.3
    fast = lash.RealtimeCompensator(params).run(log.motor_position, log.load_position, log.reference, diagnostics=True)

    fig, (a, b) = plt.subplots(2, 1, figsize=(10.0, 7.0), sharex=True, constrained_layout=True)
    a.plot(log.t, log.torque, color="0.3", lw=2.2, label="logged U")
    a.plot(log.t, out.U, color="tab:blue", lw=0.8, label="replayed, same compensator (identical)")
    a.plot(log.t, off.U, color="tab:red", lw=0.8, label="replayed, observers off")
    a.plot(log.t, fast.U, color="tab:green", lw=0.8, label="replayed, k3 = 0.3")
    a.set(ylabel="U [N m]", title="the logged encoder trace replayed through lash.RealtimeCompensator.run()")
    b.plot(log.t, fast.law["j0_hat"], color="tab:green", lw=1.0, label=r"$\hat j_0$, k3 = 0.3")
    b.plot(log.t, lash.RealtimeCompensator.from_scenario(sc).run(log.motor_position, log.load_position, log.reference,
                                                                  diagnostics=True).law["j0_hat"],
           color="tab:blue", lw=1.0, label=r"$\hat j_0$, as logged")
    b.set(xlabel="t [s]", ylabel=r"$\hat j_0$ [rad]")
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    png = os.path.join(args.out, "replay.png")
    fig.savefig(png, dpi=110)
    print("wrote", png)
    if args.log is None and diff != 0.0:
        print("error: the replay does not reproduce the logged commands")
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
