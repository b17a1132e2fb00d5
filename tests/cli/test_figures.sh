#!/usr/bin/env bash
# CLI test of python/lash_figures.py on synthetic CSVs.
# Run by ctest as: bash tests/cli/test_figures.sh <path-to-lash-binary> <repo-source-dir>
# ($1 is not used: the script is exercised directly.)
. "$(dirname "$0")/lib.sh"

SCRIPT="$SRC/python/lash_figures.py"

if [ ! -x "$PY" ]; then bad "$PY not found"; finish; fi
if [ ! -f "$SCRIPT" ]; then bad "$SCRIPT not found"; finish; fi
if ! "$PY" -c 'import numpy, matplotlib' 2>/dev/null; then bad "numpy/matplotlib not importable by $PY"; finish; fi

RUN="$TMP/run"
# ---------------------------------------------------------------- synthetic data
"$PY" - "$RUN" <<'EOF'
import json, os, sys
import numpy as np

run = sys.argv[1]
COLS = ("t theta_sd dtheta_sd ddtheta_sd theta_s dtheta_s ddtheta_s theta_e dtheta_e dtheta "
        "e_s de_s theta_ed theta_eref dtheta_eref e_e_ref U C w F F_hat w_hat F_tilde w_tilde "
        "mu_hat j0_hat c_hat z z_d z_f e_z mu theta_e_meas theta_s_meas").split()
N0, K, J0, JS = 59.0, 1.0, 0.1, 7.5
rng = np.random.default_rng(1)

def transmitted(dtheta, k, j0):
    return k * (dtheta - 4 * j0 * np.tanh(dtheta / (4 * j0)))

def build(t, thsd, dthsd, ddthsd, ths, dths, ddths, comp, k, j0, noise):
    F = 8.0 * np.tanh(dths / 0.01) + 16.0 * dths
    C = JS * ddths + F
    # invert C(dtheta) by a few Newton steps
    dtheta = C / k
    for _ in range(60):
        g = transmitted(dtheta, k, j0) - C
        dg = k * (1 - 1 / np.cosh(dtheta / (4 * j0)) ** 2) + 1e-3
        dtheta = dtheta - g / dg
    w = C - k * dtheta
    the = N0 * ths + dtheta
    dthe = np.gradient(the, t)
    ramp = 1 - np.exp(-t / 0.5) if comp else np.zeros_like(t)
    F_hat, w_hat = F * ramp, w * ramp
    z_d = JS * ddthsd + F_hat + w_hat
    theref = N0 * thsd + z_d / k
    U = C + 0.001 * dthe + noise * rng.standard_normal(t.size)
    d = dict(t=t, theta_sd=thsd, dtheta_sd=dthsd, ddtheta_sd=ddthsd, theta_s=ths, dtheta_s=dths,
             ddtheta_s=ddths, theta_e=the, dtheta_e=dthe, dtheta=dtheta, e_s=ths - thsd,
             de_s=dths - dthsd, theta_ed=the - theref, theta_eref=theref,
             dtheta_eref=np.gradient(theref, t), e_e_ref=the - theref, U=U, C=C, w=w, F=F,
             F_hat=F_hat, w_hat=w_hat, F_tilde=F - F_hat, w_tilde=w - w_hat,
             mu_hat=0.5 * ramp, j0_hat=j0 * (0.5 + 0.5 * ramp), c_hat=np.full_like(t, 1 / j0),
             z=C, z_d=z_d, z_f=z_d, e_z=C - z_d, mu=np.full_like(t, 0.5),
             theta_e_meas=the, theta_s_meas=ths)
    return d

def write(path, d, cols=COLS, extra=False, truncate_at=None):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    cols = list(cols)
    arr = np.column_stack([d[c] for c in cols])
    if extra:
        cols.append("extra_column")
        arr = np.column_stack([arr, np.arange(arr.shape[0])])
    with open(path, "w") as fh:
        fh.write(",".join(cols) + "\n")
        np.savetxt(fh, arr, delimiter=",", fmt="%.9g")

