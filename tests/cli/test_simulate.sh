#!/usr/bin/env bash
# CLI tests of `lash simulate`: exit codes, messages, output files, --set, no partial output.
# Run by ctest as: bash tests/cli/test_simulate.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"

EXP="$SRC/scenarios/paper-experiment.toml"
SIM="$SRC/scenarios/paper-simulation.toml"

HEADER="t,theta_sd,dtheta_sd,ddtheta_sd,theta_s,dtheta_s,ddtheta_s,theta_e,dtheta_e,dtheta,e_s,de_s,theta_ed,theta_eref,dtheta_eref,e_e_ref,U,C,w,F,F_hat,w_hat,F_tilde,w_tilde,mu_hat,j0_hat,c_hat,z,z_d,z_f,e_z,mu,theta_e_meas,theta_s_meas"

# ------------------------------------------------------------------ a short run of a shipped scenario
O="$TMP/ok"
expect_lash "shipped scenario, duration 2 s" 0 simulate "$EXP" --out "$O" --set simulation.duration=2
for f in baseline.csv compensated.csv run.json; do
  expect_true "wrote $f" test -s "$O/paper-experiment/$f"
done
expect_true "wrote metrics.json" test -s "$O/metrics.json"
for f in baseline compensated; do
  h="$(head -n 1 "$O/paper-experiment/$f.csv")"
  [ "$h" = "$HEADER" ] && ok "$f.csv header" || bad "$f.csv header: $h"
  n="$(wc -l < "$O/paper-experiment/$f.csv")"
  # 2 s / (1e-4 s x 10) = 2000 intervals -> 2001 rows + header
  [ "$n" -eq 2002 ] && ok "$f.csv has 2001 rows" || bad "$f.csv has $((n - 1)) rows, expected 2001"
  if grep -qiE 'nan|inf' "$O/paper-experiment/$f.csv"; then bad "$f.csv has non-finite values"; else ok "$f.csv finite"; fi
done
expect_true "run.json has N0" grep -q '"N0": 59.0' "$O/paper-experiment/run.json"
expect_true "run.json has integrator" grep -q '"integrator": "rk4"' "$O/paper-experiment/run.json"
expect_true "run.json has status" grep -q '"status": "completed"' "$O/paper-experiment/run.json"
expect_true "metrics.json has static_error" grep -q '"static_error"' "$O/metrics.json"
expect_output "summary" "baseline" "compensated" "static error"
expect_no_temp "shipped scenario" "$O"

# ------------------------------------------------------------------ --set goes through the key table
O2="$TMP/set"
expect_lash "--set plant.K=3 and an enum" 0 simulate "$EXP" --out "$O2" --set simulation.duration=0.5 --set plant.K=3 \
  --set plant.friction.model=tustin_gauss --set 'runs=["compensated"]'
expect_true "--set plant.K reached run.json" grep -q '"K": 3.0' "$O2/paper-experiment/run.json"
expect_true "--set enum applied" grep -q '"model": "tustin_gauss"' "$O2/paper-experiment/run.json"
[ ! -e "$O2/paper-experiment/baseline.csv" ] && [ -s "$O2/paper-experiment/compensated.csv" ] && ok "runs override" || bad "runs override"
# a second scenario into the same folder keeps the first in metrics.json
expect_lash "second scenario into the same --out" 0 simulate "$SIM" --out "$O2" --set simulation.duration=0.5
grep -q '"paper-experiment"' "$O2/metrics.json" && grep -q '"paper-simulation"' "$O2/metrics.json" \
  && ok "metrics.json holds both scenarios" || bad "metrics.json lost a scenario"
expect_lash "--preset overrides the file" 0 simulate "$EXP" --out "$TMP/preset" --preset paper_literal --set simulation.duration=0.2
grep -q '"outer_loop_sign": 1.0' "$TMP/preset/paper-experiment/run.json" && grep -q '"preset": "paper_literal"' "$TMP/preset/paper-experiment/run.json" \
  && ok "--preset paper_literal applied" || bad "--preset not applied"

# ------------------------------------------------------------------ a diverged run is an outcome
O3="$TMP/div"
expect_lash "diverged run" 0 simulate "$EXP" --out "$O3" --set simulation.duration=1 --set simulation.max_velocity=50
expect_output "diverged run" "diverged at t =" "dtheta_e"
expect_true "run.json says diverged" grep -q '"status": "diverged"' "$O3/paper-experiment/run.json"
if grep -qiE 'nan|inf' "$O3/paper-experiment/baseline.csv"; then bad "diverged CSV has non-finite values"; else ok "diverged CSV finite rows only"; fi

# ------------------------------------------------------------------ bad input: exit 2, message, nothing written
bad_input() {  # bad_input NAME "expected text..." -- args (the --out is $TMP/bad-NAME)
  local name="$1"
  shift
  local -a want=()
  while [ "$1" != "--" ]; do want+=("$1"); shift; done
  shift
  local out="$TMP/bad-$(printf '%s' "$name" | tr -c 'a-zA-Z0-9' '_')"
  expect_lash "$name" 2 simulate "$@" --out "$out"
  expect_stderr "$name" "${want[@]}"
  expect_absent "$name" "$out"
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
expect_lash "--out under /proc" 3 simulate "$EXP" --out /proc/lash --set simulation.duration=0.1
expect_stderr "--out under /proc" "--out" "/proc/lash"
: > "$TMP/regular"
expect_lash "--out under a regular file" 3 simulate "$EXP" --out "$TMP/regular/out" --set simulation.duration=0.1
expect_stderr "--out under a regular file" "--out" "$TMP/regular/out"
expect_lash "--out is a regular file" 3 simulate "$EXP" --out "$TMP/regular" --set simulation.duration=0.1
expect_stderr "--out is a regular file" "$TMP/regular" "not a directory"
expect_lash "missing --out" 2 simulate "$EXP"
expect_stderr "missing --out" "--out"

finish
