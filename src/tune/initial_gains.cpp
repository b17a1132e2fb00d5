// Pole placement of the base loop (lash/tune/initial_gains.hpp).
#include "lash/tune/initial_gains.hpp"

#include <algorithm>
#include <cmath>

#include "lash/core/math.hpp"
#include "lash/model/load_torque_scaling.hpp"

namespace lash::tune {

std::optional<Gains<double>> place_base_loop(const ControllerParams<double>& c, double wi, double wo, double zeta) {
  const NominalModel<double>& m = c.model;
  const double S = load_torque_scale(m.load_torque_scaling, m.N0);
  const double s = c.outer_loop_sign;
  const double k1 = c.gains.k1;
  // (p^2 + a1 p + a0)(p^2 + b1 p + b0)
  const double a1 = 2 * zeta * wi, a0 = wi * wi, b1 = 2 * zeta * wo, b0 = wo * wo;
  const double c3 = a1 + b1, c2 = a0 + b0 + a1 * b1, c1 = a1 * b0 + b1 * a0, c0 = a0 * b0;
  const double q = m.Js * m.Jm / (m.K * S);
  Gains<double> g = c.gains;
  g.KD1 = m.Jm * c3 - m.fm;
  if (!(g.KD1 > 0)) return std::nullopt;
  // KP2, KD2 from c0 and c1 for a given KP1; the residual of c2.
  auto fill = [&](double KP1, Gains<double>& r) {
    r.KP1 = KP1;
    r.KP2 = (m.N0 - q * c0 / KP1) / s;
    r.KD2 = (((m.fm + r.KD1) * m.N0 - q * c1) / s - r.KD1 * r.KP2) / KP1;
    const double A2 = m.Jm * m.N0 + m.Js / S - s * r.KD1 * r.KD2;
    return (k1 + KP1 / m.K) * m.K / m.Jm + A2 / q - c2;
  };
  std::optional<Gains<double>> best;
  double lo = 1e-8, f_lo = 0;
  Gains<double> t = g;
  f_lo = fill(lo, t);
  for (int i = 1; i <= 280; ++i) {
    const double hi = 1e-8 * std::pow(10.0, i * 0.05);  // up to 1e6
    const double f_hi = fill(hi, t);
    if (std::isfinite(f_lo) && std::isfinite(f_hi) && (f_lo > 0) != (f_hi > 0)) {
      double a = lo, b = hi, fa = f_lo;
      for (int k = 0; k < 200; ++k) {
        const double mid = std::sqrt(a * b);
        const double fm = fill(mid, t);
        if ((fm > 0) == (fa > 0)) {
          a = mid;
          fa = fm;
        } else {
          b = mid;
        }
      }
      Gains<double> r = g;
      fill(std::sqrt(a * b), r);
      if (r.KP1 > 0 && r.KP2 > 0 && r.KD2 > 0) {
        best = r;
        break;
      }
    }
    lo = hi;
    f_lo = f_hi;
  }
  return best;
}

std::optional<StartingPoint> initial_gains(const ControllerParams<double>& c, double rate, double estimator_bandwidth) {
  StartingPoint sp;
  const double filt = std::min({c.filters.omega_f, c.filters.omega_a, estimator_bandwidth});
  const double w_rule = std::min(2 * pi * rate / 100.0, filt / 2.0);
  // The rule's pair first; then slower and faster inner pairs (never above filt / 2) and outer pairs
  // from wi / 4 towards wi / 64 and up to wi: the first that places the poles with positive gains.
  for (double fi : {1.0, 0.5, 1.5, 2.0, 0.25}) {
    const double wi = std::min(w_rule * fi, filt / 2.0);
    for (double fo : {0.25, 0.125, 0.0625, 0.03125, 0.015625, 0.5, 1.0}) {
      if (auto g = place_base_loop(c, wi, wi * fo, sp.zeta)) {
        sp.gains = *g;
        sp.omega_inner = wi;
        sp.omega_outer = wi * fo;
        return sp;
      }
    }
  }
  return std::nullopt;
}

}  // namespace lash::tune
