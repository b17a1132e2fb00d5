// Standstill-aware compensation on the shipped encoder benches (docs/standstill.md), default settings
// ([sensors.standstill] mode = auto, which is `reference` with encoders):
//   paper-experiment-encoders: compensated static error <= 0.006 rad, and the compensated torque's
//     standard deviation over the final 2 s at most 3 x the baseline's;
//   paper-simulation-encoders: compensated max |e_s| <= 0.7 x baseline, compensated TV(U) over the run
//     at most 2 x the baseline's.
// And the paper's literal form (mode = paper) still chatters there: its torque std at rest is more
// than 10 x the baseline's and its TV(U) more than 4 x (measured 47 x and 7.7 x), so these tests can fail.
// Measured with the defaults: static error 0.0016 rad, U std 2.0 x, max |e_s| 0.154 x, TV(U) 1.17 x.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"

namespace {

struct Pair {
  lash::sim::Metrics baseline, compensated;
};

Pair run(const std::string& file, const std::vector<lash::io::Override>& ov = {}) {
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + file, {}, ov);
  Pair p;
  for (const auto& r : lash::io::expand_runs(f)) {
    const auto res = lash::sim::simulate(r.scenario);
    EXPECT_TRUE(res.ok()) << file << " " << r.name << " " << res.diverged_state;
    if (!res.ok()) continue;
    (r.name == "baseline" ? p.baseline : p.compensated) = lash::sim::compute_metrics(res.trajectory, r.scenario);
  }
  return p;
}

void record(const char* key, double v) { ::testing::Test::RecordProperty(key, std::to_string(v)); }

TEST(StandstillAcceptance, AutoIsReferenceWithEncoders) {
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment-encoders.toml");
  EXPECT_EQ(f.scenario.sensors.standstill.mode, lash::sim::StandstillChoice::automatic);
  EXPECT_EQ(f.scenario.sensors.standstill_params().mode, lash::StandstillMode::reference);
  const auto ideal = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment.toml");
  EXPECT_EQ(ideal.scenario.sensors.standstill_params().mode, lash::StandstillMode::paper);
}

TEST(StandstillAcceptance, RegulationDefault) {
  const Pair p = run("paper-experiment-encoders.toml");
  ASSERT_TRUE(p.compensated.static_error && p.baseline.static_error);
  EXPECT_LE(*p.compensated.static_error, 0.006);
  EXPECT_GT(*p.baseline.static_error, 0.2);
  EXPECT_GT(p.baseline.u_std_window, 0.0);
  EXPECT_LE(p.compensated.u_std_window, 3.0 * p.baseline.u_std_window)
      << "compensated " << p.compensated.u_std_window << " baseline " << p.baseline.u_std_window;
  record("static_error", *p.compensated.static_error);
  record("u_std_ratio", p.compensated.u_std_window / p.baseline.u_std_window);
}

TEST(StandstillAcceptance, TrackingDefault) {
  const Pair p = run("paper-simulation-encoders.toml");
  EXPECT_LE(p.compensated.max_abs_e_s, 0.7 * p.baseline.max_abs_e_s)
      << "compensated " << p.compensated.max_abs_e_s << " baseline " << p.baseline.max_abs_e_s;
  EXPECT_LE(p.compensated.u_tv_per_s, 2.0 * p.baseline.u_tv_per_s)
      << "compensated " << p.compensated.u_tv_per_s << " baseline " << p.baseline.u_tv_per_s;
  record("max_e_ratio", p.compensated.max_abs_e_s / p.baseline.max_abs_e_s);
  record("tv_ratio", p.compensated.u_tv_per_s / p.baseline.u_tv_per_s);
}

TEST(StandstillAcceptance, ThePapersLiteralFormStillChatters) {
  const Pair r = run("paper-experiment-encoders.toml", {{"sensors.standstill.mode", "paper"}});
  EXPECT_GT(r.compensated.u_std_window, 10.0 * r.baseline.u_std_window);
  EXPECT_GT(r.compensated.u_tv_per_s_window, 10.0 * r.baseline.u_tv_per_s_window);
  const Pair t = run("paper-simulation-encoders.toml", {{"sensors.standstill.mode", "paper"}});
  EXPECT_GT(t.compensated.u_tv_per_s, 4.0 * t.baseline.u_tv_per_s);
  record("paper_u_std_ratio", r.compensated.u_std_window / r.baseline.u_std_window);
  record("paper_tv_ratio", t.compensated.u_tv_per_s / t.baseline.u_tv_per_s);
}

// Every mode runs on both benches and removes the bulk of the paper form's rest chatter.
TEST(StandstillAcceptance, EveryModeQuietsTheRestTorque) {
  const Pair paper = run("paper-experiment-encoders.toml", {{"sensors.standstill.mode", "paper"}});
  for (const char* mode : {"dead_band", "hysteresis", "reference"}) {
    const Pair p = run("paper-experiment-encoders.toml", {{"sensors.standstill.mode", mode}});
    EXPECT_LT(p.compensated.u_std_window, 0.5 * paper.compensated.u_std_window) << mode;
    ASSERT_TRUE(p.compensated.static_error);
    EXPECT_LT(*p.compensated.static_error, 0.05) << mode;
  }
}

}  // namespace

namespace {

TEST(StandstillAcceptance, TheReferenceRuleNotTheSensorsMakesTheBenchTrackBetter) {
  // The paper's law tracks the paper's sine about 5x better on the encoder bench than with ideal
  // sensors at 1 kHz. The difference is the rule auto picks (reference with a quantised load encoder):
  // swap the rules and the figures swap (docs/compensators.md, verdict on tracking).
  const std::vector<lash::io::Override> no_base = {{"runs.baseline", "false"}};
  auto with = [&](std::vector<lash::io::Override> ov) {
    ov.insert(ov.end(), no_base.begin(), no_base.end());
    return ov;
  };
  const double ideal = run("paper-simulation.toml", with({{"simulation.sample_rate", "1000"}})).compensated.rms_e_s;
  const double ideal_reference = run("paper-simulation.toml", with({{"simulation.sample_rate", "1000"},
                                                                    {"sensors.standstill.mode", "reference"},
                                                                    {"sensors.standstill.velocity_band", "0.005"}}))
                                     .compensated.rms_e_s;
  const double bench = run("paper-simulation-encoders.toml", no_base).compensated.rms_e_s;
  const double bench_paper = run("paper-simulation-encoders.toml", with({{"sensors.standstill.mode", "paper"}})).compensated.rms_e_s;
  record("rms_ideal", ideal);
  record("rms_ideal_reference", ideal_reference);
  record("rms_bench", bench);
  record("rms_bench_paper", bench_paper);
  EXPECT_GT(ideal, 4.0 * bench);               // measured 0.085 against 0.016 rad
  EXPECT_NEAR(ideal_reference, bench, 0.1 * bench);  // measured 0.0163 and 0.0164 rad
  EXPECT_GT(bench_paper, 4.0 * bench);         // measured 0.10 rad
  EXPECT_NEAR(bench_paper, ideal, 0.3 * ideal);
}

}  // namespace
