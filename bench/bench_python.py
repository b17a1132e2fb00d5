#!/usr/bin/env python3
"""Cost per sample of lash.RealtimeCompensator.run() against the C++ step (`make bench`).

The replay of BM_RealtimeCompensator_step<double> (bench/bench_controller.cpp): the paper experiment's
closed loop (RK4 at 1e-4 s) sampled every 1 ms over 20 s, its encoder positions fed to the compensator
at 1 kHz (positions only, estimated velocities: the default configuration), theta_s^d = 0, restarted
with reset() at the end of the trace. Here the whole trace goes through one run() call (the loop in
C++, outputs into numpy arrays) and is timed with time.perf_counter around the call, repeated
--reps times (20 000 samples each); the cost per sample is the median over the repetitions, Python's
call overhead included. For contrast, step() called from Python once per sample is timed too.

With --bench-json (the output of lash_bench), the C++ step's median (controller/
RealtimeCompensator<double>::step(m,ref,out), median_ns) is read and the ratio reported; the run()
cost must be within 2x of it (exit status 1 otherwise). Writes --out (JSON) when given.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--bench-json build/bench.json] [--out F]
"""
import argparse
import json
import os
import statistics
import sys
import time

import lash

CXX_STEP = "controller/RealtimeCompensator<double>::step(m,ref,out)"


def cxx_step_median_ns(path):
    try:
        d = json.load(open(path))
    except (OSError, ValueError):
        return None
    for b in d.get("benchmarks", []):
        if b.get("run_name", "").startswith(CXX_STEP + "/") and b.get("aggregate_name") == "median" and "median_ns" in b:
            return b["median_ns"]
    for b in d.get("benchmarks", []):  # a run without repetitions
        if b.get("run_name", b.get("name", "")).startswith(CXX_STEP) and "median_ns" in b:
            return b["median_ns"]
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench-json", default=None, help="lash_bench's JSON output (for the C++ step's median)")
    ap.add_argument("--reps", type=int, default=50, help="timed run() calls over the 20 000-sample trace")
    ap.add_argument("--out", default=None, help="write the results as JSON here")
    args = ap.parse_args()

    sc = lash.Scenario.shipped("paper-experiment")  # continuous controller, RK4, a row every 1 ms
    trace = lash.simulate(sc)
    te, ts = trace.theta_e.copy(), trace.theta_s.copy()
    comp = lash.RealtimeCompensator({"law": sc.to_dict()["controller"], "sample_period": 1e-3})
    assert comp.default_profile, "the benchmark's configuration is the default one"

    per_sample = []
    for _ in range(args.reps):
        comp.reset((te[0], ts[0]), 0.0)
        t0 = time.perf_counter()
        out = comp.run(te[1:], ts[1:], 0.0)
        t1 = time.perf_counter()
        per_sample.append((t1 - t0) / (len(te) - 1) * 1e9)
    not_ok = 1.0 - out.status_counts().get("ok", 0) / len(out)

    comp.reset((te[0], ts[0]), 0.0)
    n_step = 20000
    t0 = time.perf_counter()
    for i in range(1, n_step + 1):
        comp.step((te[i], ts[i]), 0.0)
    step_ns = (time.perf_counter() - t0) / n_step * 1e9

    res = {
        "samples_per_run": len(te) - 1,
        "reps": args.reps,
        "run_ns_per_sample_median": statistics.median(per_sample),
        "run_ns_per_sample_min": min(per_sample),
        "python_step_ns_per_call": step_ns,
        "not_ok_fraction": not_ok,
        "python": sys.version.split()[0],
        "lash": lash.__version__,
        "host": os.uname().nodename,
    }
    print("RealtimeCompensator<double>, 1 kHz, encoder positions only, the paper experiment's trace")
    print("  run() over %d samples, %d repetitions: median %.1f ns/sample (min %.1f)" %
          (res["samples_per_run"], args.reps, res["run_ns_per_sample_median"], res["run_ns_per_sample_min"]))
    print("  step() from Python, one call per sample:   %.0f ns/sample" % step_ns)
    status = 0
    if args.bench_json and os.path.exists(args.bench_json):
        cxx = cxx_step_median_ns(args.bench_json)
        if cxx is not None:
            ratio = res["run_ns_per_sample_median"] / cxx
            res["cxx_step_median_ns"] = cxx
            res["ratio_run_to_cxx_step"] = ratio
            print("  C++ step(m,ref,out) median (lash_bench):  %.1f ns  -> run() / C++ step = %.2f (%s 2x)" %
                  (cxx, ratio, "within" if ratio <= 2.0 else "NOT within"))
            status = 0 if ratio <= 2.0 else 1
        else:
            print("  (no %s in %s)" % (CXX_STEP, args.bench_json))
    if args.out:
        with open(args.out, "w") as f:
            json.dump(res, f, indent=2)
            f.write("\n")
        print("wrote", args.out)
    return status


if __name__ == "__main__":
    raise SystemExit(main())
