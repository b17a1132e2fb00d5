#pragma once
// Internal to lash::io (not installed): parsing a TOML text, the one place where a toml++ syntax error
// becomes a ConfigError. Used by the scenario reader (scenario_toml.cpp) and, through
// src/sweep/toml_fields.hpp, by the sweep and comparison files.
#include <string>
#include <string_view>
#include <toml++/toml.h>

#include "lash/io/error.hpp"

namespace lash::io::detail {

/// Parse TOML text; a syntax error is ConfigError("source:line:column", "TOML syntax error: ...").
inline toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError(source + ":" + std::to_string(b.line) + ":" + std::to_string(b.column),
                      "TOML syntax error: " + std::string(e.description()), "");
  }
}

}  // namespace lash::io::detail
