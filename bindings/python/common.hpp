#pragma once
// Shared pieces of the Python module lash._lash (bindings/python/*.cpp):
//   - the exception classes lash.Error / ConfigError / OutputError and the translation of the C++
//     exceptions into them (lash::io::ConfigError -> lash.ConfigError, OutputError -> lash.OutputError,
//     std::invalid_argument -> lash.ConfigError: the library's "bad input" exception);
//   - nlohmann::json <-> Python objects (metrics.json, run.json and identification.json documents);
//   - Python values as TOML literals (Scenario.set and from_dict go through the scenario reader, as
//     the CLI's --set does), and as they are named in messages ("string \"abc\"", "float 2.5");
//   - a reader and a writer of Python dicts over a parameter struct's schema (lash/core/schema.hpp),
//     so that RealtimeParams are given and returned with the key names of the C++ schema.
// Every function that touches Python objects needs the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <complex>
#include <cstddef>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "lash/core/schema.hpp"
#include "lash/io/error.hpp"

namespace lash::python {

namespace py = pybind11;

// ------------------------------------------------------------------ exceptions
/// The Python classes (created once by register_errors()).
struct ErrorClasses {
  PyObject* error = nullptr;   ///< lash.Error(Exception)
  PyObject* config = nullptr;  ///< lash.ConfigError(Error, ValueError)
  PyObject* output = nullptr;  ///< lash.OutputError(Error, OSError)
};
const ErrorClasses& error_classes();
/// Creates the classes, adds them to `m` and registers the translator of the C++ exceptions.
void register_errors(py::module_& m);

/// "key: reason (detail)" as lash::io::ConfigError (thrown; translated into lash.ConfigError).
[[noreturn]] inline void config_error(const std::string& key, const std::string& reason, const std::string& detail) {
  throw io::ConfigError(key, reason, detail);
}

// ------------------------------------------------------------------ json
py::object to_python(const nlohmann::json& j);
/// Python -> json: None, bool, int, float, str, list/tuple, dict with str keys, numpy scalars and
/// arrays (as lists). Anything else: ConfigError(`key`, "cannot be written as JSON", type name).
nlohmann::json to_json(py::handle v, const std::string& key);

// ------------------------------------------------------------------ values
/// "\"text\"" with '"', '\\' and control characters escaped (TOML basic string = JSON string).
std::string quote(const std::string& s);
/// The shortest text that reads back as exactly `v` (std::to_chars), always with a '.', an exponent,
/// "inf" or "nan" so that TOML reads a float.
std::string float_text(double v);
/// How messages name a Python value, like the scenario reader names a TOML value:
/// `string "abc"`, `integer 3`, `float 2.5`, `boolean true`, `None`, otherwise "<type> <repr>".
std::string describe_value(py::handle v);
/// A Python value as a TOML literal (bool, int, float incl. numpy scalars, str, list/tuple of these).
/// None or anything else: ConfigError(key, ...).
std::string toml_literal(py::handle v, const std::string& key);
/// bool (incl. numpy.bool_) / integer (int, numpy integers, not bool) / real number tests.
bool is_bool(py::handle v);
bool is_integer(py::handle v);
bool is_number(py::handle v);
/// Conversions of a value already checked with the tests above (Python's own protocols: __float__,
/// __index__, truth); a failure raises the Python error.
inline double as_double(py::handle v) {
  const double d = PyFloat_AsDouble(v.ptr());
  if (d == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  return d;
}
inline bool as_bool(py::handle v) {
  const int r = PyObject_IsTrue(v.ptr());
  if (r < 0) throw py::error_already_set();
  return r != 0;
}
inline py::int_ as_int(py::handle v) {
  PyObject* i = PyNumber_Index(v.ptr());
  if (i == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::int_>(i);
}
/// v as long long; `overflow` != 0 when it does not fit.
inline long long as_long_long(py::handle v, int& overflow) { return PyLong_AsLongLongAndOverflow(as_int(v).ptr(), &overflow); }
inline std::string int_text(py::handle v) { return py::str(as_int(v)).cast<std::string>(); }
/// A string argument that must be one of `choices`; ConfigError(key, "expected one of ...") otherwise.
std::string choice(const std::string& key, const std::string& value, std::initializer_list<const char*> choices);
/// std::string of a str or os.PathLike (os.fspath); ConfigError(key, ...) for anything else.
std::string path_text(py::handle v, const std::string& key);

// ------------------------------------------------------------------ numpy
/// A read-only 1-D view of `n` doubles at `data` with `stride` bytes, owned by `base`.
py::array_t<double> view(const double* data, std::size_t n, std::size_t stride, py::handle base);
/// A new array copied from a vector.
template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}
py::array_t<std::complex<double>> complex_array(const std::vector<std::complex<double>>& z);

/// `n` of samples() before the first array has set it.
constexpr std::size_t kAnyLength = std::numeric_limits<std::size_t>::max();
/// A 1-D float64 input: a number (broadcast to `n` samples, stride 0) or an array-like of length `n`
/// (`n` = kAnyLength: any length, which is then returned through `n`).
struct Samples {
  py::array_t<double, py::array::c_style | py::array::forcecast> array;  ///< keeps the data alive
  const double* data = nullptr;
  std::size_t stride = 0;  ///< in elements: 0 for a broadcast number, 1 otherwise
  double scalar = 0.0;
  double operator[](std::size_t i) const noexcept { return data[i * stride]; }
};
/// `v` as Samples: a number, or array-like with ndim 1 and length `n` (n = kAnyLength sets it).
/// ConfigError(key, ...) naming the length or the shape otherwise.
Samples samples(py::handle v, const std::string& key, std::size_t& n, bool allow_scalar);

// ------------------------------------------------------------------ schema <-> dict
namespace detail {
inline std::string join(const std::string& prefix, const char* key) {
  return prefix.empty() ? std::string(key) : prefix + "." + key;
}
}  // namespace detail

/// Reads a Python dict into a parameter struct through its describe(): every key is checked for its
/// type ("expected a number (got string \"abc\")"), unknown keys are rejected with the closest known
/// one, absent keys keep the struct's value. Ranges are left to the struct's validate().
struct DictReader {
  py::handle dict;  ///< a dict, or null: the table is absent
  std::string prefix;
  std::vector<std::string> known{};

  py::handle find(const char* key) {
    known.emplace_back(key);
    if (!dict) return py::handle();
    PyObject* v = PyDict_GetItemString(dict.ptr(), key);  // borrowed
    return py::handle(v);
  }
  std::string path(const char* key) const { return detail::join(prefix, key); }

  template <class T>
  void number(const schema::Field& f, T& x) {
    const py::handle v = find(f.key);
    if (!v) return;
    if (!is_number(v) || is_bool(v)) config_error(path(f.key), "expected a number", "got " + describe_value(v));
    x = static_cast<T>(as_double(v));
  }
  template <class O>
  void optional_number(const schema::Field& f, O& x) {
    const py::handle v = find(f.key);
    if (!v) return;
    if (v.is_none()) {
      x.reset();
      return;
    }
    if (!is_number(v) || is_bool(v)) config_error(path(f.key), "expected a number or None", "got " + describe_value(v));
    x = as_double(v);
  }
  template <class I>
  void integer(const schema::Field& f, I& x) {
    const py::handle v = find(f.key);
    if (!v) return;
    long long n = 0;
    if (is_integer(v)) {
      int overflow = 0;
      n = as_long_long(v, overflow);
      if (overflow != 0) config_error(path(f.key), "is out of the integer range", "got " + describe_value(v));
    } else if (is_number(v) && !is_bool(v)) {
      const double d = as_double(v);
      if (!(d == static_cast<double>(static_cast<long long>(d))))
        config_error(path(f.key), "expected an integer", "got " + describe_value(v));
      n = static_cast<long long>(d);
    } else {
      config_error(path(f.key), "expected an integer", "got " + describe_value(v));
    }
    using L = std::numeric_limits<I>;
    if (static_cast<long double>(n) < static_cast<long double>(L::min()) ||
        static_cast<long double>(n) > static_cast<long double>(L::max()))
      config_error(path(f.key), "is out of the integer range", "got " + describe_value(v));
    x = static_cast<I>(n);
  }
  void boolean(const schema::Field& f, bool& x) {
    const py::handle v = find(f.key);
    if (!v) return;
    if (!is_bool(v)) config_error(path(f.key), "expected True or False", "got " + describe_value(v));
    x = as_bool(v);
  }
  template <class S>
  void text(const schema::Field& f, S& x) {
    const py::handle v = find(f.key);
    if (!v) return;
    if (!py::isinstance<py::str>(v)) config_error(path(f.key), "expected a string", "got " + describe_value(v));
    x = py::cast<std::string>(v);
  }
  template <class E, std::size_t N>
  void enumeration(const schema::Field& f, E& x, const schema::EnumName<E> (&names)[N]) {
    const py::handle v = find(f.key);
    if (!v) return;
    std::string expected = "expected one of";
    for (std::size_t i = 0; i < N; ++i) expected += std::string(i ? ", " : " ") + quote(names[i].name);
    if (!py::isinstance<py::str>(v)) config_error(path(f.key), expected, "got " + describe_value(v));
    const std::string word = py::cast<std::string>(v);
    for (const auto& e : names) {
      if (word == e.name) {
        x = e.value;
        return;
      }
    }
    config_error(path(f.key), expected, "got " + describe_value(v));
  }
  template <class S>
  void table(const schema::Table& t, S& s) {
    const py::handle v = find(t.key);
    if (v && !py::isinstance<py::dict>(v)) config_error(path(t.key), "expected a dict", "got " + describe_value(v));
    DictReader sub{v, path(t.key)};
    describe(sub, s);
    sub.check_unknown();
  }
  template <class F>
  void derive(F&& f) {
    f();
  }
  /// ConfigError for the first key describe() did not ask for (or a key that is not a str).
  void check_unknown() const;
};

/// Writes a parameter struct into a Python dict through its describe() (enums as their names).
struct DictWriter {
  py::dict out;

  template <class T>
  void number(const schema::Field& f, T& x) {
    out[f.key] = static_cast<double>(x);
  }
  template <class O>
  void optional_number(const schema::Field& f, O& x) {
    out[f.key] = x ? py::object(py::float_(*x)) : py::object(py::none());
  }
  template <class I>
  void integer(const schema::Field& f, I& x) {
    out[f.key] = static_cast<long long>(x);
  }
  void boolean(const schema::Field& f, bool& x) { out[f.key] = x; }
  template <class S>
  void text(const schema::Field& f, S& x) {
    out[f.key] = std::string(x);
  }
  template <class E, std::size_t N>
  void enumeration(const schema::Field& f, E& x, const schema::EnumName<E> (&names)[N]) {
    const char* n = schema::name_of(names, x);
    out[f.key] = n != nullptr ? std::string(n) : std::string("?");
  }
  template <class S>
  void table(const schema::Table& t, S& s) {
    DictWriter sub;
    describe(sub, s);
    out[t.key] = sub.out;
  }
  template <class F>
  void derive(F&&) {}
};

template <class S>
py::dict to_dict(const S& s) {
  DictWriter w;
  describe(w, const_cast<S&>(s));
  return w.out;
}

/// `d` (a dict or None) read over a copy of `base`; the key paths of messages start with `prefix`.
template <class S>
S from_dict(py::handle d, S base, const std::string& prefix = "") {
  if (d && !d.is_none() && !py::isinstance<py::dict>(d))
    config_error(prefix.empty() ? "params" : prefix, "expected a dict", "got " + describe_value(d));
  DictReader r{d.is_none() ? py::handle() : d, prefix};
  describe(r, base);
  r.check_unknown();
  return base;
}

// ------------------------------------------------------------------ module parts
void init_scenario(py::module_& m);
void init_analysis(py::module_& m);
void init_realtime(py::module_& m);
void init_identify(py::module_& m);
void init_tune(py::module_& m);

}  // namespace lash::python
