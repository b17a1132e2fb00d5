#!/usr/bin/python3
"""Draw the figures of an identification (`lash identify --out DIR`).

Usage:
    /usr/bin/python3 lash_identify_figures.py --dir DIR [--out DIR/figures] [--dpi 110]

Inputs (written by lash::io::write_identification_outputs, lash/io/identification_output.hpp;
CSV: one header line of column names, then comma-separated numbers, columns read by name):
    DIR/identification.json                   model, units, parameters (titles, the dead zone)
    DIR/diagnostics/torque.csv                t, torque_measured, torque_predicted, residual
    DIR/diagnostics/friction_samples.csv      velocity, friction
    DIR/diagnostics/friction_curve.csv        velocity, friction
    DIR/diagnostics/transmission_samples.csv  deflection, torque   (two-mass)
    DIR/diagnostics/transmission_curve.csv    deflection, torque   (two-mass)

Outputs (PNG, each written to a temporary file and renamed into place):
    torque_fit.png          measured and predicted torque against time, residual below
    friction.png            friction samples and the identified curve against velocity
    transmission.png        transmitted torque against deflection, the dead zone +-h shaded
    residual_histogram.png  histogram of the torque residual with the normal density of its std
A figure whose input files are absent is not drawn, and a PNG of that name left by an earlier run
is removed, so the folder shows this identification only.

Exit status: 0 the figures written; 2 usage / input error (no DIR, no identification.json, a CSV
that lacks a column or holds no number; nothing is written in that case); 1 failure while drawing.
"""

import argparse
import json
import math
import os
import sys

from lash_plotting import EXIT_FAIL, EXIT_USAGE, draw_all, import_pyplot, prepare_out_dir

C_MEAS = "#7f7f7f"
C_MODEL = "#1f77b4"
C_ZONE = "#ff7f0e"

# Figure table: stem -> {input file (under DIR/diagnostics): [columns]}; drawn when every file exists
# (friction: the samples or the curve suffice).
FIGURES = [
    ("torque_fit", {"torque.csv": ["t", "torque_measured", "torque_predicted"]}, "all"),
    ("friction", {"friction_samples.csv": ["velocity", "friction"],
                  "friction_curve.csv": ["velocity", "friction"]}, "any"),
    ("transmission", {"transmission_samples.csv": ["deflection", "torque"],
                      "transmission_curve.csv": ["deflection", "torque"]}, "any"),
    ("residual_histogram", {"torque.csv": ["residual"]}, "all"),
]


class ConfigError(Exception):
    """A usage / input problem: reported on stderr, exit status 2."""


def parse_args(argv):
    p = argparse.ArgumentParser(description="Figures of a lash identification.")
    p.add_argument("--dir", required=True, help="the identification output folder (lash identify --out)")
    p.add_argument("--out", default=None, help="folder for the PNGs (default DIR/figures)")
    p.add_argument("--dpi", type=float, default=110.0, help="PNG resolution (default 110)")
    args = p.parse_args(argv)
    if not (math.isfinite(args.dpi) and 20 <= args.dpi <= 1000):
        p.error("--dpi must be between 20 and 1000")
    return args


def load_csv(path, columns):
    """{column: float ndarray} of a CSV file written by lash (non-numeric cells are an error)."""
    import numpy as np
    try:
        with open(path, "r", newline="") as fh:
            header = fh.readline()
            lines = fh.read().splitlines()
    except OSError as exc:
        raise ConfigError("cannot read input file %s: %s" % (path, exc))
    names = [n.strip() for n in header.strip().split(",")]
    missing = [c for c in columns if c not in names]
    if missing:
        raise ConfigError("input file %s lacks column%s %s (has: %s)" % (
            path, "s" if len(missing) > 1 else "", ", ".join(missing), ", ".join(names)))
    idx = [names.index(c) for c in columns]
    rows = []
    for k, line in enumerate(lines, start=2):
        if not line.strip():
            continue
        cells = line.split(",")
        if len(cells) != len(names):
            raise ConfigError("%s:%d: %d fields, the header has %d" % (path, k, len(cells), len(names)))
        try:
            rows.append([float(cells[i]) if cells[i].strip() else float("nan") for i in idx])
        except ValueError:
            raise ConfigError("%s:%d: not a number in columns %s" % (path, k, ", ".join(columns)))
    data = np.array(rows, dtype=float).reshape(-1, len(idx))
    if data.shape[0] == 0:
        raise ConfigError("input file %s holds no data rows" % path)
    return {c: data[:, j] for j, c in enumerate(columns)}


