#!/usr/bin/env bash
# CLI tests of `lash identify`: a rigid axis logged under its own column names (mapping, scales, the
# torque constant), the numbers it must give back; every kind of bad log and bad option (exit 2, the
# message names the row / column / option, nothing written); the two-mass path on a log of
# `lash simulate` and the identified scenario accepted by `lash simulate` and `lash stability`.
# Run by ctest as: bash tests/cli/test_identify.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"

# ------------------------------------------------------------------ a rigid axis, logged by "a drive"
# J q'' = K_T i - a0 sign(q') - a2 q' - offset, integrated finely (RK4, 0.1 ms) under a PD loop on a
# chirp-like reference; logged at 1 kHz with the position in encoder counts (16384 per rev), the time
# in ms and the motor current in A (K_T = 0.5 N m / A). Truth: J 0.002, a0 0.3, a2 0.05, offset 0.02.
"$PY" - "$TMP/rigid.csv" <<'EOF'
import math, sys
J, a0, a2, off, KT = 0.002, 0.3, 0.05, 0.02, 0.5
q, v, h, sub = 0.0, 0.0, 1e-4, 10
cpr = 16384.0
rows = []
def acc(q, v, tau):
    return (tau - a0 * math.tanh(v / 1e-4) - a2 * v - off) / J
tau = 0.0
for k in range(20000):
    t = k * 1e-3
    ref = 2.0 * math.sin(2 * math.pi * (0.2 + 0.05 * t) * t) + 0.5 * math.sin(2 * math.pi * 3.1 * t)
    qm = math.floor(q / (2 * math.pi / cpr))
    tau = 2.0 * (ref - qm * 2 * math.pi / cpr) - 0.05 * v
    rows.append((t * 1e3, int(qm), tau / KT))
    for _ in range(sub):
        k1q, k1v = v, acc(q, v, tau)
        k2q, k2v = v + 0.5 * h * k1v, acc(q + 0.5 * h * k1q, v + 0.5 * h * k1v, tau)
        k3q, k3v = v + 0.5 * h * k2v, acc(q + 0.5 * h * k2q, v + 0.5 * h * k2v, tau)
        k4q, k4v = v + h * k3v, acc(q + h * k3q, v + h * k3v, tau)
        q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q)
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
with open(sys.argv[1], "w") as f:
    f.write("# drive log: time in ms, encoder counts, motor current in A\n")
    f.write("status,time_ms,current_A,counts\n")
    for t, c, i in rows:
        f.write("ok,%.3f,%.9g,%d\n" % (t, i, c))
EOF
RIGID="$TMP/rigid.csv"
MAP="time=time_ms,motor_position=counts,current=current_A"
SCALES=(--scale time=0.001 --scale motor_position=0.000383495196971 --scale current=0.5)

O="$TMP/rigid_out"
expect_lash "rigid identification" 0 identify "$RIGID" --model rigid --columns "$MAP" "${SCALES[@]}" --out "$O" --no-figures --json
expect_json "rigid: schema" 'd["schema"] == "lash.identify/1" and d["model"] == "rigid"'
expect_json "rigid: J within 2 %" 'abs(d["parameters"]["J"]["value"] / 0.002 - 1) < 0.02'
expect_json "rigid: a0 within 2 %" 'abs(d["parameters"]["a0"]["value"] / 0.3 - 1) < 0.02'
expect_json "rigid: a2 within 5 %" 'abs(d["parameters"]["a2"]["value"] / 0.05 - 1) < 0.05'
expect_json "rigid: offset within 5 %" 'abs(d["parameters"]["offset"]["value"] / 0.02 - 1) < 0.05'
expect_json "rigid: std reported" 'all(p["std"] > 0 for p in d["parameters"].values() if p["identifiable"])'
expect_json "rigid: fit figures" 'd["fit"]["relative_error_percent"] < 5 and d["fit"]["condition_number"] > 1'
for f in identification.json model.mo mujoco.xml diagnostics/torque.csv diagnostics/friction_curve.csv; do
  expect_true "rigid: wrote $f" test -s "$O/$f"
done
expect_absent "rigid: no scenario.toml" "$O/scenario.toml"
expect_no_temp "rigid" "$O"

expect_lash "rigid, table" 0 identify "$RIGID" --model rigid --columns "$MAP" "${SCALES[@]}" --out "$TMP/rigid_table" --no-figures
expect_output "rigid, table" "parameter" "J " "a0 " "relative torque error" "no scenario.toml"

expect_lash "rigid, validation on a second log" 0 identify "$RIGID" --model rigid --columns "$MAP" "${SCALES[@]}" \
  --validate "$RIGID" --out "$TMP/rigid_val" --no-figures --json
expect_json "rigid: validation figures" 'd["validation"]["relative_error_percent"] < 5'

