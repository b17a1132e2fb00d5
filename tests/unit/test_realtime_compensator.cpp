// RealtimeCompensator<T> (lash/realtime/compensator.hpp): the real-time contract (no heap,
// noexcept, bounded), every status path, bumpless reset, float and double, and agreement with the
// continuous-time CompensatingController on the same trajectory.
//
// Allocation counting: tests/support/allocation_counter.hpp replaces the global operator new/delete
// (all forms) and interposes malloc/calloc/realloc/free for this executable; a CountingScope counts
// every allocation made while it lives. No Eigen is used by the compensator: the header is included before anything
// else and the test checks that it did not pull Eigen in (so no EIGEN_RUNTIME_NO_MALLOC guard is
// needed around step(); if it ever does, that check fails and points here).
#include "lash/realtime/compensator.hpp"
#if defined(EIGEN_WORLD_VERSION) || defined(EIGEN_CORE_H)
#error "realtime_compensator.hpp includes Eigen: add an Eigen::internal::set_is_malloc_allowed(false) guard"
#endif

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "lash/model/plant.hpp"
#include "lash/sim/closed_loop.hpp"

// Allocation counting (replaces operator new / malloc for this executable).
#include "support/allocation_counter.hpp"
using lash::test_support::CountingScope;

namespace {

using lash::CompensatorStatus;

// ---------------------------------------------------------------------------------------------------
// Real-time contract at compile time.
static_assert(noexcept(std::declval<lash::RealtimeCompensator<float>&>().step(
                  std::declval<const lash::Measurement<float>&>(), std::declval<const lash::ReferenceSample<float>&>())));
static_assert(noexcept(std::declval<lash::RealtimeCompensator<double>&>().step(
                  std::declval<const lash::Measurement<double>&>(), std::declval<const lash::ReferenceSample<double>&>())));
static_assert(noexcept(std::declval<lash::RealtimeCompensator<double>&>().reset(
    std::declval<const lash::Measurement<double>&>(), std::declval<const lash::ReferenceSample<double>&>())));
static_assert(noexcept(std::declval<lash::RealtimeCompensator<float>&>().configure(
    std::declval<const lash::RealtimeParams<float>&>())));
static_assert(std::is_trivially_copyable_v<lash::Command<float>>);
static_assert(std::is_trivially_copyable_v<lash::Measurement<double>>);

template <typename T>
lash::Measurement<T> at_rest(T theta_s, T deflection) {
  lash::Measurement<T> m;
  m.theta_s = theta_s;
  m.theta_e = T(59) * theta_s + deflection;
  return m;
}

template <typename T>
lash::ReferenceSample<T> sine_ref(T t) {
  lash::ReferenceParams<T> r;  // 0.5 sin(0.2 pi t)
  return lash::sample_reference(r, t);
}

template <typename T>
std::string message(const lash::ConfigureResult& r) {
  char buf[256];
  r.format(buf, sizeof buf);
  return buf;
}

template <typename T>
class RealtimeTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(RealtimeTyped, Scalars);

// Tolerance on a torque of order 100 N m: float carries ~7 digits.
template <typename T>
constexpr T torque_tol() {
  return std::is_same_v<T, float> ? T(2e-3) : T(1e-9);
}

// ---------------------------------------------------------------------------------------------------
TYPED_TEST(RealtimeTyped, NotConfiguredGivesZeroTorqueAndStatus) {
  using T = TypeParam;
  lash::RealtimeCompensator<T> c;
  EXPECT_FALSE(c.configured());
  const auto cmd = c.step(at_rest<T>(T(0.1), T(0)), lash::ReferenceSample<T>{});
  EXPECT_EQ(cmd.status, CompensatorStatus::not_configured);
  EXPECT_EQ(cmd.U, T(0));
  EXPECT_EQ(c.reset(at_rest<T>(T(0), T(0))), CompensatorStatus::not_configured);
  EXPECT_STREQ(lash::to_string(cmd.status), "not_configured");
}

TYPED_TEST(RealtimeTyped, InvalidParamsAreReportedAsFieldReasonValue) {
  using T = TypeParam;
  lash::RealtimeCompensator<T> c;
  {
    lash::RealtimeParams<T> p;
    p.sample_period = T(-0.001);
    const auto r = c.configure(p);
    ASSERT_FALSE(r.ok());
    // float prints its own value of -0.001 (-0.0010000000475); the double case is checked below.
    EXPECT_EQ(message<T>(r).rfind("sample_period: must be finite and > 0 (got -0.001", 0), 0u) << message<T>(r);
  }
  {
    lash::RealtimeParams<T> p;
    p.law.gains.KP1 = T(-2);
    EXPECT_EQ(message<T>(c.configure(p)), "law.gains.KP1: must be finite and >= 0 (got -2)");
  }
  {
    lash::RealtimeParams<T> p;
    p.load_filter.bandwidth = T(5000);  // 5 rad/ms at 1 kHz: the tracking loop is unstable
    const std::string s = message<T>(c.configure(p));
    EXPECT_EQ(s.rfind("load_filter.bandwidth: is too high for the sample period", 0), 0u) << s;
    EXPECT_NE(s.find("(got 5000)"), std::string::npos) << s;
  }
  {
    lash::RealtimeParams<T> p;
    p.motor_filter.kind = lash::VelocityFilterKind::dirty_derivative;
    p.motor_filter.bandwidth = T(2000);
    EXPECT_EQ(message<T>(c.configure(p)),
              "motor_filter.bandwidth: must satisfy bandwidth * sample_period <= 1 (got 2000)");
  }
  {
    lash::RealtimeParams<T> p;
    p.U_max = T(0);
    EXPECT_EQ(message<T>(c.configure(p)), "U_max: must be > 0 (infinity = no limit) (got 0)");
  }
  {
    lash::RealtimeParams<T> p;
    p.max_jump_s = T(-1);
    EXPECT_EQ(message<T>(c.configure(p)), "max_jump_s: must be > 0 (infinity = off) (got -1)");
  }
  {
    lash::RealtimeParams<T> p;
    p.sample_period = T(0.2);  // j Ts = 10 * 0.2 = 2: Euler on the friction observer would oscillate
    p.motor_filter.bandwidth = p.load_filter.bandwidth = T(1);
    EXPECT_EQ(message<T>(c.configure(p)).rfind(
                  "sample_period: too long for the friction observer (needs lambda / v_s * Ts <= 1) (got 0.2", 0),
              0u)
        << message<T>(c.configure(p));
  }
  {
    lash::RealtimeParams<T> p;  // acceleration = estimated: the law's dirty derivative (omega_a = 200)
    p.sample_period = T(0.01);  // omega_a Ts = 2
    p.motor_filter.bandwidth = p.load_filter.bandwidth = T(20);
    EXPECT_EQ(message<T>(c.configure(p)).rfind("sample_period: too long for the acceleration filter", 0), 0u);
  }
  // A failed configure leaves the compensator unconfigured.
  EXPECT_FALSE(c.configured());
  EXPECT_EQ(c.step(at_rest<T>(T(0), T(0)), {}).status, CompensatorStatus::not_configured);
  lash::RealtimeParams<T> ok;
  EXPECT_TRUE(c.configure(ok).ok());
  EXPECT_EQ(message<T>(c.configure(ok)), "ok");
}

// The double-typed message prints -0.001 exactly; the float one its float value. Check double here.
TEST(RealtimeParamsMessage, DoubleValueIsPrintedLikeConfigError) {
  lash::RealtimeCompensator<double> c;
  lash::RealtimeParams<double> p;
  p.sample_period = -0.001;
  EXPECT_EQ(message<double>(c.configure(p)), "sample_period: must be finite and > 0 (got -0.001)");
}

// reset() then step() on the same state: the first command is the steady command for that state
// (the law evaluated with the filters at rest: z_f = z_d, dz_f = 0, velocities 0), and the following
// commands move only by the slow observer integration (mu_hat' ~ k0 |e_s| ~ 0.1/s).
TYPED_TEST(RealtimeTyped, ResetGivesNoTorqueJump) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  lash::RealtimeCompensator<T> c;
  ASSERT_TRUE(c.configure(p).ok());
  const auto m = at_rest<T>(T(-1.5707963), T(0.3));
  const lash::ReferenceSample<T> ref{};
  ASSERT_EQ(c.reset(m, ref), CompensatorStatus::ok);