# --- sine tracking, 50 s
t = np.arange(0, 50 + 1e-9, 0.005)
om = 0.2 * np.pi
thsd, dthsd, ddthsd = 0.5 * np.sin(om * t), 0.5 * om * np.cos(om * t), -0.5 * om**2 * np.sin(om * t)
for name, amp, lag, comp, noise in (("baseline", 0.44, 0.25, False, 0.3), ("compensated", 0.495, 0.03, True, 0.05)):
    s = om * t - lag
    # flattened peaks before compensation (stick), a clean sine after
    ths = amp * (np.sin(s) - (0.0 if comp else 0.08) * np.sin(3 * s)) * (1 - np.exp(-t / 1.0))
    dths = np.gradient(ths, t)
    ddths = np.gradient(dths, t)
    write(os.path.join(run, "paper-simulation", name + ".csv"),
          build(t, thsd, dthsd, ddthsd, ths, dths, ddths, comp, K, J0, noise))

# --- regulation from -pi/2 to 0, 20 s
t = np.arange(0, 20 + 1e-9, 0.002)
z = np.zeros_like(t)
for name, static, osc, comp, noise in (("baseline", 0.32, 0.04, False, 1.0), ("compensated", 0.0, 0.0, True, 0.1)):
    ths = -static - (np.pi / 2 - static) * np.exp(-t / 1.2) * np.cos(1.2 * t)
    ths = ths + osc * np.exp(-t / 6) * np.sin(9 * t) * (1 - np.exp(-t))
    dths = np.gradient(ths, t)
    ddths = np.gradient(dths, t)
    d = build(t, z, z, z, ths, dths, ddths, comp, 2.0, 0.48, noise)
    cols = COLS
    if name == "baseline":  # columns in another order + an extra one: must be read by name
        cols = list(reversed(COLS))
    write(os.path.join(run, "paper-experiment", name + ".csv"), d, cols=cols, extra=(name == "baseline"))

# --- Fig. 3 table
x = np.linspace(-16, 16, 641)
with open(os.path.join(run, "transmission.csv"), "w") as fh:
    fh.write("dtheta_over_j0,C_sigmoid_over_Kj0,C_deadzone_j0_over_Kj0,C_deadzone_4j0_over_Kj0\n")
    dz = lambda x, h: np.sign(x) * np.maximum(np.abs(x) - h, 0)
    np.savetxt(fh, np.column_stack([x, x - 4 * np.tanh(x / 4), dz(x, 1), dz(x, 4)]),
               delimiter=",", fmt="%.9g")

json.dump({"N0": 59}, open(os.path.join(run, "paper-simulation", "run.json"), "w"))
json.dump({"scenarios": {
    "paper-simulation": {"baseline": {"max_abs_e_s": 0.15, "rms_e_s": 0.09, "hysteresis_width": 0.21},
                         "compensated": {"max_abs_e_s": 0.02, "rms_e_s": 0.01, "hysteresis_width": 0.03}},
    "paper-experiment": {"baseline": {"static_error": 0.32}, "compensated": {"static_error": 0.004}}}},
    open(os.path.join(run, "metrics.json"), "w"))
EOF
if [ $? -ne 0 ] || [ ! -f "$RUN/paper-simulation/baseline.csv" ]; then
  bad "could not generate synthetic CSVs"; finish
fi

ALL="fig03_transmission fig06_sim_before fig07_sim_after fig08_sim_input_before fig09_sim_input_after
fig10_hysteresis fig11_torque fig12_exp_position fig13_exp_velocity fig14_exp_control overview"

# is_png FILE: PNG signature and size > 10 kB
is_png() {
  [ -f "$1" ] || return 1
  local sig size
  sig="$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')"
  size="$(wc -c < "$1")"
  [ "$sig" = "89504e470d0a1a0a" ] && [ "$size" -gt 10240 ]
}

# figures NAME STATUS ARG...: run the figure script, expect STATUS (output in $TMP/stdout, $TMP/stderr)
figures() {
  local name="$1" want="$2"
  shift 2
  expect_exit "$name" "$want" "$PY" "$SCRIPT" "$@"
}
count_png() { find "$1" -maxdepth 1 -name '*.png' 2>/dev/null | wc -l; }

# ---------------------------------------------------------------- 1. all figures
OUT="$TMP/figs"
figures "full run" 0 --run-dir "$RUN" --out "$OUT"
for f in $ALL; do
  expect_true "$f.png is a PNG > 10 kB" is_png "$OUT/$f.png"
