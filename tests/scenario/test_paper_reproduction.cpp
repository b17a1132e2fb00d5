// End-to-end: the shipped paper scenarios (scenarios/*.toml), run baseline and compensated with the
// default preset (paper_corrected), reproduce the paper's claims:
//   regulation static error: baseline in [0.2, 0.45] rad (paper ~0.32), compensated < 0.05 rad;
//   tracking max |e_s| (last two periods): compensated < 0.7 x baseline;
//   hysteresis loop narrower after compensation.
// With paper_literal (s_out = +1) the tracking error envelope grows, as docs/model.md §5.5 predicts.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/paper_claims.hpp"
#include "lash/sim/simulator.hpp"

namespace {

struct Pair {
  lash::sim::RunSummary baseline, compensated;
  lash::sim::Metrics mb, mc;
};

Pair run_pair(const std::string& file, const std::optional<std::string>& preset = {}) {
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + file, preset);
  Pair p;
  for (const auto& run : lash::io::expand_runs(f)) {
    const auto res = lash::sim::simulate(run.scenario);
    auto summary = lash::sim::RunSummary::from(res, run.scenario);
    if (run.name == "baseline") {
      p.baseline = summary;
      if (summary.metrics) p.mb = *summary.metrics;
    } else {
      p.compensated = summary;
      if (summary.metrics) p.mc = *summary.metrics;
    }
  }
  return p;
}

class PaperReproduction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    regulation_ = new Pair(run_pair("paper-experiment.toml"));
    tracking_ = new Pair(run_pair("paper-simulation.toml"));
  }
  static void TearDownTestSuite() {
    delete regulation_;
    delete tracking_;
  }
  static Pair* regulation_;
  static Pair* tracking_;
};
Pair* PaperReproduction::regulation_ = nullptr;
Pair* PaperReproduction::tracking_ = nullptr;

TEST_F(PaperReproduction, RunsComplete) {
  EXPECT_TRUE(regulation_->baseline.completed());
  EXPECT_TRUE(regulation_->compensated.completed());
  EXPECT_TRUE(tracking_->baseline.completed());
  EXPECT_TRUE(tracking_->compensated.completed());
}

TEST_F(PaperReproduction, RegulationStaticError) {
  ASSERT_TRUE(regulation_->mb.static_error && regulation_->mc.static_error);
  const double before = *regulation_->mb.static_error, after = *regulation_->mc.static_error;
  EXPECT_GT(before, 0.2);   // paper: ~0.32 rad with the PD controller
  EXPECT_LT(before, 0.45);
  EXPECT_LT(after, 0.05);   // removed by the observers
  RecordProperty("static_error_baseline", std::to_string(before));
  RecordProperty("static_error_compensated", std::to_string(after));
}

TEST_F(PaperReproduction, TrackingErrorReduced) {
  EXPECT_LT(tracking_->mc.max_abs_e_s, 0.7 * tracking_->mb.max_abs_e_s)
      << "baseline " << tracking_->mb.max_abs_e_s << " compensated " << tracking_->mc.max_abs_e_s;
  EXPECT_LT(tracking_->mc.rms_e_s, tracking_->mb.rms_e_s);
  EXPECT_GT(tracking_->mc.max_abs_e_s, 0.01);  // the paper: reduced, not removed
}

TEST_F(PaperReproduction, HysteresisNarrower) {
  // The closed loop's input/output loop (theta_sd, theta_s) narrows by more than 5x after compensation.
  ASSERT_TRUE(tracking_->mb.hysteresis_width_desired && tracking_->mc.hysteresis_width_desired);
  EXPECT_LT(*tracking_->mc.hysteresis_width_desired, 0.2 * *tracking_->mb.hysteresis_width_desired);
  // The (theta_e/N0, theta_s) loop is set by the torque the compliant link must pass to move the load
  // against friction, about 2 (a0 + a2 |v|) / (K N0) wide, whichever controller tracks: it is reported,
  // and it is NOT narrower after compensation (docs/paper.md, Fig. 10).
  ASSERT_TRUE(tracking_->mb.hysteresis_width && tracking_->mc.hysteresis_width);
  EXPECT_GT(*tracking_->mb.hysteresis_width, 0.3);
  EXPECT_GT(*tracking_->mc.hysteresis_width, 0.3);
}

TEST_F(PaperReproduction, LibraryClaimsAgree) {
  lash::sim::ScenarioRuns reg{regulation_->baseline, regulation_->compensated};
  lash::sim::ScenarioRuns trk{tracking_->baseline, tracking_->compensated};
  const auto claims = lash::sim::evaluate_paper_claims(reg, trk);
  ASSERT_FALSE(claims.empty());
  for (const auto& c : claims) {
    EXPECT_TRUE(c.passed) << c.name << ": " << c.criterion << " " << c.note;
  }
}

TEST(PaperLiteral, OuterLoopSignPlusOneGivesGrowingOscillation) {
  const Pair p = run_pair("paper-simulation.toml", std::string("paper_literal"));
  // docs/model.md §5.5/§6.5: with s_out = +1 the compensated loop is unstable: its tracking-error envelope
  // grows (x3 over the 50 s run; it diverges near t = 230 s when run longer).
  ASSERT_TRUE(p.compensated.envelope_growth.has_value());
  EXPECT_GT(*p.compensated.envelope_growth, 1.5);
  EXPECT_NE(p.compensated.behaviour().find("growing"), std::string::npos) << p.compensated.behaviour();
  // The baseline's base-loop instability (+0.0075 1/s) is held by the dry friction: bounded, but its
  // error (0.42 rad) is far above the corrected sign's (0.27 rad).
  ASSERT_TRUE(p.baseline.metrics.has_value());
  EXPECT_GT(p.baseline.metrics->max_abs_e_s, 0.35);
}

}  // namespace

// The physical scenarios (paper actuators, physical load-torque scaling, gains from lash tune): both
// loops complete without a growing oscillation, the compensated static error is below 10 % of the
// baseline's and the compensated tracking error below the baseline's (docs/tuning.md).
TEST(PhysicalScenarios, TunedGainsMeetTheCriteria) {
  const Pair reg = run_pair("physical-experiment.toml");
  const Pair trk = run_pair("physical-simulation.toml");
  ASSERT_TRUE(reg.baseline.completed() && reg.compensated.completed());
  ASSERT_TRUE(trk.baseline.completed() && trk.compensated.completed());
  ASSERT_TRUE(reg.mb.static_error && reg.mc.static_error);
  EXPECT_LT(*reg.mc.static_error, lash::sim::kPhysicalStaticRatio * *reg.mb.static_error);
  EXPECT_LT(trk.mc.max_abs_e_s, trk.mb.max_abs_e_s);
  const auto claims = lash::sim::evaluate_physical_claims({reg.baseline, reg.compensated}, {trk.baseline, trk.compensated});
  ASSERT_EQ(claims.size(), 3u);
  for (const auto& c : claims) EXPECT_TRUE(c.passed) << c.name << ": " << c.criterion << " " << c.note;
  RecordProperty("static_error_ratio", std::to_string(*reg.mc.static_error / *reg.mb.static_error));
}
