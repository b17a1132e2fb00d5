// identify_two_mass() on synthetic logs of a two-mass actuator unlike the paper's
// (tests/support/identify_logs.hpp), closed loop with a sampled 1 kHz PD-type controller, encoder
// quantisation and noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "lash/identify/least_squares_models.hpp"
#include "support/identify_logs.hpp"

namespace {

using namespace lash::identify;
using lash::test::Multisine;
using lash::test::Noise;
using lash::test::Plateaus;

Noise realistic(std::uint64_t seed = 7) {
  Noise n;
  n.motor_counts = 65536;   // 2^16 counts per motor revolution
  n.load_counts = 524288;   // 2^19 on the load
  n.motor_noise = 2e-5;
  n.load_noise = 2e-6;
  n.torque_std = 2e-3;
  n.seed = seed;
  return n;
}

void report(const Identification& id) {
  for (const auto& e : id.parameters)
    std::printf("  %-20s %12.6g +- %-10.3g %-10s %s %s\n", e.name.c_str(), e.value, e.std, e.unit.c_str(),
                e.identifiable ? "" : "NOT IDENTIFIABLE", e.note.c_str());
  std::printf("  fit: %.3f %% error, cond %.3g, %zu rows, resid %.3g, cutoff %.3g Hz, decimation %d, threshold %.3g\n",
              id.fit.relative_error_percent, id.fit.condition_number, id.fit.samples, id.fit.residual_std,
              id.preprocessing.cutoff_hz, id.preprocessing.decimation, id.preprocessing.velocity_threshold);
}

TEST(IdentifyTwoMass, Explore) {
  for (auto model : {lash::BacklashModel::deadzone, lash::BacklashModel::sigmoid}) {
    const auto pp = lash::test::test_actuator(model);
    const Plateaus plat({0.03, 0.06, 0.12, 0.25, 0.5, 1.0}, 1.0, 0.25);
    Noise nz = realistic();
    nz.motor_zero = 0.37;
    const Log log = lash::test::two_mass_log(pp, plat, 30.0, nz);
    TwoMassOptions o;
    o.gear_ratio = pp.N0;
    const Identification id = identify_two_mass(log, o);
    report(id);
    const auto sc = lash::test::baseline_scenario(pp, nz, 0.5, 0.25, 30.0);
    const auto res = lash::sim::simulate(sc);
    ASSERT_TRUE(res.ok());
    const Log log2 = lash::test::log_of(res, nz);
    const Identification id2 = identify_two_mass(log2, o);
    report(id2);
  }
}

}  // namespace
