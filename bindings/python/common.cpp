// The module lash._lash (python/lash/__init__.py re-exports it; guide and reference: docs/python.md)
// and the helpers its parts share (common.hpp): exceptions, json, values, numpy inputs.
// Parts: scenario.cpp (Scenario, simulate), analysis.cpp (routh, stability), realtime.cpp
// (RealtimeCompensator), identify.cpp (logs, identification, output error, least squares).
#include "common.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <complex>
#include <exception>
#include <stdexcept>

#include "lash/version.hpp"

namespace lash::python {

// ------------------------------------------------------------------ exceptions
namespace {
ErrorClasses g_errors;

/// Raise `cls(message)` with the attributes key and exit_status.
void raise_lash(PyObject* cls, const char* message, const std::string& key, int exit_status) {
  PyObject* exc = PyObject_CallFunction(cls, "s", message);
  if (exc == nullptr) return;  // the call failed; its own exception is set
  PyObject* k = PyUnicode_FromStringAndSize(key.data(), static_cast<Py_ssize_t>(key.size()));
  PyObject* s = PyLong_FromLong(exit_status);
  if (k != nullptr) PyObject_SetAttrString(exc, "key", k);
  if (s != nullptr) PyObject_SetAttrString(exc, "exit_status", s);
  Py_XDECREF(k);
  Py_XDECREF(s);
  PyErr_SetObject(cls, exc);
  Py_DECREF(exc);
}
}  // namespace

const ErrorClasses& error_classes() { return g_errors; }

void register_errors(py::module_& m) {
  g_errors.error = PyErr_NewExceptionWithDoc(
      "lash.Error",
      "Base of lash's exceptions. Attributes: key (the key path or argument the error is about, may be\n"
      "empty) and exit_status (what the lash command-line tool exits with for it: 2 bad input, 3 output).",
      PyExc_Exception, nullptr);
  if (g_errors.error == nullptr) throw py::error_already_set();
  PyObject* cfg_bases = PyTuple_Pack(2, g_errors.error, PyExc_ValueError);
  g_errors.config = PyErr_NewExceptionWithDoc(
      "lash.ConfigError",
      "Bad input: unknown key, wrong type, value out of range, unreadable file, bad argument. The\n"
      "message names the key and the value, as the CLI's do: \"plant.backlash.j0: must be finite and > 0\n"
      "(got -0.1)\". A ValueError.",
      cfg_bases, nullptr);
  Py_XDECREF(cfg_bases);
  if (g_errors.config == nullptr) throw py::error_already_set();
  PyObject* out_bases = PyTuple_Pack(2, g_errors.error, PyExc_OSError);
  g_errors.output = PyErr_NewExceptionWithDoc(
      "lash.OutputError",
      "An output that cannot be written (folder not creatable, no permission, disk full); nothing is\n"
      "left half-written. An OSError.",
      out_bases, nullptr);
  Py_XDECREF(out_bases);
  if (g_errors.output == nullptr) throw py::error_already_set();
  // The module keeps a reference to each class (the statics above stay valid while it lives).
  m.attr("Error") = py::handle(g_errors.error);
  m.attr("ConfigError") = py::handle(g_errors.config);
  m.attr("OutputError") = py::handle(g_errors.output);

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::ConfigError& e) {
      raise_lash(g_errors.config, e.what(), e.key(), static_cast<int>(e.exit_status()));
    } catch (const io::OutputError& e) {
      raise_lash(g_errors.output, e.what(), e.key(), static_cast<int>(e.exit_status()));
    } catch (const std::invalid_argument& e) {
      // The library's contract: std::invalid_argument names bad input ("log: no motion").
      raise_lash(g_errors.config, e.what(), "", static_cast<int>(io::ExitStatus::bad_input));
    }
  });
}

// ------------------------------------------------------------------ json
py::object to_python(const nlohmann::json& j) {
  using T = nlohmann::json::value_t;
  switch (j.type()) {
    case T::null:
    case T::discarded:
      return py::none();
    case T::boolean:
      return py::bool_(j.get<bool>());
    case T::number_integer:
      return py::int_(j.get<long long>());
    case T::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case T::number_float:
      return py::float_(j.get<double>());
    case T::string:
      return py::str(j.get_ref<const std::string&>());
    case T::array: {
      py::list l;
      for (const auto& x : j) l.append(to_python(x));
      return l;
    }
    case T::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    case T::binary:
      break;
  }
  return py::none();
}

