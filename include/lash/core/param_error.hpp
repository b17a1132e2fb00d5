#pragma once
// ParamError: the outcome of a parameter struct's validate().
//
// Library headers used on embedded targets (model/, control/) cannot throw or allocate, so validate()
// returns a value: the failing field's path (relative to the struct's owner, e.g. "backlash.j0"), a
// reason ("must be > 0") and the offending value. An empty field means "valid". The C++20 layer
// (lash/io/config_error.hpp) turns it into "plant.backlash.j0: must be > 0 (got -0.1)".
//
// Real-time: all functions here are constexpr/noexcept, no allocation. C++17-compatible.
#include <cmath>

namespace lash {

struct ParamError {
  const char* field = nullptr;   ///< dotted path of the offending field; nullptr when valid
  const char* reason = nullptr;  ///< e.g. "must be > 0"
  double value = 0.0;            ///< the offending value (enums: their integer value)
  constexpr bool ok() const noexcept { return field == nullptr; }
};

namespace detail {
template <typename T>
inline ParamError require_positive(const char* field, T v) noexcept {
  if (!(v > T(0)) || !std::isfinite(v)) return {field, "must be finite and > 0", static_cast<double>(v)};
  return {};
}
template <typename T>
inline ParamError require_nonnegative(const char* field, T v) noexcept {
  if (!(v >= T(0)) || !std::isfinite(v)) return {field, "must be finite and >= 0", static_cast<double>(v)};
  return {};
}
template <typename T>
inline ParamError require_finite(const char* field, T v) noexcept {
  if (!std::isfinite(v)) return {field, "must be finite", static_cast<double>(v)};
  return {};
}
template <typename T>
inline ParamError require_sign(const char* field, T v) noexcept {
  if (!(v == T(1) || v == T(-1))) return {field, "must be +1 or -1", static_cast<double>(v)};
  return {};
}
}  // namespace detail

/// Evaluate a ParamError-returning expression and return it from the caller if it failed.
#define LASH_RETURN_IF_INVALID(expr)              \
  do {                                            \
    const ::lash::ParamError lash_err_ = (expr);  \
    if (!lash_err_.ok()) return lash_err_;        \
  } while (0)

}  // namespace lash
