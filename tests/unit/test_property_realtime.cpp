// Property test of RealtimeCompensator<T>::step (lash/realtime/compensator.hpp), float and double:
// seeded random sequences of measurements and references that mix plausible values with NaN, +-inf,
// huge and subnormal numbers, invalid flags and supplied velocities / accelerations. On every sample:
//   * the command is finite and |U| <= U_max (U_max drawn finite or infinite);
//   * the status is one of the enum's values, never not_configured after a successful reset;
//   * a non-finite reference gives invalid_reference; otherwise an unusable motor reading (flag or
//     non-finite) gives invalid_measurement;
//   * a fault status commands the safe command: 0 or the held previous command;
//   * saturated is set exactly when |U| was clipped, and then |U| = U_max.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "lash/realtime/compensator.hpp"

namespace {

using lash::CompensatorStatus;

template <typename T>
class PropertyRealtime : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(PropertyRealtime, Types);

/// A value for one input: mostly near `nominal`, sometimes one of the numbers that break naive code.
template <typename T>
T draw(std::mt19937_64& rng, T nominal, T spread) {
  using L = std::numeric_limits<T>;
  std::uniform_int_distribution<int> kind(0, 19);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (kind(rng)) {
    case 0: return L::quiet_NaN();
    case 1: return L::infinity();
    case 2: return -L::infinity();
    case 3: return static_cast<T>(u(rng)) * L::max();
    case 4: return L::denorm_min() * static_cast<T>(1 + (rng() % 100));
    case 5: return static_cast<T>(std::ldexp(u(rng), static_cast<int>(rng() % 200)));  // huge, finite
    case 6: return T(0);
    default: return nominal + spread * static_cast<T>(u(rng));
  }
}

bool is_fault(CompensatorStatus s) {
  return s == CompensatorStatus::invalid_measurement || s == CompensatorStatus::invalid_reference ||
         s == CompensatorStatus::numerical_fault;
}

TYPED_TEST(PropertyRealtime, AnyMeasurementGivesASafeFiniteBoundedCommand) {
  using T = TypeParam;
  std::mt19937_64 rng(20261223u + sizeof(T));
  constexpr int kCases = 3000;
  constexpr int kSteps = 64;
  int faults_seen = 0, ok_seen = 0, saturated_seen = 0;
  for (int c = 0; c < kCases; ++c) {
    lash::RealtimeParams<T> p;
    const bool limited = (rng() % 2) == 0;
    if (limited) p.U_max = T(1) + static_cast<T>(rng() % 300);
    p.on_invalid = (rng() % 2) ? lash::SafeCommand::hold : lash::SafeCommand::zero;
    p.max_hold_samples = static_cast<std::uint32_t>(rng() % 8);
    lash::RealtimeCompensator<T> comp;
    ASSERT_TRUE(comp.configure(p).ok());
    lash::Measurement<T> m0;
    m0.theta_s = T(-1.5);
    m0.theta_e = p.law.model.N0 * m0.theta_s;
    ASSERT_EQ(comp.reset(m0, {}), CompensatorStatus::ok);

    T theta_s = m0.theta_s;
    T prev_U = T(0);
    bool have_prev = false;
    for (int k = 0; k < kSteps; ++k) {
      // A slowly moving load, read through noisy, sometimes broken channels.
      theta_s += T(1e-3) * static_cast<T>(static_cast<int>(rng() % 3) - 1);
      lash::Measurement<T> m;
      m.theta_s = draw<T>(rng, theta_s, T(1e-3));
      m.theta_e = draw<T>(rng, p.law.model.N0 * theta_s, T(1e-2));
      m.theta_e_valid = (rng() % 16) != 0;
      m.theta_s_valid = (rng() % 16) != 0;
      m.has_dtheta_e = (rng() % 4) == 0;
      m.has_dtheta_s = (rng() % 4) == 0;
      m.has_ddtheta_s = (rng() % 4) == 0;
      m.dtheta_e = draw<T>(rng, T(0), T(1));
      m.dtheta_s = draw<T>(rng, T(0), T(0.1));
      m.ddtheta_s = draw<T>(rng, T(0), T(1));
      lash::ReferenceSample<T> ref;
      const bool odd_ref = (rng() % 8) == 0;
      ref.theta_sd = odd_ref ? draw<T>(rng, T(0), T(1)) : T(0);
      ref.dtheta_sd = odd_ref ? draw<T>(rng, T(0), T(1)) : T(0);
      ref.ddtheta_sd = odd_ref ? draw<T>(rng, T(0), T(1)) : T(0);

      lash::Command<T> cmd;
      comp.step(m, ref, cmd);
      SCOPED_TRACE(::testing::Message() << "case " << c << " step " << k << " theta_e " << m.theta_e << " theta_s "
                                        << m.theta_s << " ref " << ref.theta_sd);
      ASSERT_TRUE(std::isfinite(cmd.U)) << lash::to_string(cmd.status);
      if (limited) {
        ASSERT_LE(std::fabs(cmd.U), p.U_max);
        if (cmd.saturated) {
          ASSERT_EQ(std::fabs(cmd.U), p.U_max);
        }
      } else {
        ASSERT_FALSE(cmd.saturated);
      }
      ASSERT_LE(static_cast<int>(cmd.status), static_cast<int>(CompensatorStatus::numerical_fault));
      const bool ref_bad = !std::isfinite(ref.theta_sd) || !std::isfinite(ref.dtheta_sd) || !std::isfinite(ref.ddtheta_sd);
      const bool motor_bad = !m.theta_e_valid || !std::isfinite(m.theta_e);
      if (ref_bad) {
        ASSERT_EQ(cmd.status, CompensatorStatus::invalid_reference);
      } else if (motor_bad) {
        ASSERT_EQ(cmd.status, CompensatorStatus::invalid_measurement);
      }
      if (is_fault(cmd.status)) {
        ++faults_seen;
        ASSERT_TRUE(cmd.U == T(0) || (have_prev && cmd.U == prev_U)) << cmd.U << " after " << prev_U;
      } else {
        ok_seen += cmd.status == CompensatorStatus::ok;
        saturated_seen += cmd.status == CompensatorStatus::saturated;
      }
      prev_U = cmd.U;
      have_prev = true;
    }
  }
  // The draws reach every kind of outcome (the test exercises what it claims to).
  EXPECT_GT(faults_seen, kCases);
  EXPECT_GT(ok_seen, kCases);
  EXPECT_GT(saturated_seen, 10);
}

}  // namespace
