#pragma once
// Internal (not installed): the reading side of the scenario schema (scenario_toml.cpp). Reader
// visits a struct's describe() (lash/core/schema.hpp) over one TOML table: it reads the keys it is
// asked for with their types checked, and check_unknown() rejects the first key nobody asked for,
// naming the key path and suggesting the same key at another level, a renamed key or the closest
// spelling. Errors are ConfigError (lash/io/error.hpp) with the key path; ranges are checked
// afterwards by the structs' validate().
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <utility>
#include <vector>

#include "lash/core/schema.hpp"
#include "lash/io/error.hpp"
#include "scenario_schema.hpp"

namespace lash::io::detail {

/// Case-insensitive Levenshtein distance.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Closest of `candidates` to `word`, if reasonably close (at most max(2, |word| / 3) edits).
std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates);

/// "string \"abc\"", "integer 3", "float 2.5", "boolean true", "array [1, 2]", "table".
std::string describe_node(const toml::node& n);

/// Short value text for "unknown key" messages.
std::string value_text(const toml::node& n);

/// ConfigError(path, "expected <expected>", "got <describe_node(n)>").
[[noreturn]] void type_error(const std::string& path, const char* expected, const toml::node& n);

/// Reads one TOML table into a struct. `tbl` may be null (table absent: keep the current values).
/// Types and names are checked here; ranges afterwards by the structs' validate() (the same schema).
struct Reader {
  const toml::table* tbl = nullptr;
  std::string prefix;
  std::vector<std::string> known{};

  const toml::node* find(std::string_view k) {
    known.emplace_back(k);
    return tbl ? tbl->get(k) : nullptr;
  }
  std::string path(std::string_view k) const { return join(prefix, k); }

  template <typename T>
  void number(const schema::Field& f, T& x) {
    const toml::node* n = find(f.key);
    if (!n) return;
    double v = 0.0;
    number_from(f.key, *n, v);
    x = static_cast<T>(v);
  }
  void optional_number(const schema::Field& f, std::optional<double>& x) {
    const toml::node* n = find(f.key);
    if (!n) return;
    double v = 0.0;
    number_from(f.key, *n, v);
    x = v;
  }
  void number_from(std::string_view k, const toml::node& n, double& x) {
    if (auto i = n.as_integer()) {
      x = static_cast<double>(i->get());
    } else if (auto fp = n.as_floating_point()) {
      x = fp->get();
    } else {
      type_error(path(k), "a number", n);
    }
  }
  template <typename I>
  void integer(const schema::Field& f, I& x) {
    const toml::node* n = find(f.key);
    if (!n) return;
    double v = 0.0;
    if (auto i = n->as_integer()) {
      v = static_cast<double>(i->get());
    } else if (auto fp = n->as_floating_point(); fp && std::isfinite(fp->get()) && std::floor(fp->get()) == fp->get()) {
      v = fp->get();
    } else {
      type_error(path(f.key), "an integer", *n);
    }
    if (v < static_cast<double>(std::numeric_limits<I>::min()) || v > static_cast<double>(std::numeric_limits<I>::max()))
      throw ConfigError(path(f.key), "is out of the integer range", "got " + value_text(*n));
    x = static_cast<I>(v);
  }
  void boolean(const schema::Field& f, bool& x) {
    const toml::node* n = find(f.key);
    if (!n) return;
    if (auto b = n->as_boolean()) {
      x = b->get();
    } else {
      type_error(path(f.key), "true or false", *n);
    }
  }
  void text(const schema::Field& f, std::string& x) {
    const toml::node* n = find(f.key);
    if (!n) return;
    if (auto str = n->as_string()) {
      x = str->get();
    } else {
      type_error(path(f.key), "a string", *n);
    }
  }
  template <typename E, std::size_t N>
  void enumeration(const schema::Field& f, E& x, const schema::EnumName<E> (&names)[N]) {
    const toml::node* n = find(f.key);
    if (!n) return;
    std::string expected = "one of";
    for (std::size_t i = 0; i < N; ++i) expected += std::string(i ? ", " : " ") + quote_str(names[i].name);
    std::string word;
    if (auto str = n->as_string()) {
      word = str->get();
    } else if (auto b = n->as_boolean()) {
      word = b->get() ? "true" : "false";  // c_mode = true (unquoted) is accepted for "true"
    } else {
      type_error(path(f.key), expected.c_str(), *n);
    }
    for (const auto& e : names) {
      if (word == e.name) {
        x = e.value;
        return;
      }
    }
    throw ConfigError(path(f.key), "expected " + expected, "got " + describe_node(*n));
  }
  template <typename S>
  void table(const schema::Table& t, S& s) {
    const toml::node* n = find(t.key);
    if (n && !n->is_table()) type_error(path(t.key), "a table", *n);
    Reader sub{n ? n->as_table() : nullptr, path(t.key)};
    describe(sub, s);
    sub.check_unknown();
  }
  template <typename F>
  void derive(F&& f) {
    f();
  }
  /// Throw for the first key of the table that describe() did not ask for.
  void check_unknown() const {
    if (!tbl) return;
    for (const auto& [key, node] : *tbl) {
      const std::string_view k = key.str();
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      const std::string full = join(prefix, k);
      std::string reason = "unknown key";
      // The same name at another level first (plant.KP1 -> controller.gains.KP1), then the closest
      // key of this table (plant.backlash.jo -> plant.backlash.j0).
      std::optional<std::string> hint;
      // Keys that were renamed: the new name (the closest spelling would mislead: j0_max -> j0_min).
      static constexpr std::pair<std::string_view, std::string_view> kRenamed[] = {{"j0_max", "j0_upper"}};
      for (const auto& [old_key, new_key] : kRenamed)
        if (k == old_key && std::find(known.begin(), known.end(), new_key) != known.end()) hint = join(prefix, new_key);
      if (!hint)
        for (const auto& p : all_key_paths()) {
          const auto dot = p.rfind('.');
          if (p.substr(dot == std::string::npos ? 0 : dot + 1) == k) {
            hint = p;
            break;
          }
        }
      if (!hint)
        if (auto c = closest(k, known)) hint = join(prefix, *c);
      if (hint) reason += " (did you mean " + *hint + "?)";
      throw ConfigError(full, reason, "got " + value_text(node));
    }
  }
};

}  // namespace lash::io::detail
