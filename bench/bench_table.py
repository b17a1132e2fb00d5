#!/usr/bin/env python3
"""Markdown tables from a lash_bench JSON file (the tables of docs/performance.md).

Usage: python3 bench/bench_table.py build/bench.json
Controller rows use the median over repetitions of each per-call statistic and the largest max;
scenario rows use the median CPU and wall time over repetitions.
"""
import json
import sys


def fmt(v, unit=""):
    if v == 0:
        return "0"
    if abs(v) >= 100:
        return f"{v:.0f}{unit}"
    if abs(v) >= 1e-2:
        return f"{v:.3g}{unit}"
    return f"{v:.1e}{unit}"


def main(path):
    d = json.load(open(path))
    ctx = d["context"]
    print(f"Run {ctx.get('date')} on {ctx.get('host_name')}, {ctx.get('num_cpus')} CPUs at "
          f"{ctx.get('mhz_per_cpu')} MHz, load average {', '.join(f'{x:.2f}' for x in ctx.get('load_avg', []))}\n")
    agg = {}
    for b in d["benchmarks"]:
        if b.get("run_type") != "aggregate":
            continue
        name = b["run_name"]
        agg.setdefault(name, {})[b["aggregate_name"]] = b

    print("| controller step | median [ns] | single-call median [ns] | p99 [ns] | p99.9 [ns] | max [µs] | "
          "allocations/call | mean incl. timer [ns] |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name, a in agg.items():
        if not name.startswith("controller/"):
            continue
        m, mx = a["median"], a["max"]
        print(f"| `{name.split('/')[1]}` ({m.get('label', '')}) | {m['median_ns']:.1f} | {m['median_1call_ns']:.0f} | "
              f"{m['p99_ns']:.0f} | {m['p999_ns']:.0f} | {mx['max_ns'] / 1e3:.0f} | {m['allocs_per_call']:.0f} | "
              f"{m['cpu_time']:.0f} |")
    print()
    print("| scenario | integrator | CPU [ms] | wall [ms] | steps | RHS evals | rows | err θs [rad] | err θe [rad] | "
          "vs halved step: θs / θe [rad] |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, a in agg.items():
        if not name.startswith("scenario/"):
            continue
        m = a["median"]
        parts = name.split("/")
        print(f"| {parts[1]} | {m.get('label', '')} | {fmt(m['cpu_time'])} | {fmt(m['real_time'])} | "
              f"{m['steps']:.0f} | {m['rhs_evals']:.0f} | {m['rows']:.0f} | {fmt(m['err_theta_s'])} | "
              f"{fmt(m['err_theta_e'])} | {fmt(m['halved_err_theta_s'])} / {fmt(m['halved_err_theta_e'])} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/bench.json")
