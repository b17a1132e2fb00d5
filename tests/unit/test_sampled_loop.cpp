// The sampled-data loop (lash/analysis/sampled_loop.hpp) checked three ways:
//  * as the rate grows its eigenvalues map onto those of the continuous loop through z = e^{pT}: the
//    error of p = ln(z)/T falls like T (first order: the law's forward-Euler update and the hold), so
//    halving T halves it, and at 64 kHz it is below 1.5 % of |p| + 1 1/s (0.4 % without the delay);
//  * its continuous counterpart is the simulator's analytic Jacobian (lash/sim/closed_loop_jacobian.hpp);
//  * against a simulation of the same components (Plant integrated by RK4 at T/20 with the torque
//    held, RealtimeCompensator on encoder positions, one-sample computation delay, a ramp reference
//    in steady sliding): where the analysis says unstable the oscillation grows at Re p, where it says
//    stable it decays at Re p, at the frequency Im p, and so with the damping zeta of the mode.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>
#include <limits>

#include "lash/analysis/sampled_loop.hpp"
#include "lash/control/presets.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/closed_loop_jacobian.hpp"
#include "lash/sim/sensors.hpp"

using namespace lash;
using cd = std::complex<double>;

namespace {

struct LoopSetup {
  PlantParams<double> plant{};
  ControllerParams<double> law{};
};

/// The paper's experiment (regulation gains, K = 2, j0 = 0.48), preset paper_corrected.
LoopSetup experiment() {
  LoopSetup s;
  apply_preset(Preset::paper_corrected, s.plant, s.law);
  s.plant.K = paper::experiment::K;
  s.plant.backlash.j0 = paper::experiment::j0;
  s.law.model = NominalModel<double>::from_plant(s.plant);
  s.law.gains.KP1 = paper::experiment::KP1;
  s.law.gains.KD1 = paper::experiment::KD1;
  s.law.gains.KP2 = paper::experiment::KP2;
  s.law.gains.KD2 = paper::experiment::KD2;
  s.law.backlash_observer.k2 = paper::experiment::k2;
  s.law.backlash_observer.j0_hat0 = paper::experiment::j0_hat0;
  return s;
}

RealtimeParams<double> compensator(const LoopSetup& s, double rate, bool encoders) {
  sim::SensorParams sp;
  sp.realtime = encoders;
  return sp.compensator(s.law, 1.0 / rate);
}

/// Largest distance of a continuous eigenvalue to its nearest sampled p (greedy matching), relative to
/// |p| + 1.
double mapping_error(const analysis::SampledAnalysis& a) {
  std::vector<cd> ps;
  for (const auto& m : a.modes)
    if (!m.at_origin) ps.push_back(m.p);
  double worst = 0;
  for (const cd& p : a.continuous) {
    auto it = std::min_element(ps.begin(), ps.end(), [&](cd x, cd y) { return std::abs(x - p) < std::abs(y - p); });
    worst = std::max(worst, std::abs(*it - p) / (std::abs(p) + 1.0));
    ps.erase(it);
  }
  return worst;
}

}  // namespace

TEST(SampledLoop, EigenvaluesConvergeToContinuousAtFirstOrder) {
  for (const LoopSetup& s : {LoopSetup{}, experiment()}) {
    for (int delay : {0, 1}) {
      SCOPED_TRACE("delay " + std::to_string(delay) + " K " + std::to_string(s.plant.K));
      std::vector<double> err;
      for (double rate : {4000.0, 8000.0, 16000.0, 32000.0, 64000.0}) {
        analysis::SampledLoopOptions o;
        o.delay = delay;
        const auto loop = analysis::sampled_loop(s.plant, compensator(s, rate, false), o);
        const auto a = analysis::analyse_sampled(loop, 64);
        ASSERT_EQ(a.continuous.size(), loop.Acont.rows());
        err.push_back(mapping_error(a));
      }
      for (std::size_t i = 3; i < err.size(); ++i) {  // the last two halvings: asymptotic
        const double order = std::log2(err[i - 1] / err[i]);
        EXPECT_GT(order, 0.85) << i;
        EXPECT_LT(order, 1.15) << i;
      }
      EXPECT_LT(err.back(), 0.015);
      RecordProperty("error_64kHz_delay" + std::to_string(delay), std::to_string(err.back()));
    }
  }
}

