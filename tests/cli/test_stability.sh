#!/usr/bin/env bash
# lash stability: exit codes, numbers in the JSON (schema lash.stability/1), --limits, --map.
# Usage: bash test_stability.sh <path-to-lash> <source-dir>
set -u
LASH="$1"
SRC="$2"
PY=/usr/bin/python3
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
fail=0
check() { # name expected_status command...
  local name="$1" want="$2"; shift 2
  "$@" >"$OUT/out" 2>"$OUT/err"
  local rc=$?
  if [ "$rc" != "$want" ]; then
    echo "FAIL $name: exit $rc, expected $want"; cat "$OUT/err"; fail=1
  else
    echo "ok   $name"
  fi
}
json_check() { # name python-expression-on-d
  if "$PY" -c "import json,sys; d=json.load(open('$OUT/out')); sys.exit(0 if ($2) else 1)"; then
    echo "ok   $1"
  else
    echo "FAIL $1: $2"; head -c 3000 "$OUT/out"; fail=1
  fi
}
near() { echo "abs(($1) - ($2)) <= ($3)"; }

# bad arguments -> 2
check "unknown --side" 2 "$LASH" stability --side up
check "unknown --variant" 2 "$LASH" stability --variant C
check "unknown --preset" 2 "$LASH" stability --preset nope
check "unknown --gains" 2 "$LASH" stability --gains lab
check "bad --param" 2 "$LASH" stability --param KP9=1
check "bad --param value" 2 "$LASH" stability --param KP1=abc
check "invalid value" 2 "$LASH" stability --param Js=-1
check "one --map" 2 "$LASH" stability --map KP1:1:2:3 --out "$OUT/m"
check "--map without --out" 2 "$LASH" stability --map KP1:1:2:3 --map KD1:1:2:3
check "bad --map" 2 "$LASH" stability --map KP1:1:2 --map KD1:1:2:3 --out "$OUT/m"
check "missing scenario" 2 "$LASH" stability "$OUT/no-such.toml"

# defaults: paper_corrected, simulation gains, variant A, dtheta >> 0
check "defaults" 0 "$LASH" stability --json
json_check "schema" "d['schema'] == 'lash.stability/1'"
json_check "stable" "d['verdict'] == 'stable' and d['polynomial']['counts'] == {'rhp': 0, 'imag': 0, 'lhp': 6}"
json_check "degree 6, c0 = 6.4" "d['polynomial']['degree'] == 6 and $(near "d['polynomial']['coefficients'][-1]" 6.4 1e-9)"
json_check "det cross-check" "d['polynomial']['det_max_relative_difference'] < 1e-9"
json_check "slow mode -0.00054" "$(near "d['max_real_part']" -0.000544 2e-6)"
json_check "base loop root -478.24" "any($(near "r['re']" -478.24 0.01) for r in d['base_loop']['roots'])"
json_check "base loop pair -0.03464 +- 2.9517j" "any($(near "r['re']" -0.03464 1e-4) and $(near "abs(r['im'])" 2.9517 1e-4) for r in d['base_loop']['roots'])"
json_check "printed (41) has a root at 0" "d['paper_printed']['degree'] == 8 and d['paper_printed']['zero_roots'] == 1 and d['paper_printed']['verdict'] != 'stable'"
json_check "parameters" "d['parameters']['outer_loop_sign'] == -1 and d['parameters']['variant'] == 'A' and d['parameters']['side'] == 'pos'"
json_check "state matrix 6x6" "len(d['error_system']['state_matrix']) == 6 and all(len(r) == 6 for r in d['error_system']['state_matrix'])"

# printed sign: unstable, base-loop pair +0.00751 +- 2.2758j
check "paper_literal" 0 "$LASH" stability --preset paper_literal --json
json_check "literal unstable" "d['verdict'] == 'unstable' and d['parameters']['outer_loop_sign'] == 1"
json_check "literal base pair" "any($(near "r['re']" 0.00751 2e-5) and $(near "abs(r['im'])" 2.2758 1e-4) for r in d['base_loop']['roots'])"

