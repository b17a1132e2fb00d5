// lash command-line tool: a thin layer over the library. Subcommands live in cmd_*.cpp.
#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "lash/io/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lash: friction and backlash compensation for geared electrical actuators"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("lash 0.1.0"));

  auto& entries = lash::cli::registry();
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, lash::cli::Runner>> runners;
  for (auto& e : entries) {
    const std::size_t before = app.get_subcommands({}).size();
    lash::cli::Runner run = e.setup(app);
    auto subs = app.get_subcommands({});
    if (subs.size() > before) runners.emplace_back(subs.back(), std::move(run));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message
    return 2;
  }

  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const lash::io::Error& e) {  // ConfigError / UsageError: 2, OutputError: 3 (README.md)
    std::cerr << "lash: error: " << e.what() << "\n";
    return static_cast<int>(e.exit_status());
  } catch (const std::exception& e) {
    std::cerr << "lash: internal error: " << e.what() << "\n";
    return static_cast<int>(lash::io::ExitStatus::internal);
  }
  return 2;
}
