#pragma once
// Running the Python helper scripts (figures, stability map) from a subcommand.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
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

/// Before anything runs: the figure script `name` (found by shipped_script) and an interpreter that
/// imports numpy and matplotlib, or a UsageError (exit status 2) that says what is missing and that
/// --no-figures avoids it.
inline std::filesystem::path require_figure_script(const std::string& name) {
  const auto script = shipped_script(name);
  if (!script) {
    std::string tried;
    for (const auto& c : io::figure_script_candidates())
      tried += (tried.empty() ? "" : ", ") + (c.parent_path() / name).string();
    throw UsageError("figures: " + name + " not found (looked in " + tried + "); set LASH_DATA_DIR or pass --no-figures");
  }
  const std::string py = python_exe();
  if (run_shell(shell_quote(py) + " -c 'import numpy, matplotlib' >/dev/null 2>&1") != 0)
    throw UsageError("figures: " + py +
                     " cannot import numpy and matplotlib, so the figures cannot be drawn; install them (Debian: "
                     "apt-get install python3-matplotlib python3-numpy) or pass --no-figures to get the data and "
                     "the table only (nothing was run or written)");
  return *script;
}

/// Runs `script` with the interpreter and `args` (each quoted), printing the command and where the
/// figures went; returns 0, or 1 after an error message when the script failed (data files complete).
inline int draw_figures(const std::filesystem::path& script, const std::vector<std::string>& args,
                        const std::filesystem::path& figures) {
  std::string cmd = shell_quote(python_exe()) + " " + shell_quote(script.string());
  for (const auto& a : args) cmd += " " + shell_quote(a);
  std::cout << "drawing figures: " << cmd << std::endl;
  const int st = run_shell(cmd);
  if (st != 0) {
    std::cerr << "lash: error: the figure script failed (exit status " << st << "); the data files are complete\n";
    return 1;
  }
  std::cout << "figures in " << figures.string() << "\n";
  return 0;
}

}  // namespace lash::cli