# experiment gains, dtheta << 0 side
check "exp gains" 0 "$LASH" stability --gains exp --json
json_check "exp stable" "d['verdict'] == 'stable' and d['parameters']['values']['KP1'] == 1.0"
check "negative side" 0 "$LASH" stability --side neg --json
json_check "neg unstable, c0 < 0" "d['verdict'] == 'unstable' and d['polynomial']['coefficients'][-1] < 0"

# limits: Gk0 < 57.4 (sim A), k2 < 1.27
check "limits" 0 "$LASH" stability --limits --limit-params Gk0,k2 --json
json_check "Gk0 limit 57.4" "$(near "d['limits'][0]['around_nominal']['hi']" 57.4 0.3) and d['limits'][0]['around_nominal']['lo'] == 0"
json_check "k2 limit 1.27" "$(near "d['limits'][1]['around_nominal']['hi']" 1.27 0.006) and d['limits'][1]['around_nominal']['lo_kind'] == 'domain_open'"
check "limits B" 0 "$LASH" stability --variant B --limits --limit-params Gk0 --json
json_check "Gk0 limit 10.2 (B)" "$(near "d['limits'][0]['around_nominal']['hi']" 10.2 0.06)"
check "limits text" 0 "$LASH" stability --limits
grep -q "Gk0 *nominal 1 *stable on \[0, 57.3" "$OUT/out" && echo "ok   limits text" || { echo "FAIL limits text"; fail=1; }

# --param: Gk0 = 100 is beyond the limit
check "param Gk0=100" 0 "$LASH" stability --param Gk0=100 --json
json_check "Gk0=100 unstable" "d['verdict'] == 'unstable' and $(near "d['parameters']['values']['Gk0']" 100 1e-9)"

# scenario file
check "scenario file" 0 "$LASH" stability "$SRC/scenarios/paper-simulation.toml" --json
json_check "scenario stable" "d['verdict'] == 'stable' and d['parameters']['source'].endswith('paper-simulation.toml')"
check "scenario + preset" 0 "$LASH" stability "$SRC/scenarios/paper-simulation.toml" --preset paper_literal --json
json_check "scenario literal unstable" "d['verdict'] == 'unstable'"

# map: CSV (+ PNG when matplotlib is there)
check "map" 0 "$LASH" stability --map Gk0:1:100:4 --map j:1:100:3:log --out "$OUT/map" --json
json_check "map summary" "d['map']['cells'] == 12 and d['map']['x']['parameter'] == 'Gk0'"
"$PY" - "$OUT/map/stability_map.csv" <<'PYEOF' && echo "ok   map csv" || { echo "FAIL map csv"; fail=1; }
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert list(rows[0].keys()) == ["p1", "p2", "stable", "max_real_part"], rows[0].keys()
assert len(rows) == 12
for r in rows:
    assert (r["stable"] == "1") == (float(r["max_real_part"]) < 0), r
cell = [r for r in rows if float(r["p1"]) == 1.0 and abs(float(r["p2"]) - 10.0) < 1e-9][0]
assert cell["stable"] == "1"
PYEOF
[ ! -e "$OUT/map/.stability_map.csv.tmp" ] && echo "ok   no temp file left" || { echo "FAIL temp file left"; fail=1; }
if "$PY" -c "import matplotlib" 2>/dev/null; then
  [ -s "$OUT/map/stability_map.png" ] && echo "ok   map png" || { echo "FAIL map png"; fail=1; }
fi
check "map csv only" 0 "$LASH" stability --map KP1:1:30:3 --map KP2:0:20:3 --out "$OUT/map2" --no-png
[ -s "$OUT/map2/stability_map.csv" ] && [ ! -e "$OUT/map2/stability_map.png" ] && echo "ok   --no-png" || { echo "FAIL --no-png"; fail=1; }

exit $fail
