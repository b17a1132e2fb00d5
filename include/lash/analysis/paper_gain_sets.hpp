#pragma once
// The paper's two gain sets as ControllerParams, for the stability analysis and its tests. The values
// are lash::paper::simulation and lash::paper::experiment (lash/core/paper_constants.hpp):
//   simulation (docs/model.md §7.1): the ControllerParams defaults (KP1 15, KD1 0.5, KP2 15, KD2 0.3, K 1,
//                           j0 0.1, k1 1, k2 0.01, k3 1; j = lambda/v_s = 10, G k0 = 1, docs/model.md §7.4)
//   experiment (docs/model.md §7.2): KP1 1, KD1 0.01, KP2 10, KD2 5, K 2 N m/rad, j0 0.48 rad, k1 1, k2 0.02,
//                           k3 1; J_m, f_m, J_s, N0 as in the simulation (docs/model.md §7.2 [A]);
//                           j0_hat(0) = 0.5 j0 = 0.24 rad (docs/model.md §7.4).
// Only the gains and the nominal model's K and j0 are touched: outer_loop_sign, variant, mode etc. are
// kept.
#include <stdexcept>
#include <string>

#include "lash/control/controller_params.hpp"
#include "lash/control/presets.hpp"

namespace lash::analysis {

enum class PaperGainSet { simulation = 0, experiment = 1 };

inline const char* to_string(PaperGainSet g) noexcept { return g == PaperGainSet::simulation ? "sim" : "exp"; }

/// Write the gain set `g` into `p` (see the header comment).
inline void apply_gain_set(ControllerParams<double>& p, PaperGainSet g) {
  if (g == PaperGainSet::simulation) {
    const ControllerParams<double> d{};  // the defaults are the simulation's (§7.1)
    p.gains = d.gains;
    p.model.K = d.model.K;
    p.model.j0 = d.model.j0;
    p.backlash_observer.k2 = d.backlash_observer.k2;
    p.backlash_observer.k3 = d.backlash_observer.k3;
    p.backlash_observer.j0_hat0 = d.backlash_observer.j0_hat0;
  } else {
    PlantParams<double> unused{};  // apply_paper_experiment also sets the plant's K and j0
    apply_paper_experiment(unused, p);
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