def load_inputs(d):
    """The report and the data of every figure that can be drawn: (report, {stem: {file: data}})."""
    if not os.path.isdir(d):
        raise ConfigError("identification folder not found: %s" % d)
    report_path = os.path.join(d, "identification.json")
    try:
        with open(report_path, "r") as fh:
            report = json.load(fh)
    except FileNotFoundError:
        raise ConfigError("missing %s (run lash identify --out %s first)" % (report_path, d))
    except (OSError, ValueError) as exc:
        raise ConfigError("cannot read %s: %s" % (report_path, exc))
    if report.get("schema") != "lash.identify/1":
        raise ConfigError("%s: schema %r, expected 'lash.identify/1'" % (report_path, report.get("schema")))
    diag = os.path.join(d, "diagnostics")
    cache = {}
    figures = {}
    for stem, files, rule in FIGURES:
        present = {f: cols for f, cols in files.items() if os.path.isfile(os.path.join(diag, f))}
        if not present or (rule == "all" and len(present) != len(files)):
            continue
        data = {}
        for f, cols in present.items():
            key = (f, tuple(cols))
            if key not in cache:
                cache[key] = load_csv(os.path.join(diag, f), cols)
            data[f] = cache[key]
        figures[stem] = data
    return report, figures


def param(report, name):
    """The value of an identifiable parameter, or None."""
    p = report.get("parameters", {}).get(name)
    if not p or not p.get("identifiable") or p.get("value") is None:
        return None
    return float(p["value"])


def units(report):
    lin = report.get("units") == "linear" and report.get("model") != "two-mass"
    return {"q": "m" if lin else "rad", "v": "m/s" if lin else "rad/s", "f": "N" if lin else "N m"}


def finite(*cols):
    import numpy as np
    m = np.ones_like(cols[0], dtype=bool)
    for c in cols:
        m &= np.isfinite(c)
    return [c[m] for c in cols]


def title(report, text):
    src = report.get("source")
    model = report.get("model", "?")
    return "%s (%s model%s)" % (text, model, ", " + os.path.basename(src) if src else "")


def draw_torque_fit(plt, report, data):
    u = units(report)
    d = data["torque.csv"]
    t, meas, pred = finite(d["t"], d["torque_measured"], d["torque_predicted"])
    fig, (ax, axr) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    ax.plot(t, meas, color=C_MEAS, lw=0.8, label="measured")
    ax.plot(t, pred, color=C_MODEL, lw=1.0, label="predicted by the identified model")
    err = report.get("fit", {}).get("relative_error_percent")
    if err is not None:
        ax.text(0.01, 0.97, "relative error %.3g %%" % err, transform=ax.transAxes, va="top")
    ax.set_ylabel("torque [%s]" % u["f"])
    ax.legend(loc="upper right")
    ax.set_title(title(report, "Measured and predicted torque"))
    axr.plot(t, meas - pred, color=C_MEAS, lw=0.6)
    axr.axhline(0.0, color="black", lw=0.6)
    axr.set_ylabel("residual [%s]" % u["f"])
    axr.set_xlabel("time [s]")
    fig.tight_layout()
    return fig


def draw_friction(plt, report, data):
    u = units(report)
    fig, ax = plt.subplots(figsize=(7, 5))
    if "friction_samples.csv" in data:
        v, f = finite(data["friction_samples.csv"]["velocity"], data["friction_samples.csv"]["friction"])
        ax.plot(v, f, ".", ms=2, color=C_MEAS, alpha=0.5, label="samples (torque minus the other identified terms)")
    if "friction_curve.csv" in data:
        v, f = finite(data["friction_curve.csv"]["velocity"], data["friction_curve.csv"]["friction"])
        order = v.argsort()
        ax.plot(v[order], f[order], color=C_MODEL, lw=1.6, label="identified friction curve")
    notes = []
    for name in ("a0", "a1", "a2", "v_s", "a0_pos", "a0_neg", "a2_pos", "a2_neg"):
        p = report.get("parameters", {}).get(name)
        if p is None:
            continue
        known = p.get("identifiable") and p.get("value") is not None
        notes.append("%s = %s" % (name, "%.4g %s" % (p["value"], p.get("unit", "")) if known else "not identifiable"))
    if notes:
        ax.text(0.01, 0.97, "\n".join(notes), transform=ax.transAxes, va="top", fontsize=9)
    ax.axhline(0.0, color="black", lw=0.5)
    ax.axvline(0.0, color="black", lw=0.5)
    ax.set_xlabel("velocity [%s]" % u["v"])
    ax.set_ylabel("friction [%s]" % u["f"])
    ax.set_title(title(report, "Friction against velocity"))
    ax.legend(loc="center right")
    fig.tight_layout()
    return fig