  // Expected: the continuous law at its initial state with zero velocities.
  const lash::CompensatingController<T> law(p.law);
  lash::ControllerInput<T> in;
  in.theta_e = m.theta_e;
  in.theta_s = m.theta_s;
  const auto x0 = law.initial_state(in, ref);
  lash::ControllerOutput<T> out;
  typename lash::CompensatingController<T>::State dx{};
  law.evaluate(x0, in, ref, out, dx);
  ASSERT_GT(std::fabs(out.U), T(50));  // a large steady command (~108 N m), not a trivial zero

  const auto first = c.step(m, ref);
  EXPECT_EQ(first.status, CompensatorStatus::ok);
  EXPECT_NEAR(first.U, out.U, torque_tol<T>() * std::fabs(out.U));
  EXPECT_NEAR(first.diag.dtheta_e, T(0), T(1e-6));
  EXPECT_NEAR(first.diag.law.ddz_f, T(0), T(1e-3));
  // Afterwards U moves only by the observers' integration: mu_hat' = -k0 e_s = 0.098/s changes F_hat
  // by G * 0.098 * Ts = 1.6e-3 N m per sample, which reaches U with gain ~ 1 + Jm wf^2 / K = 40 (through
  // z_f''): <= 0.07 N m per sample, smooth (second difference tiny), against a 108 N m command.
  T prev = first.U, prev_d = T(0);
  for (int k = 0; k < 20; ++k) {
    const auto cmd = c.step(m, ref);
    const T d = cmd.U - prev;
    EXPECT_LT(std::fabs(d), T(0.08)) << "step " << k;
    if (k > 0) {
      EXPECT_LT(std::fabs(d - prev_d), T(0.01)) << "step " << k;
    }
    prev = cmd.U;
    prev_d = d;
  }
  // Without observers nothing integrates: the command is constant from the first sample on.
  lash::RealtimeParams<T> po;
  po.law.mode = lash::ControllerMode::observers_off;
  lash::RealtimeCompensator<T> o;
  ASSERT_TRUE(o.configure(po).ok());
  ASSERT_EQ(o.reset(m, ref), CompensatorStatus::ok);
  const T u0 = o.step(m, ref).U;
  EXPECT_GT(std::fabs(u0), T(50));
  for (int k = 0; k < 100; ++k) ASSERT_NEAR(o.step(m, ref).U, u0, torque_tol<T>() * std::fabs(u0)) << k;
}

// Bumpless also when moving: reset with measured velocities, first command = law at those velocities.
TYPED_TEST(RealtimeTyped, ResetWithMeasuredVelocities) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.velocity = lash::SignalSource::measured;
  lash::RealtimeCompensator<T> c;
  ASSERT_TRUE(c.configure(p).ok());
  auto m = at_rest<T>(T(0.2), T(0.05));
  m.dtheta_s = T(0.3);
  m.dtheta_e = T(59) * T(0.3);
  m.has_dtheta_e = m.has_dtheta_s = true;
  p.acceleration = lash::SignalSource::measured;
  m.ddtheta_s = T(0);
  m.has_ddtheta_s = true;
  const auto ref = sine_ref<T>(T(0.4));
  ASSERT_EQ(c.reset(m, ref), CompensatorStatus::ok);
  const lash::CompensatingController<T> law(p.law);
  lash::ControllerInput<T> in{m.theta_e, m.dtheta_e, m.theta_s, m.dtheta_s, T(0)};
  const auto x0 = law.initial_state(in, ref);
  lash::ControllerOutput<T> out;
  typename lash::CompensatingController<T>::State dx{};
  law.evaluate(x0, in, ref, out, dx);
  const auto first = c.step(m, ref);
  EXPECT_NEAR(first.U, out.U, torque_tol<T>() * (T(1) + std::fabs(out.U)));
}

// Bumpless transfer from another controller: the first command equals the torque that controller
// was applying; the difference to the steady command then moves smoothly with the z_d filter
// (omega_f = 200 rad/s: it rises to ~1.2x within 3 ms as z_f' builds up, then decays, < 1 % at 50 ms).
// Smooth means at most 0.2x the transfer per 1 ms sample (a jump would be 1x in one sample).
TYPED_TEST(RealtimeTyped, BumplessTransferFromAnotherController) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.law.mode = lash::ControllerMode::observers_off;  // no observer drift: the steady command is constant
  lash::RealtimeCompensator<T> ref_c, c;
  ASSERT_TRUE(ref_c.configure(p).ok());
  ASSERT_TRUE(c.configure(p).ok());
  const auto m = at_rest<T>(T(-0.5), T(0.2));
  ASSERT_EQ(ref_c.reset(m, {}), CompensatorStatus::ok);
  const T steady = ref_c.step(m, {}).U;
  const T U_other = steady + T(20);  // e.g. a PD that was holding the axis
  ASSERT_EQ(c.reset(m, {}, U_other), CompensatorStatus::ok);
  EXPECT_EQ(c.last_command(), U_other);
  const auto first = c.step(m, {});
  EXPECT_NEAR(first.U, U_other, T(1e-3) * (T(1) + std::fabs(U_other)));
  T U = first.U;
  for (int k = 1; k < 50; ++k) {
    const T next = c.step(m, {}).U;
    ASSERT_LE(std::fabs(next - U), T(0.2) * T(20)) << k;
    ASSERT_LE(next - steady, T(1.3) * T(20)) << k;
    ASSERT_GE(next - steady, -T(0.1) * T(20)) << k;
    U = next;
  }
  EXPECT_NEAR(U, steady, T(0.01) * T(20));
  // pure_pd: z_f is unused, plain reset.
  lash::RealtimeParams<T> pp;
  pp.law.mode = lash::ControllerMode::pure_pd;
  lash::RealtimeCompensator<T> d;
  ASSERT_TRUE(d.configure(pp).ok());
  EXPECT_EQ(d.reset(m, {}, U_other), CompensatorStatus::ok);
}