TEST(SampledLoop, ContinuousCounterpartIsTheSimulatorJacobian) {
  LoopSetup s;
  s.plant.friction.model = FrictionModel::paper_dynamic;  // keeps the plant's mu state in the loop
  s.law.model = NominalModel<double>::from_plant(s.plant);
  s.law.accel_source = AccelSource::filter;
  const auto loop = analysis::sampled_loop(s.plant, compensator(s, 1000.0, false), {});
  ASSERT_EQ(loop.Acont.rows(), 10);
  // The operating point of the header: v = max(10 v_s, 1000 eps) = 1, dtheta = 80 max(j0, j0_hat0).
  const double v = 1.0, dth = 80.0 * s.plant.backlash.j0;
  ReferenceParams<double> ref{};
  ref.kind = ReferenceKind::step;
  ref.amplitude = 0.0;
  const sim::ClosedLoopSystem sys(Plant<double>(s.plant), CompensatingController<double>(s.law), ref);
  sim::ClosedLoopState x{};
  x[PlantIndex::theta_e] = dth;
  x[PlantIndex::dtheta_e] = s.plant.N0 * v;
  x[PlantIndex::dtheta_s] = v;
  x[PlantIndex::mu] = s.plant.friction.mu_c();
  x[sim::kPlantStates + ControllerIndex::mu_hat] = s.law.mu_c();
  x[sim::kPlantStates + ControllerIndex::j0_hat] = s.law.backlash_observer.j0_hat0;
  sim::ClosedLoopMatrix J{};
  const sim::ClosedLoopJacobian jac(sys);
  jac(x, 0.0, J);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      EXPECT_NEAR(loop.Acont(i, j), J[i][j], 1e-6 * (1.0 + std::fabs(J[i][j]))) << i << "," << j;
}

