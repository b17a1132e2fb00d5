// The paper's scenarios on the other plant models (LuGre, Dahl, smooth dead zone, physical backlash):
// every integrator gives the same trajectory to a stated tolerance, the bristle state stays inside its
// invariant set in closed loop, the exact per-step z update agrees with the integrated one, and the
// compensator still beats the baseline at regulation.
//   shipped files: scenarios/paper-experiment-lugre.toml, scenarios/paper-experiment-physical.toml
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"

namespace {

using lash::sim::Column;

struct ModelRun {
  std::string name;
  lash::sim::Scenario scenario;
  lash::sim::SimulationResult res;
};

std::vector<ModelRun> run_file(const std::string& file, std::vector<lash::io::Override> ov) {
  const auto f = lash::io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + file, {}, ov);
  std::vector<ModelRun> out;
  for (auto& r : lash::io::expand_runs(f)) out.push_back({r.name, r.scenario, lash::sim::simulate(r.scenario)});
  return out;
}

/// max over the recorded rows of |a - b| in column c (same time grid).
double max_diff(const lash::sim::Trajectory& a, const lash::sim::Trajectory& b, Column c) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::fabs(a.at(i, c) - b.at(i, c)));
  return d;
}

/// Runs `file` (with `extra` overrides) with each integrator against rk4: max |theta_s difference| <= tol.
void expect_integrators_agree(const std::string& file, std::vector<lash::io::Override> extra, double tol) {
  auto with = [&](const char* integrator) {
    auto ov = extra;
    ov.push_back({"simulation.integrator", integrator});
    return run_file(file, ov);
  };
  const std::vector<ModelRun> ref = with("rk4");
  for (const ModelRun& r : ref) ASSERT_TRUE(r.res.ok()) << file << " " << r.name << " rk4: " << r.res.diverged_state;
  for (const char* integrator : {"dopri5", "rosenbrock4", "auto"}) {
    const std::vector<ModelRun> other = with(integrator);
    ASSERT_EQ(other.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      ASSERT_TRUE(other[i].res.ok()) << file << " " << other[i].name << " " << integrator;
      const double d = max_diff(ref[i].res.trajectory, other[i].res.trajectory, Column::theta_s);
      std::printf("%s %s: max |theta_s(%s) - theta_s(rk4)| = %.3g rad\n", file.c_str(), ref[i].name.c_str(), integrator, d);
      EXPECT_LE(d, tol) << file << " " << ref[i].name << " " << integrator;
    }
  }
}

/// max |a - b| in column c over the rows of b whose time is also a row time of a.
double max_diff_on_common_times(const lash::sim::Trajectory& a, const lash::sim::Trajectory& b, Column c) {
  double d = 0;
  std::size_t j = 0, common = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double t = b.at(i, Column::t);
    while (j < a.size() && a.at(j, Column::t) < t - 1e-9) ++j;
    if (j < a.size() && std::fabs(a.at(j, Column::t) - t) <= 1e-9) {
      d = std::max(d, std::fabs(a.at(j, c) - b.at(i, c)));
      ++common;
    }
  }
  EXPECT_GT(common, b.size() / 2);
  return d;
}

double static_error(const ModelRun& r) {
  const auto m = lash::sim::compute_metrics(r.res.trajectory, r.scenario);
  EXPECT_TRUE(m.static_error.has_value());
  return m.static_error.value_or(1e9);
}

TEST(PlantModels, LuGreExperimentIsTheSameWithEveryIntegrator) {
  expect_integrators_agree("paper-experiment-lugre.toml", {}, 2e-5);
}

TEST(PlantModels, PhysicalBacklashExperimentIsTheSameWithEveryIntegrator) {
  // the transmission's kinks (contact, clipping) limit the fixed-step integrators to first order there
  expect_integrators_agree("paper-experiment-physical.toml", {}, 1e-3);
}

TEST(PlantModels, DahlAndSmoothDeadZoneTrackingIsTheSameWithEveryIntegrator) {
  expect_integrators_agree("paper-simulation.toml",
                           {{"plant.friction.model", "dahl"}, {"plant.backlash.model", "smooth"},
                            {"simulation.duration", "20.0"}},
                           2e-5);
}

