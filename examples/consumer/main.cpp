// Minimal consumer of the installed lash package: evaluates the controller once, simulates the first
// two seconds of the paper's experiment (regulation from theta_s = -pi/2, docs/model.md §7.2) and, when given a
// scenario file and the installed headers have the TOML loader, loads and simulates that file too.
// Prints "lash-consumer OK ..." on success; exits non-zero otherwise.
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>

#include "lash/control/compensating_controller.hpp"
#include "lash/control/paper_constants.hpp"
#include "lash/control/presets.hpp"
#include "lash/sim/simulator.hpp"
#if __has_include("lash/io/scenario.hpp")
#include "lash/io/scenario.hpp"
#define LASH_CONSUMER_HAS_IO 1
#endif

namespace {

lash::sim::Scenario experiment(double duration) {
  lash::sim::Scenario sc;
  sc.name = "consumer-experiment";
  lash::apply_paper_experiment(sc.plant, sc.controller);  // lash/control/paper_constants.hpp
  sc.reference.kind = lash::ReferenceKind::step;
  sc.reference.amplitude = 0.0;
  sc.initial.theta_s = lash::paper::experiment::theta_s0;
  sc.simulation.duration = duration;
  sc.simulation.dt = lash::paper::dt;
  return sc;
}

}  // namespace

int main(int argc, char** argv) try {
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
  std::printf("lash-consumer OK version=%s U0=%.6g theta_s(2s)=%.9f steps=%zu\n", LASH_PACKAGE_VERSION,
              out.U, theta_s, res.steps);
  // The load leaves -pi/2 and overshoots the origin (about +0.88 rad at 2 s, docs/model.md §7.2 gains).
  if (!(theta_s > -std::numbers::pi / 2 && theta_s < std::numbers::pi / 2)) return std::fprintf(stderr, "theta_s out of range\n"), 1;

#ifdef LASH_CONSUMER_HAS_IO
  if (argc > 1) {  // links the TOML loader too (exercises the private toml++ dependency of liblash.a)
    lash::sim::Scenario sc = lash::io::load_scenario(argv[1]);
    sc.simulation.duration = 0.1;
    const auto r2 = lash::sim::simulate(sc);
    if (!r2.ok()) return std::fprintf(stderr, "scenario %s failed\n", argv[1]), 1;
    std::printf("lash-consumer OK scenario=%s rows=%zu\n", argv[1], r2.trajectory.size());
  }
#else
  (void)argc;
  (void)argv;
#endif
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "lash-consumer: %s\n", e.what());
  return 1;
}
