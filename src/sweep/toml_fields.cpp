// Typed TOML fields with errors naming the key (src/sweep/toml_fields.hpp).
#include "toml_fields.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "lash/io/error.hpp"

namespace lash::sweep::fields {

using io::ConfigError;

std::string node_text(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "string \"" + n.as_string()->get() + "\"";
    case toml::node_type::integer: return std::to_string(n.as_integer()->get());
    case toml::node_type::floating_point: return io::format_number(n.as_floating_point()->get());
    case toml::node_type::boolean: return n.as_boolean()->get() ? "true" : "false";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

double number(const toml::node* n, const std::string& key) {
  if (!n) throw ConfigError(key, "missing", "required");
  if (auto v = n->value<double>(); v && (n->is_integer() || n->is_floating_point())) {
    if (!std::isfinite(*v)) throw ConfigError(key, "must be finite", "got " + node_text(*n));
    return *v;
  }
  throw ConfigError(key, "expected a number", "got " + node_text(*n));
}

std::int64_t integer(const toml::node* n, const std::string& key) {
  if (!n) throw ConfigError(key, "missing", "required");
  if (!n->is_integer()) throw ConfigError(key, "expected an integer", "got " + node_text(*n));
  return n->as_integer()->get();
}

std::string text(const toml::node* n, const std::string& key) {
  if (!n->is_string()) throw ConfigError(key, "expected a string", "got " + node_text(*n));
  return n->as_string()->get();
}

/// A TOML scalar as JSON (grid points and [set] values).
nlohmann::json scalar(const toml::node& n, const std::string& key) {
  switch (n.type()) {
    case toml::node_type::string: return n.as_string()->get();
    case toml::node_type::integer: return n.as_integer()->get();
    case toml::node_type::floating_point: return n.as_floating_point()->get();
    case toml::node_type::boolean: return n.as_boolean()->get();
    default: throw ConfigError(key, "expected a number, string or boolean", "got " + node_text(n));
  }
}

void check_keys(const toml::table& t, const std::string& prefix, std::initializer_list<const char*> allowed) {
  for (const auto& [k, v] : t) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || k.str() == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      throw ConfigError(prefix + std::string(k.str()), "unknown key (expected one of " + list + ")", "got " + node_text(v));
    }
  }
}

std::string read_text(const std::filesystem::path& path, const std::string& key) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(key, "cannot read", path.string() + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw ConfigError(key, "cannot read", path.string() + (err ? std::string(": ") + std::strerror(err) : ""));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The value at a dotted key path of the scenario's JSON (nullptr when absent).
const nlohmann::json* at_path(const nlohmann::json& j, const std::string& key) {
  const nlohmann::json* cur = &j;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &(*cur)[part];
    if (dot == std::string::npos) return cur;
    start = dot + 1;
  }
}

}  // namespace lash::sweep::fields