TEST(PlantModels, LuGreBristleStateStaysInsideItsInvariantSetAndTheCompensatorBeatsTheBaseline) {
  const std::vector<ModelRun> runs = run_file("paper-experiment-lugre.toml", {});
  ASSERT_EQ(runs.size(), 2u);
  const lash::FrictionParams<double>& fp = runs[0].scenario.plant.friction;
  ASSERT_EQ(fp.model, lash::FrictionModel::lugre);
  for (const ModelRun& r : runs) {
    ASSERT_TRUE(r.res.ok());
    double z_max = 0;
    for (std::size_t i = 0; i < r.res.trajectory.size(); ++i) z_max = std::max(z_max, std::fabs(r.res.trajectory.at(i, Column::mu)));
    EXPECT_LE(z_max, fp.bristle_law().z_bound() * (1 + 1e-9)) << r.name;
    EXPECT_GT(z_max, 0.5 * fp.bristle_law().z_bound()) << r.name;  // the bristles do load up
  }
  const double before = static_error(runs[0]), after = static_error(runs[1]);
  std::printf("LuGre experiment: static error %.4g rad (baseline), %.4g rad (compensated)\n", before, after);
  EXPECT_GT(before, 0.2);
  EXPECT_LT(after, 0.05);
}

TEST(PlantModels, ExactBristleUpdateAgreesWithTheIntegratedOneAndStaysStableAtLongSteps) {
  // Reference: z integrated with rk4 at the shipped step 0.1 ms. The exact per-step update at the same
  // step, and at 1 ms, where rk4 on dz/dt (bristle rate sigma0 |v| / g(v) ~ 1e3 1/s at the compensated
  // run's velocities) diverges.
  const std::vector<ModelRun> ref = run_file("paper-experiment-lugre.toml", {});
  for (const char* dt : {"1e-4", "1e-3"}) {
    const std::vector<ModelRun> exact =
        run_file("paper-experiment-lugre.toml", {{"simulation.dt", dt}, {"plant.friction.z_update", "exact"}});
    ASSERT_EQ(exact.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      ASSERT_TRUE(ref[i].res.ok() && exact[i].res.ok()) << dt << " " << ref[i].name;
      const double d = max_diff_on_common_times(ref[i].res.trajectory, exact[i].res.trajectory, Column::theta_s);
      std::printf("dt %s %s: max |theta_s(exact) - theta_s(ode, 0.1 ms)| = %.3g rad\n", dt, ref[i].name.c_str(), d);
      EXPECT_LE(d, std::string(dt) == "1e-4" ? 2e-5 : 2e-4) << dt << " " << ref[i].name;
      EXPECT_NEAR(static_error(exact[i]), static_error(ref[i]), 0.01 * static_error(ref[i])) << dt;
    }
  }
  const std::vector<ModelRun> ode_long = run_file("paper-experiment-lugre.toml", {{"simulation.dt", "1e-3"}});
  ASSERT_EQ(ode_long.size(), 2u);
  EXPECT_FALSE(ode_long[1].res.ok()) << "rk4 on dz/dt at 1 ms was expected to diverge in the compensated run";
  // adaptive integrators step z themselves: the exact update is refused with the key named
  try {
    (void)run_file("paper-experiment-lugre.toml", {{"plant.friction.z_update", "exact"}, {"simulation.integrator", "auto"}});
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("plant.friction.z_update"), std::string::npos) << e.what();
  }
}

TEST(PlantModels, PhysicalBacklashNeverPullsInClosedLoop) {
  const std::vector<ModelRun> runs = run_file("paper-experiment-physical.toml", {});
  for (const ModelRun& r : runs) {
    ASSERT_TRUE(r.res.ok());
    const double h = r.scenario.plant.backlash.halfwidth();
    int in_gap = 0;
    for (std::size_t i = 0; i < r.res.trajectory.size(); ++i) {
      const double dth = r.res.trajectory.at(i, Column::dtheta), C = r.res.trajectory.at(i, Column::C);
      EXPECT_GE(C * dth, 0.0) << r.name << " row " << i;
      if (std::fabs(dth) <= h) {
        EXPECT_EQ(C, 0.0);
        ++in_gap;
      }
    }
    EXPECT_GT(in_gap, 0) << r.name;  // the loop does cross the gap
  }
  EXPECT_LT(static_error(runs[1]), static_error(runs[0]));
}

}  // namespace
