// libFuzzer target: `--set key.path=value` (lash::io::parse_override), each line of the input one
// override, applied to the shipped paper-experiment scenario through the scenario loader.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "fuzz_check.hpp"
#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"

namespace {
const std::string& base_scenario() {
  static const std::string text = [] {
    std::ifstream in(LASH_SCENARIO_DIR "/paper-experiment.toml", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return text;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FUZZ_CHECK(!base_scenario().empty());
  const std::string_view text = lash::fuzz::as_text(data, size);
  std::vector<lash::io::Override> overrides;
  try {
    std::size_t start = 0;
    while (start <= text.size() && overrides.size() < 8) {
      const std::size_t nl = text.find('\n', start);
      const std::string_view line = text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
      const auto o = lash::io::parse_override(line);
      FUZZ_CHECK(!o.key.empty());
      FUZZ_CHECK(o.key.front() != ' ' && o.key.back() != ' ');
      overrides.push_back(o);
      if (nl == std::string_view::npos) break;
      start = nl + 1;
    }
    const auto file = lash::io::parse_scenario_file(base_scenario(), "paper-experiment.toml", {}, overrides);
    const std::string toml = lash::io::scenario_to_toml(file.scenario);
    FUZZ_CHECK(lash::io::scenario_to_toml(lash::io::parse_scenario(toml, "<round trip>")) == toml);
  } catch (const lash::io::Error&) {
    return 0;
  }
  return 0;
}
