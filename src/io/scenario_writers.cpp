// Scenario -> TOML text and -> JSON (run.json), with the same names and nesting as the reader,
// driven by the structs' schemas (lash/core/schema.hpp).
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <toml++/toml.h>

#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"
#include "scenario_schema.hpp"

namespace lash::io {
namespace {

using detail::describe;
using detail::enum_text;

/// Struct -> toml::table.
struct TomlWriter {
  toml::table* tbl;
  template <typename T>
  void number(const schema::Field& f, T& x) { tbl->insert_or_assign(f.key, static_cast<double>(x)); }
  template <typename I>
  void integer(const schema::Field& f, I& x) { tbl->insert_or_assign(f.key, static_cast<int64_t>(x)); }
  void boolean(const schema::Field& f, bool& x) { tbl->insert_or_assign(f.key, x); }
  void optional_number(const schema::Field& f, std::optional<double>& x) {
    if (x) tbl->insert_or_assign(f.key, *x);
  }
  void text(const schema::Field& f, std::string& x) { tbl->insert_or_assign(f.key, x); }
  template <typename E, std::size_t N>
  void enumeration(const schema::Field& f, E& x, const schema::EnumName<E> (&names)[N]) {
    tbl->insert_or_assign(f.key, std::string(enum_text(names, x)));
  }
  template <typename S>
  void table(const schema::Table& t, S& s) {
    toml::table sub;
    TomlWriter w{&sub};
    describe(w, s);
    tbl->insert_or_assign(t.key, std::move(sub));
  }
  template <typename F>
  void derive(F&&) {}
};

/// Struct -> JSON (same names and nesting).
struct JsonWriter {
  nlohmann::json* j;
  template <typename T>
  void number(const schema::Field& f, T& x) {
    const double v = static_cast<double>(x);
    (*j)[f.key] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(format_number(v));
  }
  template <typename I>
  void integer(const schema::Field& f, I& x) { (*j)[f.key] = x; }
  void boolean(const schema::Field& f, bool& x) { (*j)[f.key] = x; }
  void optional_number(const schema::Field& f, std::optional<double>& x) {
    (*j)[f.key] = x ? nlohmann::json(*x) : nlohmann::json(nullptr);
  }
  void text(const schema::Field& f, std::string& x) { (*j)[f.key] = x; }
  template <typename E, std::size_t N>
  void enumeration(const schema::Field& f, E& x, const schema::EnumName<E> (&names)[N]) {
    (*j)[f.key] = std::string(enum_text(names, x));
  }
  template <typename S>
  void table(const schema::Table& t, S& s) {
    nlohmann::json sub = nlohmann::json::object();
    JsonWriter w{&sub};
    describe(w, s);
    (*j)[t.key] = std::move(sub);
  }
  template <typename F>
  void derive(F&&) {}
};

}  // namespace

std::string_view to_string(ControllerMode m) noexcept { return enum_text(kControllerModeNames, m); }
std::string_view to_string(sim::Integrator i) noexcept { return enum_text(sim::kIntegratorNames, i); }

std::string scenario_to_toml(const sim::Scenario& scenario) {
  sim::Scenario s = scenario;
  toml::table t;
  TomlWriter w{&t};
  describe(w, s);
  std::ostringstream os;
  os << t << "\n";
  return os.str();
}

nlohmann::json scenario_to_json(const sim::Scenario& scenario) {
  sim::Scenario s = scenario;
  nlohmann::json j = nlohmann::json::object();
  JsonWriter w{&j};
  describe(w, s);
  return j;
}

}  // namespace lash::io
