#pragma once
// The paper's two cases built in C++ (docs/model.md §7.1, §7.2), for tests that must not depend on the TOML loader.
#include <cmath>

#include "lash/sim/scenario.hpp"

namespace lash::test {

inline sim::Scenario paper_simulation(double duration = 50.0) {
  sim::Scenario s;  // struct defaults = docs/model.md §7.1 / §7.4 with the paper_corrected preset
  s.name = "paper-simulation";
  s.simulation.duration = duration;
  return s;
}

inline sim::Scenario paper_experiment(double duration = 20.0) {
  sim::Scenario s;
  s.name = "paper-experiment";
  s.plant.K = 2.0;
  s.plant.backlash.j0 = 0.48;
  s.controller.model = NominalModel<double>::from_plant(s.plant);
  s.controller.gains = {1.0, 0.01, 10.0, 5.0, 1.0};
  s.controller.backlash_observer.k2 = 0.02;
  s.controller.backlash_observer.k3 = 1.0;
  s.controller.backlash_observer.j0_hat0 = 0.24;
  s.reference.kind = ReferenceKind::step;
  s.reference.amplitude = 0.0;
  s.initial.theta_s = -3.14159265358979323846 / 2;
  s.simulation.duration = duration;
  return s;
}

}  // namespace lash::test
