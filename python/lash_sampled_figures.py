#!/usr/bin/env python3
"""Bode and Nyquist figures of the sampled loop written by `lash stability --sampled --out DIR`.

Usage: lash_sampled_figures.py RESPONSE.csv OUTDIR [--title T] [--nyquist-frequency W]

RESPONSE.csv has the columns omega,re,im (the loop gain L(e^{j omega T}) with the loop broken at the
torque input, omega in rad/s up to the Nyquist frequency). Writes OUTDIR/bode.png (|L| in dB and
arg L in degrees against omega, the 0 dB and -180 deg lines) and OUTDIR/nyquist.png (L and its mirror
image for negative frequencies, the critical point -1 and the unit circle, zoomed on -1). Each PNG is
written to a temporary name and renamed, so a failed run leaves no partial file. Needs numpy and
matplotlib (Agg backend, no display).
"""
import argparse
import os
import sys


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp)
    os.replace(tmp, path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("outdir")
    ap.add_argument("--title", default="")
    ap.add_argument("--nyquist-frequency", type=float, default=None)
    a = ap.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    with open(a.csv) as f:
        header = f.readline().strip().split(",")
        if header != ["omega", "re", "im"]:
            sys.exit(f"{a.csv}: unexpected header {header}")
        data = np.array([[float(x) for x in line.split(",")] for line in f if line.strip()])
    if data.size == 0:
        sys.exit(f"{a.csv}: no data")
    w, L = data[:, 0], data[:, 1] + 1j * data[:, 2]
    mag = 20 * np.log10(np.maximum(np.abs(L), 1e-300))
    phase = np.degrees(np.unwrap(np.angle(L)))

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.5, 6.5), dpi=120, sharex=True)
    ax1.semilogx(w, mag, color="C0")
    ax1.axhline(0.0, color="0.5", lw=0.8, ls="--")
    ax1.set_ylabel("|L| [dB]")
    ax1.grid(True, which="both", alpha=0.3)
    ax2.semilogx(w, phase, color="C1")
    for k in range(-6, 3):
        if phase.min() - 180 < -180 + 360 * k < phase.max() + 180:
            ax2.axhline(-180 + 360 * k, color="0.5", lw=0.8, ls="--")
    ax2.set_ylabel("arg L [deg]")
    ax2.set_xlabel("omega [rad/s]")
    ax2.grid(True, which="both", alpha=0.3)
    if a.nyquist_frequency:
        for ax in (ax1, ax2):
            ax.axvline(a.nyquist_frequency, color="C3", lw=0.8, ls=":")
    ax1.set_title(("Loop gain at the torque input" + (": " + a.title if a.title else "")), fontsize=9)
    fig.tight_layout()
    save(fig, os.path.join(a.outdir, "bode.png"))
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.5, 6.0), dpi=120)
    ax.plot(L.real, L.imag, color="C0", label="L(e^{j omega T}), omega > 0")
    ax.plot(L.real, -L.imag, color="C0", ls="--", lw=0.8, label="omega < 0")
    t = np.linspace(0, 2 * np.pi, 400)
    ax.plot(np.cos(t), np.sin(t), color="0.6", lw=0.8)
    ax.plot([-1], [0], "x", color="C3", ms=9, mew=2, label="-1")
    ax.set_xlim(-3, 2)
    ax.set_ylim(-2.5, 2.5)
    ax.set_aspect("equal")
    ax.set_xlabel("Re L")
    ax.set_ylabel("Im L")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title("Nyquist" + (": " + a.title if a.title else ""), fontsize=9)
    fig.tight_layout()
    save(fig, os.path.join(a.outdir, "nyquist.png"))
    plt.close(fig)


if __name__ == "__main__":
    main()