TYPED_TEST(RealtimeTyped, FirstStepWithoutResetStartsBumplessly) {
  using T = TypeParam;
  lash::RealtimeCompensator<T> a, b;
  ASSERT_TRUE(a.configure({}).ok());
  ASSERT_TRUE(b.configure({}).ok());
  const auto m = at_rest<T>(T(-0.7), T(0.1));
  ASSERT_EQ(b.reset(m, {}), CompensatorStatus::ok);
  const auto ca = a.step(m, {});
  const auto cb = b.step(m, {});
  EXPECT_TRUE(a.initialised());
  EXPECT_EQ(ca.status, CompensatorStatus::ok);
  EXPECT_EQ(ca.U, cb.U);
}

/// A compensator running on a moving measurement, for the fault tests.
template <typename T>
struct Running {
  lash::RealtimeCompensator<T> c;
  T t = T(0);
  lash::Command<T> last{};
  explicit Running(const lash::RealtimeParams<T>& p = {}) {
    EXPECT_TRUE(c.configure(p).ok());
    for (int k = 0; k < 200; ++k) last = c.step(meas(), ref()), t += p.sample_period;
  }
  lash::Measurement<T> meas() const {
    lash::Measurement<T> m;
    m.theta_s = T(0.45) * std::sin(T(0.628) * t);
    m.theta_e = T(59) * m.theta_s + T(0.2);
    return m;
  }
  lash::ReferenceSample<T> ref() const { return sine_ref<T>(t); }
};

TYPED_TEST(RealtimeTyped, NanMotorReadingHoldsTheCommandAndKeepsTheState) {
  using T = TypeParam;
  Running<T> r;
  ASSERT_EQ(r.last.status, CompensatorStatus::ok);
  const auto state = r.c.state();
  auto m = r.meas();
  m.theta_e = std::numeric_limits<T>::quiet_NaN();
  const auto cmd = r.c.step(m, r.ref());
  EXPECT_EQ(cmd.status, CompensatorStatus::invalid_measurement);
  EXPECT_EQ(cmd.U, r.last.U);  // hold (default)
  EXPECT_TRUE(cmd.diag.faults & lash::fault::motor_nonfinite);
  EXPECT_TRUE(r.c.state() == state);  // not poisoned
  r.t += T(1e-3);
  m = r.meas();
  m.theta_e_valid = false;
  const auto cmd2 = r.c.step(m, r.ref());
  EXPECT_EQ(cmd2.status, CompensatorStatus::invalid_measurement);
  EXPECT_TRUE(cmd2.diag.faults & lash::fault::motor_flag);
  EXPECT_TRUE(std::isfinite(cmd2.U));
  // Recovery: a good sample gives ok and a finite command close to the last one.
  r.t += T(1e-3);
  const auto cmd3 = r.c.step(r.meas(), r.ref());
  EXPECT_EQ(cmd3.status, CompensatorStatus::ok);
  EXPECT_LT(std::fabs(cmd3.U - r.last.U), T(1));
}

TYPED_TEST(RealtimeTyped, HoldExpiresToZeroAndZeroPolicy) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.max_hold_samples = 5;
  Running<T> r(p);
  auto m = r.meas();
  m.theta_e_valid = false;
  for (int k = 0; k < 5; ++k) EXPECT_EQ(r.c.step(m, r.ref()).U, r.last.U);
  const auto expired = r.c.step(m, r.ref());
  EXPECT_EQ(expired.U, T(0));
  EXPECT_TRUE(expired.diag.faults & lash::fault::hold_expired);

  lash::RealtimeParams<T> pz;
  pz.on_invalid = lash::SafeCommand::zero;
  Running<T> z(pz);
  auto mz = z.meas();
  mz.theta_e = std::numeric_limits<T>::infinity();
  const auto cz = z.c.step(mz, z.ref());
  EXPECT_EQ(cz.status, CompensatorStatus::invalid_measurement);
  EXPECT_EQ(cz.U, T(0));
}

TYPED_TEST(RealtimeTyped, ImplausibleJumpsAreRejected) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.max_jump_e = T(0.5);   // motor moves ~0.02 rad per ms here
  p.max_jump_s = T(0.01);
  Running<T> r(p);
  ASSERT_EQ(r.last.status, CompensatorStatus::ok);
  const auto state = r.c.state();
  auto m = r.meas();
  m.theta_e += T(3);
  const auto ce = r.c.step(m, r.ref());
  EXPECT_EQ(ce.status, CompensatorStatus::invalid_measurement);
  EXPECT_TRUE(ce.diag.faults & lash::fault::motor_jump);
  EXPECT_TRUE(r.c.state() == state);
  m = r.meas();
  m.theta_s += T(0.3);
  const auto cs = r.c.step(m, r.ref());
  EXPECT_EQ(cs.status, CompensatorStatus::load_encoder_lost);
  EXPECT_TRUE(cs.diag.faults & lash::fault::load_jump);
  EXPECT_TRUE(std::isfinite(cs.U));
  // The genuine reading is accepted again.
  EXPECT_EQ(r.c.step(r.meas(), r.ref()).status, CompensatorStatus::ok);
}

