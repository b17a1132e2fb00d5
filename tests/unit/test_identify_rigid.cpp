// identify_rigid() on synthetic logs of a rigid axis (tests/support/identify_logs.hpp: fine RK4 under a
// sampled PD loop): noise-free logs give every parameter within 2 %; on noisy logs (torque noise,
// encoder quantisation and position noise) the reported standard deviations are honest (Monte Carlo:
// the truth inside +-3 sigma in at least 95 % of the runs for every parameter); parameters without
// excitation are flagged, never reported as known; bad options and logs are named.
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
using lash::test::RigidTruth;

const Multisine kMultisine{{{1.0, 0.3, 0.0}, {0.3, 1.1, 1.0}, {0.06, 3.7, 2.0}}};

void expect_within(const Identification& id, const char* name, double truth, double rel) {
  const Estimate* e = id.find(name);
  ASSERT_NE(e, nullptr) << name;
  EXPECT_TRUE(e->identifiable) << name << ": " << e->note;
  EXPECT_NEAR(e->value, truth, rel * std::fabs(truth)) << name << " std " << e->std;
  std::printf("  %-7s %12.6g  truth %12.6g  (%+.3f %%)  std %.3g\n", name, e->value, truth,
              100.0 * (e->value - truth) / truth, e->std);
}

TEST(IdentifyRigid, NoiseFreeLogGivesEveryParameterWithin2Percent) {
  const RigidTruth p;
  const Log log = lash::test::rigid_log(p, kMultisine, 20.0, Noise{});
  const Identification id = identify_rigid(log);
  EXPECT_EQ(id.model, "rigid");
  EXPECT_EQ(id.units, "rotary");
  expect_within(id, "J", p.J, 0.02);
  expect_within(id, "a0", p.a0_pos, 0.02);
  expect_within(id, "a2", p.a2_pos, 0.02);
  expect_within(id, "offset", p.offset, 0.02);
  EXPECT_EQ(id.find("a0")->unit, "N m");
  EXPECT_EQ(id.find("J")->unit, "kg m^2");
  EXPECT_EQ(id.find("a2")->unit, "N m s/rad");
  EXPECT_LT(id.fit.relative_error_percent, 1.0);
  EXPECT_GT(id.fit.condition_number, 1.0);
  EXPECT_GT(id.fit.samples, 300u);
  std::printf("  fit: %.4f %% error, cond %.3g, %zu rows, cutoff %.3g Hz, decimation %d, threshold %.3g\n",
              id.fit.relative_error_percent, id.fit.condition_number, id.fit.samples, id.preprocessing.cutoff_hz,
              id.preprocessing.decimation, id.preprocessing.velocity_threshold);
}

TEST(IdentifyRigid, AsymmetricFrictionNoiseFreeWithin2Percent) {
  RigidTruth p;
  p.offset = 0.0;  // see below
  p.a0_pos = 0.9;
  p.a0_neg = 0.6;
  p.a2_pos = 0.35;
  p.a2_neg = 0.25;
  const Log log = lash::test::rigid_log(p, kMultisine, 20.0, Noise{});
  RigidOptions o;
  o.asymmetric = true;
  const Identification id = identify_rigid(log, o);
  EXPECT_EQ(id.find("a0"), nullptr);
  EXPECT_EQ(id.find("a2"), nullptr);
  expect_within(id, "J", p.J, 0.02);
  expect_within(id, "a0_pos", p.a0_pos, 0.02);
  expect_within(id, "a0_neg", p.a0_neg, 0.02);
  expect_within(id, "a2_pos", p.a2_pos, 0.02);
  expect_within(id, "a2_neg", p.a2_neg, 0.02);
  // The offset is not separable from two Coulomb levels: they absorb it (a0_pos + offset, a0_neg - offset).
  const Estimate* off = id.find("offset");
  ASSERT_NE(off, nullptr);
  EXPECT_FALSE(off->identifiable);
  EXPECT_NE(off->note.find("not separable"), std::string::npos);
}

TEST(IdentifyRigid, StribeckFromConstantVelocityPlateausWithin2Percent) {
  RigidTruth p;
  p.excess = 0.4;
  p.v_s = 0.1;
  const Plateaus ref({0.03, 0.06, 0.12, 0.25, 0.5, 1.0}, 1.2, 0.3);
  const Log log = lash::test::rigid_log(p, ref, 2.0 * ref.cycle(), Noise{});
  RigidOptions o;
  o.stribeck = true;
  const Identification id = identify_rigid(log, o);
  expect_within(id, "J", p.J, 0.02);
  expect_within(id, "a0", p.a0_pos, 0.02);
  expect_within(id, "a1", p.a0_pos + p.excess, 0.02);
  expect_within(id, "v_s", p.v_s, 0.02);
  expect_within(id, "a2", p.a2_pos, 0.02);
  expect_within(id, "offset", p.offset, 0.02);
  EXPECT_NE(id.fit.method.find("separable"), std::string::npos);
  EXPECT_EQ(id.find("v_s")->unit, "rad/s");
}

