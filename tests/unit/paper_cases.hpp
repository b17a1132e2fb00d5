#pragma once
// The paper's two cases built in C++ (docs/model.md §7.1, §7.2; values lash/core/paper_constants.hpp),
// for tests that must not depend on the TOML loader.
#include "lash/core/paper_constants.hpp"
#include "lash/control/presets.hpp"
#include "lash/sim/scenario.hpp"

namespace lash::test {

inline sim::Scenario paper_simulation(double duration = paper::simulation::duration) {
  sim::Scenario s;  // struct defaults = docs/model.md §7.1 / §7.4 with the paper_corrected preset
  s.name = "paper-simulation";
  s.simulation.duration = duration;
  return s;
}

inline sim::Scenario paper_experiment(double duration = paper::experiment::duration) {
  sim::Scenario s;
  s.name = "paper-experiment";
  apply_paper_experiment(s.plant, s.controller);
  s.reference.kind = ReferenceKind::step;
  s.reference.amplitude = 0.0;
  s.reference.offset = paper::experiment::target;
  s.initial.theta_s = paper::experiment::theta_s0;
  s.simulation.duration = duration;
  return s;
}

}  // namespace lash::test
