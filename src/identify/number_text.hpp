#pragma once
// Internal: how identification messages print a number ("%.6g"), one definition for src/identify/.
#include <cstdio>
#include <string>

namespace lash::identify::detail {

/// v with 6 significant digits ("%.6g").
inline std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace lash::identify::detail
