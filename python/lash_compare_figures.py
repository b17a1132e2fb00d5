#!/usr/bin/python3
"""Figures of a `lash compare` output folder (docs/compensators.md, "Comparing methods").

Usage:
    /usr/bin/python3 lash_compare_figures.py --dir OUT --out OUT/figures [--dpi 110]

Reads OUT/compare.json and OUT/compare_traces.csv and writes
    compare_<case>.png   the load position error e_s of every method against time, one panel per
                         sensor set (a diverged run ends where it stopped)
    compare_scores.png   heat map of the row scores (rows: case / sensor set, columns: methods;
                         1 = best of the row), the overall score and rank under each method
Exit status: 0 written; 2 bad arguments or not a lash compare folder; 1 unexpected failure.
"""

import argparse
import csv
import json
import math
import os
import sys

from lash_plotting import EXIT_FAIL, EXIT_OK, EXIT_USAGE, draw_all, import_pyplot, prepare_out_dir, style_axes

PROG = "lash_compare_figures.py"


def load(folder):
    jpath = os.path.join(folder, "compare.json")
    tpath = os.path.join(folder, "compare_traces.csv")
    for p in (jpath, tpath):
        if not os.path.isfile(p):
            raise ValueError("--dir: %s not found (is %s a lash compare output folder?)" % (p, folder))
    with open(jpath, encoding="utf-8") as f:
        summary = json.load(f)
    if summary.get("format") != "lash-compare 1":
        raise ValueError("--dir: %s is not a lash compare result" % jpath)
    traces = {}
    with open(tpath, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            key = (row["case"], row["sensor"], row["method"])
            tr = traces.setdefault(key, ([], []))
            tr[0].append(float(row["t"]))
            tr[1].append(float(row["e_s"]))
    return summary, traces


def draw_case(plt, summary, traces, case):
    sensors = [s["name"] for s in summary["sensors"]]
    methods = [m["name"] for m in summary["methods"]]
    fig, axes = plt.subplots(len(sensors), 1, figsize=(9, 2.8 * len(sensors)), sharex=True, squeeze=False)
    for ax, sensor in zip(axes[:, 0], sensors):
        for method in methods:
            t, e = traces.get((case["name"], sensor, method), ([], []))
            if t:
                ax.plot(t, e, lw=1.0, label=method)
        style_axes(ax, "t [s]" if sensor == sensors[-1] else "", "e_s [rad]")
        ax.set_title("sensors: %s" % sensor)
        ax.legend(loc="best", fontsize=8)
    fig.suptitle("%s (%s): %s" % (case["name"], case["kind"], case.get("description", "")))
    fig.tight_layout()
    return fig


def draw_scores(plt, summary):
    import numpy as np
    methods = [m["name"] for m in summary["methods"]]
    rows, labels = [], []
    for case in summary["cases"]:
        for sensor in summary["sensors"]:
            vals = []
            for method in methods:
                run = next(r for r in summary["runs"]
                           if r["case"] == case["name"] and r["sensor"] == sensor["name"] and r["method"] == method)
                vals.append(run["score"] if run["score"] is not None else float("nan"))
            rows.append(vals)
            labels.append("%s / %s" % (case["name"], sensor["name"]))
    data = np.array(rows, dtype=float)
    fig, ax = plt.subplots(figsize=(2.0 + 1.6 * len(methods), 1.2 + 0.45 * len(rows)))
    im = ax.imshow(np.log10(data), cmap="viridis_r", aspect="auto", vmin=0.0)
    ranking = {r["method"]: r for r in summary["ranking"]}
    ax.set_xticks(range(len(methods)))
    ax.set_xticklabels(["%s\n#%d (%.3g)" % (m, ranking[m]["rank"], ranking[m]["overall"] or float("nan")) for m in methods])
    ax.set_yticks(range(len(labels)))
    ax.set_yticklabels(labels)
    for i in range(data.shape[0]):
        for j in range(data.shape[1]):
            v = data[i, j]
            ax.text(j, i, "-" if math.isnan(v) else "%.3g" % v, ha="center", va="center", fontsize=8,
                    color="white" if v > 3 else "black")
    cb = fig.colorbar(im, ax=ax)
    cb.set_label("log10 row score (0 = best of the row)")
    ax.set_title("%s: row scores (lower is better)" % summary.get("name", "compare"))
    fig.tight_layout()
    return fig


def main(argv=None):
    ap = argparse.ArgumentParser(prog=PROG, description="Figures of a lash compare output folder")
    ap.add_argument("--dir", required=True, help="the folder lash compare wrote (compare.json, compare_traces.csv)")
    ap.add_argument("--out", required=True, help="folder for the PNG files (created if needed)")
    ap.add_argument("--dpi", type=int, default=110)
    args = ap.parse_args(argv)
    try:
        summary, traces = load(args.dir)
    except (ValueError, OSError, json.JSONDecodeError, KeyError) as exc:
        print("%s: error: %s" % (PROG, exc), file=sys.stderr)
        return EXIT_USAGE
    err = prepare_out_dir(args.out)
    if err:
        print("%s: error: %s" % (PROG, err), file=sys.stderr)
        return EXIT_USAGE
    plt = import_pyplot(PROG, args.dpi)
    if plt is None:
        return EXIT_FAIL
    jobs = [("compare_%s" % c["name"], (lambda c=c: draw_case(plt, summary, traces, c))) for c in summary["cases"]]
    jobs.append(("compare_scores", lambda: draw_scores(plt, summary)))
    return draw_all(plt, jobs, args.out, args.dpi, PROG)


if __name__ == "__main__":
    sys.exit(main())
