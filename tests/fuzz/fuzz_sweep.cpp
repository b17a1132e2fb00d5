// libFuzzer target: sweep files (lash::sweep::parse_sweep), with relative `base` paths resolved in the
// shipped scenarios/sweeps/ folder. An accepted definition must give a canonical form that is stable
// and, for its first samples, values of one per parameter and a scenario the loader accepts or rejects
// with a ConfigError (a drawn value outside a key's range is the sample's error, not a crash).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "lash/io/error.hpp"
#include "lash/sweep/definition.hpp"
#include "lash/sweep/sampling.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = lash::fuzz::as_text(data, size);
  // `base` is read from disk: keep the fuzzer away from devices and special files, which block or
  // never end (a user naming one gets what the file system gives).
  if (text.find("/dev") != std::string_view::npos || text.find("/proc") != std::string_view::npos ||
      text.find("/sys") != std::string_view::npos)
    return 0;
  try {
    const auto def = lash::sweep::parse_sweep(text, "<fuzz>", LASH_SCENARIO_DIR "/sweeps");
    FUZZ_CHECK(def.samples > 0);
    FUZZ_CHECK(def.grid_points >= 1);
    FUZZ_CHECK(def.canonical().dump() == def.canonical().dump());
    const std::uint64_t n = def.samples < 3 ? def.samples : 3;
    for (std::uint64_t i = 0; i < n; ++i) {
      const auto values = lash::sweep::sample_values(def, i);
      FUZZ_CHECK(values.size() == def.parameters.size());
      try {
        (void)def.scenario(values);
      } catch (const lash::io::Error&) {
      }
    }
  } catch (const lash::io::Error&) {
    return 0;
  }
  return 0;
}
