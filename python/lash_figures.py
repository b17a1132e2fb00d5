#!/usr/bin/python3
"""Draw the figures of Merzouki, Cadiou & M'Sirdi (2004) from a `lash reproduce` run.

Usage:
    /usr/bin/python3 lash_figures.py --run-dir OUT [--out OUT/figures]
                                     [--only fig06,fig10] [--n0 59] [--dpi 110]

Inputs (CSV: one header line of column names, then comma-separated numbers;
columns are read by name, extra columns are ignored, a run that diverged may
simply end early):
    OUT/paper-simulation/{baseline,compensated}.csv
    OUT/paper-experiment/{baseline,compensated}.csv
    OUT/transmission.csv
    OUT/metrics.json              (optional: numbers shown in legends)
    OUT/paper-simulation/run.json (optional: "N0", used for Fig. 10)

Exit status: 0 all requested figures written; 2 usage / configuration error
(bad arguments, missing input file or column; nothing is written in that
case); 1 unexpected failure while drawing.
"""

import argparse
import json
import math
import os
import sys

from lash_plotting import EXIT_FAIL, EXIT_USAGE, draw_all, import_pyplot, prepare_out_dir, style_axes

DEFAULT_N0 = 59.0
HYSTERESIS_WINDOW_S = 20.0  # last two periods of the 10 s sine

SIM = "paper-simulation"
EXP = "paper-experiment"
SIM_BASE = os.path.join(SIM, "baseline.csv")
SIM_COMP = os.path.join(SIM, "compensated.csv")
EXP_BASE = os.path.join(EXP, "baseline.csv")
EXP_COMP = os.path.join(EXP, "compensated.csv")
TRANSMISSION = "transmission.csv"

# Colours / styles shared by every figure.
C_BEFORE = "#d62728"   # before compensation (PD only)
C_AFTER = "#1f77b4"    # after compensation
C_DESIRED = "black"
LBL_BEFORE = "before compensation"
LBL_AFTER = "after compensation"

# Axis labels (quantity [unit]).
L_T = "time [s]"
L_THS = r"$\theta_s$ [rad]"
L_ES = r"$e_s = \theta_s - \theta_s^d$ [rad]"
L_THE = r"$\theta_e$ [rad]"
L_EE = r"$\theta_e - \theta_e^{ref}$ [rad]"
L_U = r"$U$ [N m]"


class ConfigError(Exception):
    """A usage / configuration problem: reported on stderr, exit status 2."""


