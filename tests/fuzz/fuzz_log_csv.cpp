// libFuzzer target: the log CSV reader (lash::io::parse_log_csv) on arbitrary text, with the default
// options and with the checks relaxed (2 rows, no motion, any sampling) so that more inputs get past
// them into the later stages. Accepted input: every signal read has one finite value per row, time is
// strictly increasing, the median period is positive.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "lash/io/error.hpp"
#include "lash/io/log_csv.hpp"

namespace {
void check_accepted(const lash::io::LogFile& f) {
  const auto& L = f.log;
  const std::size_t n = L.t.size();
  FUZZ_CHECK(n >= 2);
  for (std::size_t i = 0; i < n; ++i) FUZZ_CHECK(std::isfinite(L.t[i]));
  for (std::size_t i = 1; i < n; ++i) FUZZ_CHECK(L.t[i] > L.t[i - 1]);
  FUZZ_CHECK(L.motor_position.size() == n);
  for (double v : L.motor_position) FUZZ_CHECK(std::isfinite(v));
  FUZZ_CHECK(L.torque.size() == n);
  for (double v : L.torque) FUZZ_CHECK(std::isfinite(v));
  FUZZ_CHECK(f.median_period > 0.0);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = lash::fuzz::as_text(data, size);
  lash::io::LogReadOptions relaxed;
  relaxed.min_samples = 2;
  relaxed.min_motion = 0.0;
  relaxed.sampling_tolerance = 1e300;
  const lash::io::LogReadOptions* const option_sets[] = {nullptr, &relaxed};
  for (const auto* options : option_sets) {
    try {
      check_accepted(options ? lash::io::parse_log_csv(text, "<fuzz>", *options) : lash::io::parse_log_csv(text, "<fuzz>"));
    } catch (const lash::io::Error&) {
    }
  }
  return 0;
}