// The plausibility test is on the innovation (reading - prediction), not on the raw increment: a
// motor spinning at 800 rad/s (0.8 rad per sample, above max_jump_e = 0.5) is accepted once its
// velocity is known, and a start with an unknown velocity cannot lock the encoder out for good.
TYPED_TEST(RealtimeTyped, FastSmoothMotionIsPlausible) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.max_jump_e = T(0.5);
  p.law.mode = lash::ControllerMode::observers_off;
  lash::RealtimeCompensator<T> c;
  ASSERT_TRUE(c.configure(p).ok());
  auto at = [](int k) {
    lash::Measurement<T> m;
    m.theta_s = T(0.01) * T(k) * T(1e-3);
    m.theta_e = T(800) * T(k) * T(1e-3);
    return m;
  };
  // Known velocity at reset: every sample is plausible.
  auto m0 = at(0);
  m0.dtheta_e = T(800);
  m0.has_dtheta_e = true;
  ASSERT_EQ(c.reset(m0, {}), CompensatorStatus::ok);
  for (int k = 1; k < 50; ++k) ASSERT_NE(c.step(at(k), {}).status, CompensatorStatus::invalid_measurement) << k;
  // Unknown velocity at reset: rejected at first, then accepted (re-seeded) after the lockout gap.
  lash::RealtimeCompensator<T> u;
  ASSERT_TRUE(u.configure(p).ok());
  ASSERT_EQ(u.reset(at(0), {}), CompensatorStatus::ok);
  int rejected = 0, k = 1;
  bool resynced = false;
  for (; k < 40; ++k) {
    const auto cmd = u.step(at(k), {});
    if (cmd.status == CompensatorStatus::invalid_measurement) {
      ++rejected;
      EXPECT_TRUE(cmd.diag.faults & lash::fault::motor_jump);
    } else {
      resynced = resynced || (cmd.diag.faults & lash::fault::motor_resync);
      if (rejected > 0) break;
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_LE(rejected, 9);
  EXPECT_TRUE(resynced);
  const auto after = u.step(at(k + 1), {});
  EXPECT_NE(after.status, CompensatorStatus::invalid_measurement);
  EXPECT_NEAR(after.diag.dtheta_e_est, T(800), T(1));
}

TYPED_TEST(RealtimeTyped, LostLoadEncoderDegradesGracefully) {
  using T = TypeParam;
  Running<T> r;
  const auto before = r.c.state();
  auto m = r.meas();
  m.theta_s_valid = false;
  m.theta_s = T(123);  // garbage next to a false flag must not be read
  const auto c1 = r.c.step(m, r.ref());
  EXPECT_EQ(c1.status, CompensatorStatus::load_encoder_lost);
  EXPECT_TRUE(c1.diag.faults & lash::fault::load_flag);
  EXPECT_TRUE(c1.diag.mu_frozen && c1.diag.j0_frozen);
  // Dead reckoning: theta_s = last + Ts v, velocity held: bumpless at the loss.
  EXPECT_NEAR(c1.diag.theta_s, T(0.45) * std::sin(T(0.628) * r.t), T(1e-4));
  EXPECT_EQ(c1.diag.dtheta_s, r.last.diag.dtheta_s);
  EXPECT_LT(std::fabs(c1.U - r.last.U), T(0.5));
  T U_prev = c1.U;
  for (int k = 0; k < 500; ++k) {
    r.t += T(1e-3);
    m = r.meas();
    m.theta_s = std::numeric_limits<T>::quiet_NaN();
    const auto ck = r.c.step(m, r.ref());
    ASSERT_EQ(ck.status, CompensatorStatus::load_encoder_lost);
    ASSERT_TRUE(std::isfinite(ck.U));
    ASSERT_TRUE(ck.diag.faults & lash::fault::load_nonfinite);
    ASSERT_LT(std::fabs(ck.U - U_prev), T(1)) << k;  // smooth: the inner loop keeps running
    U_prev = ck.U;
  }
  EXPECT_EQ(r.c.state()[lash::ControllerIndex::mu_hat], before[lash::ControllerIndex::mu_hat]);
  EXPECT_EQ(r.c.state()[lash::ControllerIndex::j0_hat], before[lash::ControllerIndex::j0_hat]);
  r.t += T(1e-3);
  const auto back = r.c.step(r.meas(), r.ref());
  EXPECT_EQ(back.status, CompensatorStatus::ok);
  // Re-seeded after the long gap: the velocity is the mean over the gap, close to the true one.
  EXPECT_NEAR(back.diag.dtheta_s, T(0.45) * T(0.628) * std::cos(T(0.628) * r.t), T(0.05));
  EXPECT_TRUE(std::isfinite(back.U));

  // hold and zero policies.
  lash::RealtimeParams<T> ph;
  ph.on_load_lost = lash::LoadLossPolicy::hold;
  Running<T> h(ph);
  auto mh = h.meas();
  mh.theta_s_valid = false;
  const auto ch = h.c.step(mh, h.ref());
  EXPECT_EQ(ch.status, CompensatorStatus::load_encoder_lost);
  EXPECT_EQ(ch.U, h.last.U);
  lash::RealtimeParams<T> pz;
  pz.on_load_lost = lash::LoadLossPolicy::zero;
  Running<T> z(pz);
  auto mz = z.meas();
  mz.theta_s_valid = false;
  EXPECT_EQ(z.c.step(mz, z.ref()).U, T(0));
}

TYPED_TEST(RealtimeTyped, InvalidReferenceAndNumericalFault) {
  using T = TypeParam;
  Running<T> r;
  auto ref = r.ref();
  ref.ddtheta_sd = std::numeric_limits<T>::quiet_NaN();
  const auto state = r.c.state();
  const auto ci = r.c.step(r.meas(), ref);
  EXPECT_EQ(ci.status, CompensatorStatus::invalid_reference);
  EXPECT_EQ(ci.U, r.last.U);
  EXPECT_TRUE(ci.diag.faults & lash::fault::reference_nonfinite);
  // A finite but absurd reading overflows the law: numerical_fault, finite safe command, state kept.
  auto m = r.meas();
  m.theta_e = std::numeric_limits<T>::max() / T(4);
  const auto cn = r.c.step(m, r.ref());
  EXPECT_EQ(cn.status, CompensatorStatus::numerical_fault);
  EXPECT_TRUE(std::isfinite(cn.U));
  EXPECT_TRUE(cn.diag.faults & lash::fault::output_nonfinite);
  EXPECT_TRUE(r.c.state() == state);
  EXPECT_EQ(r.c.step(r.meas(), r.ref()).status, CompensatorStatus::ok);
}

// step() does not test the reference up front: a non-finite component makes U non-finite and the
// final probe reports it. Every component, every non-finite value, every controller mode (also with
// zero outer-loop gains, where inf * 0 = NaN), and the precedence over a rejected reading: always
// invalid_reference with exactly fault::reference_nonfinite, the last command held, no state change,
// both estimators skip the sample (the next good sample gives exactly what it gives after a skip).
TYPED_TEST(RealtimeTyped, NonfiniteReferenceIsInvalidReferenceOnEveryPath) {
  using T = TypeParam;
  using L = std::numeric_limits<T>;
  for (const lash::ControllerMode mode :
       {lash::ControllerMode::compensated, lash::ControllerMode::observers_off, lash::ControllerMode::pure_pd}) {
    for (const bool zero_outer : {false, true}) {
      lash::RealtimeParams<T> p;
      p.law.mode = mode;
      if (zero_outer) p.law.gains.KP2 = p.law.gains.KD2 = T(0);
      for (int comp = 0; comp < 3; ++comp) {
        for (const T bad : {L::infinity(), -L::infinity(), L::quiet_NaN()}) {
          // 0: good readings; 1: motor unusable; 2: load lost (hold); 3: load lost (dead reckoning).
          for (int reading = 0; reading < 4; ++reading) {
            lash::RealtimeParams<T> q = p;
            if (reading == 2) q.on_load_lost = lash::LoadLossPolicy::hold;
            Running<T> r(q), twin(q);
            ASSERT_EQ(r.last.status, CompensatorStatus::ok);
            auto ref = r.ref();
            (comp == 0 ? ref.theta_sd : comp == 1 ? ref.dtheta_sd : ref.ddtheta_sd) = bad;
            auto m = r.meas();
            if (reading == 1) m.theta_e_valid = false;
            if (reading >= 2) m.theta_s_valid = false;
            const auto state = r.c.state();
            const auto cmd = r.c.step(m, ref);
            const std::string where = "mode " + std::to_string(static_cast<int>(mode)) + " zero_outer " +
                                      std::to_string(zero_outer) + " component " + std::to_string(comp) +
                                      " reading " + std::to_string(reading);
            EXPECT_EQ(cmd.status, CompensatorStatus::invalid_reference) << where;
            EXPECT_EQ(cmd.diag.faults, lash::fault::reference_nonfinite) << where;
            EXPECT_EQ(cmd.U, r.last.U) << where;
            EXPECT_TRUE(r.c.state() == state) << where;
            // Skipped by both estimators: the same as a sample with the motor reading missing.
            auto m_missing = twin.meas();
            m_missing.theta_e_valid = false;
            (void)twin.c.step(m_missing, twin.ref());
            r.t += T(1e-3);
            twin.t += T(1e-3);
            const auto next = r.c.step(r.meas(), r.ref());
            const auto next_twin = twin.c.step(twin.meas(), twin.ref());
            EXPECT_EQ(next.status, CompensatorStatus::ok) << where;
            EXPECT_EQ(next.U, next_twin.U) << where;
            EXPECT_TRUE(r.c.state() == twin.c.state()) << where;
          }
        }
      }
    }
  }
}

// Regulation from -pi/2 (docs/model.md §7.2): the initial command is ~108 N m. With U_max = 20 N m the command
// saturates; mu_hat' > 0 there (it would raise U further), so mu_hat must not integrate while
// saturated, whereas without the limit it grows.
TYPED_TEST(RealtimeTyped, SaturationWithAntiWindup) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.U_max = T(20);
  lash::RealtimeParams<T> pf;  // no limit
  lash::RealtimeCompensator<T> c, f;
  ASSERT_TRUE(c.configure(p).ok());
  ASSERT_TRUE(f.configure(pf).ok());
  const auto m = at_rest<T>(T(-1.5707963), T(0));
  int saturated = 0;
  for (int k = 0; k < 300; ++k) {
    const auto cmd = c.step(m, {});
    f.step(m, {});
    ASSERT_LE(std::fabs(cmd.U), T(20));
    if (cmd.status == CompensatorStatus::saturated) {
      ++saturated;
      EXPECT_TRUE(cmd.saturated);
      EXPECT_EQ(cmd.U, T(20));
      EXPECT_GT(cmd.diag.law.U, T(20));
      EXPECT_TRUE(cmd.diag.mu_frozen);
    }
  }
  EXPECT_EQ(saturated, 300);
  EXPECT_EQ(c.state()[lash::ControllerIndex::mu_hat], T(0));
  EXPECT_GT(f.state()[lash::ControllerIndex::mu_hat], T(0.005));  // 0.3 s * ~0.03/s
  // Saturated in the other direction, an observer rate that lowers U is still integrated.
  lash::RealtimeCompensator<T> n;
  ASSERT_TRUE(n.configure(p).ok());
  const auto mn = at_rest<T>(T(1.5707963), T(0));
  const auto cn = n.step(mn, {});
  EXPECT_EQ(cn.U, T(-20));
  EXPECT_TRUE(cn.diag.mu_frozen);  // mu_hat' < 0 lowers U further: frozen
}

