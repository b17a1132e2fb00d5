#!/usr/bin/env bash
# CLI tests of `lash simulate`: exit codes, messages, output files, --set, no partial output.
# Run by ctest as: bash tests/cli/test_simulate.sh <path-to-lash-binary> <repo-source-dir>
set -u

LASH="${1:?usage: test_simulate.sh LASH_BINARY SOURCE_DIR}"
SRC="${2:-$(cd "$(dirname "$0")/../.." && pwd)}"
EXP="$SRC/scenarios/paper-experiment.toml"
SIM="$SRC/scenarios/paper-simulation.toml"

pass=0
fail=0
ok()  { pass=$((pass + 1)); echo "PASS: $*"; }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

TMP="$(mktemp -d "${TMPDIR:-/tmp}/lash_sim_test.XXXXXX")"
[ -n "${KEEP_TMP:-}" ] && echo "keeping $TMP" || trap 'rm -rf "$TMP"' EXIT

HEADER="t,theta_sd,dtheta_sd,ddtheta_sd,theta_s,dtheta_s,ddtheta_s,theta_e,dtheta_e,dtheta,e_s,de_s,theta_ed,theta_eref,dtheta_eref,e_e_ref,U,C,w,F,F_hat,w_hat,F_tilde,w_tilde,mu_hat,j0_hat,c_hat,z,z_d,z_f,e_z,mu"

# run NAME EXPECTED_RC -- args...: runs lash, stores stdout+stderr in $OUT_TEXT, checks the exit code.
run() {
  local name="$1" want="$2"
  shift 3
  OUT_TEXT="$("$LASH" "$@" 2>&1)"
  local rc=$?
  if [ "$rc" -eq "$want" ]; then ok "$name: exit $rc"; else bad "$name: exit $rc, expected $want; output: $OUT_TEXT"; fi
}
contains() {  # contains NAME TEXT...
  local name="$1"
  shift
  for s in "$@"; do
    if printf '%s' "$OUT_TEXT" | grep -qF -- "$s"; then ok "$name: message has '$s'"; else bad "$name: message lacks '$s': $OUT_TEXT"; fi
  done
}
absent() {  # absent NAME PATH: nothing was written
  if [ ! -e "$2" ]; then ok "$1: no output at $2"; else bad "$1: partial output left at $2: $(ls -A "$2")"; fi
}

# ------------------------------------------------------------------ a short run of a shipped scenario
O="$TMP/ok"
run "shipped scenario, duration 2 s" 0 -- simulate "$EXP" --out "$O" --set simulation.duration=2
for f in baseline.csv compensated.csv run.json; do
  [ -s "$O/paper-experiment/$f" ] && ok "wrote $f" || bad "missing $O/paper-experiment/$f"
done
[ -s "$O/metrics.json" ] && ok "wrote metrics.json" || bad "missing metrics.json"
for f in baseline compensated; do
  h="$(head -n 1 "$O/paper-experiment/$f.csv")"
  [ "$h" = "$HEADER" ] && ok "$f.csv header" || bad "$f.csv header: $h"
  n="$(wc -l < "$O/paper-experiment/$f.csv")"
  # 2 s / (1e-4 s x 10) = 2000 intervals -> 2001 rows + header
  [ "$n" -eq 2002 ] && ok "$f.csv has 2001 rows" || bad "$f.csv has $((n - 1)) rows, expected 2001"
  if grep -qiE 'nan|inf' "$O/paper-experiment/$f.csv"; then bad "$f.csv has non-finite values"; else ok "$f.csv finite"; fi
done
grep -q '"N0": 59.0' "$O/paper-experiment/run.json" && ok "run.json has N0" || bad "run.json lacks N0"
grep -q '"integrator": "rk4"' "$O/paper-experiment/run.json" && ok "run.json has integrator" || bad "run.json lacks integrator"
grep -q '"status": "completed"' "$O/paper-experiment/run.json" && ok "run.json has status" || bad "run.json lacks status"
grep -q '"static_error"' "$O/metrics.json" && ok "metrics.json has static_error" || bad "metrics.json lacks static_error"
contains "summary" "baseline" "compensated" "static error"
if ls -A "$O" "$O/paper-experiment" | grep -q '\.tmp\.'; then bad "temporary files left"; else ok "no temporary files"; fi

# ------------------------------------------------------------------ --set goes through the key table
O2="$TMP/set"
run "--set plant.K=3 and an enum" 0 -- simulate "$EXP" --out "$O2" --set simulation.duration=0.5 --set plant.K=3 \
  --set plant.friction.model=tustin_gauss --set 'runs=["compensated"]'
grep -q '"K": 3.0' "$O2/paper-experiment/run.json" && ok "--set plant.K reached run.json" || bad "--set plant.K not applied"
grep -q '"model": "tustin_gauss"' "$O2/paper-experiment/run.json" && ok "--set enum applied" || bad "--set enum not applied"
[ ! -e "$O2/paper-experiment/baseline.csv" ] && [ -s "$O2/paper-experiment/compensated.csv" ] && ok "runs override" || bad "runs override"
# a second scenario into the same folder keeps the first in metrics.json
run "second scenario into the same --out" 0 -- simulate "$SIM" --out "$O2" --set simulation.duration=0.5
grep -q '"paper-experiment"' "$O2/metrics.json" && grep -q '"paper-simulation"' "$O2/metrics.json" \
  && ok "metrics.json holds both scenarios" || bad "metrics.json lost a scenario"
