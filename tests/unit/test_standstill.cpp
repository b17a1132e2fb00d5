// StandstillLogic (lash/realtime/standstill.hpp): each mode's sign s and velocity v_f against the
// equations of the header, the latches' hystereses, the band derived from the encoder resolution, the
// parameter errors; and the RealtimeCompensator with every mode: noexcept, no allocation (faults mixed
// in), the diagnostics v_f and friction_sign, and the paper mode unchanged (bit for bit the default).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "lash/core/math.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/realtime/standstill.hpp"
#include "support/allocation_counter.hpp"

namespace {

using lash::StandstillMode;
using Logic = lash::StandstillLogic<double>;
using lash::test_support::CountingScope;

static_assert(noexcept(std::declval<const Logic&>().evaluate(0.0, 0.0, 0.0, 0.0)));
static_assert(noexcept(std::declval<Logic&>().commit(std::declval<const Logic::State&>())));
static_assert(noexcept(std::declval<Logic&>().configure(std::declval<const lash::StandstillParams<double>&>(), 1e-3,
                                                          300.0, 1e3)));

constexpr double kQ = 2.0 * lash::pi / 65536.0;  // one count of a 16-bit load encoder

Logic make(StandstillMode mode, double hyst = 2.0, double eps = 1e-3) {
  lash::StandstillParams<double> p;
  p.mode = mode;
  p.load_quantum = kQ;
  p.position_hysteresis = hyst;
  Logic l;
  l.configure(p, 5e-4, 300.0, eps > 0 ? 1.0 / eps : 0.0);
  l.reset(0.0);
  return l;
}

TEST(Standstill, BandIsTheVelocityResolution) {
  lash::StandstillParams<double> p;
  p.load_quantum = kQ;
  EXPECT_DOUBLE_EQ(p.band(5e-4, 300.0), kQ * 300.0);    // bandwidth below the sample rate
  EXPECT_DOUBLE_EQ(p.band(1e-2, 300.0), kQ * 100.0);    // sample rate below the bandwidth
  p.band_factor = 2.5;
  EXPECT_DOUBLE_EQ(p.band(5e-4, 300.0), 2.5 * kQ * 300.0);
  p.velocity_band = 0.07;
  EXPECT_DOUBLE_EQ(p.band(5e-4, 300.0), 0.07);           // set explicitly
  const Logic paper = make(StandstillMode::paper);
  EXPECT_EQ(paper.band(), 0.0);
}

TEST(Standstill, ParamErrorsNameTheField) {
  lash::StandstillParams<double> p;
  p.mode = StandstillMode::dead_band;
  auto e = p.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "velocity_band");
  p.load_quantum = kQ;
  EXPECT_TRUE(p.validate().ok());
  p.position_hysteresis = 2;
  p.load_quantum = 0;
  p.velocity_band = 0.01;
  e = p.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "load_quantum");
  lash::RealtimeParams<double> rp;
  rp.standstill.band_factor = -1;
  char buf[200];
  rp.validate().format(buf, sizeof buf);
  EXPECT_EQ(std::string(buf).rfind("standstill.band_factor: must be finite and > 0 (got -1)", 0), 0u) << buf;
}

TEST(Standstill, PaperIsTheLiteralForm) {
  const Logic l = make(StandstillMode::paper);
  for (double v : {-0.3, -1e-4, 0.0, 2e-4, 0.5}) {
    const auto o = l.evaluate(v, 0.1, 0.2, 0.01);
    EXPECT_DOUBLE_EQ(o.sgn, lash::fast_tanh(v * 1e3));
    EXPECT_EQ(o.v_f, v);
  }
}

TEST(Standstill, DeadBandZeroInsideTheBand) {
  const Logic l = make(StandstillMode::dead_band);
  const double vb = l.band();
  auto o = l.evaluate(0.9 * vb, 0, 0.3, 0);
  EXPECT_EQ(o.sgn, 0.0);
  EXPECT_EQ(o.v_f, 0.0);
  o = l.evaluate(-1.1 * vb, 0, 0.3, 0);
  EXPECT_DOUBLE_EQ(o.sgn, lash::fast_tanh(-1.1 * vb * 1e3));
  EXPECT_EQ(o.v_f, -1.1 * vb);
}