def draw_transmission(plt, report, data):
    fig, ax = plt.subplots(figsize=(7, 5))
    if "transmission_samples.csv" in data:
        x, c = finite(data["transmission_samples.csv"]["deflection"], data["transmission_samples.csv"]["torque"])
        ax.plot(x, c, ".", ms=2, color=C_MEAS, alpha=0.5, label="samples (motor equation)")
    if "transmission_curve.csv" in data:
        x, c = finite(data["transmission_curve.csv"]["deflection"], data["transmission_curve.csv"]["torque"])
        order = x.argsort()
        ax.plot(x[order], c[order], color=C_MODEL, lw=1.6, label="identified C = K DZ(dtheta; h)")
    h = param(report, "deadzone_halfwidth")
    k = param(report, "K")
    if h is not None:
        ax.axvspan(-h, h, color=C_ZONE, alpha=0.15, label="dead zone |dtheta| <= h = %.4g rad" % h)
    if k is not None:
        ax.text(0.01, 0.97, "K = %.4g N m/rad" % k, transform=ax.transAxes, va="top")
    ax.axhline(0.0, color="black", lw=0.5)
    ax.set_xlabel(r"deflection $\theta_e - N_0\theta_s$ - encoder offset [rad]")
    ax.set_ylabel("transmitted torque C [N m]")
    ax.set_title(title(report, "Transmitted torque against deflection"))
    ax.legend(loc="lower right")
    fig.tight_layout()
    return fig


def draw_residual_histogram(plt, report, data):
    import numpy as np
    u = units(report)
    (r,) = finite(data["torque.csv"]["residual"])
    fig, ax = plt.subplots(figsize=(7, 4.5))
    bins = max(10, min(80, int(math.sqrt(max(r.size, 1)))))
    ax.hist(r, bins=bins, density=True, color=C_MEAS, alpha=0.7, label="residual (%d samples)" % r.size)
    s = float(np.std(r)) if r.size > 1 else 0.0
    if s > 0:
        x = np.linspace(r.min(), r.max(), 400)
        m = float(np.mean(r))
        ax.plot(x, np.exp(-0.5 * ((x - m) / s) ** 2) / (s * math.sqrt(2 * math.pi)), color=C_MODEL, lw=1.4,
                label="normal, mean %.3g, std %.3g %s" % (m, s, u["f"]))
    ax.set_xlabel("measured - predicted torque [%s]" % u["f"])
    ax.set_ylabel("density [1/%s]" % u["f"])
    ax.set_title(title(report, "Torque residual"))
    ax.legend(loc="upper right")
    fig.tight_layout()
    return fig


DRAWERS = {"torque_fit": draw_torque_fit, "friction": draw_friction, "transmission": draw_transmission,
           "residual_histogram": draw_residual_histogram}


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        report, figures = load_inputs(args.dir)
        out_dir = args.out if args.out is not None else os.path.join(args.dir, "figures")
        problem = prepare_out_dir(out_dir)
        if problem:
            raise ConfigError(problem)
    except ConfigError as exc:
        print("lash_identify_figures: error: %s" % exc, file=sys.stderr)
        return EXIT_USAGE
    plt = import_pyplot("lash_identify_figures", args.dpi)
    if plt is None:
        return EXIT_FAIL
    jobs = []
    for stem, _, _ in FIGURES:
        if stem in figures:
            jobs.append((stem, lambda stem=stem: DRAWERS[stem](plt, report, figures[stem])))
            continue
        stale = os.path.join(out_dir, stem + ".png")
        if os.path.exists(stale):
            os.remove(stale)
    return draw_all(plt, jobs, out_dir, args.dpi, "lash_identify_figures")


if __name__ == "__main__":
    sys.exit(main())