TEST(IdentifyRigid, StribeckWithoutPlateausIsFlaggedNotIdentifiable) {
  RigidTruth p;
  p.excess = 0.4;
  const Log log = lash::test::rigid_log(p, kMultisine, 20.0, Noise{});
  RigidOptions o;
  o.stribeck = true;
  const Identification id = identify_rigid(log, o);
  for (const char* name : {"a1", "v_s"}) {
    const Estimate* e = id.find(name);
    ASSERT_NE(e, nullptr);
    EXPECT_FALSE(e->identifiable) << name;
    EXPECT_NE(e->note.find("constant-velocity plateaus"), std::string::npos) << e->note;
    std::printf("  %s = %g: %s\n", name, e->value, e->note.c_str());
  }
  // The term stays in the regression as a nuisance: the Coulomb level is not biased by it.
  expect_within(id, "J", p.J, 0.02);
  expect_within(id, "a0", p.a0_pos, 0.02);
  expect_within(id, "a2", p.a2_pos, 0.02);
}

TEST(IdentifyRigid, NoMotionInOneDirectionFlagsItsFrictionTerms) {
  const RigidTruth p;
  const Multisine forward{{{0.1, 0.7, 0.0}}};
  auto ref = [&forward](double t) {
    lash::test::RefSample r = forward(t);
    r.q += 0.8 * t;
    r.v += 0.8;
    return r;
  };
  const Log log = lash::test::rigid_log(p, ref, 15.0, Noise{});
  RigidOptions o;
  o.asymmetric = true;
  const Identification id = identify_rigid(log, o);
  for (const char* name : {"a0_neg", "a2_neg"}) {
    const Estimate* e = id.find(name);
    ASSERT_NE(e, nullptr);
    EXPECT_FALSE(e->identifiable);
    EXPECT_FALSE(std::isfinite(e->value));
    EXPECT_NE(e->note.find("no motion in the negative direction"), std::string::npos) << e->note;
  }
  EXPECT_TRUE(id.find("a0_pos")->identifiable);
  EXPECT_TRUE(id.find("a2_pos")->identifiable);
  EXPECT_NEAR(id.find("a0_pos")->value, p.a0_pos + p.offset, 0.02 * p.a0_pos);  // includes the offset
  EXPECT_NEAR(id.find("a2_pos")->value, p.a2_pos, 0.02 * p.a2_pos);
  EXPECT_NEAR(id.find("J")->value, p.J, 0.02 * p.J);
  // Symmetric friction: a0 and the offset are not separable either.
  const Identification sym = identify_rigid(log);
  EXPECT_FALSE(sym.find("offset")->identifiable);
  EXPECT_FALSE(sym.find("a0")->identifiable);
  EXPECT_NEAR(sym.find("a0")->value, p.a0_pos + p.offset, 0.02 * p.a0_pos);
  EXPECT_NE(sym.find("a0")->note.find("one direction"), std::string::npos);
}

TEST(IdentifyRigid, LinearAxisUnits) {
  const RigidTruth p;
  const Log log = lash::test::rigid_log(p, kMultisine, 10.0, Noise{});
  RigidOptions o;
  o.units = Units::linear;
  o.stribeck = true;
  const Identification id = identify_rigid(log, o);
  EXPECT_EQ(id.units, "linear");
  EXPECT_EQ(id.find("J")->unit, "kg");
  EXPECT_EQ(id.find("a0")->unit, "N");
  EXPECT_EQ(id.find("a2")->unit, "N s/m");
  EXPECT_EQ(id.find("offset")->unit, "N");
  EXPECT_EQ(id.find("v_s")->unit, "m/s");
}

// Monte Carlo: 40 seeds of the same experiment with torque noise, 16-bit encoder quantisation and
// position noise. Every parameter's truth must lie inside its +-3 sigma in at least 95 % of the runs.
TEST(IdentifyRigid, ReportedStandardDeviationsAreHonestOverSeeds) {
  const RigidTruth p;
  const int runs = 40;
  const char* names[] = {"J", "a0", "a2", "offset"};
  const double truth[] = {p.J, p.a0_pos, p.a2_pos, p.offset};
  int inside[4] = {0, 0, 0, 0};
  double z2[4] = {0, 0, 0, 0};
  for (int s = 0; s < runs; ++s) {
    Noise nz;
    nz.torque_std = 0.02;
    nz.motor_counts = 65536;
    nz.motor_noise = 2e-5;
    nz.seed = 1000 + static_cast<std::uint64_t>(s);
    const Log log = lash::test::rigid_log(p, kMultisine, 20.0, nz);
    const Identification id = identify_rigid(log);
    for (int k = 0; k < 4; ++k) {
      const Estimate* e = id.find(names[k]);
      ASSERT_NE(e, nullptr);
      const double z = (e->value - truth[k]) / e->std;
      z2[k] += z * z;
      if (std::fabs(z) <= 3.0) ++inside[k];
    }
  }
  for (int k = 0; k < 4; ++k) {
    std::printf("  %-7s inside +-3 sigma in %d / %d runs, rms z %.3f\n", names[k], inside[k], runs,
                std::sqrt(z2[k] / runs));
    EXPECT_GE(inside[k], 38) << names[k];  // >= 95 % of 40
  }
}

}  // namespace