TEST(Standstill, HysteresisLatchesTheLastMotion) {
  Logic l = make(StandstillMode::hysteresis, 2.0);
  const double vb = l.band();
  auto o = l.evaluate(0.5 * vb, 0, 0, 0);
  EXPECT_EQ(o.sgn, 0.0);  // never moved
  l.commit(o.next);
  o = l.evaluate(2 * vb, 0, 0, 0);
  EXPECT_EQ(o.sgn, 1.0);
  EXPECT_EQ(o.v_f, 2 * vb);
  l.commit(o.next);
  // Back inside the band with count noise of one count either way: the sign holds, v_f = 0.
  for (int k = 0; k < 100; ++k) {
    o = l.evaluate(((k % 3) - 1) * 0.9 * vb, ((k % 3) - 1) * kQ, 0, 0);
    EXPECT_EQ(o.sgn, 1.0) << k;
    EXPECT_EQ(o.v_f, 0.0);
    l.commit(o.next);
  }
  // A slow reversal inside the band: flips once the load has moved more than 2 counts back from the anchor.
  double th = kQ;
  int flipped_at = -1;
  for (int k = 0; k < 10 && flipped_at < 0; ++k) {
    th -= kQ;
    o = l.evaluate(-0.5 * vb, th, 0, 0);
    l.commit(o.next);
    if (o.sgn == -1.0) flipped_at = k;
  }
  EXPECT_NEAR(th, -3 * kQ, 1e-3 * kQ) << flipped_at;  // anchor at 0: more than 2 counts back
  EXPECT_GE(flipped_at, 0);
}

TEST(Standstill, ReferenceFeedsTheReferenceForward) {
  Logic l = make(StandstillMode::reference, 2.0);
  const double vb = l.band();
  // Reference moving, load still: sign and viscous velocity from the reference.
  auto o = l.evaluate(0.2 * vb, 0, -0.25, 0.01);
  EXPECT_DOUBLE_EQ(o.sgn, lash::fast_tanh(-0.25 * 1e3));
  EXPECT_EQ(o.v_f, -0.25);
  // Load moving: the measured sign, the reference velocity in the viscous term.
  o = l.evaluate(0.3, 0, 0.25, 0);
  EXPECT_DOUBLE_EQ(o.sgn, lash::fast_tanh(300.0));
  EXPECT_EQ(o.v_f, 0.25);
  // Reference at rest: the direction of the set point, latched with 2 counts of hysteresis.
  o = l.evaluate(0.0, 0, 0.0, 1.5 * kQ);
  EXPECT_EQ(o.sgn, 0.0);  // inside the hysteresis, nothing latched yet
  o = l.evaluate(0.0, 0, 0.0, 3 * kQ);
  EXPECT_EQ(o.sgn, -1.0);
  EXPECT_EQ(o.v_f, 0.0);
  l.commit(o.next);
  o = l.evaluate(0.0, 0, 0.0, -1.5 * kQ);  // within the hysteresis: held
  EXPECT_EQ(o.sgn, -1.0);
  o = l.evaluate(0.0, 0, 0.0, -2.5 * kQ);  // past it: flips toward the set point
  EXPECT_EQ(o.sgn, 1.0);
  // Reference at rest, load moving above the band: v_f is the measured velocity.
  o = l.evaluate(-2 * vb, 0, 0.0, 0);
  EXPECT_EQ(o.v_f, -2 * vb);
}

TEST(Standstill, ExactSignWhenEpsIsZero) {
  const Logic l = make(StandstillMode::reference, 2.0, 0.0);
  EXPECT_EQ(l.evaluate(0.0, 0, 0.1, 0).sgn, 1.0);
  EXPECT_EQ(l.evaluate(0.3, 0, 0.1, 0).sgn, 1.0);
  EXPECT_EQ(l.evaluate(-0.3, 0, 0.1, 0).sgn, -1.0);
}

// ---- in the compensator ----------------------------------------------------------------------------

lash::RealtimeParams<double> params(StandstillMode mode) {
  lash::RealtimeParams<double> p;
  p.sample_period = 5e-4;
  p.U_max = 60;
  p.max_jump_e = 1;
  p.max_jump_s = 0.05;
  p.standstill.mode = mode;
  p.standstill.load_quantum = kQ;
  p.standstill.position_hysteresis = 2;
  return p;
}