# --------------------------------------------------------------------------
# Figure table: (key, file name stem, {input file: [columns needed]}); the drawer for
# each key is in DRAWERS (below the drawing functions).
# --------------------------------------------------------------------------
FIGURES = [
    ("fig03", "fig03_transmission",
     {TRANSMISSION: ["dtheta_over_j0", "C_sigmoid_over_Kj0",
                     "C_deadzone_j0_over_Kj0", "C_deadzone_4j0_over_Kj0"]}),
    ("fig06", "fig06_sim_before", {SIM_BASE: ["t", "theta_sd", "theta_s", "e_s"]}),
    ("fig07", "fig07_sim_after", {SIM_COMP: ["t", "theta_sd", "theta_s", "e_s"]}),
    ("fig08", "fig08_sim_input_before", {SIM_BASE: ["t", "theta_eref", "theta_e", "e_e_ref"]}),
    ("fig09", "fig09_sim_input_after", {SIM_COMP: ["t", "theta_eref", "theta_e", "e_e_ref"]}),
    ("fig10", "fig10_hysteresis",
     {SIM_BASE: ["t", "theta_e", "theta_s", "theta_sd"], SIM_COMP: ["t", "theta_e", "theta_s", "theta_sd"]}),
    ("fig11", "fig11_torque",
     {SIM_BASE: ["t", "U", "dtheta", "C"], SIM_COMP: ["t", "U", "dtheta", "C", "w_hat"]}),
    ("fig12", "fig12_exp_position",
     {EXP_BASE: ["t", "theta_sd", "theta_s"], EXP_COMP: ["t", "theta_sd", "theta_s"]}),
    ("fig13", "fig13_exp_velocity", {EXP_BASE: ["t", "dtheta_s"], EXP_COMP: ["t", "dtheta_s"]}),
    ("fig14", "fig14_exp_control", {EXP_BASE: ["t", "U"], EXP_COMP: ["t", "U"]}),
    ("overview", "overview",
     {SIM_BASE: ["t", "e_s", "theta_e", "theta_s", "theta_sd"], SIM_COMP: ["t", "e_s", "theta_e", "theta_s", "theta_sd"],
      EXP_BASE: ["t", "theta_sd", "theta_s", "U"], EXP_COMP: ["t", "theta_sd", "theta_s", "U"]}),
]
FIGURE_KEYS = [f[0] for f in FIGURES]


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="lash_figures.py",
        description="Draw the paper's figures (PNG) from the CSVs written by `lash reproduce`.")
    p.add_argument("--run-dir", required=True, metavar="DIR",
                   help="output folder of `lash reproduce` (holds paper-simulation/, "
                        "paper-experiment/, transmission.csv)")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="folder for the PNGs (created if missing; default RUN_DIR/figures)")
    p.add_argument("--only", metavar="LIST", default=None,
                   help="comma-separated subset of: " + ",".join(FIGURE_KEYS)
                        + " (also accepts full file stems such as fig06_sim_before)")
    p.add_argument("--n0", type=float, default=None,
                   help="gear ratio N0 for Fig. 10 (default: 'N0' from "
                        "paper-simulation/run.json, else 59)")
    p.add_argument("--dpi", type=float, default=110.0, help="PNG resolution (default 110)")
    args = p.parse_args(argv)

    if args.only is None:
        args.selected = list(FIGURE_KEYS)
    else:
        wanted = [w.strip() for w in args.only.split(",") if w.strip()]
        if not wanted:
            p.error("--only: empty figure list")
        by_stem = {f[1]: f[0] for f in FIGURES}
        sel = []
        for w in wanted:
            key = w[:-4] if w.endswith(".png") else w
            key = by_stem.get(key, key)
            if key.startswith("fig") and key[3:].isdigit() and len(key) == 4:
                key = "fig0" + key[3:]  # fig6 -> fig06
            if key not in FIGURE_KEYS:
                p.error("--only: unknown figure '%s' (choose from %s)" % (w, ",".join(FIGURE_KEYS)))
            if key not in sel:
                sel.append(key)
        args.selected = [k for k in FIGURE_KEYS if k in sel]
    if args.n0 is not None and not (math.isfinite(args.n0) and args.n0 > 0):
        p.error("--n0 must be a positive number")
    if not (math.isfinite(args.dpi) and 20 <= args.dpi <= 1000):
        p.error("--dpi must be between 20 and 1000")
    return args


# --------------------------------------------------------------------------
# Input
# --------------------------------------------------------------------------
def read_header(path):
    try:
        with open(path, "r", newline="") as fh:
            line = fh.readline()
    except FileNotFoundError:
        raise ConfigError("missing input file: %s" % path)
    except OSError as exc:
        raise ConfigError("cannot read input file %s: %s" % (path, exc))
    names = [n.strip().strip('"') for n in line.strip().split(",")]
    if not line.strip() or not any(names):
        raise ConfigError("input file %s is empty (expected a header line of column names)" % path)
    return names


def load_columns(path, columns):
    """Return {column: float ndarray} for the requested columns of a CSV file.

    Tolerates a truncated last line (a run that stopped mid-write) and
    non-numeric cells (read as NaN)."""
    import numpy as np
    names = read_header(path)
    missing = [c for c in columns if c not in names]
    if missing:
        raise ConfigError("input file %s lacks required column%s: %s (has: %s)" % (
            path, "s" if len(missing) > 1 else "", ", ".join(missing), ", ".join(names)))
    idx = [names.index(c) for c in columns]
    ncol = len(names)
    data = None
    try:
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=idx, ndmin=2,
                              dtype=float)
    except ValueError:
        data = None
    if data is None:
        rows = []
        with open(path, "r", newline="") as fh:
            fh.readline()
            for line in fh:
                cells = line.strip().split(",")
                if len(cells) != ncol:
                    continue  # truncated / malformed line
                row = []
                for i in idx:
                    try:
                        row.append(float(cells[i]))
                    except ValueError:
                        row.append(float("nan"))
                rows.append(row)
        data = np.array(rows, dtype=float).reshape(-1, len(idx))
    return {c: data[:, k] for k, c in enumerate(columns)}


