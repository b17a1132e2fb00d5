#!/usr/bin/python3
"""Draw the validation figures of the plant models (docs/plant-models.md).

Usage:
    /usr/bin/python3 python/lash_plant_model_figures.py --out docs/img [--runs DIR] [--dpi 110]

The bristle-friction curves are computed here with numpy/scipy from the equations of
docs/plant-models.md (an independent implementation of include/lash/model/lugre.hpp, on the parameter
set of Canudas de Wit et al. 1995 that tests/unit/test_lugre.cpp uses), so the figures also cross-check
the C++ numbers quoted in the document. The transmission figure plots the laws of
include/lash/model/transmission.hpp; with --runs DIR (the output folder of
`lash simulate scenarios/paper-experiment-physical.toml --out DIR`) it adds the closed-loop samples of
the transmitted torque against the deflection.

Outputs (PNG, each written to a temporary file and renamed into place):
    plant_models_lugre.png         Stribeck curve, frictional lag, presliding, break-away, stick-slip, Dahl loop
    plant_models_transmission.png  sigmoid, smooth and sharp dead zones; physical backlash in closed loop

Exit status: 0 written; 1 failure while drawing; 2 usage error (missing numpy/scipy/matplotlib, bad --runs).
"""

import argparse
import csv
import math
import os
import sys

from lash_plotting import EXIT_FAIL, EXIT_OK, EXIT_USAGE, save_as

# Canudas de Wit et al. (1995), Table I; unit mass.
S0, S1, S2, FC, FS, VS = 1e5, math.sqrt(1e5), 0.4, 1.0, 1.5, 1e-3


def g(v):
    return FC + (FS - FC) * math.exp(-(v / VS) ** 2)


def zdot(v, z):
    return v - S0 * abs(v) * z / g(v)


def force(v, z):
    return S0 * z + S1 * zdot(v, z) + S2 * v


def mass_rhs(applied):
    def f(t, s):
        x, v, z = s
        zd = zdot(v, z)
        return [v, applied(t, x) - (S0 * z + S1 * zd + S2 * v), zd]

    return f


def solve(rhs, t_end, y0, **kw):
    from scipy.integrate import solve_ivp

    return solve_ivp(rhs, (0.0, t_end), y0, method="LSODA", rtol=1e-8, atol=1e-12, **kw)


def lugre_figure(plt, np, out, dpi):
    fig, ax = plt.subplots(2, 3, figsize=(13, 7.5))

    # Stribeck curve
    v = np.linspace(-0.01, 0.01, 801)
    ax[0, 0].plot(v * 1e3, [g(x) * np.sign(x) + S2 * x for x in v], color="#1f77b4")
    ax[0, 0].set(title="steady state: the Stribeck curve", xlabel="v [mm/s]", ylabel="F [N]")

    # frictional lag
    for omega, col in ((1.0, "#2ca02c"), (10.0, "#ff7f0e"), (25.0, "#d62728")):
        vel = lambda t, w=omega: 1e-3 * (math.cos(w * t) + 1.5)
        period = 2 * math.pi / omega
        sol = solve(lambda t, z: [zdot(vel(t), z[0])], 3 * period, [g(vel(0)) / S0],
                    t_eval=np.linspace(2 * period, 3 * period, 2000))
        vv = np.array([vel(t) for t in sol.t])
        ax[0, 1].plot(vv * 1e3, [force(a, b) for a, b in zip(vv, sol.y[0])], color=col, label=f"omega = {omega:g} rad/s")
    vs = np.linspace(0.5e-3, 2.5e-3, 200)
    ax[0, 1].plot(vs * 1e3, [g(x) + S2 * x for x in vs], "k--", lw=0.8, label="steady state")
    ax[0, 1].set(title="frictional lag: v = 1e-3 (cos wt + 1.5)", xlabel="v [mm/s]", ylabel="F [N]")
    ax[0, 1].legend(fontsize=7)

    # presliding
    fr = np.linspace(0.01, 0.9, 12)
    xs = []
    for a in fr:
        sol = solve(mass_rhs(lambda t, x, a=a: a * FS * min(t / 2.0, 1.0)), 4.0, [0.0, 0.0, 0.0])
        xs.append(sol.y[0, -1])
    ff = np.linspace(0.0, 0.92, 200)
    ax[0, 2].plot(-(FS / S0) * np.log(1 - ff) * 1e6, ff * FS, color="#1f77b4", label="-(Fs/s0) ln(1 - Fa/Fs)")
    ax[0, 2].plot(np.array(xs) * 1e6, fr * FS, "o", color="#d62728", ms=4, label="simulated, at rest")
    ax[0, 2].plot(ff * FS / S0 * 1e6, ff * FS, ":", color="k", lw=0.8, label="stiffness sigma0")
    ax[0, 2].set(title="presliding displacement", xlabel="x [um]", ylabel="applied force [N]")
    ax[0, 2].legend(fontsize=7)

    # break-away vs force rate
    rates = [1, 2, 5, 10, 20, 50]
    fb = []
    for r in rates:
        ev = lambda t, s: s[0] - 10 * FS / S0
        ev.terminal = True
        sol = solve(mass_rhs(lambda t, x, r=r: r * t), 10.0, [0.0, 0.0, 0.0], events=ev)
        fb.append(r * sol.t_events[0][0])
    ax[1, 0].semilogx(rates, fb, "o-", color="#1f77b4")
    ax[1, 0].axhline(FS, color="k", ls="--", lw=0.8)
    ax[1, 0].set(title="break-away force against force rate", xlabel="dF/dt [N/s]", ylabel="break-away force [N]")

    # stick-slip
    k, vp = 2.0, 0.1
    sol = solve(mass_rhs(lambda t, x: k * (vp * t - x)), 30.0, [0.0, 0.0, 0.0], t_eval=np.linspace(0, 30, 6000), max_step=1e-3)
    ax[1, 1].plot(sol.t, sol.y[1], color="#1f77b4", label="mass velocity [m/s]")
    ax[1, 1].plot(sol.t, k * (vp * sol.t - sol.y[0]), color="#ff7f0e", label="spring force [N]")
    ax[1, 1].set(title="stick-slip: k = 2 N/m pulled at 0.1 m/s", xlabel="t [s]")
    ax[1, 1].legend(fontsize=7)

    # Dahl loop
    s0d, A = 2.0e3, 1e-3
    for omega, col in ((1.0, "#1f77b4"), (100.0, "#d62728")):
        period = 2 * math.pi / omega
        vel = lambda t, w=omega: A * w * math.cos(w * t)
        sol = solve(lambda t, z: [vel(t) - s0d * abs(vel(t)) * z[0] / FC], 3 * period, [0.0],
                    t_eval=np.linspace(2 * period, 3 * period, 2000), max_step=period / 2000)
        ax[1, 2].plot(A * np.sin(omega * sol.t) * 1e3, s0d * sol.y[0], color=col, lw=2 if omega == 1 else 1,
                      ls="-" if omega == 1 else "--", label=f"omega = {omega:g} rad/s")
    ax[1, 2].axhline(FC * math.tanh(s0d * A / FC), color="k", ls=":", lw=0.8)
    ax[1, 2].set(title="Dahl: rate-independent hysteresis", xlabel="x [mm]", ylabel="F [N]")
    ax[1, 2].legend(fontsize=7)

    fig.tight_layout()
    save_as(fig, os.path.join(out, "plant_models_lugre.png"), dpi)


