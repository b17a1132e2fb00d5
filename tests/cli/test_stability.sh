#!/usr/bin/env bash
# lash stability: exit codes, numbers in the JSON (schema lash.stability/1), --limits, --map.
# Usage: bash test_stability.sh <path-to-lash> <source-dir>
. "$(dirname "$0")/lib.sh"

near() { echo "abs(($1) - ($2)) <= ($3)"; }

# bad arguments -> 2
expect_lash "unknown --side" 2 stability --side up
expect_lash "unknown --variant" 2 stability --variant C
expect_lash "unknown --preset" 2 stability --preset nope
expect_lash "unknown --gains" 2 stability --gains lab
expect_lash "bad --param" 2 stability --param KP9=1
expect_lash "bad --param value" 2 stability --param KP1=abc
expect_lash "invalid value" 2 stability --param Js=-1
expect_lash "one --map" 2 stability --map KP1:1:2:3 --out "$TMP/m"
expect_lash "--map without --out" 2 stability --map KP1:1:2:3 --map KD1:1:2:3
expect_lash "bad --map" 2 stability --map KP1:1:2 --map KD1:1:2:3 --out "$TMP/m"
expect_lash "missing scenario" 2 stability "$TMP/no-such.toml"

# defaults: paper_corrected, simulation gains, variant A, dtheta >> 0
expect_lash "defaults" 0 stability --json
expect_json "schema" "d['schema'] == 'lash.stability/1'"
expect_json "stable" "d['verdict'] == 'stable' and d['polynomial']['counts'] == {'rhp': 0, 'imag': 0, 'lhp': 6}"
expect_json "degree 6, c0 = 6.4" "d['polynomial']['degree'] == 6 and $(near "d['polynomial']['coefficients'][-1]" 6.4 1e-9)"
expect_json "det cross-check" "d['polynomial']['det_max_relative_difference'] < 1e-9"
expect_json "slow mode -0.00054" "$(near "d['max_real_part']" -0.000544 2e-6)"
expect_json "base loop root -478.24" "any($(near "r['re']" -478.24 0.01) for r in d['base_loop']['roots'])"
expect_json "base loop pair -0.03464 +- 2.9517j" "any($(near "r['re']" -0.03464 1e-4) and $(near "abs(r['im'])" 2.9517 1e-4) for r in d['base_loop']['roots'])"
expect_json "printed (41) has a root at 0" "d['paper_printed']['degree'] == 8 and d['paper_printed']['zero_roots'] == 1 and d['paper_printed']['verdict'] != 'stable'"
expect_json "parameters" "d['parameters']['outer_loop_sign'] == -1 and d['parameters']['variant'] == 'A' and d['parameters']['side'] == 'pos'"
expect_json "state matrix 6x6" "len(d['error_system']['state_matrix']) == 6 and all(len(r) == 6 for r in d['error_system']['state_matrix'])"

# printed sign: unstable, base-loop pair +0.00751 +- 2.2758j
expect_lash "paper_literal" 0 stability --preset paper_literal --json
expect_json "literal unstable" "d['verdict'] == 'unstable' and d['parameters']['outer_loop_sign'] == 1"
expect_json "literal base pair" "any($(near "r['re']" 0.00751 2e-5) and $(near "abs(r['im'])" 2.2758 1e-4) for r in d['base_loop']['roots'])"

# experiment gains, dtheta << 0 side
expect_lash "exp gains" 0 stability --gains exp --json
expect_json "exp stable" "d['verdict'] == 'stable' and d['parameters']['values']['KP1'] == 1.0"
expect_lash "negative side" 0 stability --side neg --json
expect_json "neg unstable, c0 < 0" "d['verdict'] == 'unstable' and d['polynomial']['coefficients'][-1] < 0"

# limits: Gk0 < 57.4 (sim A), k2 < 1.27
expect_lash "limits" 0 stability --limits --limit-params Gk0,k2 --json
expect_json "Gk0 limit 57.4" "$(near "d['limits'][0]['around_nominal']['hi']" 57.4 0.3) and d['limits'][0]['around_nominal']['lo'] == 0"
expect_json "k2 limit 1.27" "$(near "d['limits'][1]['around_nominal']['hi']" 1.27 0.006) and d['limits'][1]['around_nominal']['lo_kind'] == 'domain_open'"
expect_lash "limits B" 0 stability --variant B --limits --limit-params Gk0 --json
expect_json "Gk0 limit 10.2 (B)" "$(near "d['limits'][0]['around_nominal']['hi']" 10.2 0.06)"
expect_lash "limits text" 0 stability --limits
expect_true "limits text" grep -q "Gk0 *nominal 1 *stable on \[0, 57.3" "$TMP/stdout"

# --param: Gk0 = 100 is beyond the limit
expect_lash "param Gk0=100" 0 stability --param Gk0=100 --json
expect_json "Gk0=100 unstable" "d['verdict'] == 'unstable' and $(near "d['parameters']['values']['Gk0']" 100 1e-9)"

# scenario file
expect_lash "scenario file" 0 stability "$SRC/scenarios/paper-simulation.toml" --json
expect_json "scenario stable" "d['verdict'] == 'stable' and d['parameters']['source'].endswith('paper-simulation.toml')"
expect_lash "scenario + preset" 0 stability "$SRC/scenarios/paper-simulation.toml" --preset paper_literal --json
expect_json "scenario literal unstable" "d['verdict'] == 'unstable'"

# map: CSV (+ PNG when matplotlib is there)
expect_lash "map" 0 stability --map Gk0:1:100:4 --map j:1:100:3:log --out "$TMP/map" --json
expect_json "map summary" "d['map']['cells'] == 12 and d['map']['x']['parameter'] == 'Gk0'"
"$PY" - "$TMP/map/stability_map.csv" <<'PYEOF' && ok "map csv" || bad "map csv"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert list(rows[0].keys()) == ["p1", "p2", "stable", "max_real_part"], rows[0].keys()
assert len(rows) == 12
for r in rows:
    assert (r["stable"] == "1") == (float(r["max_real_part"]) < 0), r
cell = [r for r in rows if float(r["p1"]) == 1.0 and abs(float(r["p2"]) - 10.0) < 1e-9][0]
assert cell["stable"] == "1"
PYEOF
expect_no_temp "map" "$TMP/map"
if "$PY" -c "import matplotlib" 2>/dev/null; then
  expect_true "map png" test -s "$TMP/map/stability_map.png"
fi
expect_lash "map csv only" 0 stability --map KP1:1:30:3 --map KP2:0:20:3 --out "$TMP/map2" --no-png
expect_true "--no-png: CSV" test -s "$TMP/map2/stability_map.csv"
expect_absent "--no-png: no PNG" "$TMP/map2/stability_map.png"

finish
