// libFuzzer target: the scenario loader (lash::io::parse_scenario_file) on arbitrary text.
// Accepted input: the scenario validates, expands into runs, and its TOML (scenario_to_toml) parses
// back to a scenario that writes the same TOML (the round trip the header promises).
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lash::io::ScenarioFile file;
  try {
    file = lash::io::parse_scenario_file(lash::fuzz::as_text(data, size), "<fuzz>");
  } catch (const lash::io::Error&) {
    return 0;  // rejected with a message: the promised behaviour
  }
  const auto runs = lash::io::expand_runs(file);
  FUZZ_CHECK(runs.size() <= 2);
  const std::string toml = lash::io::scenario_to_toml(file.scenario);
  const auto again = lash::io::parse_scenario(toml, "<round trip>");
  FUZZ_CHECK(lash::io::scenario_to_toml(again) == toml);
  return 0;
}
