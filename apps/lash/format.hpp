#pragma once
// Number formatting shared by the subcommands' text and JSON output.
#include <cmath>
#include <complex>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lash/io/json_number.hpp"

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


/// [{"re": .., "im": ..}, ...]
inline nlohmann::json complex_list_json(const std::vector<std::complex<double>>& z) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : z) a.push_back({{"re", x.real()}, {"im", x.imag()}});
  return a;
}

/// A subcommand's report on stdout: the JSON (indented by 2) with --json, else the text.
inline void print_report(bool as_json, const nlohmann::json& j, const std::string& text) {
  if (as_json)
    std::cout << j.dump(2) << "\n";
  else
    std::cout << text;
}

}  // namespace lash::cli
