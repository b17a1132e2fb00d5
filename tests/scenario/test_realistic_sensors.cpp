// The compensator still beats the baseline with realistic sensors and actuator:
// the RealtimeCompensator at 2 kHz on quantised (4096 / 65536 counts per rev), noisy (0.3 / 0.2 count
// std), one-sample-delayed encoder positions, torque limited to 100 N m (the paper's regulation needs
// ~120 N m at the start, so the limit is hit).
//
//   regulation (paper experiment, docs/model.md §7.2): baseline static error in [0.2, 0.45] rad (paper ~0.32),
//     compensated < 0.05 rad and < 0.2 x baseline; |U| <= torque limit on every recorded sample.
//   tracking (paper simulation, docs/model.md §7.1, 20 s): compensated max |e_s| < 0.8 x baseline.
//   determinism: the same seed gives the same trajectory bit for bit; another seed a different one.
// The scenarios are the shipped files scenarios/paper-*-encoders.toml; the same settings are also
// built in code from the ideal files so that a change of the files cannot silently weaken the test.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"

namespace {

using lash::sim::Column;

lash::sim::SensorParams bench_sensors() {
  lash::sim::SensorParams s;
  s.motor.counts_per_rev = 4096;
  s.load.counts_per_rev = 65536;
  s.motor.noise_std = 5e-4;  // ~0.3 count
  s.load.noise_std = 2e-5;   // ~0.2 count
  s.delay_samples = 1;
  s.seed = 42;
  s.torque_limit = 100.0;
  s.motor_filter_bandwidth = 1000.0;
  s.load_filter_bandwidth = 300.0;
  return s;
}

struct Outcome {
  lash::sim::SimulationResult res;
  lash::sim::Metrics m;
};

Outcome run(lash::sim::Scenario sc) {
  Outcome o;
  o.res = lash::sim::simulate(sc);
  if (o.res.ok()) o.m = lash::sim::compute_metrics(o.res.trajectory, sc);
  return o;
}

struct Pair {
  Outcome baseline, compensated;
  double torque_limit = 0;
};

Pair run_file(const std::string& file, bool sensors_in_code, double duration = 0) {
  std::vector<lash::io::Override> ov;
  if (sensors_in_code) ov.push_back({"simulation.sample_rate", "2000.0"});
  if (duration > 0) ov.push_back({"simulation.duration", std::to_string(duration)});
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + file, {}, ov);
  Pair p;
  for (auto run_spec : lash::io::expand_runs(f)) {
    if (sensors_in_code) run_spec.scenario.sensors = bench_sensors();
    EXPECT_TRUE(run_spec.scenario.sensors.positions_only()) << file;
    p.torque_limit = run_spec.scenario.sensors.torque_limit;
    (run_spec.name == "baseline" ? p.baseline : p.compensated) = run(run_spec.scenario);
  }
  return p;
}

void expect_regulation_beats_baseline(const Pair& p) {
  ASSERT_TRUE(p.baseline.res.ok()) << p.baseline.res.diverged_state;
  ASSERT_TRUE(p.compensated.res.ok()) << p.compensated.res.diverged_state;
  ASSERT_TRUE(p.baseline.m.static_error && p.compensated.m.static_error);
  const double before = *p.baseline.m.static_error, after = *p.compensated.m.static_error;
  EXPECT_GT(before, 0.2);
  EXPECT_LT(before, 0.45);
  EXPECT_LT(after, 0.05);
  EXPECT_LT(after, 0.2 * before);
  for (const auto* o : {&p.baseline, &p.compensated})
    for (const auto& r : o->res.trajectory.rows())
      ASSERT_LE(std::fabs(r[static_cast<std::size_t>(Column::U)]), p.torque_limit + 1e-12);
  EXPECT_NEAR(p.compensated.m.max_abs_U, p.torque_limit, 1e-9);  // the limit is actually reached
  ::testing::Test::RecordProperty("static_error_baseline", std::to_string(before));
  ::testing::Test::RecordProperty("static_error_compensated", std::to_string(after));
}

TEST(RealisticSensors, RegulationInCode) {
  expect_regulation_beats_baseline(run_file("paper-experiment.toml", true));
}

TEST(RealisticSensors, RegulationScenarioFile) {
  expect_regulation_beats_baseline(run_file("paper-experiment-encoders.toml", false));
}

TEST(RealisticSensors, TrackingScenarioFile) {
  const Pair p = run_file("paper-simulation-encoders.toml", false, 20.0);
  ASSERT_TRUE(p.baseline.res.ok() && p.compensated.res.ok());
  EXPECT_LT(p.compensated.m.max_abs_e_s, 0.8 * p.baseline.m.max_abs_e_s)
      << "baseline " << p.baseline.m.max_abs_e_s << " compensated " << p.compensated.m.max_abs_e_s;
  EXPECT_LT(p.compensated.m.rms_e_s, p.baseline.m.rms_e_s);
}

TEST(RealisticSensors, SeededAndReproducible) {
  auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment.toml", {},
                                        {{"simulation.sample_rate", "2000.0"}, {"simulation.duration", "2.0"}});
  auto sc = f.scenario;
  sc.sensors = bench_sensors();
  const auto a = lash::sim::simulate(sc);
  const auto b = lash::sim::simulate(sc);
  sc.sensors.seed = 43;
  const auto c = lash::sim::simulate(sc);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  ASSERT_EQ(a.trajectory.size(), c.trajectory.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    ASSERT_TRUE(a.trajectory.row(i) == b.trajectory.row(i)) << "row " << i;
    differs = differs || a.trajectory.at(i, Column::U) != c.trajectory.at(i, Column::U);
  }
  EXPECT_TRUE(differs);
}

// Ideal encoders read as positions only (realtime = true: velocities from the compensator's tracking
// loops) stay close to ideal sensors (exact velocities and acceleration): the only difference is the
// velocity estimation (measured at 2 kHz: static error 0.00389 vs 0.00427 rad; docs/realtime.md).
TEST(RealisticSensors, IdealSensorsThroughTheRealtimePath) {
  auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/paper-experiment.toml", {},
                                        {{"simulation.sample_rate", "2000.0"}});
  for (auto r : lash::io::expand_runs(f)) {
    if (r.name != "compensated") continue;
    const auto ideal = run(r.scenario);
    r.scenario.sensors.realtime = true;
    r.scenario.sensors.motor_filter_bandwidth = 1000;
    const auto rt = run(r.scenario);
    ASSERT_TRUE(ideal.res.ok() && rt.res.ok());
    EXPECT_LT(*rt.m.static_error, 0.05);
    EXPECT_NEAR(*rt.m.static_error, *ideal.m.static_error, 0.01);
  }
}

}  // namespace
