#!/usr/bin/env bash
# lash routh: exit codes and numbers in the JSON (schema lash.routh/1, docs/stability.md).
# Usage: bash test_routh.sh <path-to-lash> <source-dir>
. "$(dirname "$0")/lib.sh"

# bad input -> 2
expect_lash "nan" 2 routh 1 nan
expect_lash "inf" 2 routh 1 inf
expect_lash "degree 0" 2 routh 5
expect_lash "trailing zero (root at 0)" 2 routh 1 2 0
expect_lash "not a number" 2 routh 1 abc
expect_lash "no coefficients" 2 routh
expect_lash "leading zero" 2 routh 0 1 2
expect_stderr "leading zero" "leading coefficient is 0"

# regular, stable
expect_lash "stable cubic" 0 routh 1 6 11 6 --json
expect_json "schema" "d['schema'] == 'lash.routh/1'"
expect_json "stable verdict" "d['verdict'] == 'stable' and d['counts'] == {'rhp': 0, 'imag': 0, 'lhp': 3}"
expect_json "roots -1 -2 -3" "sorted(round(r['re'], 9) for r in d['roots']) == [-3.0, -2.0, -1.0]"
expect_json "table rows" "[r['power'] for r in d['table']] == [3, 2, 1, 0] and d['table'][2]['entries'] == [10.0]"

# zero first element: p^5 + 2p^4 + 2p^3 + 4p^2 + 11p + 10 -> 2 rhp (shift method)
expect_lash "zero first element" 0 routh 1 2 2 4 11 10 --json
expect_json "2 rhp" "d['counts'] == {'rhp': 2, 'imag': 0, 'lhp': 3} and d['verdict'] == 'unstable'"
expect_json "shift event" "d['events'][0]['kind'] == 'zero_first_element_shift' and d['events'][0]['power'] == 3 and d['shifts'] == [1.0]"
expect_json "eigen agrees" "d['eigen_counts']['rhp'] == 2"

# zero row: (p+1)(p^2+1)(p^2+3) -> marginal, imaginary roots +-1j, +-sqrt(3)j
expect_lash "zero row" 0 routh 1 1 4 4 3 3 --json
expect_json "marginal" "d['verdict'] == 'marginal' and d['counts'] == {'rhp': 0, 'imag': 4, 'lhp': 1}"
expect_json "aux polynomial" "d['auxiliary_polynomials'] == [[1.0, 0.0, 4.0, 0.0, 3.0]]"
expect_json "imaginary roots" "sorted(round(abs(r['im']), 9) for r in d['imaginary_roots']) == [1.0, 1.0, 1.732050808, 1.732050808]"

# huge and tiny coefficients: the array of a scaled polynomial (no inf, the zero row found), verdicts
# of the roots, reported in original units
expect_lash "1e308 x (p+1)(p^2+1)" 0 routh 1e308 1e308 1e308 1e308 --json
expect_json "1e308: marginal, zero row" "d['verdict'] == 'marginal' and d['counts'] == {'rhp': 0, 'imag': 2, 'lhp': 1} and d['events'][0]['kind'] == 'zero_row'"
expect_json "1e308: scaled, all finite" "d['scaling']['coefficient_exponent'] == -1023 and all(abs(x) < 1e300 for r in d['table'] for x in r['entries'])"
expect_json "1e308: roots +-i" "sorted(round(r['im'], 9) for r in d['imaginary_roots']) == [-1.0, 1.0]"
expect_lash "1e308 text" 0 routh 1e308 1e308 1e308 1e308
if grep -qi "inf" "$TMP/stdout"; then bad "1e308 text: inf printed"; else ok "1e308 text: no inf"; fi
expect_output "1e308 text verdict" "verdict: marginal" "zero row"
expect_lash "1e-300 x (p+1)(p^2+1)" 0 routh 1e-300 1e-300 1e-300 1e-300 --json
expect_json "1e-300: marginal" "d['verdict'] == 'marginal' and d['counts']['imag'] == 2"
expect_lash "roots beyond double (fuzz finding)" 0 routh 11e-300 1e200 1 --json
expect_json "roots beyond double: stable, roots not computed" "d['verdict'] == 'stable' and d['roots'] is None"

# negative numbers as coefficients, text output
expect_lash "negative coefficients" 0 routh 1 -3 2
expect_output "text verdict" "verdict: unstable"

finish
