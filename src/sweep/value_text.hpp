#pragma once
// Internal: a JSON scalar written as the TOML value of a --set override ("0.48", "\"tustin\"", "true").
#include <charconv>
#include <string>

#include <nlohmann/json.hpp>

namespace lash::sweep {

/// A double in its shortest round-trip form, always with a '.' or an exponent (a TOML float).
inline std::string float_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
  return s;
}

inline std::string toml_value_text(const nlohmann::json& v) {
  if (v.is_number_float()) return float_text(v.get<double>());
  if (v.is_string()) return v.dump();  // JSON string escapes are valid TOML basic-string escapes
  return v.dump();                     // integers, booleans
}

}  // namespace lash::sweep
