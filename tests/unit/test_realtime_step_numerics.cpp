// Numerics of RealtimeCompensator<T>::step (lash/realtime/compensator.hpp): subnormal flushing of the
// estimates and the controller state, and the finiteness test before anything is committed. The
// encoder velocity estimator's own tests: tests/unit/test_encoder_velocity_estimator.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "lash/realtime/compensator.hpp"

namespace {

using lash::CompensatorStatus;

template <typename T>
bool subnormal(T x) {
  return std::fpclassify(x) == FP_SUBNORMAL;
}

template <typename T>
class StepNumerics : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(StepNumerics, Types);

TYPED_TEST(StepNumerics, FlushSubnormal) {
  using T = TypeParam;
  using L = std::numeric_limits<T>;
  EXPECT_EQ(lash::flush_subnormal(L::denorm_min()), T(0));
  EXPECT_EQ(lash::flush_subnormal(-L::min() / T(2)), T(0));
  EXPECT_EQ(lash::flush_subnormal(L::min()), L::min());
  EXPECT_EQ(lash::flush_subnormal(-L::min()), -L::min());
  EXPECT_EQ(lash::flush_subnormal(T(1e-30)), T(1e-30));
  EXPECT_EQ(lash::flush_subnormal(L::infinity()), L::infinity());
  EXPECT_TRUE(std::isnan(lash::flush_subnormal(L::quiet_NaN())));
}

// A load at rest with a constant (quantised) position reading: the tracking loop's velocity estimate
// decays geometrically. Without the flush it would reach and stay in the subnormal range (float: after
// ~500 samples), which carries no information and is slow on x86 (docs/performance.md).
TYPED_TEST(StepNumerics, NoSubnormalsAtRest) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  lash::RealtimeCompensator<T> c;
  ASSERT_TRUE(c.configure(p).ok());
  lash::Measurement<T> m;
  m.theta_s = T(0.25);
  m.theta_e = p.law.model.N0 * m.theta_s + T(0.01);
  m.has_dtheta_s = m.has_dtheta_e = true;
  m.dtheta_s = T(1e-3);  // reset velocity only (velocity source: estimated)
  m.dtheta_e = T(0.059);
  ASSERT_EQ(c.reset(m, {}), CompensatorStatus::ok);
  m.has_dtheta_s = m.has_dtheta_e = false;
  int subnormal_samples = 0;
  for (int k = 0; k < 5000; ++k) {
    const auto cmd = c.step(m, {});
    ASSERT_TRUE(cmd.status == CompensatorStatus::ok) << k;
    bool any = subnormal(cmd.diag.dtheta_s) || subnormal(cmd.diag.dtheta_e) || subnormal(cmd.diag.ddtheta_s) ||
               subnormal(cmd.diag.law.de_s) || subnormal(cmd.diag.law.dde_s) || subnormal(cmd.U);
    for (T x : c.state()) any = any || subnormal(x);
    subnormal_samples += any ? 1 : 0;
  }
  EXPECT_EQ(subnormal_samples, 0);
  // At rest the estimates are exactly zero, not merely tiny.
  const auto cmd = c.step(m, {});
  EXPECT_EQ(cmd.diag.dtheta_s_est, T(0));
  EXPECT_EQ(cmd.diag.dtheta_e_est, T(0));
  EXPECT_TRUE(std::isfinite(cmd.U));
}

// A non-finite measured acceleration is replaced by the estimate (flagged); an overflow inside the law
// (a finite but absurd load reading) is a numerical_fault with nothing committed.
TYPED_TEST(StepNumerics, NonfiniteAccelerationAndLawOverflow) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.acceleration = lash::SignalSource::measured;
  lash::RealtimeCompensator<T> c;
  ASSERT_TRUE(c.configure(p).ok());
  lash::Measurement<T> m;
  m.theta_s = T(0.1);
  m.theta_e = p.law.model.N0 * m.theta_s;
  ASSERT_EQ(c.reset(m, {}), CompensatorStatus::ok);
  m.has_ddtheta_s = true;
  m.ddtheta_s = std::numeric_limits<T>::quiet_NaN();
  const auto cmd = c.step(m, {});  // non-finite measured acceleration: flagged, estimate used instead
  EXPECT_TRUE(cmd.diag.faults & lash::fault::accel_nonfinite);
  EXPECT_EQ(cmd.status, CompensatorStatus::ok);
  EXPECT_TRUE(std::isfinite(cmd.U));
  const auto state = c.state();
  m.ddtheta_s = T(0);
  m.theta_s = std::numeric_limits<T>::max() / T(4);
  const auto cf = c.step(m, {});
  EXPECT_EQ(cf.status, CompensatorStatus::numerical_fault);
  EXPECT_TRUE(cf.diag.faults & lash::fault::output_nonfinite);
  EXPECT_TRUE(std::isfinite(cf.U));
  EXPECT_TRUE(c.state() == state);
}

}  // namespace