nlohmann::json to_json(py::handle v, const std::string& key) {
  if (v.is_none()) return nullptr;
  if (is_bool(v)) return as_bool(v);
  if (is_integer(v)) {
    int overflow = 0;
    const long long n = as_long_long(v, overflow);
    if (overflow != 0) config_error(key, "is out of the integer range", "got " + describe_value(v));
    return n;
  }
  if (is_number(v)) return as_double(v);
  if (py::isinstance<py::str>(v)) return py::cast<std::string>(v);
  if (py::isinstance<py::dict>(v)) {
    nlohmann::json o = nlohmann::json::object();
    for (auto [k, x] : py::reinterpret_borrow<py::dict>(v)) {
      if (!py::isinstance<py::str>(k)) config_error(key, "keys must be strings", "got " + describe_value(k));
      const std::string ks = py::cast<std::string>(k);
      o[ks] = to_json(x, key.empty() ? ks : key + "." + ks);
    }
    return o;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) || py::isinstance<py::array>(v)) {
    py::object seq = py::isinstance<py::array>(v) ? py::reinterpret_borrow<py::object>(v).attr("tolist")()
                                                  : py::reinterpret_borrow<py::object>(v);
    nlohmann::json a = nlohmann::json::array();
    std::size_t i = 0;
    for (auto x : seq) a.push_back(to_json(x, key + "[" + std::to_string(i++) + "]"));
    return a;
  }
  config_error(key, "cannot be written as JSON", "got " + describe_value(v));
}

// ------------------------------------------------------------------ values
std::string quote(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "\"";
}

std::string float_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

bool is_bool(py::handle v) {
  if (PyBool_Check(v.ptr())) return true;
  // numpy.bool_ is not a subclass of bool.
  const py::handle t = py::handle(reinterpret_cast<PyObject*>(Py_TYPE(v.ptr())));
  return py::str(t.attr("__name__")).cast<std::string>() == "bool_" &&
         py::str(t.attr("__module__")).cast<std::string>() == "numpy";
}

bool is_integer(py::handle v) {
  if (is_bool(v)) return false;
  if (PyLong_Check(v.ptr())) return true;
  // numpy integer scalars (numpy.int64, ...) implement __index__; floats do not.
  return !PyFloat_Check(v.ptr()) && PyIndex_Check(v.ptr()) && !py::isinstance<py::array>(v);
}

bool is_number(py::handle v) {
  if (is_integer(v) || PyFloat_Check(v.ptr())) return true;
  if (py::isinstance<py::str>(v) || py::isinstance<py::array>(v) || is_bool(v)) return false;
  // numpy.float32 etc.: numbers.Real without being a Python float.
  // Kept for the life of the process (a static py::object would be released after the interpreter).
  static const py::handle real = py::object(py::module_::import("numbers").attr("Real")).release();
  return py::isinstance(v, real);
}

std::string describe_value(py::handle v) {
  if (v.is_none()) return "None";
  if (is_bool(v)) return std::string("boolean ") + (as_bool(v) ? "true" : "false");
  if (is_integer(v)) return "integer " + int_text(v);
  if (is_number(v)) return "float " + io::format_number(as_double(v));
  if (py::isinstance<py::str>(v)) return "string " + quote(py::cast<std::string>(v));
  const std::string type = py::str(py::handle(reinterpret_cast<PyObject*>(Py_TYPE(v.ptr()))).attr("__name__"));
  std::string r = py::repr(v);
  if (r.size() > 60) r = r.substr(0, 57) + "...";
  return type + " " + r;
}

std::string toml_literal(py::handle v, const std::string& key) {
  if (is_bool(v)) return as_bool(v) ? "true" : "false";
  if (is_integer(v)) return int_text(v);
  if (is_number(v)) return float_text(as_double(v));
  if (py::isinstance<py::str>(v)) return quote(py::cast<std::string>(v));
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string s = "[";
    bool first = true;
    for (auto x : v) {
      s += (first ? "" : ", ") + toml_literal(x, key);
      first = false;
    }
    return s + "]";
  }
  if (v.is_none()) config_error(key, "expected a value", "got None");
  config_error(key, "expected a number, a bool, a string or a list of them", "got " + describe_value(v));
}

