#pragma once
// Running the Python helper scripts (figures, stability map) from a subcommand.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "lash/io/output.hpp"

namespace lash::cli {

/// The interpreter for the helper scripts: $LASH_PYTHON, else /usr/bin/python3.
inline std::string python_exe() {
  if (const char* p = std::getenv("LASH_PYTHON"); p && *p) return p;
  return "/usr/bin/python3";
}

/// `s` as one single-quoted shell word.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

/// Runs `command` through the shell; its exit status (127 if no shell could run, 128 if killed).
inline int run_shell(const std::string& command) {
  const int rc = std::system(command.c_str());
  if (rc == -1) return 127;
  if (WIFEXITED(rc)) return WEXITSTATUS(rc);
  return 128;
}

/// A helper script shipped beside lash_figures.py (python/ in the source tree, share/lash installed).
inline std::optional<std::filesystem::path> shipped_script(const std::string& name) {
  for (const auto& c : io::figure_script_candidates()) {
    std::error_code ec;
    const auto p = c.parent_path() / name;
    if (std::filesystem::exists(p, ec)) return p;
  }
  return std::nullopt;
}

}  // namespace lash::cli