TYPED_TEST(RealtimeTyped, LoadAccelerationSources) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.acceleration = lash::SignalSource::measured;
  Running<T> r(p);
  auto m = r.meas();
  m.ddtheta_s = T(0.7);
  m.has_ddtheta_s = true;
  EXPECT_EQ(r.c.step(m, r.ref()).diag.ddtheta_s, T(0.7));
  m.ddtheta_s = std::numeric_limits<T>::quiet_NaN();
  const auto c = r.c.step(m, r.ref());
  EXPECT_EQ(c.status, CompensatorStatus::ok);
  EXPECT_TRUE(c.diag.faults & lash::fault::accel_nonfinite);
  EXPECT_TRUE(std::isfinite(c.U));
}

// The compensator discretises the z_d filter with zoh_second_order(omega_f, zeta, Ts) (checked against
// closed forms in tests/unit/test_zoh.cpp).
TEST(RealtimeDiscretisation, ZdFilterUsesTheZoh) {
  lash::RealtimeParams<double> p;
  p.law.filters.omega_f = 150.0;
  p.law.filters.zeta = 0.8;
  p.sample_period = 5e-4;
  lash::RealtimeCompensator<double> c;
  ASSERT_TRUE(c.configure(p).ok());
  std::array<double, 4> Phi{};
  std::array<double, 2> Gamma{};
  lash::zoh_second_order(150.0, 0.8, 5e-4, Phi, Gamma);
  EXPECT_EQ(c.zd_filter_phi(), Phi);
  EXPECT_EQ(c.zd_filter_gamma(), Gamma);
}

// Seeded random property test (seed 42): 200 000 samples of a plausible trajectory with random faults
// (flags, NaN, inf, huge finite values, jumps, non-finite references and derivatives) mixed in. The
// command is always finite and within U_max, and every status comes from the documented set.
TYPED_TEST(RealtimeTyped, RandomFaultsNeverGiveANonFiniteTorque) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.U_max = T(80);
  p.max_jump_e = T(2);
  p.max_jump_s = T(0.05);
  p.velocity = lash::SignalSource::measured;  // exercise the supplied-derivative paths too
  lash::RealtimeCompensator<T> c;
  ASSERT_TRUE(c.configure(p).ok());
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const T bad[] = {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                   -std::numeric_limits<T>::infinity(), std::numeric_limits<T>::max(), T(1e6), T(-3)};
  int seen[7] = {};
  for (int k = 0; k < 200000; ++k) {
    const T t = T(k) * p.sample_period;
    lash::Measurement<T> m;
    m.theta_s = T(0.45) * std::sin(T(0.628) * t);
    m.theta_e = T(59) * m.theta_s + T(0.3) * std::sin(T(2) * t);
    m.dtheta_s = T(0.45) * T(0.628) * std::cos(T(0.628) * t);
    m.dtheta_e = T(59) * m.dtheta_s;
    m.has_dtheta_e = m.has_dtheta_s = u(rng) < 0.5;
    auto ref = sine_ref<T>(t);
    const double r = u(rng);
    const T b = bad[static_cast<std::size_t>(u(rng) * 6) % 6];
    if (r < 0.02) m.theta_e = b;
    else if (r < 0.04) m.theta_s = b;
    else if (r < 0.05) m.theta_e_valid = false;
    else if (r < 0.06) m.theta_s_valid = false;
    else if (r < 0.065) m.dtheta_e = b;
    else if (r < 0.07) ref.ddtheta_sd = b;
    else if (r < 0.072) ref.theta_sd = b;
    const auto cmd = c.step(m, ref);
    ASSERT_TRUE(std::isfinite(cmd.U)) << k;
    ASSERT_LE(std::fabs(cmd.U), p.U_max) << k;
    ASSERT_LE(static_cast<int>(cmd.status), 5) << k;
    ++seen[static_cast<int>(cmd.status)];
  }
  EXPECT_GT(seen[0] + seen[1], 100000) << seen[0] << " " << seen[1] << " " << seen[2] << " " << seen[3] << " "
                                       << seen[4] << " " << seen[5];
  for (auto st : {CompensatorStatus::load_encoder_lost, CompensatorStatus::invalid_measurement,
                  CompensatorStatus::invalid_reference})
    EXPECT_GT(seen[static_cast<int>(st)], 100) << lash::to_string(st);
  // The state is still sane: the last good sample gives a finite command of ordinary size.
  EXPECT_TRUE(std::isfinite(c.state()[lash::ControllerIndex::mu_hat]));
  EXPECT_TRUE(std::isfinite(c.state()[lash::ControllerIndex::j0_hat]));
}