std::string choice(const std::string& key, const std::string& value, std::initializer_list<const char*> choices) {
  for (const char* c : choices)
    if (value == c) return value;
  std::string expected = "expected one of";
  bool first = true;
  for (const char* c : choices) {
    expected += std::string(first ? " " : ", ") + quote(c);
    first = false;
  }
  config_error(key, expected, "got " + quote(value));
}

std::string path_text(py::handle v, const std::string& key) {
  if (py::isinstance<py::str>(v)) return py::cast<std::string>(v);
  static const py::handle fspath = py::object(py::module_::import("os").attr("fspath")).release();
  try {
    py::object s = fspath(v);
    if (py::isinstance<py::str>(s)) return py::cast<std::string>(s);
  } catch (const py::error_already_set&) {
  }
  config_error(key, "expected a path (str or os.PathLike)", "got " + describe_value(v));
}

// ------------------------------------------------------------------ numpy
py::array_t<double> view(const double* data, std::size_t n, std::size_t stride, py::handle base) {
  py::array_t<double> a({static_cast<py::ssize_t>(n)}, {static_cast<py::ssize_t>(stride)}, data, base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array_t<std::complex<double>> complex_array(const std::vector<std::complex<double>>& z) {
  py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(z.size()));
  if (!z.empty()) std::copy(z.begin(), z.end(), a.mutable_data());
  return a;
}

Samples samples(py::handle v, const std::string& key, std::size_t& n, bool allow_scalar) {
  Samples s;
  if (allow_scalar && is_number(v) && !is_bool(v)) {
    s.scalar = as_double(v);
    s.data = &s.scalar;
    s.stride = 0;
    return s;
  }
  if (v.is_none() || py::isinstance<py::str>(v) || py::isinstance<py::dict>(v))
    config_error(key, allow_scalar ? "expected a number or a 1-D array" : "expected a 1-D array", "got " + describe_value(v));
  try {
    s.array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
  } catch (const py::error_already_set&) {
    s.array = {};
  }
  if (!s.array) {
    PyErr_Clear();
    config_error(key, "expected an array of numbers", "got " + describe_value(v));
  }
  if (s.array.ndim() != 1) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < s.array.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(s.array.shape(i));
    config_error(key, "expected a 1-D array", "got shape " + shape + (s.array.ndim() == 1 ? ",)" : ")"));
  }
  const auto len = static_cast<std::size_t>(s.array.shape(0));
  if (n == kAnyLength) {
    n = len;
  } else if (len != n) {
    config_error(key, "must have as many samples as the first array", "got " + std::to_string(len) + ", expected " +
                                                                         std::to_string(n));
  }
  s.data = s.array.data();
  s.stride = 1;
  return s;
}

// ------------------------------------------------------------------ DictReader
namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

void DictReader::check_unknown() const {
  if (!dict) return;
  for (auto [k, v] : py::reinterpret_borrow<py::dict>(dict)) {
    if (!py::isinstance<py::str>(k))
      config_error(prefix.empty() ? "params" : prefix, "keys must be strings", "got " + describe_value(k));
    const std::string key = py::cast<std::string>(k);
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string reason = "unknown key";
    std::size_t best = std::numeric_limits<std::size_t>::max();
    const std::string* hint = nullptr;
    for (const auto& c : known) {
      const std::size_t d = edit_distance(key, c);
      if (d < best) {
        best = d;
        hint = &c;
      }
    }
    if (hint && best <= std::max<std::size_t>(2, key.size() / 3)) reason += " (did you mean " + detail::join(prefix, hint->c_str()) + "?)";
    config_error(detail::join(prefix, key.c_str()), reason, "got " + describe_value(v));
  }
}

}  // namespace lash::python

PYBIND11_MODULE(_lash, m) {
  namespace lp = lash::python;
  m.doc() = "lash: friction and backlash compensation for geared electrical actuators (C++ core). See docs/python.md.";
  m.attr("__version__") = lash::version_string;
  m.attr("version_info") = pybind11::make_tuple(lash::version_major, lash::version_minor, lash::version_patch);
  lp::register_errors(m);
  lp::init_scenario(m);
  lp::init_analysis(m);
  lp::init_realtime(m);
  lp::init_identify(m);
  lp::init_tune(m);
}
