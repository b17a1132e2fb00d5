#pragma once
// The numbers a closed-loop test of a compensator compares on the paper's regulation (a step from
// -pi/2 to the target 0): one simulation of the scenario, its static error and error statistics
// (lash/sim/metrics.hpp) and the overshoot past the target; and the shipped scenario it runs, sampled.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

#include <string>

#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::test_support {

struct RegulationNumbers {
  double static_error = 0.0;  ///< [rad]
  double rms = 0.0;           ///< rms |e_s| over the metrics window [rad]
  double max_abs = 0.0;       ///< max |e_s| over the metrics window [rad]
  double overshoot = 0.0;     ///< max theta_s over the run (the target is 0, the start below it) [rad]
};

/// scenarios/<file> (e.g. "paper-experiment.toml") with the controller sampled at `rate` [Hz].
inline sim::Scenario sampled_scenario(const char* file, double rate = 1000.0) {
  sim::Scenario sc = io::load_scenario_file(std::string(LASH_SCENARIO_DIR) + "/" + file).scenario;
  sc.simulation.sample_rate = rate;
  return sc;
}

inline RegulationNumbers regulation_numbers(const sim::Scenario& sc) {
  const auto r = sim::simulate(sc);
  const auto m = sim::compute_metrics(r.trajectory, sc);
  EXPECT_TRUE(m.static_error.has_value());
  RegulationNumbers n;
  n.static_error = m.static_error.value_or(1e9);
  n.rms = m.rms_e_s;
  n.max_abs = m.max_abs_e_s;
  const auto is = static_cast<std::size_t>(sim::Column::theta_s);
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) n.overshoot = std::fmax(n.overshoot, r.trajectory.row(k)[is]);
  return n;
}

}  // namespace lash::test_support
