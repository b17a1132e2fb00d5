#pragma once
// Parameter schema: every parameter struct states each of its fields ONCE, beside the struct, as
//
//   template <class V, class T>
//   void describe(V& v, BacklashParams<T>& p) {
//     v.enumeration({"model", "", "transmission law"}, p.model, kBacklashModelNames);
//     v.number({"j0", "rad", "dead-zone half-width", schema::positive()}, p.j0);
//   }
//
// (key, unit, one-line description, valid range, optional note on a special value; the default is
// the value of a default-constructed struct). Nested structs are `v.table({"backlash", "..."}, p.backlash)`.
// Everything that needs the names or ranges is a visitor over describe():
//   - validate(): schema::check_fields() (this header) checks every field against its range and every
//     enum against its name table, then the struct adds its cross-field rules as explicit code;
//   - the scenario reader and writers, the JSON writer and the key listing (lash/io, src/io/scenario_toml.cpp);
//   - schema::field_of() / key_of() find a field's descriptor from the field itself, so cross-field
//     rules, the compensator's error paths and the stability-limit parameter names and domains never
//     spell a key or a range again.
// The visitor protocol: number(Field, T&) for floating-point fields, integer(Field, I&), boolean(Field,
// bool&), enumeration(Field, E&, names), table(Table, S&), derive(f) (a hook run in place by readers:
// a default that follows another field), and, outside the core, optional_number and text.
//
// Enum name tables are declared beside each enum as `constexpr schema::EnumName<E> kXNames[] = {...}`;
// the names are the spellings of the scenario files, and "is a known value" is derived from the table.
//
// C++17, standard library only; no allocation, no exceptions, no RTTI, no printf (compiles with
// -fno-exceptions -fno-rtti; validate() links on a target without printf or malloc).
#include <cstddef>
#include <type_traits>
#include <utility>

#include "lash/core/param_error.hpp"

namespace lash::schema {

/// Kind of one end of a range.
enum class Bound : unsigned char { none, open, closed };

/// The valid values of a numeric field. NaN fails every range that has a bound or `finite`.
struct Range {
  double lo = 0.0;
  Bound lo_bound = Bound::none;
  double hi = 0.0;
  Bound hi_bound = Bound::none;
  bool finite = false;  ///< reject +-inf and NaN
  bool sign = false;    ///< only -1 or +1

  constexpr bool contains(double v) const noexcept {
    if (sign) return v == 1.0 || v == -1.0;
    if (finite && !(v - v == 0.0)) return false;  // inf - inf and NaN - NaN are NaN
    if (lo_bound == Bound::open && !(v > lo)) return false;
    if (lo_bound == Bound::closed && !(v >= lo)) return false;
    if (hi_bound == Bound::open && !(v < hi)) return false;
    if (hi_bound == Bound::closed && !(v <= hi)) return false;
    return true;
  }
  constexpr bool checked() const noexcept { return sign || finite || lo_bound != Bound::none || hi_bound != Bound::none; }

