// Property test of the simulator and its outputs: 1200 seeded random valid parameter sets and gains
// (1 to 6 plant and controller numbers of the scenario schema drawn log-uniformly within x1/16 ... x16
// of the paper experiment's value, the controller mode drawn among its names, the velocity bound of the
// divergence test in 1 ... 1e6 rad/s; 0.05 s of the experiment, both runs), each run through the same
// path as `lash simulate` (lash::io::run_scenario_file). For every run:
//   * the status is completed (t_end = duration) or diverged, and a diverged run names the state
//     and stops at a time in (0, duration];
//   * every value of the trajectory is finite;
//   * the files written (every 25th case: CSV, run.json, metrics.json by lash::io::write_outputs) hold
//     no NaN and no infinity.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lash/io/error.hpp"
#include "lash/io/run_output.hpp"
#include "lash/io/scenario.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Lower-case text contains a token that spells a non-finite number.
bool has_nonfinite_token(const std::string& text) {
  std::string t = text;
  for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return t.find("nan") != std::string::npos || t.find("inf") != std::string::npos;
}

struct Knob {
  std::string key;
  double nominal;
};

/// The plant and controller numbers of the schema with a finite, non-zero value in `base`.
std::vector<Knob> knobs(const lash::io::ScenarioFile& base) {
  std::vector<Knob> out;
  const nlohmann::json j = lash::io::scenario_to_json(base.scenario);
  for (const auto& k : lash::io::key_table()) {
    if (k.type != "number") continue;
    if (k.key.rfind("plant.", 0) != 0 && k.key.rfind("controller.", 0) != 0) continue;
    std::string ptr = "/" + k.key;
    for (char& ch : ptr)
      if (ch == '.') ch = '/';
    const nlohmann::json::json_pointer jp(ptr);
    if (!j.contains(jp) || !j.at(jp).is_number()) continue;
    const double v = j.at(jp).get<double>();
    if (std::isfinite(v) && v != 0.0) out.push_back({k.key, v});
  }
  return out;
}

TEST(PropertySimulator, RandomValidParametersCompleteOrReportDivergenceAndWriteNoNaN) {
  const fs::path exp = fs::path(LASH_SCENARIO_DIR) / "paper-experiment.toml";
  const std::string text = read_text(exp);
  const std::vector<lash::io::Override> shorten = {{"simulation.duration", "0.05"}};
  const auto base = lash::io::parse_scenario_file(text, exp.string(), {}, shorten);
  const auto ks = knobs(base);
  ASSERT_GT(ks.size(), 20u) << "the schema walk found too few numbers";
  const char* modes[] = {"\"compensated\"", "\"observers_off\"", "\"pure_pd\""};

  const fs::path out = fs::temp_directory_path() / ("lash_property_sim_" + std::to_string(static_cast<long>(::getpid())));
  fs::remove_all(out);

  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> log_factor(std::log(1.0 / 16), std::log(16.0));
  constexpr int kCases = 1200;
  int accepted = 0, rejected = 0, completed = 0, diverged = 0, written = 0;
  for (int c = 0; accepted < kCases && c < 20 * kCases; ++c) {
    std::vector<lash::io::Override> ov = shorten;
    const int n = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < n; ++i) {
      const Knob& k = ks[rng() % ks.size()];
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", k.nominal * std::exp(log_factor(rng)));
      ov.push_back({k.key, buf});
    }
    ov.push_back({"controller.mode", modes[rng() % 3]});
    // The divergence bound on the velocities, 1 ... 1e6 rad/s: low bounds make runs diverge (by
    // definition), so that path is exercised too.
    char vmax[32];
    std::snprintf(vmax, sizeof vmax, "%.6g", std::pow(10.0, 6.0 * std::uniform_real_distribution<double>(0, 1)(rng)));
    ov.push_back({"simulation.max_velocity", vmax});
    lash::io::ScenarioFile file;
    try {
      file = lash::io::parse_scenario_file(text, exp.string(), {}, ov);
    } catch (const lash::io::ConfigError&) {
      ++rejected;  // an invalid combination: reported with a message, which the other tests check
      continue;
    }
    ++accepted;
    const auto outcome = lash::io::run_scenario_file(file, /*parallel=*/false);
    for (const auto& r : outcome.runs) {
      const auto& res = r.result;
      SCOPED_TRACE(::testing::Message() << "case " << c << " run " << r.name);
      const double T = r.scenario.simulation.duration;
      if (res.status == lash::sim::RunStatus::completed) {
        ++completed;
        EXPECT_NEAR(res.t_end, T, 1e-9 * T);
        EXPECT_TRUE(res.diverged_state.empty());
      } else {
        ++diverged;
        EXPECT_FALSE(res.diverged_state.empty());
        EXPECT_GT(res.t_end, 0.0);
        EXPECT_LE(res.t_end, T * (1 + 1e-12));
      }
      for (const auto& row : res.trajectory.rows())
        for (double v : row) ASSERT_TRUE(std::isfinite(v));
    }
    if (accepted % 25 == 0) {
      const fs::path dir = out / std::to_string(accepted);
      lash::io::prepare_outputs(dir, {file});
      lash::io::write_outputs(dir, {outcome}, nullptr, false);
      for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        ++written;
        const std::string body = read_text(e.path());
        // run.json spells parameters by name: only look at the numbers, not key names like "info".
        std::string numbers;
        for (std::size_t i = 0; i < body.size(); ++i) {
          if (body[i] == '"') {
            const auto close = body.find('"', i + 1);
            i = close == std::string::npos ? body.size() : close;
            continue;
          }
          numbers.push_back(body[i]);
        }
        EXPECT_FALSE(has_nonfinite_token(e.path().extension() == ".csv" ? body.substr(body.find('\n') + 1) : numbers))
            << e.path();
      }
      fs::remove_all(dir);
    }
  }
  fs::remove_all(out);
  EXPECT_EQ(accepted, kCases) << rejected << " rejected";
  EXPECT_GT(written, 150);
  // Both outcomes occur: the draws reach unstable gains as well as stable ones.
  EXPECT_GT(completed, kCases / 4);
  EXPECT_GT(diverged, 0);
  std::printf("property simulator: %d accepted, %d rejected, %d runs completed, %d diverged, %d files checked\n",
              accepted, rejected, completed, diverged, written);
}

}  // namespace
