#pragma once
// Internal (not installed): what every run of simulate() starts from, and the adaptive runs
// (rosenbrock4, auto), implemented in adaptive_run.cpp.
// The simulator passes its row builder and divergence checks so that rows and statuses are exactly
// those of the fixed-step integrators.
#include <cmath>
#include <cstddef>

#include "lash/sim/closed_loop.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::sim::detail {

/// Integration steps of a run: duration / dt, rounded.
inline std::size_t step_count(const SimulationParams& sp) noexcept {
  return static_cast<std::size_t>(std::llround(sp.duration / sp.dt));
}

/// An empty result with room for every row a run of `sp` records.
inline SimulationResult empty_result(const SimulationParams& sp) {
  SimulationResult res;
  res.trajectory.reserve(step_count(sp) / static_cast<std::size_t>(sp.decimation) + 2);
  return res;
}

/// The stacked closed loop (plant + continuous-time law + reference) of a scenario.
inline ClosedLoopSystem closed_loop(const Scenario& sc) {
  return ClosedLoopSystem(Plant<double>(sc.plant), CompensatingController<double>(sc.controller), sc.reference);
}

struct RunHooks {
  Trajectory::Row (*make_row)(double t, const ClosedLoopState& x, const ClosedLoopEval& e);
  int (*first_bad_state)(const ClosedLoopState& x, const SimulationParams& s);  ///< -1 when all good
  /// Append the row, or mark the run diverged on its first non-finite column (false, nothing recorded).
  bool (*push_row)(SimulationResult& res, const Trajectory::Row& r);
  /// Mark the run diverged on the first bad state of x (false); true when every state is good.
  bool (*states_ok)(SimulationResult& res, const ClosedLoopState& x, const SimulationParams& s);
};

/// Continuous-controller run with an adaptive integrator: RODAS4 (Integrator::rosenbrock4,
/// lash/integrators/rodas4.hpp) or the Dormand-Prince / RODAS4 switch (Integrator::auto_switch,
/// lash/integrators/auto_switch.hpp). Rows at t = k dt for k = 0, decimation, 2 decimation, ... and at the
/// end, from the dense output.
SimulationResult run_adaptive(const Scenario& scenario, const RunHooks& hooks);

}  // namespace lash::sim::detail
