#pragma once
// Output-error refinement of an identification by simulation with lash's own simulator
// (docs/identification.md). validate() is declared in lash/identify/validation.hpp.
//
// refine_output_error(): the log comes from a closed loop with a known controller (`loop`: the scenario
// whose controller, reference, sensors and simulation settings produced the log; its plant is replaced
// by the identified one). Starting from `start`, a Levenberg-Marquardt search adjusts the plant
// parameters so that the simulated torque and positions match the log; the statistics come from the
// Jacobian at the optimum.
#include "lash/identify/identification.hpp"
#include "lash/identify/log.hpp"
#include "lash/identify/validation.hpp"
#include "lash/sim/scenario.hpp"

namespace lash::identify {

struct OutputErrorOptions {
  int max_iterations = 20;
  double tolerance = 1e-6;     ///< stop when the relative cost decrease is below it
  double torque_weight = 1.0;  ///< weight of the torque residual against the position residuals
};

Identification refine_output_error(const Log& log, const sim::Scenario& loop, const Identification& start,
                                   const OutputErrorOptions& options = {});

}  // namespace lash::identify
