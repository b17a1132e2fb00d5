// Eigenvalues, frequency response and margins of the sampled loop (lash/analysis/sampled_loop.hpp).
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "lash/analysis/sampled_loop.hpp"
#include "lash/core/math.hpp"

namespace lash::analysis {
namespace {

using cd = std::complex<double>;

SampledMode mode_of(cd z, double T) {
  SampledMode m;
  m.z = z;
  if (std::abs(z) < 1e-12) {
    m.at_origin = true;
    m.p = cd(-std::numeric_limits<double>::infinity(), 0.0);
    m.damping = 1.0;
    m.natural_frequency = std::numeric_limits<double>::infinity();
    return m;
  }
  m.p = std::log(z) / T;
  m.natural_frequency = std::abs(m.p);
  m.damping = m.natural_frequency > 0 ? -m.p.real() / m.natural_frequency : 0.0;
  return m;
}

std::vector<cd> eigenvalues(const Eigen::MatrixXd& M) {
  std::vector<cd> v;
  if (M.rows() == 0) return v;
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) v.push_back(es.eigenvalues()[i]);
  return v;
}

/// Wrap an angle to (-pi, pi].
double wrap(double a) {
  a = std::fmod(a + pi, 2 * pi);
  if (a <= 0) a += 2 * pi;
  return a - pi;
}

}  // namespace

std::complex<double> loop_gain(const SampledLoop& loop, double omega) {
  const cd z = std::exp(cd(0.0, omega * loop.T));
  Eigen::MatrixXcd M = -loop.A.cast<cd>();
  M.diagonal().array() += z;
  const Eigen::VectorXcd x = M.partialPivLu().solve(loop.B.cast<cd>());
  return -(loop.C.cast<cd>() * x)(0, 0);
}

SampledAnalysis analyse_sampled(const SampledLoop& loop, int n_freq, double omega_min) {
  SampledAnalysis a;
  for (const cd& z : eigenvalues(loop.Phi)) a.modes.push_back(mode_of(z, loop.T));
  std::sort(a.modes.begin(), a.modes.end(), [](const SampledMode& x, const SampledMode& y) {
    return std::abs(x.z) != std::abs(y.z) ? std::abs(x.z) > std::abs(y.z) : x.z.imag() > y.z.imag();
  });
  a.spectral_radius = a.modes.empty() ? 0.0 : std::abs(a.modes.front().z);
  a.verdict = a.spectral_radius < 1.0 - 1e-9 ? SampledVerdict::stable
              : a.spectral_radius <= 1.0 + 1e-9 ? SampledVerdict::marginal
                                                : SampledVerdict::unstable;
  if (!a.modes.empty()) a.slowest = a.modes.front();
  a.continuous = eigenvalues(loop.Acont);
  std::sort(a.continuous.begin(), a.continuous.end(), [](cd x, cd y) { return x.real() > y.real(); });
  // Open-loop eigenvalues: the rigid-body double integrator sits at z = 1, which rounding moves by
  // about sqrt(machine epsilon); within 1e-6 of the unit circle counts as on it.
  for (const cd& z : eigenvalues(loop.A)) {
    if (std::abs(z) > 1.0 + 1e-6) ++a.margins.open_loop_unstable;
    else if (std::abs(z) >= 1.0 - 1e-6) ++a.margins.open_loop_on_circle;
  }

  // Frequency response, log-spaced up to the Nyquist frequency.
  const double w_hi = pi / loop.T;
  const double w_lo = std::min(omega_min, 1e-3 * w_hi);
  n_freq = std::max(n_freq, 16);
  FrequencyResponse& fr = a.response;
  fr.omega.resize(static_cast<std::size_t>(n_freq));
  fr.L.resize(static_cast<std::size_t>(n_freq));
  for (int i = 0; i < n_freq; ++i) {
    const double w = w_lo * std::pow(w_hi / w_lo, static_cast<double>(i) / (n_freq - 1));
    fr.omega[static_cast<std::size_t>(i)] = w;
    fr.L[static_cast<std::size_t>(i)] = loop_gain(loop, w);
  }
  LoopMargins& m = a.margins;
  m.modulus_margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < fr.L.size(); ++i) {
    const double d = std::abs(1.0 + fr.L[i]);
    if (d < m.modulus_margin) {
      m.modulus_margin = d;
      m.modulus_frequency = fr.omega[i];
    }
  }
  // Crossings between grid points, interpolated in log omega.
  for (std::size_t i = 1; i < fr.L.size(); ++i) {
    const cd L0 = fr.L[i - 1], L1 = fr.L[i];
    const double w0 = fr.omega[i - 1], w1 = fr.omega[i];
    const double g0 = std::log(std::abs(L0)), g1 = std::log(std::abs(L1));
    if ((g0 > 0) != (g1 > 0)) {  // gain crossover |L| = 1
      const double s = g0 / (g0 - g1);
      const double w = w0 * std::pow(w1 / w0, s);
      const cd Lc = loop_gain(loop, w);
      // Phase margin: the angle between L and -1 at the crossover, pi - |arg L| in [0, pi] (the phase
      // the loop may lose there before the curve passes through -1; the verdict says on which side it is).
      const double pm = pi - std::fabs(std::arg(Lc));
      const double pm_deg = pm * 180.0 / pi;
      if (pm_deg < m.phase_margin) {
        m.phase_margin = pm_deg;
        m.crossover_frequency = w;
      }
      // Extra delay tau that rotates L(w) onto -1: arg L - w tau = -pi (mod 2 pi), tau >= 0.
      double rot = wrap(std::arg(Lc) + pi);
      if (rot < 0) rot += 2 * pi;
      m.delay_margin = std::min(m.delay_margin, rot / w);
    }
    // Phase crossover: L crosses the negative real axis.
    if ((L0.imag() > 0) != (L1.imag() > 0) && (L0.real() < 0 || L1.real() < 0)) {
      const double s = L0.imag() / (L0.imag() - L1.imag());
      const double w = w0 * std::pow(w1 / w0, s);
      const cd Lc = loop_gain(loop, w);
      if (Lc.real() < 0) {
        const double r = std::abs(Lc);
        if (r < 1.0 && 1.0 / r < m.gain_margin) {
          m.gain_margin = 1.0 / r;
          m.gain_margin_frequency = w;
        }
        if (r > 1.0) m.gain_reduction_margin = std::max(m.gain_reduction_margin, 1.0 / r);
      }
    }
  }
  return a;
}

}  // namespace lash::analysis
