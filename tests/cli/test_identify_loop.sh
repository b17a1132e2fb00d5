#!/usr/bin/env bash
# The identification loop of docs/identification.md, through the CLI, on a drive that is not the
# paper's (scenarios/identification-bench.toml: 30:1, dead zone, Tustin friction, physical scaling,
# 1 kHz PD cascade on quantised noisy encoders):
#   excite -> log (lash simulate) -> identify -> validate -> simulate the identified actuator ->
#   stability, and the output-error refinement on a tracking log.
# The identified parameters must come back within: Jm, K, h, Js, a0 10 %; a2 15 %; a1, v_s 25 % (the log
# has constant-velocity plateaus), and a1, v_s flagged not identifiable on a log without plateaus.
# Run by ctest as: bash tests/cli/test_identify_loop.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"

BENCH="$SRC/scenarios/identification-bench.toml"

# ------------------------------------------------------------------ excite: the bench's reference is lash excite's
# The base: the bench without its reference; lash excite with the arguments the bench file names must
# give the excitation and the duration written in it.
"$PY" - "$BENCH" "$TMP/base.toml" <<'EOF'
import sys
s = open(sys.argv[1]).read()
a, b = s.index("[reference]"), s.index("[simulation]")
open(sys.argv[2], "w").write(s[:a] + s[b:])
EOF
expect_lash "excite the bench" 0 excite "$TMP/base.toml" --out "$TMP/ex" --amplitude 1 --torque-limit 2 --multisine-velocity 0.2
expect_true "excite: wrote excitation.toml" test -s "$TMP/ex/excitation.toml"
expect_true "excite: the bench's duration" grep -q "duration = 80.974205623407" "$TMP/ex/excitation.toml"

# ------------------------------------------------------------------ log, identify
expect_lash "log: simulate the bench" 0 simulate "$BENCH" --out "$TMP/log"
LOG="$TMP/log/identification-bench/baseline.csv"
expect_true "log written" test -s "$LOG"

ID="$TMP/id"
expect_lash "identify two-mass" 0 identify "$LOG" --model two-mass --gear-ratio 30 --out "$ID" --no-figures --json
within() {  # within NAME TRUE TOL: the parameter NAME of the last JSON is identifiable and within TOL of TRUE
  expect_json "$1 within $(awk "BEGIN{print 100*$3}") % of $2" \
    "d['parameters']['$1']['identifiable'] and abs(d['parameters']['$1']['value'] / $2 - 1) < $3"
}
within Jm 5e-4 0.10
within K 12 0.10
within deadzone_halfwidth 0.05 0.10
within Js 0.5 0.10
within a0 2 0.10
within a2 1 0.15
within a1 3 0.25
within v_s 0.05 0.25
expect_json "j0 = h / 4" 'abs(d["parameters"]["j0"]["value"] * 4 / d["parameters"]["deadzone_halfwidth"]["value"] - 1) < 1e-12'
expect_json "torque fit within 5 %" 'd["fit"]["relative_error_percent"] < 5'
for f in identification.json scenario.toml model.mo mujoco.xml diagnostics/transmission_samples.csv; do
  expect_true "identify: wrote $f" test -s "$ID/$f"
done

# ------------------------------------------------------------------ without plateaus: the Stribeck term is flagged
expect_lash "log without plateaus" 0 simulate "$BENCH" --out "$TMP/noplat" --set reference.excitation.plateau_count=0 \
  --set simulation.duration=40
expect_lash "identify without plateaus" 0 identify "$TMP/noplat/identification-bench/baseline.csv" --model two-mass \
  --gear-ratio 30 --out "$TMP/id_noplat" --no-figures --json
expect_json "no plateaus: a1 flagged" 'not d["parameters"]["a1"]["identifiable"] and d["parameters"]["a1"]["value"] is None'
expect_json "no plateaus: v_s flagged" 'not d["parameters"]["v_s"]["identifiable"]'
within Jm 5e-4 0.10
within Js 0.5 0.10

# ------------------------------------------------------------------ validate on a second log (tracking, other seed)
"$PY" - "$BENCH" "$TMP/sine.toml" <<'EOF'
import sys
s = open(sys.argv[1]).read()
a, b = s.index("[reference]"), s.index("[simulation]")
s = s[:a] + '[reference]\nkind = "sine"\namplitude = 0.5\nfrequency = 0.5\n\n' + s[b:]
s = s.replace("duration = 80.974205623407329", "duration = 20.0").replace("seed = 7", "seed = 11")
open(sys.argv[2], "w").write(s)
EOF
expect_lash "second log" 0 simulate "$TMP/sine.toml" --out "$TMP/log2"
LOG2="$TMP/log2/identification-bench/baseline.csv"
expect_lash "identify + validate (closed loop)" 0 identify "$LOG" --model two-mass --gear-ratio 30 --out "$TMP/id_val" \
  --no-figures --json --validate "$LOG2" --validate-loop "$TMP/sine.toml"
expect_json "validation: torque error within 5 %" 'd["validation"]["relative_error_percent"] < 5'
expect_json "validation: closed-loop position error below 1 mrad rms" \
  'd["validation"]["position_rms_error"] < 1e-3 and d["validation"]["position_method"].startswith("closed loop")'
expect_lash "identify + validate (open loop)" 0 identify "$LOG" --model two-mass --gear-ratio 30 --out "$TMP/id_val2" \
  --no-figures --json --validate "$LOG2"
expect_json "validation: open-loop position error below 10 mrad rms" \
  'd["validation"]["position_rms_error"] < 1e-2 and d["validation"]["position_method"].startswith("open loop")'

# ------------------------------------------------------------------ the identified actuator in lash simulate / stability
expect_lash "simulate the identified scenario" 0 simulate "$ID/scenario.toml" --out "$TMP/idsim" \
  --set simulation.duration=10
expect_output "identified scenario completes" "completed"
expect_lash "stability of the identified scenario" 0 stability "$ID/scenario.toml"
expect_output "stability verdict" "verdict"

# ------------------------------------------------------------------ output-error refinement on the tracking log
expect_lash "refine output-error" 0 identify "$LOG2" --model two-mass --gear-ratio 30 --out "$TMP/id_oe" --no-figures \
  --json --loop "$TMP/sine.toml" --refine output-error
expect_json "output error: method" 'd["fit"]["method"].startswith("output error") and d["fit"]["iterations"] > 0'
within Jm 5e-4 0.05
within K 12 0.05
within deadzone_halfwidth 0.05 0.05
within Js 0.5 0.05
within a0 2 0.05
within a2 1 0.10

finish
