#!/usr/bin/python3
"""Summary figures of a `lash sweep` database (docs/sweep.md).

Usage:
    /usr/bin/python3 lash_sweep_figures.py --db OUT/sweep.db --out OUT/figures
                                           [--metric static_error] [--dpi 110]

Reads the SQLite database (Python's sqlite3, read-only) and writes
    sweep_metrics.png     distribution of every metric, baseline and compensated (samples whose run
                          completed)
    sweep_parameters.png  the main metric (--metric; default static_error for a regulation,
                          max_abs_e_s otherwise) of both runs against each swept parameter
    sweep_status.png      the share of ok / diverged / error samples, and the success rate (ok) against
                          each swept parameter (10 bins)
    sweep_compare.png     compensated against baseline main metric, one point per ok sample
Exit status: 0 written; 2 bad arguments or not a sweep database; 1 unexpected failure.
"""

import argparse
import json
import math
import os
import sqlite3
import sys

from lash_plotting import EXIT_FAIL, EXIT_OK, EXIT_USAGE, save_as
RUNS = ("baseline", "compensated")
COLOURS = {"baseline": "tab:red", "compensated": "tab:blue"}
SKIP = {"window_start", "window_end", "kind"}


def load(path):
    if not os.path.isfile(path):
        raise ValueError(f"--db: no such file ({path})")
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        meta = dict(con.execute("SELECT key, value FROM meta").fetchall())
        if meta.get("format") != "lash-sweep 1":
            raise ValueError(f"--db: not a lash sweep database ({path})")
        keys = json.loads(meta["parameters"])
        rows = []
        for idx, status, params, base, comp in con.execute(
                "SELECT idx, status, parameters, baseline, compensated FROM samples ORDER BY idx"):
            rows.append({"idx": idx, "status": status, "params": json.loads(params),
                         "baseline": json.loads(base) if base else None,
                         "compensated": json.loads(comp) if comp else None})
    except sqlite3.DatabaseError as e:
        raise ValueError(f"--db: not a lash sweep database ({path}: {e})")
    finally:
        con.close()
    return meta, keys, rows


def metric(row, run, name):
    r = row[run]
    if not r or r.get("status") != "completed" or not r.get("metrics"):
        return None
    v = r["metrics"].get(name)
    return v if isinstance(v, (int, float)) and math.isfinite(v) else None


def numeric_keys(keys, rows):
    return [k for k in keys if any(isinstance(r["params"].get(k), (int, float)) and not isinstance(r["params"].get(k), bool)
                                   for r in rows)]


def main_metric(rows, wanted):
    if wanted:
        return wanted
    for r in rows:
        for run in RUNS:
            if r[run] and r[run].get("metrics"):
                return "static_error" if r[run]["metrics"].get("kind") == "regulation" else "max_abs_e_s"
    return "max_abs_e_s"


def panels(plt, count, cols, width, height):
    """A figure of `count` panels on rows of `cols` (the unused ones hidden) and its axes, flat."""
    c = max(1, min(cols, count))
    r = max(1, math.ceil(count / c))
    fig, axes = plt.subplots(r, c, figsize=(width * c, height * r), squeeze=False)
    flat = list(axes.flat)
    for ax in flat[count:]:
        ax.axis("off")
    return fig, flat


def save(plt, fig, out, name, dpi, written):
    fig.tight_layout()
    try:
        written.append(save_as(fig, os.path.join(out, name), dpi))
    finally:
        plt.close(fig)