def softplus(x, np):
    return np.maximum(x, 0) + np.log1p(np.exp(-np.abs(x)))


def transmission_figure(plt, np, out, dpi, runs):
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    j0, K = 0.1, 1.0
    x = np.linspace(-0.5, 0.5, 2001)
    dz = np.where(x > j0, x - j0, np.where(x < -j0, x + j0, 0.0))
    ax[0].plot(x / j0, K * dz / (K * j0), "k", lw=1, label="sharp dead zone, h = j0")
    ax[0].plot(x / j0, (x - 4 * j0 * np.tanh(x / (4 * j0))) / j0, color="#1f77b4", label="paper's sigmoid (c = 1/(2 j0))")
    for eps, col in ((0.02, "#ff7f0e"), (0.005, "#2ca02c")):
        c = eps * (softplus((x - j0) / eps, np) - softplus((-x - j0) / eps, np))
        ax[0].plot(x / j0, c / j0, color=col, label=f"smooth, eps = {eps / j0:g} j0")
    ax[0].axvspan(-1, 1, color="#dddddd", alpha=0.5)
    ax[0].set(title="transmission laws", xlabel="deflection / j0", ylabel="C / (K j0)")
    ax[0].legend(fontsize=7)
    if runs:
        for name, col in (("baseline", "#7f7f7f"), ("compensated", "#1f77b4")):
            rows = read_csv(os.path.join(runs, "paper-experiment-physical", name + ".csv"))
            ax[1].plot(rows["dtheta"], rows["C"], ".", ms=1.5, color=col, label=name)
        ax[1].axvspan(-0.48, 0.48, color="#dddddd", alpha=0.5)
        ax[1].set(title="physical backlash in closed loop (paper-experiment-physical)", xlabel="deflection [rad]",
                  ylabel="C [N m]")
        ax[1].legend(fontsize=7)
    else:
        ax[1].set_axis_off()
    fig.tight_layout()
    save_as(fig, os.path.join(out, "plant_models_transmission.png"), dpi)


def read_csv(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r)
        cols = {h: [] for h in header}
        for row in r:
            for h, v in zip(header, row):
                cols[h].append(float(v))
    return cols


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", required=True)
    p.add_argument("--runs", default=None)
    p.add_argument("--dpi", type=int, default=110)
    a = p.parse_args(argv)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
        import scipy  # noqa: F401
    except ImportError as e:
        print(f"lash_plant_model_figures: {e}", file=sys.stderr)
        return EXIT_USAGE
    if a.runs and not os.path.isdir(os.path.join(a.runs, "paper-experiment-physical")):
        print(f"lash_plant_model_figures: --runs {a.runs}: no paper-experiment-physical/ inside", file=sys.stderr)
        return EXIT_USAGE
    os.makedirs(a.out, exist_ok=True)
    try:
        lugre_figure(plt, np, a.out, a.dpi)
        transmission_figure(plt, np, a.out, a.dpi, a.runs)
    except Exception as e:  # noqa: BLE001
        print(f"lash_plant_model_figures: {e}", file=sys.stderr)
        return EXIT_FAIL
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
