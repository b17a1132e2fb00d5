#pragma once
// Internal (not installed): the rosenbrock4 run of simulate(), implemented in stiff_integrator.cpp.
// The simulator passes its row builder and divergence checks so that rows and statuses are exactly
// those of the fixed-step integrators.
#include "lash/sim/closed_loop.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::sim::detail {

struct RunHooks {
  Trajectory::Row (*make_row)(double t, const ClosedLoopState& x, const ClosedLoopEval& e);
  int (*first_bad_state)(const ClosedLoopState& x, const SimulationParams& s);  ///< -1 when all good
  int (*first_nonfinite)(const Trajectory::Row& r);                              ///< -1 when all finite
};

/// Continuous-controller run with the adaptive RODAS4 integrator (lash/sim/stiff_integrator.hpp).
/// Rows at t = k dt for k = 0, decimation, 2 decimation, ... and at the end, from the dense output.
SimulationResult run_rosenbrock4(const Scenario& scenario, const RunHooks& hooks);

}  // namespace lash::sim::detail
