#!/usr/bin/env python3
"""Plot a stability map written by `lash stability --map P1:lo:hi:n --map P2:lo:hi:n --out DIR`.

Usage: lash_stability_map.py MAP.csv OUT.png [--xlabel P1] [--ylabel P2] [--xlog] [--ylog] [--title T]

MAP.csv has the columns p1,p2,stable,max_real_part (one row per grid cell, p1 outer, p2 inner).
The PNG shows max Re of the six closed-loop roots (the margin of the slowest root, 1/s) as a colour
map with a symmetric-log scale, hatches the unstable cells and draws the stability boundary
(max Re = 0). The file is written to a temporary name and renamed, so a failed run leaves no
partial PNG. Needs numpy and matplotlib (Agg backend, no display).
"""
import argparse
import math
import sys

from lash_plotting import save_as


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--xlabel", default="p1")
    ap.add_argument("--ylabel", default="p2")
    ap.add_argument("--xlog", action="store_true")
    ap.add_argument("--ylog", action="store_true")
    ap.add_argument("--title", default="")
    a = ap.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import SymLogNorm
    import numpy as np

    rows = []
    with open(a.csv) as f:
        header = f.readline().strip().split(",")
        if header != ["p1", "p2", "stable", "max_real_part"]:
            sys.exit(f"{a.csv}: unexpected header {header}")
        for line in f:
            if line.strip():
                p1, p2, st, mr = line.strip().split(",")
                rows.append((float(p1), float(p2), int(st), float(mr) if mr != "nan" else math.nan))
    if not rows:
        sys.exit(f"{a.csv}: no data")
    xs = sorted({r[0] for r in rows})
    ys = sorted({r[1] for r in rows})
    ix = {v: i for i, v in enumerate(xs)}
    iy = {v: i for i, v in enumerate(ys)}
    mre = np.full((len(ys), len(xs)), np.nan)
    stable = np.zeros((len(ys), len(xs)))
    for p1, p2, st, mr in rows:
        mre[iy[p2], ix[p1]] = mr
        stable[iy[p2], ix[p1]] = st
    X, Y = np.meshgrid(np.array(xs), np.array(ys))

    fig, ax = plt.subplots(figsize=(7.5, 5.5), dpi=120)
    finite = mre[np.isfinite(mre)]
    lim = float(np.max(np.abs(finite))) if finite.size else 1.0
    lim = lim if lim > 0 else 1.0
    lin = max(lim * 1e-4, 1e-6)
    pc = ax.pcolormesh(X, Y, mre, shading="nearest", cmap="RdBu_r", norm=SymLogNorm(linthresh=lin, vmin=-lim, vmax=lim))
    cb = fig.colorbar(pc, ax=ax)
    cb.set_label("max Re of the roots [1/s] (margin of the slowest root)")
    if np.any(stable == 0):
        ax.contourf(X, Y, 1 - stable, levels=[0.5, 1.5], colors="none", hatches=["//"])
    if len(xs) > 1 and len(ys) > 1 and finite.size and np.nanmin(mre) < 0 < np.nanmax(mre):
        ax.contour(X, Y, mre, levels=[0.0], colors="k", linewidths=1.5)
    if a.xlog:
        ax.set_xscale("log")
    if a.ylog:
        ax.set_yscale("log")
    ax.set_xlabel(a.xlabel)
    ax.set_ylabel(a.ylabel)
    n_st = int(stable.sum())
    ax.set_title((a.title + "\n" if a.title else "") + f"stable (blue) {n_st} / {stable.size} cells; hatched: unstable")
    fig.tight_layout()
    try:
        save_as(fig, a.png)
    finally:
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