def load_inputs(run_dir, selected):
    """Check and load every file/column needed by the selected figures (before drawing)."""
    need = {}
    for key, _stem, files in FIGURES:
        if key not in selected:
            continue
        for f, cols in files.items():
            lst = need.setdefault(f, [])
            for c in cols:
                if c not in lst:
                    lst.append(c)
    # Report every missing file at once, then columns.
    missing = [os.path.join(run_dir, f) for f in need if not os.path.isfile(os.path.join(run_dir, f))]
    if missing:
        raise ConfigError("missing input file%s: %s" % ("s" if len(missing) > 1 else "",
                                                         ", ".join(missing)))
    data = {}
    for f, cols in need.items():
        data[f] = load_columns(os.path.join(run_dir, f), cols)
        data[f]["__file__"] = f
    return data


def load_json(path):
    try:
        with open(path, "r") as fh:
            return json.load(fh)
    except FileNotFoundError:
        return None
    except (OSError, ValueError) as exc:
        print("lash_figures: warning: ignoring unreadable %s: %s" % (path, exc), file=sys.stderr)
        return None


def find_key(obj, key):
    """First value of `key` found in a nested JSON object (breadth first)."""
    queue = [obj]
    while queue:
        o = queue.pop(0)
        if isinstance(o, dict):
            if key in o:
                return o[key]
            queue.extend(o.values())
        elif isinstance(o, list):
            queue.extend(o)
    return None


def resolve_n0(args):
    if args.n0 is not None:
        return args.n0
    run = load_json(os.path.join(args.run_dir, SIM, "run.json"))
    if run is not None:
        v = find_key(run, "N0")
        try:
            v = float(v)
            if math.isfinite(v) and v > 0:
                return v
        except (TypeError, ValueError):
            pass
    return DEFAULT_N0


def metric(metrics, scenario, run, name):
    try:
        v = float(metrics["scenarios"][scenario][run][name])
        return v if math.isfinite(v) else None
    except (KeyError, TypeError, ValueError):
        return None


# --------------------------------------------------------------------------
# Drawing helpers
# --------------------------------------------------------------------------
def finite(*arrays):
    import numpy as np
    m = np.ones(len(arrays[0]), dtype=bool)
    for a in arrays:
        m &= np.isfinite(a)
    return [a[m] for a in arrays]


def t_end(d):
    import numpy as np
    t = d["t"][np.isfinite(d["t"])]
    return float(t.max()) if t.size else float("nan")


# Longest time span seen per scenario (set in main): a run shorter than that ended early.
T_FULL = {}


def scenario_of(d):
    return os.path.dirname(d.get("__file__", ""))


def ended_early(d):
    te, full = t_end(d), T_FULL.get(scenario_of(d))
    if full is None or not math.isfinite(full):
        return False
    return not math.isfinite(te) or te < 0.98 * full


def early_end_note(runs):
    """A short note naming the runs that stopped early (a diverged run's CSV simply ends)."""
    msgs = []
    for lbl, d in runs:
        if ended_early(d):
            te = t_end(d)
            msgs.append("%s stops at t = %.3g s" % (lbl, te) if math.isfinite(te) else
                        "%s has no data" % lbl)
    return ("; ".join(msgs) + " (run ended early)") if msgs else None