lash::Measurement<double> reading(double t, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 2e-5);
  lash::Measurement<double> m;
  const double ths = 0.3 * std::sin(0.628 * t) * (t < 20 ? 1.0 : 0.0);
  m.theta_s = kQ * std::floor((ths + n(rng)) / kQ);
  m.theta_e = 59.0 * m.theta_s + 0.2 * std::sin(3 * t);
  return m;
}

TEST(StandstillCompensator, NoAllocationOnEveryPathOfEveryMode) {
  for (StandstillMode mode : {StandstillMode::paper, StandstillMode::dead_band, StandstillMode::hysteresis,
                              StandstillMode::reference}) {
    lash::RealtimeCompensator<double> c;
    std::mt19937_64 rng(3);
    long long n_alloc = 0;
    double sum = 0;
    int lost = 0, invalid = 0;
    lash::Command<double> out;
    {
      CountingScope scope;
      ASSERT_TRUE(c.configure(params(mode)).ok());
      lash::ReferenceParams<double> rp;
      for (int k = 0; k < 60000; ++k) {
        const double t = k * 5e-4;
        lash::Measurement<double> m = reading(t, rng);
        if (k % 997 == 0) m.theta_e = std::nan("");
        if (k % 1009 == 0) m.theta_s_valid = false;
        c.step(m, lash::sample_reference(rp, t), out);
        sum += out.U;
        lost += out.status == lash::CompensatorStatus::load_encoder_lost;
        invalid += out.status == lash::CompensatorStatus::invalid_measurement;
      }
      n_alloc = scope.count();
    }
    EXPECT_EQ(n_alloc, 0) << static_cast<int>(mode);
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_GT(lost, 30);
    EXPECT_GT(invalid, 30);
    EXPECT_EQ(c.default_profile(), mode == StandstillMode::paper);
  }
}

TEST(StandstillCompensator, DiagnosticsCarryTheSignAndVelocity) {
  lash::RealtimeCompensator<double> c;
  ASSERT_TRUE(c.configure(params(StandstillMode::hysteresis)).ok());
  std::mt19937_64 rng(5);
  lash::ReferenceParams<double> rp;
  double last_sign = 0;
  for (int k = 0; k < 4000; ++k) {
    const double t = k * 5e-4;
    const auto cmd = c.step(reading(t, rng), lash::sample_reference(rp, t));
    ASSERT_TRUE(cmd.ok() || cmd.status == lash::CompensatorStatus::saturated) << k;
    const double vs = cmd.diag.dtheta_s;
    const bool still = std::fabs(vs) <= c.standstill().band();
    EXPECT_EQ(cmd.diag.v_f, still ? 0.0 : vs) << k;
    EXPECT_TRUE(cmd.diag.friction_sign == 1.0 || cmd.diag.friction_sign == -1.0 || cmd.diag.friction_sign == 0.0);
    if (!still) {
      EXPECT_EQ(cmd.diag.friction_sign, vs > 0 ? 1.0 : -1.0) << k;
    }
    EXPECT_EQ(cmd.diag.friction_sign, c.standstill().state().sigma);
    last_sign = cmd.diag.friction_sign;
  }
  EXPECT_EQ(last_sign, 1.0);  // 0.3 sin(0.628 t) still rises at t = 2 s
}

TEST(StandstillCompensator, PaperModeIsTheDefaultBitForBit) {
  lash::RealtimeParams<double> a = params(StandstillMode::paper);
  lash::RealtimeParams<double> b = a;
  b.standstill = lash::StandstillParams<double>{};  // the plain default
  lash::RealtimeCompensator<double> ca, cb;
  ASSERT_TRUE(ca.configure(a).ok() && cb.configure(b).ok());
  std::mt19937_64 r1(9), r2(9);
  lash::ReferenceParams<double> rp;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * 5e-4;
    const auto x = ca.step(reading(t, r1), lash::sample_reference(rp, t));
    const auto y = cb.step(reading(t, r2), lash::sample_reference(rp, t));
    ASSERT_EQ(std::memcmp(&x.U, &y.U, sizeof x.U), 0) << k;
    EXPECT_EQ(x.diag.v_f, x.diag.dtheta_s);
    EXPECT_DOUBLE_EQ(x.diag.friction_sign, lash::fast_tanh(x.diag.dtheta_s * 1e3));
  }
}

}  // namespace
