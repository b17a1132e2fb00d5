#!/usr/bin/env bash
# CLI tests of `lash excite`: the files it writes (CSV columns and rows, a scenario `lash simulate`
# accepts as is), the torque limit, and bad input (exit 2, the message names the option, nothing written).
# Run by ctest as: bash tests/cli/test_excite.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"

EXP="$SRC/scenarios/paper-experiment.toml"
# A short excitation (about 17 s): one reversal cycle, two plateaus, one multisine period.
SHORT=(--reversals 1 --plateaus 2 --hold 0.5 --multisine-periods 1 --period 2 --f-min 0.5 --f-max 5 --fade 0.5)

# ------------------------------------------------------------------ defaults: files, columns, rows
O="$TMP/default"
expect_lash "default base" 0 excite --out "$O" "${SHORT[@]}" --rate 500
expect_true "wrote excitation.csv" test -s "$O/excitation.csv"
expect_true "wrote excitation.toml" test -s "$O/excitation.toml"
expect_output "summary" "reversals" "plateaus" "multisine" "preset physical" "rigid-equivalent" "N m" "at 500 Hz"
h="$(head -n 1 "$O/excitation.csv")"
[ "$h" = "t,theta_sd,dtheta_sd,ddtheta_sd,phase" ] && ok "CSV header" || bad "CSV header: $h"
expect_no_temp "default base" "$O"
# rows every 1/rate from 0 to (at least) the scenario's duration; every phase present; within the
# amplitude; velocity = derivative of position, acceleration = derivative of velocity (trapezoid rule)
if "$PY" - "$O/excitation.csv" "$O/excitation.toml" <<'EOF'; then ok "CSV rows, phases, amplitude, derivatives"; else bad "CSV content"; fi
import csv, math, re, sys
rows = list(csv.DictReader(open(sys.argv[1])))
toml = open(sys.argv[2]).read()
dur = float(re.search(r"^\s*duration = ([0-9.e+-]+)", toml, re.M).group(1))
amp = float(re.search(r"^\s*max_excursion = ([0-9.e+-]+)", toml, re.M).group(1))
t = [float(r["t"]) for r in rows]
x = [float(r["theta_sd"]) for r in rows]
v = [float(r["dtheta_sd"]) for r in rows]
a = [float(r["ddtheta_sd"]) for r in rows]
ph = [int(r["phase"]) for r in rows]
h = 1 / 500
assert all(abs(t[i] - i * h) < 1e-9 for i in range(len(t))), "regular grid"
assert t[-1] >= dur - 1e-9 and t[-1] - dur < h, (t[-1], dur)
assert set(ph) == {0, 1, 2, 3}, set(ph)
assert ph[0] == 0 and ph[-1] == 0
assert max(abs(y) for y in x) <= amp * (1 + 1e-9)
assert abs(x[0]) < 1e-12 and abs(x[-1]) < 1e-12 and abs(v[-1]) < 1e-12
for i in range(1, len(t)):
    assert abs(x[i] - x[i - 1] - h * (v[i] + v[i - 1]) / 2) < 2e-4 * h, ("x", t[i])
    assert abs(v[i] - v[i - 1] - h * (a[i] + a[i - 1]) / 2) < 0.1 * h, ("v", t[i])
assert re.search(r"^\s*kind = 'excitation'", toml, re.M)
assert re.search(r"^preset = \"physical\"", toml, re.M)
EOF

# ------------------------------------------------------------------ the scenario runs as is
S="$TMP/sim"
expect_lash "lash simulate excitation.toml" 0 simulate "$O/excitation.toml" --out "$S"
expect_output "simulate" "baseline" "compensated" "completed"
expect_true "simulate wrote the runs" test -s "$S/excitation/compensated.csv"
if "$PY" - "$S/metrics.json" "$S/excitation/compensated.csv" "$O/excitation.csv" <<'EOF'; then ok "metrics kind excitation, reference = CSV"; else bad "simulated excitation"; fi
import csv, json, sys
m = json.load(open(sys.argv[1]))["scenarios"]["excitation"]["compensated"]
assert m["kind"] == "excitation" and m["static_error"] is None and m["hysteresis_width"] is None, m
assert m["window_start"] == 0.0
sim = {round(float(r["t"]), 6): float(r["theta_sd"]) for r in csv.DictReader(open(sys.argv[2]))}
n = 0
for r in csv.DictReader(open(sys.argv[3])):
    t = round(float(r["t"]), 6)
    if t in sim:
        assert abs(sim[t] - float(r["theta_sd"])) < 1e-9, t
        n += 1
assert n > 1000, n
EOF

# ------------------------------------------------------------------ a base scenario: offset, name, runs
B="$TMP/base"
expect_lash "paper-experiment as base" 0 excite "$EXP" --out "$B" "${SHORT[@]}" --set 'runs=["compensated"]'
expect_true "scenario named after the base" grep -q "^name = 'paper-experiment-excitation'" "$B/excitation.toml"
expect_true "starts at the base's initial position" grep -q "offset = -1.5707963267948966" "$B/excitation.toml"
expect_true "keeps the base's runs" grep -q "^baseline = false" "$B/excitation.toml"
expect_true "CSV starts at the offset" grep -q "^0,-1.57079632679,0,0,0$" "$B/excitation.csv"
expect_lash "simulate the base's excitation (1 s)" 0 simulate "$B/excitation.toml" --out "$TMP/bsim" --set simulation.duration=1
expect_true "only the compensated run" test ! -e "$TMP/bsim/paper-experiment-excitation/baseline.csv"