run "--preset overrides the file" 0 -- simulate "$EXP" --out "$TMP/preset" --preset paper_literal --set simulation.duration=0.2
grep -q '"outer_loop_sign": 1.0' "$TMP/preset/paper-experiment/run.json" && grep -q '"preset": "paper_literal"' "$TMP/preset/paper-experiment/run.json" \
  && ok "--preset paper_literal applied" || bad "--preset not applied"

# ------------------------------------------------------------------ a diverged run is an outcome
O3="$TMP/div"
run "diverged run" 0 -- simulate "$EXP" --out "$O3" --set simulation.duration=1 --set simulation.max_velocity=50
contains "diverged run" "diverged at t =" "dtheta_e"
grep -q '"status": "diverged"' "$O3/paper-experiment/run.json" && ok "run.json says diverged" || bad "run.json lacks diverged"
if grep -qiE 'nan|inf' "$O3/paper-experiment/baseline.csv"; then bad "diverged CSV has non-finite values"; else ok "diverged CSV finite rows only"; fi

# ------------------------------------------------------------------ bad input: exit 2, message, nothing written
bad_input() {  # bad_input NAME "expected text..." -- args (the --out is $TMP/bad-NAME)
  local name="$1"
  shift
  local -a want=()
  while [ "$1" != "--" ]; do want+=("$1"); shift; done
  shift
  local out="$TMP/bad-$(printf '%s' "$name" | tr -c 'a-zA-Z0-9' '_')"
  run "$name" 2 -- simulate "$@" --out "$out"
  contains "$name" "${want[@]}"
  absent "$name" "$out"
}
bad_input "wrong type" 'plant.Js: expected a number (got string "abc")' -- "$EXP" --set plant.Js=abc
bad_input "non-positive Js" "plant.Js" "got 0" -- "$EXP" --set plant.Js=0
bad_input "non-positive Jm" "plant.Jm" "got -1" -- "$EXP" --set plant.Jm=-1
bad_input "non-positive K" "plant.K" "got -2" -- "$EXP" --set plant.K=-2
bad_input "non-positive N0" "plant.N0" "got 0" -- "$EXP" --set plant.N0=0
bad_input "j0 <= 0" "plant.backlash.j0" "got -0.1" -- "$EXP" --set plant.backlash.j0=-0.1
bad_input "dt <= 0" "simulation.dt" "got 0" -- "$EXP" --set simulation.dt=0
bad_input "sample rate the step cannot serve" "simulation.sample_rate" "got 3000" -- "$EXP" --set simulation.sample_rate=3000
bad_input "unknown key" "plant.backlash.jo: unknown key" "did you mean plant.backlash.j0" "0.2" -- "$EXP" --set plant.backlash.jo=0.2
bad_input "unknown enum" "plant.friction.model" '"coulomb"' -- "$EXP" --set plant.friction.model=coulomb
bad_input "unknown preset" "--preset" '"fast"' -- "$EXP" --preset fast
bad_input "--set without =" "--set" "plant.K" -- "$EXP" --set plant.K
bad_input "missing file" "scenario file: cannot read" "$TMP/nope.toml" -- "$TMP/nope.toml"
printf '[plant]\nJs = 7.5\nK = = 1\n' > "$TMP/syntax.toml"
bad_input "syntax error" "$TMP/syntax.toml:3:" "TOML syntax error" -- "$TMP/syntax.toml"
printf '[plant]\nJs = 7.5\n[plant.backlash]\nj0 = 0\n' > "$TMP/range.toml"
bad_input "out of range in a file" "plant.backlash.j0: must be finite and > 0 (got 0)" -- "$TMP/range.toml"
chmod 000 "$TMP/range.toml"
if [ "$(id -u)" -ne 0 ]; then
  bad_input "unreadable file" "scenario file: cannot read" "$TMP/range.toml" -- "$TMP/range.toml"
fi
chmod 644 "$TMP/range.toml"

# unwritable --out: an output failure, exit 3
run "--out under /proc" 3 -- simulate "$EXP" --out /proc/lash --set simulation.duration=0.1
contains "--out under /proc" "--out" "/proc/lash"
: > "$TMP/regular"
run "--out under a regular file" 3 -- simulate "$EXP" --out "$TMP/regular/out" --set simulation.duration=0.1
contains "--out under a regular file" "--out" "$TMP/regular/out"
run "--out is a regular file" 3 -- simulate "$EXP" --out "$TMP/regular" --set simulation.duration=0.1
contains "--out is a regular file" "$TMP/regular" "not a directory"
run "missing --out" 2 -- simulate "$EXP"
contains "missing --out" "--out"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
