#!/usr/bin/env bash
# CLI tests of `lash reproduce`: bad input and a missing plotting stack give exit 2 (an unwritable
# --out exit 3), a message naming the argument/key and value, and no output at all; a shortened run
# writes every data file and the claims table; a diverged run is reported, not a crash.
# Run by ctest as: bash tests/cli/test_reproduce_errors.sh <path-to-lash-binary> <repo-source-dir>
set -u

LASH="${1:?usage: test_reproduce_errors.sh LASH_BINARY SOURCE_DIR}"
SRC="${2:-$(cd "$(dirname "$0")/../.." && pwd)}"

pass=0
fail=0
ok()  { pass=$((pass + 1)); echo "PASS: $*"; }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

TMP="$(mktemp -d "${TMPDIR:-/tmp}/lash_repro_test.XXXXXX")"
[ -n "${KEEP_TMP:-}" ] && echo "keeping $TMP" || trap 'rm -rf "$TMP"' EXIT
export MPLCONFIGDIR="$TMP/mplconfig"

run() {  # run NAME EXPECTED_RC -- args...
  local name="$1" want="$2"
  shift 3
  OUT_TEXT="$("$LASH" "$@" 2>&1)"
  local rc=$?
  if [ "$rc" -eq "$want" ]; then ok "$name: exit $rc"; else bad "$name: exit $rc, expected $want; output: $OUT_TEXT"; fi
}
contains() {
  local name="$1"
  shift
  for s in "$@"; do
    if printf '%s' "$OUT_TEXT" | grep -qF -- "$s"; then ok "$name: message has '$s'"; else bad "$name: message lacks '$s': $OUT_TEXT"; fi
  done
}
absent() {
  if [ ! -e "$2" ]; then ok "$1: no output at $2"; else bad "$1: partial output left at $2: $(ls -A "$2")"; fi
}

# ------------------------------------------------------------------ bad input
run "unknown preset" 2 -- reproduce --out "$TMP/p" --preset fast --no-figures
contains "unknown preset" "--preset" '"fast"'
absent "unknown preset" "$TMP/p"

run "out of range --set" 2 -- reproduce --out "$TMP/k" --set plant.K=-1 --no-figures
contains "out of range --set" "plant.K" "got -1"
absent "out of range --set" "$TMP/k"

run "dt <= 0" 2 -- reproduce --out "$TMP/dt" --set simulation.dt=0 --no-figures
contains "dt <= 0" "simulation.dt" "got 0"
absent "dt <= 0" "$TMP/dt"

run "unknown key" 2 -- reproduce --out "$TMP/u" --set plant.backlash.jo=1 --no-figures
contains "unknown key" "plant.backlash.jo" "did you mean plant.backlash.j0"
absent "unknown key" "$TMP/u"

run "--out under /proc" 3 -- reproduce --out /proc/lash --no-figures --set simulation.duration=0.1
contains "--out under /proc" "--out" "/proc/lash"
: > "$TMP/regular"
run "--out under a regular file" 3 -- reproduce --out "$TMP/regular/x" --no-figures --set simulation.duration=0.1
contains "--out under a regular file" "$TMP/regular/x"

# A data folder whose scenarios/ lacks the experiment file.
mkdir -p "$TMP/data/scenarios"
cp "$SRC/scenarios/paper-simulation.toml" "$TMP/data/scenarios/"
OUT_TEXT="$(LASH_DATA_DIR="$TMP/data" "$LASH" reproduce --out "$TMP/m" --no-figures 2>&1)"
rc=$?
[ "$rc" -eq 2 ] && ok "missing shipped scenario: exit 2" || bad "missing shipped scenario: exit $rc: $OUT_TEXT"
contains "missing shipped scenario" "scenario file: cannot read" "$TMP/data/scenarios/paper-experiment.toml"
absent "missing shipped scenario" "$TMP/m"

# A shipped scenario with a syntax error (in LASH_DATA_DIR).
cp "$SRC/scenarios/paper-experiment.toml" "$TMP/data/scenarios/"
printf '\n[plant\n' >> "$TMP/data/scenarios/paper-experiment.toml"
OUT_TEXT="$(LASH_DATA_DIR="$TMP/data" "$LASH" reproduce --out "$TMP/s" --no-figures 2>&1)"
rc=$?
[ "$rc" -eq 2 ] && ok "syntax error: exit 2" || bad "syntax error: exit $rc: $OUT_TEXT"
contains "syntax error" "paper-experiment.toml:" "TOML syntax error"
absent "syntax error" "$TMP/s"

# Figures requested but python/matplotlib missing: said clearly, exit 2, nothing run or written.
OUT_TEXT="$(LASH_PYTHON="$TMP/no-python" "$LASH" reproduce --out "$TMP/f" --set simulation.duration=0.1 2>&1)"
rc=$?
[ "$rc" -eq 2 ] && ok "no python: exit 2" || bad "no python: exit $rc: $OUT_TEXT"
contains "no python" "matplotlib" "--no-figures"
absent "no python" "$TMP/f"

run "missing --out" 2 -- reproduce --no-figures
contains "missing --out" "--out"

# ------------------------------------------------------------------ a short successful run (data only)
O="$TMP/ok"
run "short reproduce" 0 -- reproduce --out "$O" --no-figures --set simulation.duration=1
contains "short reproduce" "claim" "paper" "baseline" "compensated" "verdict" "regulation static error" \
  "tracking max |e_s|" "hysteresis width" "U total variation"
for f in metrics.json transmission.csv paper-simulation/baseline.csv paper-simulation/compensated.csv \
         paper-simulation/run.json paper-experiment/baseline.csv paper-experiment/compensated.csv paper-experiment/run.json; do
  [ -s "$O/$f" ] && ok "wrote $f" || bad "missing $O/$f"
done
[ "$(head -n 1 "$O/transmission.csv")" = "dtheta_over_j0,C_sigmoid_over_Kj0,C_deadzone_j0_over_Kj0,C_deadzone_4j0_over_Kj0" ] \
  && ok "transmission.csv header" || bad "transmission.csv header: $(head -n 1 "$O/transmission.csv")"
grep -q '"claims"' "$O/metrics.json" && ok "metrics.json has claims" || bad "metrics.json lacks claims"
grep -q '"paper-simulation"' "$O/metrics.json" && grep -q '"paper-experiment"' "$O/metrics.json" \
  && ok "metrics.json has both scenarios" || bad "metrics.json lacks a scenario"
if find "$O" -name '*.tmp.*' | grep -q .; then bad "temporary files left"; else ok "no temporary files"; fi
[ ! -e "$O/figures" ] && ok "--no-figures draws nothing" || bad "--no-figures wrote figures"

# A diverged run is reported with its time and state, exit 0, finite CSV rows only.
run "diverged reproduce" 0 -- reproduce --out "$TMP/div" --no-figures --set simulation.duration=1 --set simulation.max_velocity=50
contains "diverged reproduce" "diverged at t =" "in state"
if grep -qiE 'nan|inf' "$TMP/div/paper-experiment/baseline.csv"; then bad "non-finite values in CSV"; else ok "diverged CSV finite"; fi

# --check turns a failed claim into exit 1 (1 s runs cannot reproduce the regulation claim).
run "--check with failing claims" 1 -- reproduce --out "$TMP/chk" --no-figures --check --set simulation.duration=1
contains "--check with failing claims" "claim failed"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
