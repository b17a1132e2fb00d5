#pragma once
// Number formatting shared by the subcommands' text and JSON output.
#include <cmath>
#include <complex>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lash::cli {

/// printf "%.<digits>g" of v.
inline std::string fmt_g(double v, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

/// "a + bj" / "a - bj", or just "a" for a real number.
inline std::string fmt_complex(const std::complex<double>& z, int digits = 6) {
  if (z.imag() == 0.0) return fmt_g(z.real(), digits);
  return fmt_g(z.real(), digits) + (z.imag() < 0 ? " - " : " + ") + fmt_g(std::fabs(z.imag()), digits) + "j";
}

/// An optional metric with printf format `f` (one double conversion), "-" when absent.
inline std::string fmt_value(const std::optional<double>& v, const char* f = "%.4g") {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, *v);
  return buf;
}

/// JSON number, or null for a non-finite value (JSON has no NaN or infinity).
inline nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// [{"re": .., "im": ..}, ...]
inline nlohmann::json complex_list_json(const std::vector<std::complex<double>>& z) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : z) a.push_back({{"re", x.real()}, {"im", x.imag()}});
  return a;
}

}  // namespace lash::cli
