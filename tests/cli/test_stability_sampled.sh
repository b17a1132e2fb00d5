#!/usr/bin/env bash
# lash stability --sampled: exit codes, the numbers of the JSON (schema lash.stability.sampled/1), files.
# Usage: bash test_stability_sampled.sh <path-to-lash> <source-dir>
. "$(dirname "$0")/lib.sh"

near() { echo "abs(($1) - ($2)) <= ($3)"; }
EXP="$SRC/scenarios/paper-experiment.toml"

# bad arguments -> 2
expect_lash "negative --delay" 2 stability --sampled --delay -1
expect_lash "zero --rate" 2 stability --sampled --rate 0
expect_lash "rate too low for the estimators" 2 stability --sampled "$EXP" --rate 100
expect_stderr "names the field" "motor_filter.bandwidth"
expect_lash "--rate without --sampled" 2 stability "$EXP" --rate 500
expect_lash "--sampled with --limits" 2 stability "$EXP" --sampled --limits

# the paper's experiment: stable at 1 kHz with a one-sample delay, unstable at 400 Hz (the test
# SampledLoop.SimulationDivergesWhereUnstableAndDecaysAtTheModesRate runs both)
expect_lash "experiment 1 kHz" 0 stability --sampled "$EXP" --json
expect_json "schema" "d['schema'] == 'lash.stability.sampled/1'"
expect_json "stable, 1 kHz, delay 1, encoders" "d['verdict'] == 'stable' and d['parameters']['rate'] == 1000 and d['parameters']['delay'] == 1 and d['parameters']['velocities'] == 'estimated'"
expect_json "slowest mode the j0 observer" "$(near "d['slowest']['p'][0]" -0.0029544 2e-6) and d['slowest']['damping'] == 1.0"
expect_json "margins" "d['margins']['modulus_margin'] > 0.05 and d['margins']['phase_margin_deg'] > 0 and d['margins']['delay_margin'] > 0"
expect_lash "experiment 400 Hz" 0 stability --sampled "$EXP" --rate 400 --json
expect_json "unstable pair +1.085 +- 72.95j" "d['verdict'] == 'unstable' and $(near "d['slowest']['p'][0]" 1.0848 1e-3) and $(near "abs(d['slowest']['p'][1])" 72.953 1e-2)"
# the continuous loop: sampled eigenvalues near e^{pT} at a high rate with ideal sensors and no delay
expect_lash "ideal sensors 64 kHz" 0 stability --sampled --rate 64000 --delay 0 --ideal-sensors --json
expect_json "continuous pair matched" "any($(near "m['p'][0]" -0.03144 2e-4) and $(near "abs(m['p'][1])" 3.0076 2e-3) for m in d['eigenvalues'] if m['p'])"
expect_json "continuous eigenvalues listed" "any($(near "p[0]" -0.0314386 1e-6) for p in d['continuous']['eigenvalues'])"
# the physical preset with the paper's gains: unstable (docs/tuning.md); the shipped tuned scenario: stable
expect_lash "physical, paper gains" 0 stability --sampled "$EXP" --preset physical --json
expect_json "physical paper gains unstable" "d['verdict'] == 'unstable'"
expect_lash "physical-experiment" 0 stability --sampled "$SRC/scenarios/physical-experiment.toml" --json
expect_json "tuned stable with margin" "d['verdict'] == 'stable' and d['margins']['modulus_margin'] >= 0.3"

# files: CSV, JSON, Bode and Nyquist
expect_lash "--out without figures" 0 stability --sampled "$EXP" --out "$TMP/s" --no-figures
expect_true "frequency_response.csv" test -s "$TMP/s/frequency_response.csv"
expect_true "sampled.json" test -s "$TMP/s/sampled.json"
expect_absent "no bode.png" "$TMP/s/bode.png"
if "$PY" -c 'import numpy, matplotlib' 2>/dev/null; then
  expect_lash "--out with figures" 0 stability --sampled "$EXP" --out "$TMP/f"
  expect_true "bode.png" test -s "$TMP/f/bode.png"
  expect_true "nyquist.png" test -s "$TMP/f/nyquist.png"
  expect_no_temp "no temporaries" "$TMP/f"
fi
touch "$TMP/file"
expect_lash "--out is a file" 3 stability --sampled "$EXP" --out "$TMP/file/x" --no-figures
finish
