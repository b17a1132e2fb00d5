// Consumer of the installed lash::lash and lash::io: evaluates the controller once, simulates the first
// two seconds of the paper's experiment (regulation from theta_s = -pi/2, docs/model.md §7.2) and, when
// given a scenario file, loads it with the TOML reader of lash::io and simulates it for 0.1 s.
// Prints "lash-consumer-full OK ..." on success; exits non-zero otherwise.
#include <cmath>
#include <cstdio>
#include <exception>
#include <cstring>

#include "lash/control/compensating_controller.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/control/presets.hpp"
#include "lash/core/math.hpp"
#include "lash/io/scenario.hpp"
#include "lash/sim/simulator.hpp"
#include "lash/version.hpp"

namespace {

lash::sim::Scenario experiment(double duration) {
  lash::sim::Scenario sc;
  sc.name = "consumer-experiment";
  lash::apply_paper_experiment(sc.plant, sc.controller);  // lash/core/paper_constants.hpp
  sc.reference.kind = lash::ReferenceKind::step;
  sc.reference.amplitude = 0.0;
  sc.initial.theta_s = lash::paper::experiment::theta_s0;
  sc.simulation.duration = duration;
  sc.simulation.dt = lash::paper::dt;
  return sc;
}

}  // namespace

int main(int argc, char** argv) try {
  if (std::strcmp(lash::version_string, LASH_PACKAGE_VERSION) != 0) {
    return std::fprintf(stderr, "lash/version.hpp says %s, the package %s\n", lash::version_string, LASH_PACKAGE_VERSION), 1;
  }
  // One controller evaluation at rest on the reference (must give a finite torque).
  const lash::CompensatingController<double> ctrl{lash::ControllerParams<double>{}};
  const lash::ControllerInput<double> in{};
  const lash::ReferenceSample<double> ref{};
  lash::ControllerOutput<double> out;
  lash::CompensatingController<double>::State dx{};
  ctrl.evaluate(ctrl.initial_state(in, ref), in, ref, out, dx);
  if (!std::isfinite(out.U)) return std::fprintf(stderr, "controller torque not finite\n"), 1;

  const auto res = lash::sim::simulate(experiment(2.0));
  if (!res.ok() || res.trajectory.empty()) return std::fprintf(stderr, "simulation failed\n"), 1;
  const double theta_s = res.trajectory.at(res.trajectory.size() - 1, lash::sim::Column::theta_s);
  std::printf("lash-consumer-full OK version=%s U0=%.6g theta_s(2s)=%.9f steps=%zu\n", LASH_PACKAGE_VERSION,
              out.U, theta_s, res.steps);
  // The load leaves -pi/2 and overshoots the origin (about +0.88 rad at 2 s, docs/model.md §7.2 gains).
  if (!(theta_s > -lash::pi_v<double> / 2 && theta_s < lash::pi_v<double> / 2)) return std::fprintf(stderr, "theta_s out of range\n"), 1;

  if (argc > 1) {  // links the TOML reader (exercises the private toml++ dependency of liblash_io.a)
    lash::sim::Scenario sc = lash::io::load_scenario(argv[1]);
    sc.simulation.duration = 0.1;
    const auto r2 = lash::sim::simulate(sc);
    if (!r2.ok()) return std::fprintf(stderr, "scenario %s failed\n", argv[1]), 1;
    std::printf("lash-consumer-full OK scenario=%s rows=%zu\n", argv[1], r2.trajectory.size());
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "lash-consumer-full: %s\n", e.what());
  return 1;
}