done
n="$(grep -c . "$TMP/stdout")"
if [ "$n" -eq 11 ]; then ok "one stdout line per figure"; else bad "expected 11 stdout lines, got $n"; fi
n="$(count_png "$OUT")"
if [ "$n" -eq 11 ]; then ok "exactly 11 PNGs"; else bad "expected 11 PNGs, found $n"; fi
expect_no_temp "full run" "$OUT"
if [ ! -s "$TMP/stderr" ]; then ok "no warnings on stderr"; else bad "stderr not empty: $(head -c 600 "$TMP/stderr")"; fi

# default --out is RUN_DIR/figures
figures "default --out" 0 --run-dir "$RUN" --only fig03
expect_true "default --out is RUN_DIR/figures" is_png "$RUN/figures/fig03_transmission.png"
rm -rf "$RUN/figures"

# ---------------------------------------------------------------- 2. --only subset
OUT2="$TMP/only"
figures "--only fig06,fig10" 0 --run-dir "$RUN" --out "$OUT2" --only fig06,fig10
n="$(count_png "$OUT2")"
if [ "$n" -eq 2 ] && is_png "$OUT2/fig06_sim_before.png" && is_png "$OUT2/fig10_hysteresis.png"; then
  ok "--only fig06,fig10 writes exactly those two"
else bad "--only fig06,fig10 wrote $n PNGs"; fi

# ---------------------------------------------------------------- 3. missing CSV
RUN3="$TMP/run_missing"
cp -r "$RUN" "$RUN3"
rm "$RUN3/paper-experiment/compensated.csv"
OUT3="$TMP/out_missing"
figures "missing CSV" 2 --run-dir "$RUN3" --out "$OUT3"
expect_stderr "missing CSV" "paper-experiment/compensated.csv"
expect_absent "missing CSV" "$OUT3"
# a figure that does not need the missing file still works
figures "--only fig06 without the experiment CSV" 0 --run-dir "$RUN3" --out "$OUT3" --only fig06
expect_true "--only fig06 without the experiment CSV: PNG" is_png "$OUT3/fig06_sim_before.png"

# ---------------------------------------------------------------- 4. missing column
RUN4="$TMP/run_nocol"
cp -r "$RUN" "$RUN4"
"$PY" - "$RUN4/paper-simulation/baseline.csv" <<'EOF'
import sys
p = sys.argv[1]
lines = open(p).read().splitlines()
hdr = lines[0].split(",")
k = hdr.index("e_s")
with open(p, "w") as fh:
    for ln in lines:
        cells = ln.split(",")
        del cells[k]
        fh.write(",".join(cells) + "\n")
EOF
OUT4="$TMP/out_nocol"
figures "missing column" 2 --run-dir "$RUN4" --out "$OUT4"
expect_stderr "missing column" "e_s" "paper-simulation/baseline.csv"
expect_absent "missing column" "$OUT4"

# ---------------------------------------------------------------- 5. diverged run (CSV ends early, last line cut)
RUN5="$TMP/run_diverged"
cp -r "$RUN" "$RUN5"
"$PY" - "$RUN5/paper-simulation/compensated.csv" "$RUN5/paper-experiment/compensated.csv" <<'EOF'
import sys
for p in sys.argv[1:]:
    lines = open(p).read().splitlines()
    keep = lines[: len(lines) // 2]
    with open(p, "w") as fh:
        fh.write("\n".join(keep) + "\n" + lines[len(lines) // 2][:17])  # half a line, no newline
EOF
OUT5="$TMP/out_diverged"
figures "truncated (diverged) CSVs" 0 --run-dir "$RUN5" --out "$OUT5"
n="$(count_png "$OUT5")"
if [ "$n" -eq 11 ]; then ok "truncated (diverged) CSVs still give 11 figures"; else bad "truncated CSVs gave $n PNGs"; fi

# ---------------------------------------------------------------- 6. bad arguments
figures "--only fig99" 2 --run-dir "$RUN" --out "$TMP/bad" --only fig99
figures "unknown option" 2 --run-dir "$RUN" --no-such-option
figures "missing --run-dir" 2 --out "$TMP/bad"
figures "absent run dir" 2 --run-dir "$TMP/does-not-exist" --out "$TMP/bad"
expect_stderr "absent run dir" "does-not-exist"

# ---------------------------------------------------------------- 7. no temporaries anywhere
expect_no_temp "every run" "$TMP/figs" "$TMP/only" "$OUT3" "$OUT5"

finish
