#pragma once
// A scenario run with any integrator against fixed-step RK4 at dt = 2e-5 s (5x below the paper's step
// (1e-4 s); its own error at the final state is below 1e-10 rad on the paper scenarios), both recording
// a row every 1 ms. `dt` is the tested run's step (fixed-step integrators) or row grid and first-step
// bound (adaptive ones).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "lash/sim/simulator.hpp"

namespace lash::test {

struct Rk4Comparison {
  double final_s = 0, final_e = 0;  ///< |difference| of theta_s, theta_e at the end [rad]
  double max_row_s = 0;             ///< largest |difference| of theta_s over the common 1 ms rows [rad]
  std::size_t steps = 0, rk4_steps = 0;
};

inline Rk4Comparison compare_with_rk4(sim::Scenario sc, sim::Integrator tested, double dt = 2e-5) {
  using sim::Column;
  sc.simulation.dt = 2e-5;
  sc.simulation.decimation = 50;
  sc.simulation.integrator = sim::Integrator::rk4;
  const auto ref = sim::simulate(sc);
  sc.simulation.integrator = tested;
  sc.simulation.dt = dt;
  sc.simulation.decimation = static_cast<int>(std::lround(1e-3 / dt));
  const auto r = sim::simulate(sc);
  EXPECT_TRUE(ref.ok());
  EXPECT_TRUE(r.ok()) << r.diverged_state;
  EXPECT_EQ(r.trajectory.size(), ref.trajectory.size());
  Rk4Comparison c;
  if (!ref.ok() || !r.ok() || r.trajectory.size() != ref.trajectory.size()) return c;
  for (std::size_t i = 0; i < ref.trajectory.size(); ++i) {
    EXPECT_DOUBLE_EQ(r.trajectory.at(i, Column::t), ref.trajectory.at(i, Column::t));
    c.max_row_s =
        std::max(c.max_row_s, std::fabs(r.trajectory.at(i, Column::theta_s) - ref.trajectory.at(i, Column::theta_s)));
  }
  const std::size_t n = r.trajectory.size() - 1;
  c.final_s = std::fabs(r.trajectory.at(n, Column::theta_s) - ref.trajectory.at(n, Column::theta_s));
  c.final_e = std::fabs(r.trajectory.at(n, Column::theta_e) - ref.trajectory.at(n, Column::theta_e));
  c.steps = r.steps;
  c.rk4_steps = ref.steps;
  return c;
}

}  // namespace lash::test