  /// The rule as a sentence, "must be finite and > 0", "must be in (0, 1)", "must be +1 or -1";
  /// `note` (the meaning of a special value, e.g. "0 = off") is appended in parentheses.
  std::size_t explain(char* buf, std::size_t n, const char* note = nullptr) const noexcept {
    std::size_t at = text::append(buf, n, 0, "");
    if (sign) {
      at = text::append(buf, n, at, "must be +1 or -1");
    } else if (lo_bound != Bound::none && hi_bound != Bound::none) {
      at = text::append(buf, n, at, lo_bound == Bound::open ? "must be in (" : "must be in [");
      at = text::append_number(buf, n, at, lo);
      at = text::append(buf, n, at, ", ");
      at = text::append_number(buf, n, at, hi);
      at = text::append(buf, n, at, hi_bound == Bound::open ? ")" : "]");
    } else if (lo_bound != Bound::none || hi_bound != Bound::none) {
      const bool low = lo_bound != Bound::none;
      at = text::append(buf, n, at, finite ? "must be finite and " : "must be ");
      at = text::append(buf, n, at, low ? (lo_bound == Bound::open ? "> " : ">= ") : (hi_bound == Bound::open ? "< " : "<= "));
      at = text::append_number(buf, n, at, low ? lo : hi);
    } else {
      at = text::append(buf, n, at, finite ? "must be finite" : "any value");
    }
    if (note != nullptr && note[0] != '\0') {
      at = text::append(buf, n, at, " (");
      at = text::append(buf, n, at, note);
      at = text::append(buf, n, at, ")");
    }
    return at;
  }
};

constexpr Range any() noexcept { return {}; }
constexpr Range finite() noexcept { return {0.0, Bound::none, 0.0, Bound::none, true, false}; }
constexpr Range positive() noexcept { return {0.0, Bound::open, 0.0, Bound::none, true, false}; }
constexpr Range nonnegative() noexcept { return {0.0, Bound::closed, 0.0, Bound::none, true, false}; }
/// (0, +inf]: +inf allowed (state its meaning in the field's note).
constexpr Range positive_or_infinite() noexcept { return {0.0, Bound::open, 0.0, Bound::none, false, false}; }
constexpr Range at_least(double lo) noexcept { return {lo, Bound::closed, 0.0, Bound::none, false, false}; }
constexpr Range closed_interval(double lo, double hi) noexcept { return {lo, Bound::closed, hi, Bound::closed, true, false}; }
constexpr Range open_interval(double lo, double hi) noexcept { return {lo, Bound::open, hi, Bound::open, true, false}; }
constexpr Range unit_sign() noexcept { return {0.0, Bound::none, 0.0, Bound::none, true, true}; }

/// One field of a parameter struct.
struct Field {
  const char* key;          ///< name in the struct, the scenario files and messages
  const char* unit;         ///< SI unit ("N m", "rad/s"); "" for dimensionless values, enums and flags
  const char* description;  ///< one line
  Range range{};
  const char* note = nullptr;  ///< meaning of a special value ("0 = off"), shown with the range
};

/// A nested struct ([plant.backlash]).
struct Table {
  const char* key;
  const char* description;
};

/// One entry of an enum's name table.
template <class E>
struct EnumName {
  const char* name;
  E value;
};

template <class E, std::size_t N>
constexpr const char* name_of(const EnumName<E> (&names)[N], E v) noexcept {
  for (const auto& n : names)
    if (n.value == v) return n.name;
  return nullptr;
}
template <class E, std::size_t N>
constexpr bool is_known(const EnumName<E> (&names)[N], E v) noexcept {
  return name_of(names, v) != nullptr;
}

/// "must be one of a, b, c" for an enum.
template <class E, std::size_t N>
std::size_t explain_names(char* buf, std::size_t n, const EnumName<E> (&names)[N]) noexcept {
  std::size_t at = text::append(buf, n, 0, "must be one of ");
  for (std::size_t i = 0; i < N; ++i) {
    if (i) at = text::append(buf, n, at, ", ");
    at = text::append(buf, n, at, names[i].name);
  }
  return at;
}

template <class E>
constexpr double enum_value(E v) noexcept {
  return static_cast<double>(static_cast<int>(v));
}

namespace detail {

template <class S, class = void>
struct has_validate_nested : std::false_type {};
template <class S>
struct has_validate_nested<S, std::void_t<decltype(std::declval<const S&>().validate_nested())>> : std::true_type {};

/// Checks every field of one struct against its range / name table; the first failure wins. Nested
/// tables are checked by their own validate() (which runs their cross-field rules too), with the
/// table's key prepended to the path; a table whose full check is costly and needed only when the
/// owner uses it provides validate_nested() (its cheap rules), and the owner's validate() runs the
/// full validate() when it applies.
class FieldValidator {
 public:
  ParamError error{};