def draw(meta, keys, rows, out, wanted, dpi):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(out, exist_ok=True)
    name = meta.get("name", "sweep")
    n = len(rows)
    names = []
    for r in rows:
        for run in RUNS:
            if r[run] and r[run].get("metrics"):
                for k, v in r[run]["metrics"].items():
                    if k not in SKIP and k not in names and isinstance(v, (int, float)):
                        names.append(k)
    main = main_metric(rows, wanted)
    written = []

    # 1. distributions
    fig, axes = panels(plt, len(names), 4, 4.0, 2.8)
    for ax, m in zip(axes, names):
        for run in RUNS:
            v = [x for x in (metric(r, run, m) for r in rows) if x is not None]
            if v:
                ax.hist(v, bins=40, alpha=0.55, color=COLOURS[run], label=f"{run} ({len(v)})")
        ax.set_title(m, fontsize=9)
        ax.tick_params(labelsize=7)
    if names:
        axes[0].legend(fontsize=7)
    fig.suptitle(f"{name}: distribution of each metric ({n} samples; completed runs)")
    save(plt, fig, out, "sweep_metrics.png", dpi, written)

    # 2. main metric against each parameter
    pk = numeric_keys(keys, rows)
    if pk:
        fig, axes = panels(plt, len(pk), 3, 4.2, 3.2)
        for ax, k in zip(axes, pk):
            for run in ("compensated", "baseline"):
                pts = [(r["params"][k], metric(r, run, main)) for r in rows]
                pts = [(x, y) for x, y in pts if y is not None and isinstance(x, (int, float))]
                if pts:
                    ax.scatter([x for x, _ in pts], [y for _, y in pts], s=3, alpha=0.4, color=COLOURS[run], label=run)
            ax.set_xlabel(k, fontsize=8)
            ax.set_ylabel(main, fontsize=8)
            ax.tick_params(labelsize=7)
            ax.set_yscale("log")
        axes[0].legend(fontsize=7, markerscale=3)
        fig.suptitle(f"{name}: {main} against each swept parameter")
        save(plt, fig, out, "sweep_parameters.png", dpi, written)

    # 3. status and success rate per parameter bin
    fig, axes = panels(plt, 1 + len(pk), 4, 3.6, 3.0)
    counts = {s: sum(1 for r in rows if r["status"] == s) for s in ("ok", "diverged", "error")}
    ax = axes[0]
    ax.bar(list(counts), [100.0 * c / max(1, n) for c in counts.values()], color=["tab:green", "tab:orange", "tab:gray"])
    for i, c in enumerate(counts.values()):
        ax.text(i, 100.0 * c / max(1, n), str(c), ha="center", va="bottom", fontsize=8)
    ax.set_ylabel("% of samples")
    ax.set_ylim(0, 110)
    ax.set_title(f"status ({n} samples)", fontsize=9)
    for ax, k in zip(axes[1:], pk):
        xs = [r["params"][k] for r in rows]
        lo, hi = min(xs), max(xs)
        bins = 10
        okb, allb = [0] * bins, [0] * bins
        for r, x in zip(rows, xs):
            b = min(bins - 1, int((x - lo) / (hi - lo) * bins)) if hi > lo else 0
            allb[b] += 1
            okb[b] += r["status"] == "ok"
        centres = [lo + (hi - lo) * (b + 0.5) / bins for b in range(bins)]
        rate = [100.0 * o / a if a else float("nan") for o, a in zip(okb, allb)]
        ax.plot(centres, rate, "o-", color="tab:green", ms=3)
        ax.set_ylim(0, 105)
        ax.set_xlabel(k, fontsize=8)
        ax.set_ylabel("success rate [%]", fontsize=8)
        ax.tick_params(labelsize=7)
    fig.suptitle(f"{name}: success rate (ok = every run completed)")
    save(plt, fig, out, "sweep_status.png", dpi, written)

    # 4. compensated against baseline
    pts = [(metric(r, "baseline", main), metric(r, "compensated", main)) for r in rows if r["status"] == "ok"]
    pts = [(b, c) for b, c in pts if b is not None and c is not None and b > 0 and c > 0]
    if pts:
        fig, ax = plt.subplots(figsize=(4.8, 4.4))
        better = sum(1 for b, c in pts if c < b)
        ax.scatter([b for b, _ in pts], [c for _, c in pts], s=4, alpha=0.5, color="tab:blue")
        lo = min(min(b for b, _ in pts), min(c for _, c in pts))
        hi = max(max(b for b, _ in pts), max(c for _, c in pts))
        ax.plot([lo, hi], [lo, hi], "k--", lw=0.8, label="compensated = baseline")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(f"baseline {main}")
        ax.set_ylabel(f"compensated {main}")
        ax.set_title(f"compensated better in {better} of {len(pts)} ok samples", fontsize=9)
        ax.legend(fontsize=7)
        save(plt, fig, out, "sweep_compare.png", dpi, written)
    return written


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--db", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--metric", default="")
    ap.add_argument("--dpi", type=int, default=110)
    try:
        a = ap.parse_args(argv)
    except SystemExit as e:
        return EXIT_USAGE if e.code else EXIT_OK
    try:
        meta, keys, rows = load(a.db)
    except ValueError as e:
        print(f"lash_sweep_figures: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    if not rows:
        print("lash_sweep_figures: error: the database holds no sample", file=sys.stderr)
        return EXIT_USAGE
    try:
        for p in draw(meta, keys, rows, a.out, a.metric, a.dpi):
            print(f"wrote {p}")
    except Exception as e:  # noqa: BLE001 - reported with the exit status of a failure
        print(f"lash_sweep_figures: error while drawing: {e}", file=sys.stderr)
        return EXIT_FAIL
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
