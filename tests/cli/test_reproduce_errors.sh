#!/usr/bin/env bash
# CLI tests of `lash reproduce`: bad input and a missing plotting stack give exit 2 (an unwritable
# --out exit 3), a message naming the argument/key and value, and no output at all; a shortened run
# writes every data file and the claims table; a diverged run is reported, not a crash.
# Run by ctest as: bash tests/cli/test_reproduce_errors.sh <path-to-lash-binary> <repo-source-dir>
. "$(dirname "$0")/lib.sh"

# ------------------------------------------------------------------ bad input
expect_lash "unknown preset" 2 reproduce --out "$TMP/p" --preset fast --no-figures
expect_stderr "unknown preset" "--preset" '"fast"'
expect_absent "unknown preset" "$TMP/p"

expect_lash "out of range --set" 2 reproduce --out "$TMP/k" --set plant.K=-1 --no-figures
expect_stderr "out of range --set" "plant.K" "got -1"
expect_absent "out of range --set" "$TMP/k"

expect_lash "dt <= 0" 2 reproduce --out "$TMP/dt" --set simulation.dt=0 --no-figures
expect_stderr "dt <= 0" "simulation.dt" "got 0"
expect_absent "dt <= 0" "$TMP/dt"

expect_lash "unknown key" 2 reproduce --out "$TMP/u" --set plant.backlash.jo=1 --no-figures
expect_stderr "unknown key" "plant.backlash.jo" "did you mean plant.backlash.j0"
expect_absent "unknown key" "$TMP/u"

expect_lash "--out under /proc" 3 reproduce --out /proc/lash --no-figures --set simulation.duration=0.1
expect_stderr "--out under /proc" "--out" "/proc/lash"
: > "$TMP/regular"
expect_lash "--out under a regular file" 3 reproduce --out "$TMP/regular/x" --no-figures --set simulation.duration=0.1
expect_stderr "--out under a regular file" "$TMP/regular/x"

# A data folder whose scenarios/ lacks the experiment file.
mkdir -p "$TMP/data/scenarios"
cp "$SRC/scenarios/paper-simulation.toml" "$TMP/data/scenarios/"
expect_exit "missing shipped scenario" 2 env LASH_DATA_DIR="$TMP/data" "$LASH" reproduce --out "$TMP/m" --no-figures
expect_stderr "missing shipped scenario" "scenario file: cannot read" "$TMP/data/scenarios/paper-experiment.toml"
expect_absent "missing shipped scenario" "$TMP/m"

# A shipped scenario with a syntax error (in LASH_DATA_DIR).
cp "$SRC/scenarios/paper-experiment.toml" "$TMP/data/scenarios/"
printf '\n[plant\n' >> "$TMP/data/scenarios/paper-experiment.toml"
expect_exit "syntax error" 2 env LASH_DATA_DIR="$TMP/data" "$LASH" reproduce --out "$TMP/s" --no-figures
expect_stderr "syntax error" "paper-experiment.toml:" "TOML syntax error"
expect_absent "syntax error" "$TMP/s"

# Figures requested but python/matplotlib missing: said clearly, exit 2, nothing run or written.
expect_exit "no python" 2 env LASH_PYTHON="$TMP/no-python" "$LASH" reproduce --out "$TMP/f" --set simulation.duration=0.1
expect_stderr "no python" "matplotlib" "--no-figures"
expect_absent "no python" "$TMP/f"

expect_lash "missing --out" 2 reproduce --no-figures
expect_stderr "missing --out" "--out"

# ------------------------------------------------------------------ a short successful run (data only)
O="$TMP/ok"
expect_lash "short reproduce" 0 reproduce --out "$O" --no-figures --set simulation.duration=1
expect_output "short reproduce" "claim" "paper" "baseline" "compensated" "verdict" "regulation static error" \
  "tracking max |e_s|" "hysteresis width" "U total variation"
for f in metrics.json transmission.csv paper-simulation/baseline.csv paper-simulation/compensated.csv \
         paper-simulation/run.json paper-experiment/baseline.csv paper-experiment/compensated.csv paper-experiment/run.json; do
  expect_true "wrote $f" test -s "$O/$f"
done
[ "$(head -n 1 "$O/transmission.csv")" = "dtheta_over_j0,C_sigmoid_over_Kj0,C_deadzone_j0_over_Kj0,C_deadzone_4j0_over_Kj0" ] \
  && ok "transmission.csv header" || bad "transmission.csv header: $(head -n 1 "$O/transmission.csv")"
expect_true "metrics.json has claims" grep -q '"claims"' "$O/metrics.json"
grep -q '"paper-simulation"' "$O/metrics.json" && grep -q '"paper-experiment"' "$O/metrics.json" \
  && ok "metrics.json has both scenarios" || bad "metrics.json lacks a scenario"
expect_no_temp "short reproduce" "$O"
expect_absent "--no-figures draws nothing" "$O/figures"

# A diverged run is reported with its time and state, exit 0, finite CSV rows only.
expect_lash "diverged reproduce" 0 reproduce --out "$TMP/div" --no-figures --set simulation.duration=1 --set simulation.max_velocity=50
expect_output "diverged reproduce" "diverged at t =" "in state"
if grep -qiE 'nan|inf' "$TMP/div/paper-experiment/baseline.csv"; then bad "non-finite values in CSV"; else ok "diverged CSV finite"; fi

# --check turns a failed claim into exit 1 (1 s runs cannot reproduce the regulation claim).
expect_lash "--check with failing claims" 1 reproduce --out "$TMP/chk" --no-figures --check --set simulation.duration=1
expect_stderr "--check with failing claims" "claim failed"

finish
