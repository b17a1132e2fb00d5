// lash command-line tool: a thin layer over the library. Subcommands live in cmd_*.cpp.
#include <exception>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "lash/io/error.hpp"
#include "lash/io/interrupt.hpp"
#include "lash/version.hpp"

int main(int argc, char** argv) {
  // SIGINT/SIGTERM/SIGHUP remove this run's temporaries and empty new folders, then end the process by
  // that signal (status 128 + signal); SIGXFSZ is ignored so a file-size limit is an output failure.
  lash::io::remove_outputs_on_signal();
  CLI::App app{"lash: friction and backlash compensation for geared electrical actuators"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("lash ") + lash::version_string);

  // Fixed order: the order of `lash --help`.
  const std::vector<lash::cli::Command> runners = {lash::cli::add_compare(app),   lash::cli::add_excite(app),
                                                   lash::cli::add_identify(app),
                                                   lash::cli::add_reproduce(app), lash::cli::add_routh(app),
                                                   lash::cli::add_simulate(app),  lash::cli::add_stability(app),
                                                   lash::cli::add_sweep(app),     lash::cli::add_tune(app)};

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