// ---------------------------------------------------------------------------------------------------
// Zero heap allocations across 100 000 steps, with faults mixed in (every path of step()).
TYPED_TEST(RealtimeTyped, NoAllocationInConfigureResetStep) {
  using T = TypeParam;
  lash::RealtimeParams<T> p;
  p.U_max = T(60);
  p.max_jump_e = T(1);
  p.max_jump_s = T(0.05);
  lash::RealtimeCompensator<T> c;
  long long n_alloc = 0;
  T sum = T(0);
  int statuses[7] = {};
  lash::Command<T> out;
  {
    CountingScope scope;
    const auto r = c.configure(p);
    (void)r;
    const auto m0 = at_rest<T>(T(0), T(0));
    c.reset(m0, {});
    for (int k = 0; k < 100000; ++k) {
      const T t = T(k) * p.sample_period;
      lash::Measurement<T> m;
      m.theta_s = T(0.45) * std::sin(T(0.628) * t);
      m.theta_e = T(59) * m.theta_s + T(0.3) * std::sin(T(3) * t);
      if (k % 997 == 0) m.theta_e = std::numeric_limits<T>::quiet_NaN();
      if (k % 1009 == 0) m.theta_s_valid = false;
      if (k % 1013 == 0) m.theta_s += T(1);
      // Both forms: by value on even samples, into the reused `out` on odd ones.
      if (k % 2 == 0) {
        const auto cmd = c.step(m, sine_ref<T>(t));
        sum += cmd.U;
        ++statuses[static_cast<int>(cmd.status)];
      } else {
        c.step(m, sine_ref<T>(t), out);
        sum += out.U;
        ++statuses[static_cast<int>(out.status)];
      }
    }
    n_alloc = scope.count();
  }
  EXPECT_EQ(n_alloc, 0);
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_GT(statuses[static_cast<int>(CompensatorStatus::ok)] + statuses[static_cast<int>(CompensatorStatus::saturated)],
            90000);
  EXPECT_GT(statuses[static_cast<int>(CompensatorStatus::saturated)], 10);
  EXPECT_GT(statuses[static_cast<int>(CompensatorStatus::invalid_measurement)], 50);
  EXPECT_GT(statuses[static_cast<int>(CompensatorStatus::load_encoder_lost)], 100);
  // The counter itself works.
  {
    CountingScope scope;
    std::vector<int>* v = new std::vector<int>(10);
    delete v;
    void* q = std::malloc(16);
    std::free(q);
    EXPECT_GE(scope.count(), lash::test_support::kCountsMalloc ? 3 : 2);
  }
}

// ---------------------------------------------------------------------------------------------------
// Discrete vs continuous on the same trajectory.
//
// The paper's simulation scenario (sine tracking, docs/model.md §7.1, 10 s) is integrated with the continuous
// controller (RK4, dt = 2.5e-5 s). The recorded plant trajectory is replayed through the
// RealtimeCompensator (open loop: the compensator sees exactly the continuous run's plant states), so
// any difference in U is the compensator's own discretisation:
//   (a) measured velocities and acceleration, 10 kHz: the only error is first order in Ts (forward
//       Euler on mu_hat, j0_hat; z_d held over the sample in the ZOH filter, which the law sees through
//       Jm/K z_f'' = Jm wf^2/K (z_d - z_f) = 39 (z_d - z_f)). It peaks at the load's velocity reversal
//       (t = 1.78 s, where mu_hat' jumps with sgn(theta_s')) at 0.17 N m, 0.7 % of max |U| = 24 N m.
//       Tolerance 0.25 N m (1 %) at 10 kHz, and the error must halve with Ts (order 1: ratio 0.4-0.6).
//   (b) positions only, 10 kHz, tracking loops at 4000 rad/s (w Ts = 0.4), compared with a continuous
//       run that uses the same acceleration source (accel_source = filter): the velocity lag ~ 2/w
//       = 0.5 ms on the motor velocity during the fast deflection reversal (KD1 = 0.5, and z_f'')
//       dominates: measured max 2.7 N m (11 %), RMS 0.18 N m (1.4 %). Tolerances: RMS <= 2 % of RMS U,
//       max <= 15 % of max U, and the error falls ~ 1/w (w = 2000 gives >= 1.7x the RMS error).
struct ReplayRow {
  lash::Measurement<double> m;
  lash::ReferenceSample<double> ref;
  double U = 0;
};

