#pragma once
// A polynomial given as text, one coefficient per argument, highest power first (`lash routh c_n ... c_0`).
//
// Each argument must be a whole decimal or hexadecimal floating-point number (strtod, nothing after it)
// and finite, and not below the smallest normal double (a coefficient that underflows is rejected, not
// rounded to 0 or a subnormal); the polynomial must be one the Routh analysis accepts (lash/analysis/routh.hpp:
// degree >= 1, c_n != 0, c_0 != 0). Errors are ConfigError (exit status 2) naming the argument:
// "coefficient 2: not a number (abc)", "coefficient 1: must be finite (1e999)".
#include <string>
#include <vector>

#include "lash/analysis/polynomial.hpp"

namespace lash::io {

/// One coefficient; `index` (0 = c_n) names it in the error.
double parse_coefficient(const std::string& text, std::size_t index);

/// The polynomial of `coefficients` (c_n ... c_0), checked for the Routh analysis.
analysis::Polynomial parse_polynomial(const std::vector<std::string>& coefficients);

}  // namespace lash::io
