// The key listing of scenario files: every key path with its type, unit, default and range, from
// the structs' schemas (known_keys(), key_table(); docs/scenarios.md's key reference).
#include <string>
#include <vector>

#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"
#include "scenario_schema.hpp"

namespace lash::io {
namespace detail {
namespace {

/// The range of a field as a phrase ("finite and > 0"), "" when any value is valid.
std::string range_text(const schema::Field& f) {
  if (!f.range.checked()) return std::string();
  char buf[160];
  f.range.explain(buf, sizeof buf, f.note);
  std::string r(buf);
  const std::string must = "must be ";
  return r.rfind(must, 0) == 0 ? r.substr(must.size()) : r;
}

/// Lists every key with its schema (KeyInfo); the struct visited is default-constructed, so the
/// values seen are the defaults.
struct KeyLister {
  std::string prefix;
  std::vector<KeyInfo>* out;
  void add(const schema::Field& f, std::string type, std::string def, std::string range) {
    out->push_back({join(prefix, f.key), std::move(type), f.unit, std::move(def), std::move(range), f.description});
  }
  template <typename T>
  void number(const schema::Field& f, T& x) { add(f, "number", format_number(static_cast<double>(x)), range_text(f)); }
  template <typename I>
  void integer(const schema::Field& f, I& x) { add(f, "integer", std::to_string(x), range_text(f)); }
  void boolean(const schema::Field& f, bool& x) { add(f, "bool", x ? "true" : "false", ""); }
  void optional_number(const schema::Field& f, std::optional<double>& x) {
    add(f, "number", x ? format_number(*x) : std::string(), range_text(f));
  }
  void text(const schema::Field& f, std::string& x) { add(f, "string", quote_str(x), ""); }
  template <typename E, std::size_t N>
  void enumeration(const schema::Field& f, E& x, const schema::EnumName<E> (&names)[N]) {
    std::string type;
    for (std::size_t i = 0; i < N; ++i) type += std::string(i ? " | " : "") + names[i].name;
    add(f, "string", quote_str(enum_text(names, x)), "one of " + type);
  }
  template <typename S>
  void table(const schema::Table& t, S& s) {
    KeyLister sub{join(prefix, t.key), out};
    describe(sub, s);
  }
  template <typename F>
  void derive(F&&) {}
};

std::vector<KeyInfo> scenario_key_table() {
  std::vector<KeyInfo> keys;
  KeyLister l{"", &keys};
  sim::Scenario s;
  describe(l, s);
  return keys;
}

}  // namespace

std::vector<std::string> all_key_paths() {
  std::vector<std::string> keys;
  for (const auto& k : scenario_key_table()) keys.push_back(k.key);
  std::vector<KeyInfo> runs;
  KeyLister l{"", &runs};
  RunPlan r;
  l.table({"runs", ""}, r);
  for (const auto& k : runs) keys.push_back(k.key);
  keys.emplace_back("preset");
  return keys;
}

}  // namespace detail

std::vector<std::string> known_keys() { return detail::all_key_paths(); }
std::vector<KeyInfo> key_table() { return detail::scenario_key_table(); }

}  // namespace lash::io
