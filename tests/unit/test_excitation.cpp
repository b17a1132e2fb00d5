// The identification excitation (lash/control/excitation.hpp): continuity of position, velocity and
// acceleration (also across the phase joins and at the ends), velocity and acceleration equal to the
// central differences of position and velocity (O(h^2)), |acceleration| <= a_max in the reversals and
// plateaus, plateau velocities exact over their holds, excursion within max_excursion, the multisine's
// spectrum (a DFT of its velocity) inside [f_min, f_max] with a low crest factor, validate()'s errors,
// float against double, no allocation, and the reference kind "excitation" in a scenario.
#include "support/allocation_counter.hpp"  // first: replaces operator new (one TU per executable)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <string>
#include <vector>

#include "lash/control/excitation.hpp"
#include "lash/control/reference.hpp"
#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"
#include "lash/sim/metrics.hpp"
#include "lash/sim/paper_claims.hpp"
#include "lash/sim/simulator.hpp"

namespace {

using lash::ExcitationParams;
using lash::ExcitationPhase;
using lash::sample_excitation;
namespace ex = lash::detail::excitation;

using P = ExcitationParams<double>;

/// Every time at which a piece of the trajectory starts or ends (phase spans, blends, holds, rests).
std::vector<double> joins(const P& p) {
  std::vector<double> t;
  const auto s = lash::excitation_schedule(p);
  for (const auto& span : {s.reversals, s.plateaus, s.multisine}) {
    t.push_back(span.start);
    t.push_back(span.end);
  }
  t.push_back(0.0);
  t.push_back(s.duration);
  // reversals: ramp, first cruise, then per cycle reversal / cruise / reversal / cruise
  const ex::Reversals<double> r(p);
  double at = s.reversals.start + r.Ts;
  t.push_back(at);
  at += r.L / r.v;
  for (int c = 0; c < p.reversal_cycles; ++c) {
    for (double d : {r.Tr, 2 * r.xr / r.v, r.Tr}) {
      t.push_back(at);
      at += d;
    }
    t.push_back(at);
    t.push_back(at + (c == p.reversal_cycles - 1 ? r.L / r.v : 2 * r.xr / r.v));
    at += 2 * r.xr / r.v;
  }
  // plateaus: the holds (each move's blends end and start there) and the rests around the moves
  for (int i = 0; i < p.plateau_count; ++i) {
    const auto q = lash::excitation_plateau(p, i);
    const double ramp = 2 * q.velocity / p.acceleration;
    for (double h0 : {q.positive_start, q.negative_start}) {
      t.push_back(h0 - ramp);
      t.push_back(h0);
      t.push_back(h0 + q.hold);
      t.push_back(h0 + q.hold + ramp);
    }
  }
  const ex::Plateaus<double> pl(p);
  t.push_back(s.plateaus.start + pl.pos_duration);
  t.push_back(s.plateaus.end - pl.pos_duration);
  // multisine: the fades
  t.push_back(s.multisine.start + p.multisine_fade);
  t.push_back(s.multisine.end - p.multisine_fade);
  return t;
}

struct Bounds {
  double x = 0, v = 0, a = 0, jerk = 0;
};

/// Peaks of |x|, |v|, |a| on a grid of step h over [t0, t1], and of |da/dt| from differences of a.
Bounds peaks(const P& p, double t0, double t1, double h) {
  Bounds b;
  double a_prev = sample_excitation(p, t0).ddtheta_sd;
  for (double t = t0; t <= t1; t += h) {
    const auto s = sample_excitation(p, t);
    b.x = std::max(b.x, std::fabs(s.theta_sd));
    b.v = std::max(b.v, std::fabs(s.dtheta_sd));
    b.a = std::max(b.a, std::fabs(s.ddtheta_sd));
    b.jerk = std::max(b.jerk, std::fabs(s.ddtheta_sd - a_prev) / h);
    a_prev = s.ddtheta_sd;
  }
  return b;
}

// ---------------------------------------------------------------------------------------------------
TEST(Excitation, ScheduleIsTheSumOfItsClosedFormPhases) {
  const P p;
  const auto s = lash::excitation_schedule(p);
  // (a): Ts + n P with Ts = 2v/a, Tr = 4v/a, xr = A - v Tr (1/4 + 1/pi^2), P = 2 Tr + 4 xr / v
  const double v = p.reversal_velocity, a = p.acceleration, A = p.reversal_amplitude;
  const double Ts = 2 * v / a, Tr = 4 * v / a, xr = A - v * Tr * (0.25 + 1 / (lash::pi * lash::pi));
  EXPECT_NEAR(s.reversals.length(), Ts + p.reversal_cycles * (2 * Tr + 4 * xr / v), 1e-12);
  // (c): 2 T_f + n_ms T_p
  EXPECT_NEAR(s.multisine.length(), 2 * p.multisine_fade + p.multisine_periods * p.multisine_period, 1e-12);
  // (b): two positioning moves, a rest, and per plateau 2 (rest + 4 v_i/a + h_i)
  const ex::Plateaus<double> pl(p);
  double b = 2 * pl.pos_duration + p.rest;
  for (int i = 0; i < p.plateau_count; ++i) {
    const auto q = lash::excitation_plateau(p, i);
    b += 2 * (p.rest + 4 * q.velocity / a + q.hold);
  }
  EXPECT_NEAR(s.plateaus.length(), b, 1e-12);
  // rests: before each phase and at the end
  EXPECT_DOUBLE_EQ(s.reversals.start, p.rest);
  EXPECT_NEAR(s.plateaus.start, s.reversals.end + p.rest, 1e-12);
  EXPECT_NEAR(s.multisine.start, s.plateaus.end + p.rest, 1e-12);
  EXPECT_NEAR(s.duration, s.multisine.end + p.rest, 1e-12);
  EXPECT_DOUBLE_EQ(lash::excitation_duration(p), s.duration);
  EXPECT_EQ(lash::excitation_phase(p, 0.25), ExcitationPhase::rest);
  EXPECT_EQ(lash::excitation_phase(p, s.reversals.start + 0.1), ExcitationPhase::reversals);
  EXPECT_EQ(lash::excitation_phase(p, s.plateaus.start + 0.1), ExcitationPhase::plateaus);
  EXPECT_EQ(lash::excitation_phase(p, s.multisine.start + 0.1), ExcitationPhase::multisine);
  EXPECT_EQ(lash::excitation_phase(p, s.duration - 0.1), ExcitationPhase::rest);
}

TEST(Excitation, SkippedPhasesTakeNoTimeAndNoRest) {
  P p;
  p.reversal_cycles = 0;
  p.multisine_periods = 0;
  ASSERT_TRUE(p.validate().ok());
  const auto s = lash::excitation_schedule(p);
  EXPECT_TRUE(s.reversals.empty());
  EXPECT_TRUE(s.multisine.empty());
  EXPECT_DOUBLE_EQ(s.plateaus.start, p.rest);
  EXPECT_NEAR(s.duration, s.plateaus.end + p.rest, 1e-12);
  p.plateau_count = 0;
  p.multisine_periods = 2;
  const auto m = lash::excitation_schedule(p);
  EXPECT_DOUBLE_EQ(m.multisine.start, p.rest);
  EXPECT_NEAR(m.duration, 2 * p.rest + 2 * p.multisine_fade + 2 * p.multisine_period, 1e-12);
}

TEST(Excitation, AtRestAtZeroAtTheEndsAndBetweenThePhases) {
  const P p;
  const auto s = lash::excitation_schedule(p);
  std::vector<double> rest_times = {-1.0, 0.0, 0.5 * p.rest, s.duration, s.duration + 3.0};
  for (const auto& span : {s.reversals, s.plateaus, s.multisine}) {
    rest_times.push_back(span.start);
    rest_times.push_back(span.end);
    rest_times.push_back(span.start - 0.5 * p.rest);
  }
  for (double t : rest_times) {
    const auto r = sample_excitation(p, t);
    EXPECT_NEAR(r.theta_sd, 0.0, 1e-12) << t;
    EXPECT_NEAR(r.dtheta_sd, 0.0, 1e-12) << t;
    EXPECT_NEAR(r.ddtheta_sd, 0.0, 1e-12) << t;
  }
}

TEST(Excitation, PositionVelocityAndAccelerationHaveNoJumpAtAnyJoin) {
  const P p;
  const auto all = peaks(p, -0.5, lash::excitation_duration(p) + 0.5, 1e-4);
  const double d = 1e-9;
  int checked = 0;
  for (double t : joins(p)) {
    const auto l = sample_excitation(p, t - d), r = sample_excitation(p, t + d);
    EXPECT_LE(std::fabs(r.theta_sd - l.theta_sd), 2 * d * all.v + 1e-13) << "x at t = " << t;
    EXPECT_LE(std::fabs(r.dtheta_sd - l.dtheta_sd), 2 * d * all.a + 1e-12) << "v at t = " << t;
    EXPECT_LE(std::fabs(r.ddtheta_sd - l.ddtheta_sd), 2 * d * all.jerk * 1.5 + 1e-9) << "a at t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 70);
}

/// max over `ts` of |(f(t+h) - f(t-h))/(2h) - f'(t)| / h^2 for f = position (which = 0) or velocity.
double central_difference_error(const P& p, const std::vector<double>& ts, double h, int which) {
  double worst = 0;
  for (double t : ts) {
    const auto lo = sample_excitation(p, t - h), hi = sample_excitation(p, t + h), c = sample_excitation(p, t);
    const double num = which == 0 ? (hi.theta_sd - lo.theta_sd) / (2 * h) : (hi.dtheta_sd - lo.dtheta_sd) / (2 * h);
    const double exact = which == 0 ? c.dtheta_sd : c.ddtheta_sd;
    worst = std::max(worst, std::fabs(num - exact) / (h * h));
  }
  return worst;
}

TEST(Excitation, VelocityAndAccelerationAreTheCentralDifferencesOfPositionAndVelocityToSecondOrder) {
  const P p;
  const double T = lash::excitation_duration(p);
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-0.2, T + 0.2);
  std::vector<double> ts;
  for (int i = 0; i < 5000; ++i) ts.push_back(u(rng));
  for (double t : joins(p))
    for (double o : {-3e-4, -1e-5, 0.0, 1e-5, 3e-4}) ts.push_back(t + o);
  // The error divided by h^2 stays bounded as h shrinks (second order): it would grow 2x per halving
  // at first order. Its size is max|x'''| / 6 (velocity) and max|x''''| / 6 (acceleration).
  const double v1 = central_difference_error(p, ts, 4e-4, 0), v2 = central_difference_error(p, ts, 2e-4, 0),
               v3 = central_difference_error(p, ts, 1e-4, 0);
  EXPECT_LT(v3, 1.15 * v1) << v1 << " " << v2 << " " << v3;
  EXPECT_LT(v2, 1.15 * v1);
  const double jerk = peaks(p, 0, T, 5e-5).jerk;
  EXPECT_LT(v3, jerk / 6 * 1.05) << "max|jerk| " << jerk;
  EXPECT_GT(v3, jerk / 6 * 0.5);
  const double a1 = central_difference_error(p, ts, 4e-5, 1), a2 = central_difference_error(p, ts, 2e-5, 1),
               a3 = central_difference_error(p, ts, 1e-5, 1);
  EXPECT_LT(a3, 1.15 * a1) << a1 << " " << a2 << " " << a3;
  EXPECT_LT(a2, 1.15 * a1);
  // absolute: at h = 1e-5 s the differences agree to 1e-6 of the peaks
  const auto pk = peaks(p, 0, T, 1e-3);
  EXPECT_LT(v3 * 1e-10, 1e-6 * pk.v);
  EXPECT_LT(a3 * 1e-10, 1e-6 * pk.a);
}

TEST(Excitation, AccelerationIsBoundedByAMaxInTheReversalsAndPlateausAndReachesIt) {
  P p;
  for (double a_max : {0.5, 2.0, 8.0}) {
    p.acceleration = a_max;
    p.plateau_v_max = 0.6 * std::sqrt(a_max * p.max_excursion);
    ASSERT_TRUE(p.validate().ok()) << a_max;
    const auto s = lash::excitation_schedule(p);
    for (const auto& span : {s.reversals, s.plateaus}) {
      const auto b = peaks(p, span.start, span.end, 1e-4);
      EXPECT_LE(b.a, a_max * (1 + 1e-12)) << a_max;
      EXPECT_GT(b.a, a_max * 0.99) << a_max;
    }
  }
}

TEST(Excitation, PlateauVelocitiesAreExactlyTheLogSpacedValuesOverTheirHolds) {
  const P p;
  const int n = p.plateau_count;
  for (int i = 0; i < n; ++i) {
    const auto q = lash::excitation_plateau(p, i);
    const double want = p.plateau_v_min * std::pow(p.plateau_v_max / p.plateau_v_min, double(i) / (n - 1));
    EXPECT_NEAR(q.velocity, want, 1e-15 * want) << i;
    if (i == 0) {
      EXPECT_EQ(q.velocity, p.plateau_v_min);
    }
    if (i == n - 1) {
      EXPECT_EQ(q.velocity, p.plateau_v_max);
    }
    // the hold: the requested one, unless the travel 2E limits it
    const double fit = (2 * p.max_excursion - 2 * q.velocity * q.velocity / p.acceleration) / q.velocity;
    EXPECT_DOUBLE_EQ(q.hold, std::min(p.plateau_hold, fit)) << i;
    for (int k = 0; k <= 200; ++k) {
      const double f = k / 200.0;
      const auto plus = sample_excitation(p, q.positive_start + f * q.hold);
      const auto minus = sample_excitation(p, q.negative_start + f * q.hold);
      EXPECT_EQ(plus.dtheta_sd, q.velocity) << i << " " << f;
      EXPECT_EQ(minus.dtheta_sd, -q.velocity) << i << " " << f;
      EXPECT_EQ(plus.ddtheta_sd, 0.0);
      EXPECT_EQ(minus.ddtheta_sd, 0.0);
    }
    EXPECT_EQ(lash::excitation_phase(p, q.positive_start), ExcitationPhase::plateaus);
  }
  // The default's fastest plateau is limited by the amplitude (hold (1 - 2 0.16/0.5)/0.4 = 0.9 s
  // < 1.5 s, travel = 2E).
  const auto last = lash::excitation_plateau(p, n - 1);
  EXPECT_NEAR(last.hold, 0.9, 1e-12);
  EXPECT_NEAR(last.travel, 2 * p.max_excursion, 1e-12);
}

TEST(Excitation, ExcursionStaysWithinTheAmplitudeLimit) {
  P p;
  const auto s = lash::excitation_schedule(p);
  const auto rev = peaks(p, s.reversals.start, s.reversals.end, 1e-4);
  EXPECT_LE(rev.x, p.reversal_amplitude * (1 + 1e-12));
  EXPECT_GT(rev.x, p.reversal_amplitude * (1 - 1e-6));
  const auto pla = peaks(p, s.plateaus.start, s.plateaus.end, 1e-4);
  EXPECT_LE(pla.x, p.max_excursion * (1 + 1e-12));
  EXPECT_GT(pla.x, p.max_excursion * (1 - 1e-6));  // the fastest plateau spans [-E, E]
  // the multisine's excursion is below its bound, which is tight, even when scaled to the limit
  const double bound = lash::multisine_peak_bound(p);
  const auto ms = peaks(p, s.multisine.start, s.multisine.end, 2e-4);
  EXPECT_LE(ms.x, bound);
  EXPECT_GT(ms.x, 0.98 * bound);
  p.multisine_rms_velocity *= p.max_excursion / bound;
  ASSERT_TRUE(p.validate().ok());
  const auto full = peaks(p, 0, lash::excitation_duration(p), 1e-4);
  EXPECT_LE(full.x, p.max_excursion);
  EXPECT_GT(full.x, 0.98 * p.max_excursion);
  // a tighter limit: every phase fits
  P q;
  q.max_excursion = 0.1;
  q.plateau_v_max = 0.2;
  ASSERT_TRUE(q.validate().ok());
  EXPECT_LE(peaks(q, 0, lash::excitation_duration(q), 1e-4).x, 0.1 * (1 + 1e-12));
}

/// The DFT coefficient of samples y at bin m (N samples).
std::complex<double> dft(const std::vector<double>& y, long m) {
  std::complex<double> acc = 0;
  const double N = static_cast<double>(y.size());
  for (std::size_t i = 0; i < y.size(); ++i)
    acc += y[i] * std::polar(1.0, -2 * lash::pi * static_cast<double>(m) * static_cast<double>(i) / N);
  return acc;
}

TEST(Excitation, MultisineVelocityHasEnergyOnlyInTheBandAndALowCrestFactor) {
  P p;
  p.reversal_cycles = 0;
  p.plateau_count = 0;
  p.multisine_period = 4.0;   // f0 = 0.25 Hz
  p.multisine_f_min = 0.5;    // k = 2 ..
  p.multisine_f_max = 6.0;    // .. 24
  p.multisine_periods = 3;
  ASSERT_TRUE(p.validate().ok());
  const auto band = lash::multisine_band(p);
  EXPECT_EQ(band.k_min, 2);
  EXPECT_EQ(band.k_max, 24);
  const auto s = lash::excitation_schedule(p);
  const double t0 = s.multisine.start + p.multisine_fade;
  const double fs = 100.0;                                     // > 2 f_max
  const long N = static_cast<long>(p.multisine_periods * p.multisine_period * fs);  // whole periods
  std::vector<double> v(static_cast<std::size_t>(N));
  double sq = 0, peak = 0;
  for (long i = 0; i < N; ++i) {
    v[static_cast<std::size_t>(i)] = sample_excitation(p, t0 + static_cast<double>(i) / fs).dtheta_sd;
    sq += v[static_cast<std::size_t>(i)] * v[static_cast<std::size_t>(i)];
    peak = std::max(peak, std::fabs(v[static_cast<std::size_t>(i)]));
  }
  const double rms = std::sqrt(sq / static_cast<double>(N));
  EXPECT_NEAR(rms, p.multisine_rms_velocity, 1e-9 * p.multisine_rms_velocity);
  // bins m = k * periods are the harmonics; everything else (and DC) must be empty
  double in_band = 0, out_band = 0, e_min = 1e300, e_max = 0;
  for (long m = 0; m <= N / 2; ++m) {
    const double e = std::norm(dft(v, m));
    const bool harmonic = m % p.multisine_periods == 0 && m / p.multisine_periods >= band.k_min &&
                          m / p.multisine_periods <= band.k_max;
    if (harmonic) {
      in_band += e;
      e_min = std::min(e_min, e);
      e_max = std::max(e_max, e);
    } else {
      out_band += e;
    }
  }
  EXPECT_LT(out_band, 1e-20 * in_band) << out_band / in_band;
  EXPECT_LT(e_max / e_min - 1, 1e-9);  // flat: equal velocity amplitudes
  // Schroeder phases: crest factor peak / rms below 2 (sqrt(2) for one sine; with all phases 0 the
  // n = 23 harmonics add up at t = 0: n V / (V sqrt(n/2)) = sqrt(2 n) = 6.8)
  const double crest = peak / rms;
  EXPECT_LT(crest, 2.0) << crest;
  EXPECT_GT(crest, std::sqrt(2.0));
  EXPECT_LT(crest, 0.3 * std::sqrt(2.0 * band.count()));
}

TEST(Excitation, DefaultMultisineHasTheStatedRmsAndACrestFactorBelowTwo) {
  const P p;  // harmonics 1 .. 50 of 0.2 Hz
  const auto s = lash::excitation_schedule(p);
  const double t0 = s.multisine.start + p.multisine_fade;
  const int N = 20000;  // one period at 4 kHz
  double sq = 0, peak = 0;
  for (int i = 0; i < N; ++i) {
    const double v = sample_excitation(p, t0 + p.multisine_period * i / N).dtheta_sd;
    sq += v * v;
    peak = std::max(peak, std::fabs(v));
  }
  const double rms = std::sqrt(sq / N);
  EXPECT_NEAR(rms, p.multisine_rms_velocity, 1e-9);
  EXPECT_LT(peak / rms, 2.0) << peak / rms;
}

TEST(Excitation, MultisineFadesStartAndEndAtRest) {
  const P p;
  const auto s = lash::excitation_schedule(p);
  for (double t : {s.multisine.start, s.multisine.end}) {
    const auto r = sample_excitation(p, t);
    EXPECT_EQ(r.theta_sd, 0.0);
    EXPECT_EQ(r.dtheta_sd, 0.0);
    EXPECT_EQ(r.ddtheta_sd, 0.0);
  }
  // inside the fades |x| <= the full-amplitude bound
  const auto fade = peaks(p, s.multisine.start, s.multisine.start + p.multisine_fade, 1e-4);
  EXPECT_LE(fade.x, lash::multisine_peak_bound(p));
}

TEST(Excitation, BandEdgesWithinRoundingIncludeTheHarmonic) {
  P p;
  p.multisine_period = 10.0;
  p.multisine_f_min = 0.2;   // 0.2 * 10 = 2.0000000000000004
  p.multisine_f_max = 0.7;   // 0.7 * 10 = 7.000000000000001
  auto b = lash::multisine_band(p);
  EXPECT_EQ(b.k_min, 2);
  EXPECT_EQ(b.k_max, 7);
  ExcitationParams<float> f;
  f.multisine_period = 10.0f;
  f.multisine_f_min = 0.2f;
  f.multisine_f_max = 0.7f;
  const auto bf = lash::multisine_band(f);
  EXPECT_EQ(bf.k_min, 2);
  EXPECT_EQ(bf.k_max, 7);
}

// ---------------------------------------------------------------------------------------------------
std::string field_of(const P& p) { return p.validate().field; }

TEST(Excitation, ValidateNamesTheFieldOfEachRule) {
  EXPECT_TRUE(P{}.validate().ok());
  P p;
  p.reversal_cycles = 0;
  p.plateau_count = 0;
  p.multisine_periods = 0;
  EXPECT_EQ(field_of(p), "reversal_cycles");
  p = P{};
  p.reversal_amplitude = 0.6;
  EXPECT_EQ(field_of(p), "reversal_amplitude");
  EXPECT_STREQ(p.validate().reason, "must be <= max_excursion");
  p = P{};
  p.reversal_velocity = 0.1;  // needs A >= (2 + 4/pi^2) 0.01 / 0.5 = 0.0481
  EXPECT_EQ(field_of(p), "reversal_amplitude");
  p.reversal_amplitude = 0.049;
  EXPECT_TRUE(p.validate().ok());
  p = P{};
  p.plateau_v_min = 0.6;
  EXPECT_EQ(field_of(p), "plateau_v_min");
  p = P{};
  p.plateau_v_max = 0.5;  // 0.5^2 = a E: no hold left
  EXPECT_EQ(field_of(p), "plateau_v_max");
  p.plateau_v_max = 0.49;
  EXPECT_TRUE(p.validate().ok());
  p = P{};
  p.multisine_f_min = 11.0;
  EXPECT_EQ(field_of(p), "multisine_f_min");
  p = P{};
  p.multisine_period = 1.0;
  p.multisine_f_min = 0.2;
  p.multisine_f_max = 0.5;  // no whole harmonic of 1 Hz in [0.2, 0.5]
  EXPECT_EQ(field_of(p), "multisine_f_max");
  p = P{};
  p.multisine_f_max = 250.0;  // k_max = 1250
  EXPECT_EQ(field_of(p), "multisine_f_max");
  p.multisine_f_min = 199.0;
  p.multisine_f_max = 200.0;  // k 995 .. 1000: allowed, but the peak bound is small
  EXPECT_TRUE(p.validate().ok()) << p.validate().reason;
  p = P{};
  p.multisine_f_max = 50.0;  // 250 harmonics
  EXPECT_EQ(field_of(p), "multisine_f_max");
  p = P{};
  p.multisine_rms_velocity = 5.0;
  EXPECT_EQ(field_of(p), "multisine_rms_velocity");
  EXPECT_NE(std::string(p.validate().reason).find("exceed max_excursion (0.5 rad)"), std::string::npos)
      << p.validate().reason;
  // rules of a skipped phase do not apply
  p.multisine_periods = 0;
  EXPECT_TRUE(p.validate().ok());
  p = P{};
  p.reversal_cycles = 0;
  p.reversal_amplitude = 3.0;
  EXPECT_TRUE(p.validate().ok());
  // field ranges
  p = P{};
  p.plateau_count = -1;
  EXPECT_EQ(field_of(p), "plateau_count");
  p = P{};
  p.multisine_fade = 0.0;
  EXPECT_EQ(field_of(p), "multisine_fade");
  p = P{};
  p.acceleration = std::nan("");
  EXPECT_EQ(field_of(p), "acceleration");
}

TEST(Excitation, ScenarioLoaderNamesTheFullKeyPath) {
  try {
    (void)lash::io::parse_scenario("[reference]\nkind = \"excitation\"\n[reference.excitation]\nplateau_v_max = 2.0\n",
                                   "<t>");
    FAIL() << "accepted";
  } catch (const lash::io::ConfigError& e) {
    EXPECT_EQ(e.key(), "reference.excitation.plateau_v_max") << e.what();
  }
  const auto sc = lash::io::parse_scenario(
      "[reference]\nkind = \"excitation\"\noffset = 0.25\n[reference.excitation]\nreversal_cycles = 1\n", "<t>");
  EXPECT_EQ(sc.reference.kind, lash::ReferenceKind::excitation);
  EXPECT_EQ(sc.reference.excitation.reversal_cycles, 1);
  EXPECT_EQ(sc.reference.period(), 0.0);
  EXPECT_FALSE(sc.is_tracking());
  // sample_reference adds the offset to the excitation
  const auto pl = lash::excitation_plateau(sc.reference.excitation, 1);
  const double t = pl.positive_start + 0.5 * pl.hold;
  const auto r = lash::sample_reference(sc.reference, t);
  const auto e = sample_excitation(sc.reference.excitation, t);
  EXPECT_DOUBLE_EQ(r.theta_sd, 0.25 + e.theta_sd);
  EXPECT_DOUBLE_EQ(r.dtheta_sd, e.dtheta_sd);
  EXPECT_DOUBLE_EQ(r.ddtheta_sd, e.ddtheta_sd);
  EXPECT_NE(e.dtheta_sd, 0.0);
}

TEST(Excitation, MultisinePeakIsCheckedOnlyWhenTheReferenceIsAnExcitation) {
  // multisine_rms_velocity = 5 makes the peak exceed max_excursion: only the peak scan sees it
  lash::ReferenceParams<double> r;
  r.excitation.multisine_rms_velocity = 5.0;
  ASSERT_FALSE(r.excitation.validate().ok());
  EXPECT_TRUE(r.excitation.validate_nested().ok()) << r.excitation.validate_nested().reason;
  r.kind = lash::ReferenceKind::sine;
  EXPECT_TRUE(r.validate().ok()) << r.validate().reason;
  r.kind = lash::ReferenceKind::excitation;
  const lash::ParamError e = r.validate();
  ASSERT_FALSE(e.ok());
  EXPECT_STREQ(e.field, "excitation.multisine_rms_velocity");
  // the cheap rules still apply to the table whatever the kind
  r.kind = lash::ReferenceKind::step;
  r.excitation = P{};
  r.excitation.plateau_v_min = 0.6;
  EXPECT_STREQ(r.validate().field, "excitation.plateau_v_min");
  // and through the scenario loader, with the full key path
  try {
    (void)lash::io::parse_scenario(
        "[reference]\nkind = \"excitation\"\n[reference.excitation]\nmultisine_rms_velocity = 5.0\n", "<t>");
    FAIL() << "accepted";
  } catch (const lash::io::ConfigError& ce) {
    EXPECT_EQ(ce.key(), "reference.excitation.multisine_rms_velocity") << ce.what();
  }
  EXPECT_NO_THROW((void)lash::io::parse_scenario(
      "[reference]\nkind = \"sine\"\n[reference.excitation]\nmultisine_rms_velocity = 5.0\n", "<t>"));
}

// ---------------------------------------------------------------------------------------------------
TEST(Excitation, FloatAndDoubleAgree) {
  const P d;
  const ExcitationParams<float> f;
  ASSERT_TRUE(f.validate().ok());
  EXPECT_NEAR(lash::excitation_duration(f), lash::excitation_duration(d), 1e-4);
  const auto bd = lash::multisine_band(d);
  const auto bf = lash::multisine_band(f);
  EXPECT_EQ(bd.k_min, bf.k_min);
  EXPECT_EQ(bd.k_max, bf.k_max);
  const auto pk = peaks(d, 0, lash::excitation_duration(d), 1e-3);
  double ex_ = 0, ev = 0, ea = 0;
  for (double t = -0.1; t < lash::excitation_duration(d) + 0.1; t += 1e-3) {
    const float tf = static_cast<float>(t);
    const auto a = sample_excitation(d, static_cast<double>(tf));  // the same instant
    const auto b = sample_excitation(f, tf);
    ex_ = std::max(ex_, std::fabs(a.theta_sd - static_cast<double>(b.theta_sd)));
    ev = std::max(ev, std::fabs(a.dtheta_sd - static_cast<double>(b.dtheta_sd)));
    ea = std::max(ea, std::fabs(a.ddtheta_sd - static_cast<double>(b.ddtheta_sd)));
  }
  EXPECT_LT(ex_, 1e-5 * pk.x) << ex_;
  EXPECT_LT(ev, 1e-4 * pk.v) << ev;
  EXPECT_LT(ea, 1e-3 * pk.a) << ea;
  EXPECT_NEAR(lash::multisine_peak_bound(f), lash::multisine_peak_bound(d), 1e-5 * lash::multisine_peak_bound(d));
}

TEST(Excitation, SamplingAndValidatingDoNotAllocate) {
  const P d;
  const ExcitationParams<float> f;
  lash::ReferenceParams<double> r;
  r.kind = lash::ReferenceKind::excitation;
  double sink = 0;
  const lash::test_support::CountingScope scope;
  for (int i = 0; i < 20000; ++i) {
    const double t = 0.004 * i;
    sink += sample_excitation(d, t).theta_sd;
    sink += static_cast<double>(sample_excitation(f, static_cast<float>(t)).dtheta_sd);
    sink += lash::sample_reference(r, t).ddtheta_sd;
  }
  sink += d.validate().ok() ? 1 : 0;
  sink += f.validate().ok() ? 1 : 0;
  sink += lash::excitation_plateau(d, 3).hold + lash::excitation_duration(d);
  EXPECT_EQ(scope.count(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(Excitation, IsNoexcept) {
  const P p;
  static_assert(noexcept(sample_excitation(p, 0.0)), "sample_excitation must be noexcept");
  static_assert(noexcept(p.validate()), "validate must be noexcept");
  static_assert(noexcept(lash::excitation_duration(p)), "excitation_duration must be noexcept");
  SUCCEED();
}

// ---------------------------------------------------------------------------------------------------
TEST(Excitation, SimulatedScenarioTracksItAndReportsExcitationMetrics) {
  // The paper simulation's plant and gains with the physical preset, short phases.
  lash::sim::Scenario sc = lash::io::parse_scenario(
      "preset = \"physical\"\n[reference]\nkind = \"excitation\"\n[reference.excitation]\nreversal_cycles = 1\n"
      "plateau_count = 2\nplateau_hold = 1.0\nmultisine_periods = 1\n",
      "<t>");
  sc.simulation.duration = lash::excitation_duration(sc.reference.excitation);
  const auto res = lash::sim::simulate(sc);
  ASSERT_EQ(res.status, lash::sim::RunStatus::completed);
  const auto m = lash::sim::compute_metrics(res.trajectory, sc);
  EXPECT_EQ(m.kind, "excitation");
  EXPECT_EQ(m.window_start, 0.0);  // the whole run
  EXPECT_FALSE(m.static_error.has_value());
  EXPECT_FALSE(m.hysteresis_width.has_value());
  EXPECT_FALSE(lash::sim::envelope_growth(res.trajectory, sc).has_value());
  // the recorded reference is the excitation, and the load follows it
  double peak_ref = 0;
  for (std::size_t i = 0; i < res.trajectory.size(); ++i) {
    const double t = res.trajectory.at(i, lash::sim::Column::t);
    EXPECT_NEAR(res.trajectory.at(i, lash::sim::Column::theta_sd), sample_excitation(sc.reference.excitation, t).theta_sd,
                1e-12);
    peak_ref = std::max(peak_ref, std::fabs(res.trajectory.at(i, lash::sim::Column::theta_sd)));
  }
  EXPECT_GT(peak_ref, 0.3);
  EXPECT_LT(m.max_abs_e_s, 0.1 * peak_ref) << m.max_abs_e_s;
}

}  // namespace
