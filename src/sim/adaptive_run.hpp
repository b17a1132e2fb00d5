#pragma once
// Internal (not installed): the adaptive runs of simulate() (rosenbrock4, auto), implemented in
// adaptive_run.cpp.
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

/// Continuous-controller run with an adaptive integrator: RODAS4 (Integrator::rosenbrock4,
/// lash/integrators/rodas4.hpp) or the Dormand-Prince / RODAS4 switch (Integrator::auto_switch,
/// lash/integrators/auto_switch.hpp). Rows at t = k dt for k = 0, decimation, 2 decimation, ... and at the
/// end, from the dense output.
SimulationResult run_adaptive(const Scenario& scenario, const RunHooks& hooks);

}  // namespace lash::sim::detail
