// Coefficient arguments of `lash routh` (lash/io/polynomial_args.hpp).
#include "lash/io/polynomial_args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "lash/analysis/routh.hpp"
#include "lash/io/error.hpp"

namespace lash::io {

double parse_coefficient(const std::string& text, std::size_t index) {
  const std::string key = "coefficient " + std::to_string(index);
  const char* b = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(b, &end);
  // An embedded NUL would end the C string early: the whole std::string must be consumed.
  if (end == b || static_cast<std::size_t>(end - b) != text.size()) throw ConfigError(key, "not a number", text);
  if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) > 1.0)) throw ConfigError(key, "must be finite", text);
  if (errno == ERANGE) throw ConfigError(key, "below the smallest normal double (2.2e-308)", text);
  return v;
}

analysis::Polynomial parse_polynomial(const std::vector<std::string>& coefficients) {
  if (coefficients.empty()) throw ConfigError("coefficients", "at least two are needed", "got none");
  std::vector<double> c;
  c.reserve(coefficients.size());
  for (std::size_t i = 0; i < coefficients.size(); ++i) c.push_back(parse_coefficient(coefficients[i], i));
  auto P = analysis::Polynomial::from_descending(c);
  try {
    analysis::validate_for_routh(P);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("coefficients", e.what(), "got " + std::to_string(coefficients.size()) + " coefficients");
  }
  return P;
}

}  // namespace lash::io
