#pragma once
// Internal (not installed): what the scenario-file reader (scenario_toml.cpp), the writers
// (scenario_writers.cpp) and the key listing (scenario_keys.cpp) share: the schema of the file-level
// [runs] table, enum and string spellings, and the list of every key path.
#include <string>
#include <string_view>
#include <vector>

#include "lash/io/scenario.hpp"

namespace lash::io::detail {

// The schema of every parameter struct is declared beside the struct (describe(), lash/core/schema.hpp);
// only the file-level [runs] table is described here.
constexpr schema::EnumName<ControllerMode> kBaselineModeNames[] = {{"observers_off", ControllerMode::observers_off},
                                                                   {"pure_pd", ControllerMode::pure_pd}};

template <class V>
void describe(V& v, RunPlan& r) {
  v.boolean({"baseline", "", "run the baseline (\"before compensation\")"}, r.baseline);
  v.boolean({"compensated", "", "run the compensated controller"}, r.compensated);
  v.enumeration({"baseline_mode", "", "the baseline controller"}, r.baseline_mode, kBaselineModeNames);
}

template <class E, std::size_t N>
inline std::string_view enum_text(const schema::EnumName<E> (&names)[N], E v) noexcept {
  const char* n = schema::name_of(names, v);
  return n != nullptr ? std::string_view(n) : std::string_view("?");
}

inline std::string join(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

inline std::string quote_str(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

/// Every key path: the Scenario schema's, then the file-level keys (scenario_keys.cpp).
std::vector<std::string> all_key_paths();

}  // namespace lash::io::detail
