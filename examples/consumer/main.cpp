// Minimal consumer of the installed lash::core (header-only, C++17, standard library only): the
// RealtimeCompensator closes the loop at 2 kHz around the plant model of lash/model/plant.hpp, integrated
// here by explicit Euler at 10 kHz, for the first two seconds of the paper's experiment (regulation from
// theta_s = -pi/2 to 0, docs/model.md §7.2). Built with -fno-exceptions -fno-rtti, as firmware would.
// Prints "lash-consumer OK ..." on success; exits non-zero otherwise.
#include <cmath>
#include <cstdio>
#include <cstring>

#include "lash/core/math.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/control/presets.hpp"
#include "lash/model/plant.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/version.hpp"

int main() {
  // The installed header and the package's version file come from the same project(VERSION ...).
  if (std::strcmp(lash::version_string, LASH_PACKAGE_VERSION) != 0) {
    std::fprintf(stderr, "lash/version.hpp says %s, the package %s\n", lash::version_string, LASH_PACKAGE_VERSION);
    return 1;
  }

  constexpr double kTs = 5e-4;  // controller sample period [s]
  constexpr int kSub = 5;       // plant sub-steps per sample
  constexpr int kSamples = 4000;

  lash::PlantParams<double> pp;  // paper experiment: K = 2 N m/rad, j0 = 0.48 rad, its gain set
  lash::RealtimeParams<double> p;
  lash::apply_paper_experiment(pp, p.law);
  const lash::Plant<double> plant(pp);

  p.sample_period = kTs;
  p.motor_filter.bandwidth = 1000.0;
  p.load_filter.bandwidth = 300.0;
  p.U_max = 100.0;

  static lash::RealtimeCompensator<double> comp;
  const lash::ConfigureResult cr = comp.configure(p);
  if (!cr.ok()) return std::fprintf(stderr, "configure failed: %s\n", cr.error.field), 1;

  lash::Plant<double>::State x{};
  x[lash::PlantIndex::theta_s] = lash::paper::experiment::theta_s0;
  x[lash::PlantIndex::theta_e] = pp.N0 * x[lash::PlantIndex::theta_s];
  const lash::ReferenceSample<double> ref{};  // theta_s^d = 0
  double U0 = 0.0;
  int not_ok = 0;
  for (int k = 0; k < kSamples; ++k) {
    lash::Measurement<double> m;
    m.theta_e = x[lash::PlantIndex::theta_e];
    m.theta_s = x[lash::PlantIndex::theta_s];
    const lash::Command<double> cmd = comp.step(m, ref);
    if (k == 0) U0 = cmd.U;
    if (cmd.status != lash::CompensatorStatus::ok && cmd.status != lash::CompensatorStatus::saturated) ++not_ok;
    for (int s = 0; s < kSub; ++s) {
      lash::Plant<double>::State dx{};
      plant.derivatives(x, cmd.U, dx);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += (kTs / kSub) * dx[i];
    }
  }
  const double theta_s = x[lash::PlantIndex::theta_s];
  std::printf("lash-consumer OK version=%s U0=%.6g theta_s(2s)=%.9f steps=%d\n", lash::version_string, U0, theta_s,
              kSamples);
  // Every step returns ok or saturated (the first saturates at U_max); the load leaves -pi/2 and
  // overshoots the origin (about +0.88 rad at 2 s with these gains).
  if (not_ok != 0) return std::fprintf(stderr, "%d steps neither ok nor saturated\n", not_ok), 1;
  if (!(std::isfinite(U0) && theta_s > 0.0 && theta_s < lash::pi_v<double> / 2)) {
    return std::fprintf(stderr, "theta_s out of range\n"), 1;
  }
  return 0;
}
