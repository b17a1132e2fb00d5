#!/usr/bin/env bash
# lash routh: exit codes and numbers in the JSON (schema lash.routh/1, docs/stability.md).
# Usage: bash test_routh.sh <path-to-lash> <source-dir>
set -u
LASH="$1"
PY=/usr/bin/python3
fail=0
check() { # name expected_status command...
  local name="$1" want="$2"; shift 2
  "$@" >/tmp/lash_routh_out.$$ 2>/tmp/lash_routh_err.$$
  local rc=$?
  if [ "$rc" != "$want" ]; then
    echo "FAIL $name: exit $rc, expected $want"; cat /tmp/lash_routh_err.$$; fail=1
  else
    echo "ok   $name"
  fi
}
json_check() { # name python-expression-on-d  (reads /tmp/lash_routh_out.$$)
  if "$PY" -c "import json,sys; d=json.load(open('/tmp/lash_routh_out.$$')); sys.exit(0 if ($2) else 1)"; then
    echo "ok   $1"
  else
    echo "FAIL $1: $2"; head -c 2000 /tmp/lash_routh_out.$$; fail=1
  fi
}

# bad input -> 2
check "leading zero" 2 "$LASH" routh 0 1 2
check "nan" 2 "$LASH" routh 1 nan
check "inf" 2 "$LASH" routh 1 inf
check "degree 0" 2 "$LASH" routh 5
check "trailing zero (root at 0)" 2 "$LASH" routh 1 2 0
check "not a number" 2 "$LASH" routh 1 abc
check "no coefficients" 2 "$LASH" routh
grep -q "leading coefficient" /tmp/lash_routh_err.$$ 2>/dev/null || true
"$LASH" routh 0 1 2 2>&1 | grep -q "leading coefficient is 0" && echo "ok   message names the problem" || { echo "FAIL message"; fail=1; }

# regular, stable
check "stable cubic" 0 "$LASH" routh 1 6 11 6 --json
json_check "schema" "d['schema'] == 'lash.routh/1'"
json_check "stable verdict" "d['verdict'] == 'stable' and d['counts'] == {'rhp': 0, 'imag': 0, 'lhp': 3}"
json_check "roots -1 -2 -3" "sorted(round(r['re'], 9) for r in d['roots']) == [-3.0, -2.0, -1.0]"
json_check "table rows" "[r['power'] for r in d['table']] == [3, 2, 1, 0] and d['table'][2]['entries'] == [10.0]"

# zero first element: p^5 + 2p^4 + 2p^3 + 4p^2 + 11p + 10 -> 2 rhp (shift method)
check "zero first element" 0 "$LASH" routh 1 2 2 4 11 10 --json
json_check "2 rhp" "d['counts'] == {'rhp': 2, 'imag': 0, 'lhp': 3} and d['verdict'] == 'unstable'"
json_check "shift event" "d['events'][0]['kind'] == 'zero_first_element_shift' and d['events'][0]['power'] == 3 and d['shifts'] == [1.0]"
json_check "eigen agrees" "d['eigen_counts']['rhp'] == 2"

# zero row: (p+1)(p^2+1)(p^2+3) -> marginal, imaginary roots +-1j, +-sqrt(3)j
check "zero row" 0 "$LASH" routh 1 1 4 4 3 3 --json
json_check "marginal" "d['verdict'] == 'marginal' and d['counts'] == {'rhp': 0, 'imag': 4, 'lhp': 1}"
json_check "aux polynomial" "d['auxiliary_polynomials'] == [[1.0, 0.0, 4.0, 0.0, 3.0]]"
json_check "imaginary roots" "sorted(round(abs(r['im']), 9) for r in d['imaginary_roots']) == [1.0, 1.0, 1.732050808, 1.732050808]"

# negative numbers as coefficients, text output
check "negative coefficients" 0 "$LASH" routh 1 -3 2
grep -q "verdict: unstable" /tmp/lash_routh_out.$$ && echo "ok   text verdict" || { echo "FAIL text verdict"; fail=1; }

rm -f /tmp/lash_routh_out.$$ /tmp/lash_routh_err.$$
exit $fail
