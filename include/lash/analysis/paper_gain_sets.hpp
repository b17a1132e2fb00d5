#pragma once
// The paper's two gain sets as ControllerParams, for the stability analysis and its tests.
//   simulation (docs/model.md §7.1): the ControllerParams defaults (KP1 15, KD1 0.5, KP2 15, KD2 0.3, K 1,
//                           j0 0.1, k1 1, k2 0.01, k3 1; j = lambda/v_s = 10, G k0 = 1, docs/model.md §7.4)
//   experiment (docs/model.md §7.2): KP1 1, KD1 0.01, KP2 10, KD2 5, K 2 N m/rad, j0 0.48 rad, k1 1, k2 0.02,
//                           k3 1; J_m, f_m, J_s, N0 as in the simulation (docs/model.md §7.2 [A]);
//                           j0_hat(0) = 0.5 j0 = 0.24 rad (docs/model.md §7.4).
// Only the gains and the nominal model are touched: outer_loop_sign, variant, mode etc. are kept.
#include <stdexcept>
#include <string>

#include "lash/control/controller_params.hpp"

namespace lash::analysis {

enum class PaperGainSet { simulation = 0, experiment = 1 };

inline const char* to_string(PaperGainSet g) noexcept { return g == PaperGainSet::simulation ? "sim" : "exp"; }

/// Write the gain set `g` into `p` (see the header comment).
inline void apply_gain_set(ControllerParams<double>& p, PaperGainSet g) {
  const ControllerParams<double> d{};
  if (g == PaperGainSet::simulation) {
    p.gains = d.gains;
    p.model.K = d.model.K;
    p.model.j0 = d.model.j0;
    p.backlash_observer.k2 = d.backlash_observer.k2;
    p.backlash_observer.k3 = d.backlash_observer.k3;
    p.backlash_observer.j0_hat0 = d.backlash_observer.j0_hat0;
  } else {
    p.gains.KP1 = 1.0;
    p.gains.KD1 = 0.01;
    p.gains.KP2 = 10.0;
    p.gains.KD2 = 5.0;
    p.gains.k1 = 1.0;
    p.model.K = 2.0;
    p.model.j0 = 0.48;
    p.backlash_observer.k2 = 0.02;
    p.backlash_observer.k3 = 1.0;
    p.backlash_observer.j0_hat0 = 0.24;
  }
}

/// Parameters for gain set g, outer-loop sign s_out and observer variant v (everything else default).
inline ControllerParams<double> paper_params(PaperGainSet g, double s_out = -1.0,
                                             J0ObserverVariant v = J0ObserverVariant::A) {
  ControllerParams<double> p{};
  apply_gain_set(p, g);
  p.outer_loop_sign = s_out;
  p.backlash_observer.variant = v;
  return p;
}

}  // namespace lash::analysis
