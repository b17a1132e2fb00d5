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
// Real-time: noexcept, no allocation. Constructing and prepending use no printf (so validate() links
// without it on a target); format() and format_number() use snprintf into the caller's buffer. C++17.
#include <cstddef>
#include <cstdio>

namespace lash {

/// Building text in fixed buffers without printf: the validation path (configure() on a target)
/// must not pull in printf, which on newlib allocates for floating-point conversions.
namespace text {

/// Write src at dst[at], truncating to the buffer (always terminated); returns the new length.
inline std::size_t append(char* dst, std::size_t n, std::size_t at, const char* src) noexcept {
  if (n == 0) return at;
  if (src == nullptr) src = "";
  for (; at + 1 < n && *src != '\0'; ++at, ++src) dst[at] = *src;
  dst[at < n ? at : n - 1] = '\0';
  return at;
}

/// An unsigned integer in decimal.
inline std::size_t append_unsigned(char* dst, std::size_t n, std::size_t at, unsigned long v) noexcept {
  char digits[24];
  std::size_t k = 0;
  do {
    digits[k++] = static_cast<char>('0' + static_cast<int>(v % 10u));
    v /= 10u;
  } while (v != 0u && k < sizeof digits);
  char out[25];
  for (std::size_t i = 0; i < k; ++i) out[i] = digits[k - 1 - i];
  out[k] = '\0';
  return append(dst, n, at, out);
}

/// A number for messages about ranges: integers exactly, others with up to 6 decimals (scientific
/// notation below 1e-4 and from 1e9): "0", "10000", "0.5", "1e-06", "1e+12", "-inf", "nan".
/// 32-bit integer arithmetic only (small on targets without 64-bit division).
inline std::size_t append_number(char* dst, std::size_t n, std::size_t at, double v) noexcept {
  if (v != v) return append(dst, n, at, "nan");
  if (v < 0.0) {
    at = append(dst, n, at, "-");
    v = -v;
  }
  if (v > 1.7976931348623157e308) return append(dst, n, at, "inf");
  int exp10 = 0;
  if (v != 0.0 && (v < 1e-4 || v >= 1e9)) {
    while (v >= 10.0) {
      v /= 10.0;
      ++exp10;
    }
    while (v < 1.0) {
      v *= 10.0;
      --exp10;
    }
  }
  unsigned long whole = static_cast<unsigned long>(v);
  unsigned long frac = static_cast<unsigned long>((v - static_cast<double>(whole)) * 1e6 + 0.5);
  if (frac >= 1000000u) {
    ++whole;
    frac -= 1000000u;
  }
  at = append_unsigned(dst, n, at, whole);
  if (frac != 0u) {
    char f[8] = {'.', '0', '0', '0', '0', '0', '0', '\0'};
    for (int i = 6; i >= 1; --i) {
      f[i] = static_cast<char>('0' + static_cast<int>(frac % 10u));
      frac /= 10u;
    }
    int last = 6;
    while (f[last] == '0') f[last--] = '\0';
    at = append(dst, n, at, f);
  }
  if (exp10 != 0) {
    at = append(dst, n, at, exp10 < 0 ? "e-" : "e+");
    const int e = exp10 < 0 ? -exp10 : exp10;
    if (e < 10) at = append(dst, n, at, "0");
    at = append_unsigned(dst, n, at, static_cast<unsigned long>(e));
  }
  return at;
}

}  // namespace text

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

struct [[nodiscard]] ParamError {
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
    std::size_t at = text::append(field, kPathSize, 0, key);
    at = text::append(field, kPathSize, at, ".");
    text::append(field, kPathSize, at, old);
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
  static void copy(char* dst, std::size_t n, const char* src) noexcept { text::append(dst, n, 0, src); }
};

/// Evaluate a ParamError-returning expression and return it from the caller if it failed.
#define LASH_RETURN_IF_INVALID(expr)             \
  do {                                           \
    const ::lash::ParamError lash_err_ = (expr); \
    if (!lash_err_.ok()) return lash_err_;       \
  } while (0)

}  // namespace lash