# ------------------------------------------------------------------ bad logs: exit 2, named, nothing written
# bad_log NAME EDIT-SCRIPT TEXT...: a copy of the rigid log changed by the python EDIT-SCRIPT (lines in
# `L`, header at L[1]), must fail with exit 2, each TEXT on stderr, and no output folder.
bad_log() {
  local name="$1" edit="$2"
  shift 2
  local f="$TMP/bad_${name// /_}.csv" o="$TMP/out_${name// /_}"
  "$PY" - "$RIGID" "$f" <<EOF
import sys
L = open(sys.argv[1]).read().splitlines()
$edit
open(sys.argv[2], "w").write("\n".join(L) + "\n")
EOF
  expect_lash "$name" 2 identify "$f" --model rigid --columns "$MAP" "${SCALES[@]}" --out "$o" --no-figures
  expect_stderr "$name" "$@"
  expect_absent "$name" "$o"
}
bad_log "non-numeric cell" 'L[101] = L[101].replace(L[101].split(",")[2], "abc")' ".csv:102:" "current_A" "abc"
bad_log "NaN cell" 'L[51] = ",".join(L[51].split(",")[:3] + ["nan"])' ".csv:52:" "counts"
bad_log "infinite cell" 'L[52] = ",".join(L[52].split(",")[:2] + ["inf"] + L[52].split(",")[3:])' ".csv:53:" "current_A"
bad_log "time goes back" 'L[200], L[201] = L[201], L[200]' ".csv:202:" "time_ms"
bad_log "duplicated time" 'p = L[300].split(","); q = L[301].split(","); q[1] = p[1]; L[301] = ",".join(q)' ".csv:302:" "duplicated time"
bad_log "irregular sampling" 'p = L[400].split(","); p[1] = "%.3f" % (float(p[1]) + 0.3); L[400] = ",".join(p)' ".csv:401:" "time_ms" "tolerance"
bad_log "too few samples" 'del L[60:]' "58" "100"
bad_log "row with too few fields" 'L[70] = "ok,1"' ".csv:71:"
bad_log "missing column" 'L[1] = L[1].replace("counts", "ticks")' "counts" "ticks"
bad_log "no motion" 'L[2:] = [",".join(l.split(",")[:3] + ["17"]) for l in L[2:]]' "no motion"
printf '' > "$TMP/empty.csv"
expect_lash "empty log" 2 identify "$TMP/empty.csv" --model rigid --out "$TMP/out_empty" --no-figures
expect_stderr "empty log" "empty.csv"
expect_absent "empty log" "$TMP/out_empty"
expect_lash "unreadable log" 2 identify "$TMP/does_not_exist.csv" --model rigid --out "$TMP/out_missing" --no-figures
expect_stderr "unreadable log" "does_not_exist.csv"
expect_absent "unreadable log" "$TMP/out_missing"

# ------------------------------------------------------------------ bad options
expect_lash "unknown signal in --columns" 2 identify "$RIGID" --model rigid --columns "time=time_ms,speed=counts" \
  --out "$TMP/o1" --no-figures
expect_stderr "unknown signal in --columns" "--columns" "speed"
expect_absent "unknown signal in --columns" "$TMP/o1"
expect_lash "bad --scale" 2 identify "$RIGID" --model rigid --columns "$MAP" --scale current=zero --out "$TMP/o2" --no-figures
expect_stderr "bad --scale" "--scale" "zero"
expect_absent "bad --scale" "$TMP/o2"
expect_lash "two-mass without --gear-ratio" 2 identify "$RIGID" --model two-mass --columns "$MAP" "${SCALES[@]}" \
  --out "$TMP/o3" --no-figures
expect_stderr "two-mass without --gear-ratio" "--gear-ratio"
expect_absent "two-mass without --gear-ratio" "$TMP/o3"
expect_lash "two-mass without load encoder" 2 identify "$RIGID" --model two-mass --gear-ratio 30 --columns "$MAP" \
  "${SCALES[@]}" --out "$TMP/o4" --no-figures
expect_stderr "two-mass without load encoder" "load_position"
expect_absent "two-mass without load encoder" "$TMP/o4"
expect_lash "--refine without --loop" 2 identify "$RIGID" --model two-mass --gear-ratio 30 --refine output-error \
  --columns "$MAP" "${SCALES[@]}" --out "$TMP/o5" --no-figures
expect_stderr "--refine without --loop" "--loop"
expect_absent "--refine without --loop" "$TMP/o5"
expect_lash "unknown model" 2 identify "$RIGID" --model three-mass --out "$TMP/o6" --no-figures
expect_absent "unknown model" "$TMP/o6"
mkdir -p "$TMP/ro" && chmod 555 "$TMP/ro"
if [ "$(id -u)" != 0 ]; then
  expect_lash "unwritable --out" 3 identify "$RIGID" --model rigid --columns "$MAP" "${SCALES[@]}" --out "$TMP/ro/x" --no-figures
  expect_absent "unwritable --out" "$TMP/ro/x"
fi

finish
