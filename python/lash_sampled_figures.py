#!/usr/bin/env python3
"""Bode and Nyquist figures of the sampled loop written by `lash stability --sampled --out DIR`.

Usage: lash_sampled_figures.py RESPONSE.csv OUTDIR [--title T] [--nyquist-frequency W]

RESPONSE.csv has the columns omega,re,im (the loop gain L(e^{j omega T}) with the loop broken at the
torque input, omega in rad/s up to the Nyquist frequency). Writes OUTDIR/bode.png (|L| in dB and
arg L in degrees against omega, the 0 dB and -180 deg lines) and OUTDIR/nyquist.png (L and its mirror
image for negative frequencies, the critical point -1 and the unit circle, zoomed on -1). Each PNG is
written through lash_plotting.save_as (a temporary name renamed: no partial file). Exit status as
lash_plotting: 0 written, 1 failure, 2 bad input. Needs numpy and matplotlib (Agg backend).
"""
import argparse
import os
import sys

from lash_plotting import EXIT_FAIL, EXIT_USAGE, import_pyplot, save_as, style_axes


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("outdir")
    ap.add_argument("--title", default="")
    ap.add_argument("--nyquist-frequency", type=float, default=None)
    a = ap.parse_args(argv)

    plt = import_pyplot("lash_sampled_figures.py", 120)
    if plt is None:
        return EXIT_FAIL
    import numpy as np

    with open(a.csv) as f:
        header = f.readline().strip().split(",")
        if header != ["omega", "re", "im"]:
            print(f"{a.csv}: unexpected header {header}", file=sys.stderr)
            return EXIT_USAGE
        data = np.array([[float(x) for x in line.split(",")] for line in f if line.strip()])
    if data.size == 0:
        print(f"{a.csv}: no data", file=sys.stderr)
        return EXIT_USAGE
    w, L = data[:, 0], data[:, 1] + 1j * data[:, 2]
    mag = 20 * np.log10(np.maximum(np.abs(L), 1e-300))
    phase = np.degrees(np.unwrap(np.angle(L)))

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
    ax1.semilogx(w, mag, color="C0")
    ax1.axhline(0.0, color="0.5", lw=0.8, ls="--")
    style_axes(ax1, "", "|L| [dB]")
    ax2.semilogx(w, phase, color="C1")
    for k in range(-6, 3):
        if phase.min() - 180 < -180 + 360 * k < phase.max() + 180:
            ax2.axhline(-180 + 360 * k, color="0.5", lw=0.8, ls="--")
    style_axes(ax2, "omega [rad/s]", "arg L [deg]")
    if a.nyquist_frequency:
        for ax in (ax1, ax2):
            ax.axvline(a.nyquist_frequency, color="C3", lw=0.8, ls=":")
    ax1.set_title(("Loop gain at the torque input" + (": " + a.title if a.title else "")), fontsize=9)
    fig.tight_layout()
    try:
        save_as(fig, os.path.join(a.outdir, "bode.png"))
    finally:
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.5, 6.0))
    ax.plot(L.real, L.imag, color="C0", label="L(e^{j omega T}), omega > 0")
    ax.plot(L.real, -L.imag, color="C0", ls="--", lw=0.8, label="omega < 0")
    t = np.linspace(0, 2 * np.pi, 400)
    ax.plot(np.cos(t), np.sin(t), color="0.6", lw=0.8)
    ax.plot([-1], [0], "x", color="C3", ms=9, mew=2, label="-1")
    ax.set_xlim(-3, 2)
    ax.set_ylim(-2.5, 2.5)
    ax.set_aspect("equal")
    style_axes(ax, "Re L", "Im L")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title("Nyquist" + (": " + a.title if a.title else ""), fontsize=9)
    fig.tight_layout()
    try:
        save_as(fig, os.path.join(a.outdir, "nyquist.png"))
    finally:
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
