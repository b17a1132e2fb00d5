#pragma once
// ParamError: the outcome of a parameter struct's validate(), and the one formatter of
// "key.path: reason (got value)" messages.
//
// Library headers used on embedded targets (core/, model/, control/, realtime/) cannot throw or
// allocate, so validate() returns a value: the dotted key path of the failing field relative to the
// struct validate() was called on ("backlash.j0" from PlantParams, "j0" from BacklashParams), a
// reason ("must be finite and > 0") and the offending value. The path and the reason are held in
// fixed buffers (nested structs prepend their key on the way out; no allocation), truncated if they
// ever exceed them. An empty path means "valid".
//
// format_message() is the single place that lays out "key: reason (detail)"; ParamError::format()
// and the io layer's exceptions (lash/io/error.hpp) both use it.
//
// Real-time: noexcept, no allocation (snprintf into caller buffers). C++17.
#include <cstddef>
#include <cstdio>

namespace lash {

/// "[prefix.]key: reason (detail)" into buf (snprintf semantics: returns the length it needed). A
/// null or empty prefix or key is left out with its separator; so is an empty detail with its
/// parentheses.
inline int format_message(char* buf, std::size_t n, const char* prefix, const char* key, const char* reason,
                          const char* detail) noexcept {
  const auto given = [](const char* s) { return s != nullptr && s[0] != '\0'; };
  const char* p = given(prefix) && given(key) ? prefix : "";
  const char* dot = given(prefix) && given(key) ? "." : "";
  const char* k = given(key) ? key : "";
  const char* colon = given(key) ? ": " : "";
  const char* r = reason != nullptr ? reason : "";
  if (given(detail)) return std::snprintf(buf, n, "%s%s%s%s%s (%s)", p, dot, k, colon, r, detail);
  return std::snprintf(buf, n, "%s%s%s%s%s", p, dot, k, colon, r);
}

/// A number as messages and config files spell it: %.12g ("0.1", "-0.001", "inf", "nan").
inline int format_number(char* buf, std::size_t n, double v) noexcept { return std::snprintf(buf, n, "%.12g", v); }

struct ParamError {
  static constexpr std::size_t kPathSize = 64;
  static constexpr std::size_t kReasonSize = 128;
  static constexpr std::size_t kDetailSize = 48;
  /// A buffer this large always holds format()'s message (256 suffices without a prefix).
  static constexpr std::size_t kMessageSize = 320;

  char field[kPathSize] = {};     ///< dotted key path of the offending field; empty when valid
  char reason[kReasonSize] = {};  ///< e.g. "must be finite and > 0"
  double value = 0.0;             ///< the offending value (enums: their integer value)
  const char* value_name = nullptr;  ///< enums: the value's name when it has one (static storage)

  ParamError() noexcept = default;
  ParamError(const char* key, const char* why, double got, const char* got_name = nullptr) noexcept
      : value(got), value_name(got_name) {
    copy(field, kPathSize, key);
    copy(reason, kReasonSize, why);
  }

  bool ok() const noexcept { return field[0] == '\0'; }

  /// Make the path relative to the owner of this struct: "j0" -> "backlash.j0".
  ParamError& prepend(const char* key) noexcept {
    if (ok() || key == nullptr || key[0] == '\0') return *this;
    char old[kPathSize];
    copy(old, kPathSize, field);
    std::size_t at = append(field, kPathSize, 0, key);
    at = append(field, kPathSize, at, ".");
    append(field, kPathSize, at, old);
    return *this;
  }

  /// "[prefix.]field: reason (got value)", or "ok". Returns snprintf's result.
  int format(char* buf, std::size_t n, const char* prefix = nullptr) const noexcept {
    if (ok()) return std::snprintf(buf, n, "ok");
    char detail[kDetailSize];
    format_detail(detail, sizeof detail);
    return format_message(buf, n, prefix, field, reason, detail);
  }
  /// The parenthesised part of the message: "got -0.1", "got rosenbrock4".
  int format_detail(char* buf, std::size_t n) const noexcept {
    if (value_name != nullptr) return std::snprintf(buf, n, "got %s", value_name);
    char number[40];
    format_number(number, sizeof number, value);
    return std::snprintf(buf, n, "got %s", number);
  }

 private:
  static void copy(char* dst, std::size_t n, const char* src) noexcept { append(dst, n, 0, src); }
  /// Write src at dst[at], truncating to the buffer; returns the new length.
  static std::size_t append(char* dst, std::size_t n, std::size_t at, const char* src) noexcept {
    if (src == nullptr) src = "";
    for (; at + 1 < n && *src != '\0'; ++at, ++src) dst[at] = *src;
    if (at < n) dst[at] = '\0';
    return at;
  }
};

/// Evaluate a ParamError-returning expression and return it from the caller if it failed.
#define LASH_RETURN_IF_INVALID(expr)             \
  do {                                           \
    const ::lash::ParamError lash_err_ = (expr); \
    if (!lash_err_.ok()) return lash_err_;       \
  } while (0)

}  // namespace lash