std::vector<ReplayRow> continuous_run(double duration, double dt, lash::AccelSource accel) {
  const lash::Plant<double> plant{lash::PlantParams<double>{}};
  lash::ControllerParams<double> cp;
  cp.accel_source = accel;
  const lash::CompensatingController<double> ctrl{cp};
  const lash::ReferenceParams<double> refp{};
  const lash::sim::ClosedLoopSystem sys(plant, ctrl, refp);
  lash::Plant<double>::State xp0{};
  auto x = sys.initial_state(xp0, 0.0);
  std::vector<ReplayRow> rows;
  const int n = static_cast<int>(std::lround(duration / dt));
  rows.reserve(static_cast<std::size_t>(n) + 1);
  lash::sim::ClosedLoopState k1{}, k2{}, k3{}, k4{}, tmp{};
  for (int i = 0; i <= n; ++i) {
    const double t = i * dt;
    lash::sim::ClosedLoopEval e;
    sys.evaluate(x, k1, t, e);
    ReplayRow r;
    r.m.theta_e = x[lash::PlantIndex::theta_e];
    r.m.theta_s = x[lash::PlantIndex::theta_s];
    r.m.dtheta_e = x[lash::PlantIndex::dtheta_e];
    r.m.dtheta_s = x[lash::PlantIndex::dtheta_s];
    r.m.ddtheta_s = e.forces.ddtheta_s;
    r.m.has_dtheta_e = r.m.has_dtheta_s = r.m.has_ddtheta_s = true;
    r.ref = e.ref;
    r.U = e.out.U;
    rows.push_back(r);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + 0.5 * dt * k1[j];
    sys(tmp, k2, t + 0.5 * dt);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + 0.5 * dt * k2[j];
    sys(tmp, k3, t + 0.5 * dt);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + dt * k3[j];
    sys(tmp, k4, t + dt);
    for (std::size_t j = 0; j < x.size(); ++j) x[j] += dt / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return rows;
}

struct ReplayStats {
  double max_err = 0, rms_err = 0, max_u = 0, rms_u = 0;
};

/// Replay every `stride`-th row (Ts = stride * dt) and compare U after `skip` seconds.
template <typename T>
ReplayStats replay(const std::vector<ReplayRow>& rows, std::size_t stride, lash::RealtimeParams<T> p, double skip) {
  lash::RealtimeCompensator<T> c;
  EXPECT_TRUE(c.configure(p).ok());
  ReplayStats s;
  double n = 0;
  for (std::size_t i = 0; i < rows.size(); i += stride) {
    lash::Measurement<T> m;
    m.theta_e = static_cast<T>(rows[i].m.theta_e);
    m.theta_s = static_cast<T>(rows[i].m.theta_s);
    m.dtheta_e = static_cast<T>(rows[i].m.dtheta_e);
    m.dtheta_s = static_cast<T>(rows[i].m.dtheta_s);
    m.ddtheta_s = static_cast<T>(rows[i].m.ddtheta_s);
    m.has_dtheta_e = m.has_dtheta_s = m.has_ddtheta_s = true;
    lash::ReferenceSample<T> ref{static_cast<T>(rows[i].ref.theta_sd), static_cast<T>(rows[i].ref.dtheta_sd),
                                 static_cast<T>(rows[i].ref.ddtheta_sd)};
    const auto cmd = c.step(m, ref);
    EXPECT_EQ(cmd.status, CompensatorStatus::ok);
    if (static_cast<double>(i / stride) * static_cast<double>(p.sample_period) < skip) continue;
    const double d = static_cast<double>(cmd.U) - rows[i].U;
    s.max_err = std::max(s.max_err, std::fabs(d));
    s.max_u = std::max(s.max_u, std::fabs(rows[i].U));
    s.rms_err += d * d;
    s.rms_u += rows[i].U * rows[i].U;
    n += 1;
  }
  s.rms_err = std::sqrt(s.rms_err / n);
  s.rms_u = std::sqrt(s.rms_u / n);
  return s;
}

template <typename T>
lash::RealtimeParams<T> measured_params(T Ts) {
  lash::RealtimeParams<T> q;
  q.sample_period = Ts;
  q.velocity = lash::SignalSource::measured;
  q.acceleration = lash::SignalSource::measured;
  return q;
}

TEST(RealtimeVsContinuous, MeasuredDerivativesFirstOrderInTs) {
  const double dt = 2.5e-5;
  const auto rows = continuous_run(10.0, dt, lash::AccelSource::oracle);
  const auto s10k = replay(rows, 4, measured_params(4 * dt), 0.01);
  const auto s20k = replay(rows, 2, measured_params(2 * dt), 0.01);
  RecordProperty("max_abs_dU_10kHz", std::to_string(s10k.max_err));
  EXPECT_GT(s10k.max_u, 10.0);
  EXPECT_LE(s10k.max_err, 0.25) << "max |U| " << s10k.max_u;
  EXPECT_GT(s10k.max_err, 1e-4);  // a real comparison, not two copies of the same numbers
  const double ratio = s20k.max_err / s10k.max_err;
  EXPECT_GT(ratio, 0.4);
  EXPECT_LT(ratio, 0.6);
  // float at 10 kHz: same bound (float rounding adds ~1e-5 relative).
  const auto sf = replay<float>(rows, 4, measured_params(1e-4f), 0.01);
  EXPECT_LE(sf.max_err, 0.25) << "float";
}

TEST(RealtimeVsContinuous, TenKilohertzFromPositionsOnly) {
  const double dt = 2.5e-5;
  const auto rows = continuous_run(10.0, dt, lash::AccelSource::filter);
  lash::RealtimeParams<double> p;
  p.sample_period = 1e-4;
  p.motor_filter.bandwidth = p.load_filter.bandwidth = 4000;
  const auto s = replay(rows, 4, p, 0.1);
  EXPECT_LE(s.rms_err, 0.02 * s.rms_u) << "rms dU " << s.rms_err << " rms U " << s.rms_u;
  EXPECT_LE(s.max_err, 0.15 * s.max_u) << "max dU " << s.max_err << " max U " << s.max_u;
  p.motor_filter.bandwidth = p.load_filter.bandwidth = 2000;
  const auto s2 = replay(rows, 4, p, 0.1);
  EXPECT_GT(s2.rms_err, 1.7 * s.rms_err);
  // float, 4000 rad/s.
  lash::RealtimeParams<float> pf;
  pf.sample_period = 1e-4f;
  pf.motor_filter.bandwidth = pf.load_filter.bandwidth = 4000.0f;
  const auto sf = replay(rows, 4, pf, 0.1);
  EXPECT_LE(sf.rms_err, 0.02 * sf.rms_u) << "float";
  EXPECT_LE(sf.max_err, 0.15 * sf.max_u) << "float";
}

// ---------------------------------------------------------------------------------------------------
// step(m, ref, out): every field of the caller's Command is written on every path.
static_assert(noexcept(std::declval<lash::RealtimeCompensator<float>&>().step(
    std::declval<const lash::Measurement<float>&>(), std::declval<const lash::ReferenceSample<float>&>(),
    std::declval<lash::Command<float>&>())));
static_assert(noexcept(std::declval<lash::RealtimeCompensator<double>&>().step(
    std::declval<const lash::Measurement<double>&>(), std::declval<const lash::ReferenceSample<double>&>(),
    std::declval<lash::Command<double>&>())));

/// Garbage in every field: NaN bits in the numbers, all-ones in the integers, true in the flags,
/// a status no path returns first.
template <typename T>
void poison(lash::Command<T>& c, unsigned char byte) {
  std::memset(static_cast<void*>(&c), byte, sizeof c);
  c.status = CompensatorStatus::numerical_fault;
  c.saturated = true;
  c.diag.mu_frozen = true;
  c.diag.j0_frozen = true;
}

template <typename T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// Field-by-field, bit for bit (NaN compares equal to the same NaN; padding is not compared).
template <typename T>
::testing::AssertionResult same_command(const lash::Command<T>& a, const lash::Command<T>& b) {
  const auto& la = a.diag.law;
  const auto& lb = b.diag.law;
  const T lash::ControllerOutput<T>::*law_fields[] = {
      &lash::ControllerOutput<T>::U,     &lash::ControllerOutput<T>::F_hat,  &lash::ControllerOutput<T>::w_hat,
      &lash::ControllerOutput<T>::mu_hat, &lash::ControllerOutput<T>::j0_hat, &lash::ControllerOutput<T>::c_hat,
      &lash::ControllerOutput<T>::z,     &lash::ControllerOutput<T>::z_d,    &lash::ControllerOutput<T>::z_f,
      &lash::ControllerOutput<T>::dz_f,  &lash::ControllerOutput<T>::ddz_f,  &lash::ControllerOutput<T>::e_z,
      &lash::ControllerOutput<T>::e_s,   &lash::ControllerOutput<T>::de_s,   &lash::ControllerOutput<T>::dde_s,
      &lash::ControllerOutput<T>::ddtheta_s, &lash::ControllerOutput<T>::theta_ed, &lash::ControllerOutput<T>::dtheta_ed,
      &lash::ControllerOutput<T>::theta_eref, &lash::ControllerOutput<T>::dtheta_eref};
  static_assert(sizeof(lash::ControllerOutput<T>) == 20 * sizeof(T), "a ControllerOutput field is not compared");
  for (std::size_t i = 0; i < sizeof law_fields / sizeof law_fields[0]; ++i)
    if (!same_bits(la.*law_fields[i], lb.*law_fields[i]))
      return ::testing::AssertionFailure() << "diag.law field #" << i << ": " << la.*law_fields[i] << " vs "
                                           << lb.*law_fields[i];
  const auto& da = a.diag;
  const auto& db = b.diag;
#define LASH_SAME(f)                                                                          \
  if (!same_bits(a.f, b.f)) return ::testing::AssertionFailure() << #f << " differs";
  LASH_SAME(U) LASH_SAME(status) LASH_SAME(saturated)
#undef LASH_SAME
#define LASH_SAME(f)                                                                          \
  if (!same_bits(da.f, db.f)) return ::testing::AssertionFailure() << "diag." #f " differs";
  LASH_SAME(theta_s) LASH_SAME(dtheta_e) LASH_SAME(dtheta_s) LASH_SAME(ddtheta_s) LASH_SAME(dtheta_e_est)
  LASH_SAME(dtheta_s_est) LASH_SAME(faults) LASH_SAME(mu_frozen) LASH_SAME(j0_frozen) LASH_SAME(sample)
#undef LASH_SAME
  return ::testing::AssertionSuccess();
}

/// Two compensators in lockstep over a script that visits every status: one by value, one into a
/// reused Command that is poisoned before each call (0xFF, 0x7F bytes) or left with the previous
/// sample's values. The results must agree field by field.
template <typename T>
void check_out_parameter_writes_everything(const lash::RealtimeParams<T>& p, bool configure,
                                           std::vector<int>& seen) {
  lash::RealtimeCompensator<T> a, b;
  if (configure) {
    ASSERT_TRUE(a.configure(p).ok());
    ASSERT_TRUE(b.configure(p).ok());
  }
  lash::Command<T> out;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  for (int k = 0; k < 400; ++k) {
    const T t = T(1e-3) * static_cast<T>(k);
    lash::Measurement<T> m;
    m.theta_s = T(0.45) * std::sin(T(0.628) * t);
    m.theta_e = T(59) * m.theta_s + T(0.2);
    m.dtheta_s = T(0.45) * T(0.628) * std::cos(T(0.628) * t);
    m.dtheta_e = T(59) * m.dtheta_s;
    m.has_dtheta_e = m.has_dtheta_s = m.has_ddtheta_s = (k % 3 == 0);
    lash::ReferenceSample<T> ref = sine_ref<T>(t);
    if (k < 2) m.theta_e_valid = false;                 // start fails: invalid_measurement, zero
    if (k == 2) m.theta_s_valid = false;                // start fails: load_encoder_lost
    if (k >= 40 && k < 50) m.theta_e = nan;             // invalid_measurement, hold; then resync
    if (k >= 60 && k < 75) m.theta_s_valid = false;     // load lost; then load resync
    if (k == 80) ref.dtheta_sd = nan;                      // invalid_reference
    if (k == 90) m.theta_e = std::numeric_limits<T>::max() / T(4);  // numerical_fault
    if (k == 100) m.dtheta_e = nan;                     // velocity_nonfinite (measured velocities)
    if (k == 103) m.ddtheta_s = nan;                    // accel_nonfinite (measured acceleration)
    if (k >= 110 && k < 115) m.theta_s = m.theta_s + T(1);  // load jump (with a finite max_jump_s)
    if (k >= 200 && k < 320) m.theta_e_valid = (k % 2 == 0);
    const lash::Command<T> by_value = a.step(m, ref);
    if (k % 3 == 0) poison(out, 0xFF);
    else if (k % 3 == 1) poison(out, 0x7F);  // else: the previous sample's Command
    b.step(m, ref, out);
    ASSERT_TRUE(same_command(by_value, out)) << "sample " << k << ", status " << lash::to_string(by_value.status);
    ASSERT_TRUE(std::isfinite(out.U));
    ++seen[static_cast<std::size_t>(by_value.status)];
  }
}

TYPED_TEST(RealtimeTyped, OutParameterStepWritesEveryFieldOnEveryPath) {
  using T = TypeParam;
  std::vector<int> seen(7, 0);
  lash::RealtimeParams<T> p;
  p.max_jump_s = T(0.1);
  p.max_hold_samples = 3;  // also hold_expired
  check_out_parameter_writes_everything<T>(p, true, seen);
  lash::RealtimeParams<T> pm = p;  // measured velocities and acceleration, saturation, zero policies
  pm.velocity = lash::SignalSource::measured;
  pm.acceleration = lash::SignalSource::measured;
  pm.U_max = T(5);
  pm.on_invalid = lash::SafeCommand::zero;
  pm.on_load_lost = lash::LoadLossPolicy::hold;
  check_out_parameter_writes_everything<T>(pm, true, seen);
  lash::RealtimeParams<T> pz = p;
  pz.on_load_lost = lash::LoadLossPolicy::zero;
  check_out_parameter_writes_everything<T>(pz, true, seen);
  check_out_parameter_writes_everything<T>(p, false, seen);  // not_configured
  for (std::size_t s = 0; s < seen.size(); ++s)
    EXPECT_GT(seen[s], 0) << "status never reached: " << lash::to_string(static_cast<CompensatorStatus>(s));
}

}  // namespace