  template <class T>
  void number(const Field& f, T& x) noexcept {
    static_assert(std::is_floating_point<T>::value, "number(): floating-point fields only");
    check(f, static_cast<double>(x));
  }
  template <class I>
  void integer(const Field& f, I& x) noexcept {
    static_assert(std::is_integral<I>::value, "integer(): integral fields only");
    check(f, static_cast<double>(x));
  }
  void boolean(const Field&, bool&) noexcept {}
  template <class E, std::size_t N>
  void enumeration(const Field& f, E& x, const EnumName<E> (&names)[N]) noexcept {
    if (!error.ok() || is_known(names, x)) return;
    error = ParamError(f.key, "", enum_value(x));
    explain_names(error.reason, ParamError::kReasonSize, names);
  }
  template <class O>
  void optional_number(const Field& f, O& x) noexcept {
    if (x) check(f, static_cast<double>(*x));
  }
  template <class S>
  void text(const Field&, S&) noexcept {}
  template <class S>
  void table(const Table& t, S& s) noexcept {
    if (!error.ok()) return;
    if constexpr (has_validate_nested<S>::value) error = s.validate_nested();
    else error = s.validate();
    error.prepend(t.key);
  }
  template <class F>
  void derive(F&&) noexcept {}

 private:
  void check(const Field& f, double v) noexcept {
    if (!error.ok() || f.range.contains(v)) return;
    error = ParamError(f.key, "", v);
    f.range.explain(error.reason, ParamError::kReasonSize, f.note);
  }
};

/// Finds the descriptor of the field (or the key of the table) of type M stored at one address,
/// searching nested tables too. The type disambiguates a table from its first field (same address).
template <class M>
class FieldFinder {
 public:
  explicit FieldFinder(const M* target) noexcept : target_(target) {}
  Field found{nullptr, "", "", Range{}, nullptr};

  template <class T>
  void number(const Field& f, T& x) noexcept { match(f, &x); }
  template <class I>
  void integer(const Field& f, I& x) noexcept { match(f, &x); }
  void boolean(const Field& f, bool& x) noexcept { match(f, &x); }
  template <class E, std::size_t N>
  void enumeration(const Field& f, E& x, const EnumName<E> (&)[N]) noexcept { match(f, &x); }
  template <class O>
  void optional_number(const Field& f, O& x) noexcept { match(f, &x); }
  template <class S>
  void text(const Field& f, S& x) noexcept { match(f, &x); }
  template <class S>
  void table(const Table& t, S& s) noexcept {
    if (found.key != nullptr) return;
    if (same(&s)) {
      found = Field{t.key, "", t.description, Range{}, nullptr};
      return;
    }
    describe(*this, s);
  }
  template <class F>
  void derive(F&&) noexcept {}

 private:
  template <class X>
  bool same(const X* p) const noexcept {
    if constexpr (std::is_same<X, M>::value) return p == target_;
    return false;
  }
  template <class X>
  void match(const Field& f, const X* p) noexcept {
    if (found.key == nullptr && same(p)) found = f;
  }
  const M* target_;
};

}  // namespace detail

/// Range and enum checks of every field of `s` (nested tables through their validate()). The
/// visitors only read; describe() takes a non-const reference because readers share it.
template <class S>
ParamError check_fields(const S& s) noexcept {
  detail::FieldValidator v;
  describe(v, const_cast<S&>(s));
  return v.error;
}

/// The descriptor of `member`, a field of `owner` or of a table nested in it (found by address);
/// key == nullptr if it is not described. For a nested table: its key and description.
template <class S, class M>
Field field_of(const S& owner, const M& member) noexcept {
  detail::FieldFinder<M> v(&member);
  describe(v, const_cast<S&>(owner));
  return v.found;
}

/// The key of `member` (its own key, not a path: field_of(owner, member).key).
template <class S, class M>
const char* key_of(const S& owner, const M& member) noexcept {
  return field_of(owner, member).key;
}

/// A cross-field rule's error on `member` of `owner`, keyed by the schema.
template <class S, class M>
ParamError error(const S& owner, const M& member, const char* reason, double value,
                 const char* value_name = nullptr) noexcept {
  return ParamError(key_of(owner, member), reason, value, value_name);
}

}  // namespace lash::schema
