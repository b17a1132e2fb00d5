#pragma once
// Internal to lash::io: reading typed fields of a TOML document with errors that name the key, shared
// by the sweep file (src/sweep/definition.cpp) and the comparison file (src/compare/definition.cpp).
// Every failure is a lash::io::ConfigError "key: reason (got value)".
#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "../io/toml_parse.hpp"

namespace lash::sweep::fields {

/// A node as messages spell it: string "a", 3, 0.5, true, an array, a table.
std::string node_text(const toml::node& n);
/// A finite number (integer or float); "missing" when n is null.
double number(const toml::node* n, const std::string& key);
/// An integer; "missing" when n is null.
std::int64_t integer(const toml::node* n, const std::string& key);
/// A string. Precondition: n is not null.
std::string text(const toml::node* n, const std::string& key);
/// A TOML scalar as JSON (string, integer, float, boolean).
nlohmann::json scalar(const toml::node& n, const std::string& key);
/// Every key of `t` is one of `allowed` (else "prefix<key>: unknown key (expected one of ...)").
void check_keys(const toml::table& t, const std::string& prefix, std::initializer_list<const char*> allowed);
/// The whole file at `path`; ConfigError(key, "cannot read", path: reason).
std::string read_text(const std::filesystem::path& path, const std::string& key);
/// The value at a dotted key path of a JSON object (nullptr when absent): "plant.backlash.j0".
const nlohmann::json* at_path(const nlohmann::json& j, const std::string& key);
/// Parse TOML text; a syntax error is ConfigError("source:line:column", "TOML syntax error: ...").
using io::detail::parse_toml;

}  // namespace lash::sweep::fields