def divergence_onset(y):
    """Index where a curve first leaves, by a wide margin (1.5 times its width), the range of
    its first half: the onset of a divergence. len(y) if it never does (or is monotone, e.g. t)."""
    import numpy as np
    y = np.asarray(y, dtype=float)
    n = y.size
    ok = np.isfinite(y)
    yf = y[ok]
    if yf.size < 20 or np.all(np.diff(yf) >= 0):
        return n
    h = yf[: max(yf.size // 2, 10)]
    lo, hi = float(h.min()), float(h.max())
    span = max(hi - lo, 1e-9 * max(1.0, abs(lo), abs(hi)))
    with np.errstate(invalid="ignore"):
        bad = np.flatnonzero(~ok | (y < lo - 1.5 * span) | (y > hi + 1.5 * span))
    # non-finite samples before the first-half range was established do not count as onset
    bad = bad[ok[bad] | (bad >= n // 2)]
    return int(bad[0]) if bad.size else n


def clip_diverged(ax, any_early):
    """Keep a diverging run from squashing the other curves: clip the axes to the curves'
    ranges before their divergence when the extremes are far outside them."""
    import numpy as np
    lines = [ln for ln in ax.get_lines() if len(ln.get_xdata()) > 2]
    sane = {"x": [], "y": []}
    full = {"x": [], "y": []}
    for ln in lines:
        xy = {"x": np.asarray(ln.get_xdata(), dtype=float), "y": np.asarray(ln.get_ydata(), dtype=float)}
        k = min(divergence_onset(xy["x"]), divergence_onset(xy["y"]))
        for a in ("x", "y"):
            v = xy[a][np.isfinite(xy[a])]
            if v.size:
                full[a].append((float(v.min()), float(v.max())))
            v = xy[a][:k]
            v = v[np.isfinite(v)]
            if v.size:
                sane[a].append((float(v.min()), float(v.max())))
    clipped = []
    for a, setter in (("y", ax.set_ylim), ("x", ax.set_xlim)):
        if not sane[a] or not full[a]:
            continue
        lo, hi = min(r[0] for r in sane[a]), max(r[1] for r in sane[a])
        span = max(hi - lo, 1e-9 * max(1.0, abs(lo), abs(hi)))
        ratio = (max(r[1] for r in full[a]) - min(r[0] for r in full[a])) / span
        if ratio > (2.0 if any_early else 10.0):
            setter(lo - 0.08 * span, hi + 0.08 * span)
            clipped.append(a)
    return clipped


def add_legend(ax, loc, fontsize=9, runs=None, ncol=1, room=False):
    """Finish an axes: clip diverging data, optional head room for a top legend, then the
    legend (loc=None: none) with notes about runs that ended early / clipped axes."""
    from matplotlib.lines import Line2D
    runs = runs or []
    notes = []
    note = early_end_note(runs)
    if note:
        notes.append(note)
    clipped = clip_diverged(ax, any(ended_early(d) for _l, d in runs))
    if clipped:
        notes.append("%s axis clipped: diverging values off-scale" % " and ".join(clipped))
    if room or (notes and loc is not None and loc.startswith("upper")):
        headroom(ax, 0.22 + 0.08 * len(notes))
    if loc is None:
        if notes:
            ax.text(0.01, 0.98, "\n".join(notes), transform=ax.transAxes, ha="left", va="top",
                    fontsize=fontsize, color="0.25",
                    bbox=dict(boxstyle="round", fc="white", ec="0.7", alpha=0.9))
        return
    handles, labels = ax.get_legend_handles_labels()
    for n in notes:
        handles.append(Line2D([], [], ls="none"))
        labels.append(n)
    ax.legend(handles, labels, loc=loc, fontsize=fontsize, ncol=1 if notes else ncol)


def headroom(ax, frac=0.22):
    """Extend the y range upwards so that a legend at the top does not hide the curves."""
    lo, hi = ax.get_ylim()
    if math.isfinite(lo) and math.isfinite(hi) and hi > lo:
        ax.set_ylim(lo, hi + frac * (hi - lo))


def fmt(v, unit):
    return "%.3g %s" % (v, unit)


def plot_time_pair(ax, before, after, col, desired=None, desired_label=None):
    """Overlay `col` vs t for the before/after runs (and optionally a desired signal)."""
    if desired is not None:
        t, y = finite(after["t"], after[desired]) if len(after["t"]) >= len(before["t"]) \
            else finite(before["t"], before[desired])
        ax.plot(t, y, color=C_DESIRED, ls="--", lw=1.2, label=desired_label, zorder=3)
    ax.plot(*finite(before["t"], before[col]), color=C_BEFORE, lw=1.3, label=LBL_BEFORE)
    ax.plot(*finite(after["t"], after[col]), color=C_AFTER, lw=1.3, label=LBL_AFTER)


def hysteresis_xy(d, n0, desired=False):
    """The loop over the last window: x = theta_e/N0 (input reducer position), or x = theta_sd
    (the closed loop's input) when desired=True; y = theta_s."""
    te = t_end(d)
    m = d["t"] >= te - HYSTERESIS_WINDOW_S
    xs = d["theta_sd"][m] if desired else d["theta_e"][m] / n0
    x, y = finite(xs, d["theta_s"][m])
    return x, y


def width_label(base, metrics, run, key="hysteresis_width"):
    w = metric(metrics, SIM, run, key)
    return base if w is None else "%s (width %s)" % (base, fmt(w, "rad"))


def hysteresis_axes(ax, before, after, n0, metrics, fontsize=None, desired=False):
    key = "hysteresis_width_desired" if desired else "hysteresis_width"
    ax.plot(*hysteresis_xy(before, n0, desired), color=C_BEFORE, lw=1.3,
            label=width_label(LBL_BEFORE, metrics, "baseline", key))
    ax.plot(*hysteresis_xy(after, n0, desired), color=C_AFTER, lw=1.3,
            label=width_label(LBL_AFTER, metrics, "compensated", key))
    n0s = ("%g" % n0)
    if desired:
        style_axes(ax, r"desired $\theta_s^d$ [rad]", L_THS)
    else:
        style_axes(ax, r"$\theta_e / N_0$ [rad]  ($N_0$ = %s)" % n0s, L_THS)
    add_legend(ax, "upper left", fontsize=fontsize, runs=[("before", before), ("after", after)])


# --------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------
def fig03(plt, data, ctx):
    d = data[TRANSMISSION]
    fig, ax = plt.subplots(figsize=(7.0, 5.0), constrained_layout=True)
    x = d["dtheta_over_j0"]
    ax.plot(*finite(x, d["C_deadzone_j0_over_Kj0"]), color="0.45", ls="--", lw=1.3,
            label=r"ideal dead zone, half-width $j_0$")
    ax.plot(*finite(x, d["C_deadzone_4j0_over_Kj0"]), color="0.45", ls=":", lw=1.6,
            label=r"ideal dead zone, half-width $4j_0$")
    ax.plot(*finite(x, d["C_sigmoid_over_Kj0"]), color=C_AFTER, lw=2.0,
            label=r"sigmoid, eq. (15): $\Delta\theta - 4j_0\tanh(c\Delta\theta/2)$, $c = 1/(2j_0)$")
    ax.axhline(0, color="0.7", lw=0.8)
    ax.axvline(0, color="0.7", lw=0.8)
    style_axes(ax, r"$\Delta\theta / j_0$ [-]", r"$C / (K j_0)$ [-]")
    ax.set_title("Fig. 3 — approximation of the transmitted torque by a dead zone")
    ax.legend(loc="upper left", fontsize=9)
    return fig


def _fig_sim_output(plt, d, title, run, ctx):
    fig, (a, b) = plt.subplots(2, 1, figsize=(8.0, 6.4), sharex=True, constrained_layout=True)
    a.plot(*finite(d["t"], d["theta_sd"]), color=C_DESIRED, ls="--", lw=1.2,
           label=r"desired $\theta_s^d$")
    a.plot(*finite(d["t"], d["theta_s"]), color=C_BEFORE if run == "baseline" else C_AFTER,
           lw=1.3, label=r"real $\theta_s$")
    style_axes(a, "", L_THS)
    add_legend(a, "upper right", ncol=2, runs=[("this run", d)], room=True)
    a.set_title("(a) desired and real output position", fontsize=10)
    b.plot(*finite(d["t"], d["e_s"]), color=C_BEFORE if run == "baseline" else C_AFTER, lw=1.3)
    b.axhline(0, color="0.6", lw=0.8)
    style_axes(b, L_T, L_ES)
    add_legend(b, None, runs=[("this run", d)])
    mx = metric(ctx["metrics"], SIM, run, "max_abs_e_s")
    rms = metric(ctx["metrics"], SIM, run, "rms_e_s")
    parts = []
    if mx is not None:
        parts.append(r"max $|e_s|$ = " + fmt(mx, "rad"))
    if rms is not None:
        parts.append(r"rms $e_s$ = " + fmt(rms, "rad"))
    b.set_title("(b) output position error" + (" — " + ",  ".join(parts) if parts else ""),
                fontsize=10)
    fig.suptitle(title)
    return fig


def fig06(plt, data, ctx):
    return _fig_sim_output(plt, data[SIM_BASE], "Fig. 6 — simulation, before compensation",
                           "baseline", ctx)


def fig07(plt, data, ctx):
    return _fig_sim_output(plt, data[SIM_COMP], "Fig. 7 — simulation, after compensation",
                           "compensated", ctx)


def _fig_sim_input(plt, d, title, run):
    col = C_BEFORE if run == "baseline" else C_AFTER
    fig, (a, b) = plt.subplots(2, 1, figsize=(8.0, 6.4), sharex=True, constrained_layout=True)
    a.plot(*finite(d["t"], d["theta_eref"]), color=C_DESIRED, ls="--", lw=1.2,
           label=r"desired $\theta_e^{ref}$")
    a.plot(*finite(d["t"], d["theta_e"]), color=col, lw=1.3, label=r"real $\theta_e$")
    style_axes(a, "", L_THE)
    add_legend(a, "upper right", ncol=2, runs=[("this run", d)], room=True)
    a.set_title("(a) desired and real input (motor) position", fontsize=10)
    b.plot(*finite(d["t"], d["e_e_ref"]), color=col, lw=1.3)
    b.axhline(0, color="0.6", lw=0.8)
    style_axes(b, L_T, L_EE)
    add_legend(b, None, runs=[("this run", d)])
    b.set_title("(b) input position error", fontsize=10)
    fig.suptitle(title)
    return fig


def fig08(plt, data, ctx):
    return _fig_sim_input(plt, data[SIM_BASE], "Fig. 8 — simulation, input, before compensation",
                          "baseline")


def fig09(plt, data, ctx):
    return _fig_sim_input(plt, data[SIM_COMP], "Fig. 9 — simulation, input, after compensation",
                          "compensated")


def fig10(plt, data, ctx):
    fig, (a, b) = plt.subplots(1, 2, figsize=(12.0, 5.4), constrained_layout=True)
    hysteresis_axes(a, data[SIM_BASE], data[SIM_COMP], ctx["n0"], ctx["metrics"], fontsize=8)
    a.set_title("(a) input reducer vs output position", fontsize=10)
    hysteresis_axes(b, data[SIM_BASE], data[SIM_COMP], ctx["n0"], ctx["metrics"], fontsize=8,
                    desired=True)
    b.set_title("(b) desired vs real output position", fontsize=10)
    fig.suptitle("Fig. 10 — hysteresis between input and output (simulation, last %g s of each run)"
                 % HYSTERESIS_WINDOW_S)
    return fig


def fig11(plt, data, ctx):
    base, comp = data[SIM_BASE], data[SIM_COMP]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11.0, 4.8), constrained_layout=True)
    plot_time_pair(a, base, comp, "U")
    style_axes(a, L_T, L_U)
    add_legend(a, "upper right", runs=[("before", base), ("after", comp)], ncol=2, room=True)
    a.set_title("(a) control torque", fontsize=10)
    b.plot(*finite(base["dtheta"], base["C"]), color=C_BEFORE, lw=1.3,
           label=r"before: $C$")
    b.plot(*finite(comp["dtheta"], comp["C"] - comp["w_hat"]), color=C_AFTER, lw=1.3,
           label=r"after: $C - \hat w = K\Delta\theta + \tilde w$")
    b.axhline(0, color="0.7", lw=0.8)
    b.axvline(0, color="0.7", lw=0.8)
    style_axes(b, r"$\Delta\theta = \theta_e - N_0\theta_s$ [rad]", r"transmitted torque [N m]")
    add_legend(b, "upper left", runs=[("before", base), ("after", comp)])
    b.set_title("(b) linearisation of the disturbed torque", fontsize=10)
    fig.suptitle("Fig. 11 — simulation, control torque and transmitted torque, before/after")
    return fig


def _exp_static(ctx, run):
    v = metric(ctx["metrics"], EXP, run, "static_error")
    return "" if v is None else " (static error %s)" % fmt(v, "rad")


def fig12(plt, data, ctx):
    base, comp = data[EXP_BASE], data[EXP_COMP]
    fig, ax = plt.subplots(figsize=(8.0, 4.8), constrained_layout=True)
    plot_time_pair(ax, base, comp, "theta_s", desired="theta_sd",
                   desired_label=r"desired $\theta_s^d$")
    lines = ax.get_lines()
    lines[1].set_label(LBL_BEFORE + _exp_static(ctx, "baseline"))
    lines[2].set_label(LBL_AFTER + _exp_static(ctx, "compensated"))
    style_axes(ax, L_T, L_THS)
    add_legend(ax, "lower right", runs=[("before", base), ("after", comp)])
    ax.set_title("Fig. 12 — experiment scenario, output position before and after compensation")
    return fig


def fig13(plt, data, ctx):
    base, comp = data[EXP_BASE], data[EXP_COMP]
    fig, ax = plt.subplots(figsize=(8.0, 4.8), constrained_layout=True)
    plot_time_pair(ax, base, comp, "dtheta_s")
    ax.axhline(0, color="0.6", lw=0.8)
    style_axes(ax, L_T, r"$\dot\theta_s$ [rad/s]")
    add_legend(ax, "upper right", runs=[("before", base), ("after", comp)], ncol=2, room=True)
    ax.set_title("Fig. 13 — experiment scenario, output velocity before and after compensation")
    return fig


def fig14(plt, data, ctx):
    base, comp = data[EXP_BASE], data[EXP_COMP]
    fig, ax = plt.subplots(figsize=(8.0, 4.8), constrained_layout=True)
    plot_time_pair(ax, base, comp, "U")
    ax.axhline(0, color="0.6", lw=0.8)
    style_axes(ax, L_T, L_U)
    add_legend(ax, "upper right", runs=[("before", base), ("after", comp)], ncol=2, room=True)
    ax.set_title("Fig. 14 — experiment scenario, control signal before and after compensation")
    return fig


def overview(plt, data, ctx):
    sb, sc, eb, ec = data[SIM_BASE], data[SIM_COMP], data[EXP_BASE], data[EXP_COMP]
    fig, axs = plt.subplots(2, 2, figsize=(11.0, 8.0), constrained_layout=True)
    a, b, c, d = axs[0, 0], axs[0, 1], axs[1, 0], axs[1, 1]
    plot_time_pair(a, sb, sc, "e_s")
    a.axhline(0, color="0.6", lw=0.8)
    style_axes(a, L_T, L_ES)
    add_legend(a, "upper right", fontsize=8, runs=[("before", sb), ("after", sc)], ncol=2, room=True)
    a.set_title("simulation: output error (Figs 6b, 7b)", fontsize=10)
    hysteresis_axes(b, sb, sc, ctx["n0"], ctx["metrics"], fontsize=8, desired=True)
    b.set_title("simulation: input/output loop, last %g s (Fig. 10b)" % HYSTERESIS_WINDOW_S, fontsize=10)
    plot_time_pair(c, eb, ec, "theta_s", desired="theta_sd", desired_label=r"desired $\theta_s^d$")
    lines = c.get_lines()
    lines[1].set_label(LBL_BEFORE + _exp_static(ctx, "baseline"))
    lines[2].set_label(LBL_AFTER + _exp_static(ctx, "compensated"))
    style_axes(c, L_T, L_THS)
    add_legend(c, "lower right", fontsize=8, runs=[("before", eb), ("after", ec)])
    c.set_title("experiment scenario: output position (Fig. 12)", fontsize=10)
    plot_time_pair(d, eb, ec, "U")
    d.axhline(0, color="0.6", lw=0.8)
    style_axes(d, L_T, L_U)
    add_legend(d, "upper right", fontsize=8, runs=[("before", eb), ("after", ec)], ncol=2, room=True)
    d.set_title("experiment scenario: control signal (Fig. 14)", fontsize=10)
    fig.suptitle("lash — Merzouki, Cadiou & M'Sirdi (2004): before vs after compensation")
    return fig


DRAWERS = {"fig03": fig03, "fig06": fig06, "fig07": fig07, "fig08": fig08, "fig09": fig09,
           "fig10": fig10, "fig11": fig11, "fig12": fig12, "fig13": fig13, "fig14": fig14,
           "overview": overview}


# --------------------------------------------------------------------------
def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        if not os.path.isdir(args.run_dir):
            raise ConfigError("run directory not found: %s" % args.run_dir)
        data = load_inputs(args.run_dir, args.selected)
        out_dir = args.out if args.out is not None else os.path.join(args.run_dir, "figures")
        problem = prepare_out_dir(out_dir)
        if problem:
            raise ConfigError(problem)
    except ConfigError as exc:
        print("lash_figures: error: %s" % exc, file=sys.stderr)
        return EXIT_USAGE

    metrics = load_json(os.path.join(args.run_dir, "metrics.json")) or {}
    ctx = {"metrics": metrics, "n0": resolve_n0(args)}
    for f, d in data.items():
        if "t" in d:
            sc = os.path.dirname(f)
            te = t_end(d)
            if math.isfinite(te):
                T_FULL[sc] = max(T_FULL.get(sc, te), te)

    plt = import_pyplot("lash_figures", args.dpi)
    if plt is None:
        return EXIT_FAIL
    stems = {f[0]: f[1] for f in FIGURES}
    return draw_all(plt, [(stems[k], lambda k=k: DRAWERS[k](plt, data, ctx)) for k in args.selected],
                    out_dir, args.dpi, "lash_figures")


if __name__ == "__main__":
    sys.exit(main())
