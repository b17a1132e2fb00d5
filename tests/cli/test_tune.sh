#!/usr/bin/env bash
# lash tune: exit codes, output files, determinism for any thread count, the tuned scenario loads.
# Usage: bash test_tune.sh <path-to-lash> <source-dir>
. "$(dirname "$0")/lib.sh"

EXP="$SRC/scenarios/paper-experiment.toml"
QUICK=(--preset physical --samples 2 --evaluations 12 --set simulation.duration=4 --no-figures)

expect_lash "missing --out" 2 tune "$EXP"
expect_lash "--samples 0" 2 tune "$EXP" --out "$TMP/x" --samples 0
expect_stderr "names samples" "samples"
expect_absent "nothing written" "$TMP/x"
expect_lash "--uncertainty 2" 2 tune "$EXP" --out "$TMP/x" --uncertainty 2
expect_lash "--min-margin 0" 2 tune "$EXP" --out "$TMP/x" --min-margin 0
expect_lash "--seed -1" 2 tune "$EXP" --out "$TMP/x" --seed -1
expect_lash "--max-overshoot 0" 2 tune "$EXP" --out "$TMP/x" --max-overshoot 0
expect_stderr "names max_overshoot" "max_overshoot"
expect_lash "--max-ripple -1" 2 tune "$EXP" --out "$TMP/x" --max-ripple -1
expect_stderr "names max_ripple" "max_ripple"
expect_lash "bad --set" 2 tune "$EXP" --out "$TMP/x" --set plant.K=-1
expect_absent "nothing written" "$TMP/x"

expect_lash "one thread" 0 tune "$EXP" "${QUICK[@]}" --threads 1 --out "$TMP/t1"
for f in scenario.toml tune.json tune.txt tune.csv; do expect_true "$f" test -s "$TMP/t1/$f"; done
expect_lash "two threads" 0 tune "$EXP" "${QUICK[@]}" --threads 2 --out "$TMP/t2" --json
expect_json "schema" "d['schema'] == 'lash.tune/1' and d['options']['samples'] == 2 and d['evaluations'] == 12"
expect_json "limits off by default" "d['options']['max_overshoot'] is None and d['options']['max_ripple'] is None and d['tuned']['nominal']['overshoot_compensated'] is not None"
expect_lash "with limits" 0 tune "$EXP" "${QUICK[@]}" --threads 2 --max-overshoot 5 --max-ripple 1 --out "$TMP/t4" --json
expect_json "limits in the report" "d['options']['max_overshoot'] == 5 and d['options']['max_ripple'] == 1 and d['tuned']['nominal']['ripple_compensated'] >= 0"
expect_true "limits in the text" grep -q 'overshoot <= 5 %, ripple at rest <= 1 N m' "$TMP/t4/tune.txt"
expect_json "tuned no worse" "d['tuned']['cost'] <= d['start']['cost'] and d['tuned']['cost'] <= d['scenario']['cost']"
expect_true "same tuned scenario for 1 and 2 threads" cmp -s "$TMP/t1/scenario.toml" "$TMP/t2/scenario.toml"
expect_true "same report" cmp -s "$TMP/t1/tune.json" "$TMP/t2/tune.json"
expect_lash "other seed" 0 tune "$EXP" "${QUICK[@]}" --seed 2 --out "$TMP/t3"
if cmp -s "$TMP/t1/tune.json" "$TMP/t3/tune.json"; then bad "seed 2 gives another report"; else ok "seed 2 gives another report"; fi
# the tuned scenario is a scenario: it loads, keeps the preset, and simulates
expect_lash "tuned scenario simulates" 0 simulate "$TMP/t1/scenario.toml" --out "$TMP/sim"
expect_true "preset kept" grep -q '^preset = "physical"' "$TMP/t1/scenario.toml"
if "$PY" -c 'import numpy, matplotlib' 2>/dev/null; then
  expect_lash "figure" 0 tune "$EXP" --preset physical --samples 1 --evaluations 3 --set simulation.duration=2 --out "$TMP/fig"
  expect_true "tune.png" test -s "$TMP/fig/tune.png"
  expect_no_temp "no temporaries" "$TMP/fig"
fi
finish