namespace {

struct Measured {
  double sigma = 0, omega = 0;  // growth rate [1/s], frequency [rad/s]
  bool finite = true;
};

/// The real loop in steady sliding on a ramp at v = 1 rad/s (the analysis' operating point), encoders
/// only, one-sample computation delay; returns the growth rate and frequency of the oscillation of the
/// load acceleration (first differences of the load velocity at the samples) from its peaks in [t0, t1].
Measured simulate(LoopSetup s, double rate, double t0, double t1, bool kick) {
  if (!kick) s.law.friction_observer.mu_hat0 = s.law.mu_c();  // start the observer on the steady friction
  const double T = 1.0 / rate, v = 1.0;
  const Plant<double> plant(s.plant);
  RealtimeCompensator<double> rt;
  EXPECT_TRUE(rt.configure(compensator(s, rate, true)).ok());
  // Steady sliding: S C = F(v) with C = K (dtheta - 4 j0) on the saturated side.
  Plant<double>::State xp{};
  xp[PlantIndex::dtheta_s] = v;
  xp[PlantIndex::dtheta_e] = s.plant.N0 * v;
  const double F = plant.forces(xp).F;
  xp[PlantIndex::theta_e] = F / (s.plant.load_scale() * s.plant.K) + 4 * s.plant.backlash.j0;
  Measurement<double> m0;
  m0.theta_e = xp[PlantIndex::theta_e];
  m0.theta_s = 0.0;
  m0.dtheta_e = xp[PlantIndex::dtheta_e];
  m0.dtheta_s = v;
  m0.has_dtheta_e = m0.has_dtheta_s = true;
  ReferenceSample<double> ref{0.0, v, 0.0};
  rt.reset(m0, ref);
  const int sub = 20;
  const double h = T / sub;
  double u_applied = 0.0, u_next = 0.0, v_prev = v;
  std::vector<double> t_peak, a_peak;
  double a1 = 0, a2 = 0;  // the last two differences
  double last_max = std::numeric_limits<double>::quiet_NaN(), t_max = 0;
  bool collecting = true;
  Measured out;
  const long n = static_cast<long>(t1 / T);
  for (long k = 0; k < n; ++k) {
    const double t = k * T;
    Measurement<double> m;
    m.theta_e = xp[PlantIndex::theta_e];
    m.theta_s = xp[PlantIndex::theta_s];
    ref.theta_sd = v * t;
    const Command<double> c = rt.step(m, ref);
    u_applied = u_next;  // one-sample computation delay
    u_next = c.U;
    auto f = [&](const Plant<double>::State& x, Plant<double>::State& dx) { plant.derivatives(x, u_applied, dx); };
    for (int i = 0; i < sub; ++i) {
      Plant<double>::State k1, k2, k3, k4, y;
      f(xp, k1);
      for (int j = 0; j < 5; ++j) y[j] = xp[j] + 0.5 * h * k1[j];
      f(y, k2);
      for (int j = 0; j < 5; ++j) y[j] = xp[j] + 0.5 * h * k2[j];
      f(y, k3);
      for (int j = 0; j < 5; ++j) y[j] = xp[j] + h * k3[j];
      f(y, k4);
      for (int j = 0; j < 5; ++j) xp[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    if (!std::isfinite(xp[PlantIndex::dtheta_s]) || std::fabs(xp[PlantIndex::dtheta_s] - v) > 0.5) {
      out.finite = false;  // left the sliding region (or diverged)
      break;
    }
    const double a = xp[PlantIndex::dtheta_s] - v_prev;
    v_prev = xp[PlantIndex::dtheta_s];
    // Half the swing from each local maximum to the next local minimum: slow offsets cancel.
    if (k >= 2 && a1 > a2 && a1 >= a) {
      last_max = a1;
      t_max = t - T;
    }
    if (k >= 2 && a1 < a2 && a1 <= a && std::isfinite(last_max) && t_max > t0) {
      // Only while the oscillation is small (load acceleration amplitude below 2 rad/s^2): larger
      // swings leave the region where the loop is affine.
      if (0.5 * (last_max - a1) > 2.0 * T) collecting = false;
      if (collecting) t_peak.push_back(t_max);
      if (collecting) a_peak.push_back(std::log(0.5 * (last_max - a1)));
      last_max = std::numeric_limits<double>::quiet_NaN();
    }
    a2 = a1;
    a1 = a;
  }
  // Least-squares slope of log peak against time; frequency from the mean peak spacing.
  const double N = static_cast<double>(t_peak.size());
  if (N < 10) return out;
  double st = 0, sa = 0, stt = 0, sta = 0;
  for (std::size_t i = 0; i < t_peak.size(); ++i) {
    st += t_peak[i];
    sa += a_peak[i];
    stt += t_peak[i] * t_peak[i];
    sta += t_peak[i] * a_peak[i];
  }
  out.sigma = (N * sta - st * sa) / (N * stt - st * st);
  out.omega = 2 * pi * (N - 1) / (t_peak.back() - t_peak.front());
  return out;
}

/// The oscillatory mode of the analysis nearest to omega.
analysis::SampledMode mode_near(const analysis::SampledAnalysis& a, double omega) {
  analysis::SampledMode best;
  double d = 1e300;
  for (const auto& m : a.modes)
    if (!m.at_origin && m.p.imag() > 0 && std::fabs(m.p.imag() - omega) < d) {
      d = std::fabs(m.p.imag() - omega);
      best = m;
    }
  return best;
}

}  // namespace

TEST(SampledLoop, SimulationDivergesWhereUnstableAndDecaysAtTheModesRate) {
  const LoopSetup s = experiment();
  struct Case {
    double rate, t0, t1;
    bool kick;
  };
  for (const Case c : {Case{400.0, 0.2, 12.0, false}, Case{450.0, 2.0, 20.0, false}, Case{500.0, 3.0, 12.0, true}}) {
    SCOPED_TRACE("rate " + std::to_string(c.rate));
    const auto loop = analysis::sampled_loop(s.plant, compensator(s, c.rate, true), {});
    const auto a = analysis::analyse_sampled(loop, 64);
    const Measured sim = simulate(s, c.rate, c.t0, c.t1, c.kick);
    const analysis::SampledMode md = mode_near(a, sim.omega);
    EXPECT_NEAR(sim.omega, md.p.imag(), 0.01 * md.p.imag());
    EXPECT_NEAR(sim.sigma, md.p.real(), 0.05 + 0.05 * std::fabs(md.p.real()));
    const double zeta_sim = -sim.sigma / std::hypot(sim.sigma, sim.omega);
    EXPECT_NEAR(zeta_sim, md.damping, 1e-3);
    if (c.rate < 480.0) EXPECT_EQ(a.verdict, analysis::SampledVerdict::unstable);
    else EXPECT_EQ(a.verdict, analysis::SampledVerdict::stable);
    EXPECT_EQ(sim.sigma > 0, a.verdict == analysis::SampledVerdict::unstable);
    EXPECT_EQ(!sim.finite, a.verdict == analysis::SampledVerdict::unstable);  // grew out of the region by t1
    RecordProperty("sigma_sim_" + std::to_string(static_cast<int>(c.rate)), std::to_string(sim.sigma));
    RecordProperty("sigma_analysis_" + std::to_string(static_cast<int>(c.rate)), std::to_string(md.p.real()));
  }
}