# ------------------------------------------------------------------ the torque limit lowers the acceleration
T="$TMP/torque"
expect_lash "--torque-limit 0.29" 0 excite --out "$T" --torque-limit 0.29
expect_output "--torque-limit 0.29" "acceleration lowered from 0.5 to" "multisine lowered to RMS velocity" "limit 0.29 N m"
if "$PY" - "$TMP/stdout" "$T/excitation.toml" <<'EOF'; then ok "peak estimate <= limit, lower acceleration written"; else bad "torque limit"; fi
import re, sys
out = open(sys.argv[1]).read()
peak = float(re.search(r"peak ([0-9.e+-]+) N m, limit 0.29 N m", out).group(1))
assert 0.285 < peak <= 0.29, peak
acc = float(re.search(r"^\s*acceleration = ([0-9.e+-]+)", open(sys.argv[2]).read(), re.M).group(1))
assert acc < 0.5, acc
EOF
# caps on the multisine's peaks
expect_lash "--multisine-max-acceleration 1" 0 excite --out "$TMP/cap" "${SHORT[@]}" --multisine-max-acceleration 1
expect_output "--multisine-max-acceleration 1" "by --multisine-max-acceleration"
# the base's sensors.torque_limit is the default limit
expect_lash "sensors.torque_limit of the base" 2 excite --out "$TMP/sens" --set simulation.sample_rate=1000 \
  --set sensors.torque_limit=0.1
expect_stderr "sensors.torque_limit of the base" "sensors.torque_limit: friction and viscous drag alone need" "(got 0.1)"
expect_absent "sensors.torque_limit of the base" "$TMP/sens"

# ------------------------------------------------------------------ bad input: exit 2, message, nothing written
bad_input() {  # bad_input NAME "expected text..." -- args (the --out is $TMP/bad-NAME)
  local name="$1"
  shift
  local -a want=()
  while [ "$1" != "--" ]; do want+=("$1"); shift; done
  shift
  local out="$TMP/bad-$(printf '%s' "$name" | tr -c 'a-zA-Z0-9' '_')"
  expect_lash "$name" 2 excite "$@" --out "$out"
  expect_stderr "$name" "${want[@]}"
  expect_absent "$name" "$out"
}
bad_input "torque below friction" "--torque-limit: friction and viscous drag alone need" "(got 0.1)" -- --torque-limit 0.1
bad_input "torque too low for the plateaus" "--torque-limit: allows an acceleration of only" "plateau_v_max" "(got 0.27)" -- --torque-limit 0.27
bad_input "torque <= 0" "--torque-limit: must be > 0" "(got -1)" -- --torque-limit -1
bad_input "v-max too fast" "--v-max: leaves no constant-velocity hold" "(got 2)" -- --v-max 2
bad_input "v-max not a number" '--v-max: expected a number (got "abc")' -- --v-max abc
bad_input "plateaus not an integer" '--plateaus: expected an integer (got "1.5")' -- --plateaus 1.5
bad_input "negative reversals" "--reversals: must be in [0, 1000]" "(got -1)" -- --reversals -1
bad_input "no phase" "--reversals: no phase" -- --reversals 0 --plateaus 0 --multisine-periods 0
bad_input "f-min above f-max" "--f-min: must be <= multisine_f_max" "(got 20)" -- --f-min 20
bad_input "multisine above the amplitude" "--multisine-amplitude: exceeds the amplitude limit" "(got 0.6)" -- --multisine-amplitude 0.6
bad_input "multisine velocity too large" "--multisine-velocity: makes the multisine's peak" "exceed max_excursion" -- --multisine-velocity 20
bad_input "amplitude below the reversals" "reference.excitation.reversal_amplitude: must be <= max_excursion" \
  "max_excursion from --amplitude 0.01" -- --amplitude 0.01
bad_input "multisine velocity cap 0" "--multisine-max-velocity: must be > 0" "(got 0)" -- --multisine-max-velocity 0
bad_input "rate 0" "--rate: must be finite and > 0" "(got 0)" -- --rate 0
bad_input "amplitude and velocity both" "excludes" -- --multisine-amplitude 0.1 --multisine-velocity 0.1
bad_input "bad --set" "plant.Js: must be finite and > 0" "(got 0)" -- --set plant.Js=0
bad_input "bad excitation key" "reference.excitation.plateau_v_max" "(got 3)" -- --set reference.excitation.plateau_v_max=3
bad_input "unknown excitation key" "reference.excitation.v_max: unknown key" -- --set reference.excitation.v_max=1
bad_input "missing base" "scenario file: cannot read" -- "$TMP/nope.toml"

# ------------------------------------------------------------------ an unwritable --out: exit 3, nothing left
printf 'x' > "$TMP/a-file"
expect_lash "--out under a file" 3 excite --out "$TMP/a-file/sub" "${SHORT[@]}"
expect_stderr "--out under a file" "--out"
expect_absent "--out under a file" "$TMP/a-file/sub"

finish
