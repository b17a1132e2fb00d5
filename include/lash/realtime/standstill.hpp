#pragma once
// Standstill-aware friction sign and friction velocity for the sampled compensator (docs/standstill.md).
//
// The friction observer (11) and the friction estimate read the load velocity twice:
//   mu_hat' = -j mu_hat + j mu_c s - k0 e_s,      F_hat = G mu_hat + a2 v_f,
// with, in the paper's literal form, s = sgn_eps(v) = tanh(v / eps) and v_f = v (v: the load velocity
// the law uses). With encoders, v is a differentiated, quantised position whose resolution
//   v_q = q_s min(1/Ts, w_s)      (q_s = 2 pi / counts per rev, w_s the load estimator's bandwidth)
// is one or two orders above eps: at rest s flips between -1 and +1 with the count noise, mu_hat and
// F_hat follow, a2 v adds the velocity noise itself, and the torque chatters. StandstillMode selects s
// and v_f. "Still" means |v| <= v_b, with the band v_b = band_factor v_q (or velocity_band when set):
//   paper      : s = sgn_eps(v),                      v_f = v                      (the paper's form)
//   dead_band  : s = still ? 0 : sgn_eps(v),          v_f = still ? 0 : v
//   hysteresis : s = sigma,                           v_f = still ? 0 : v
//   reference  : s = still ? r + (1 - |r|) tau : sgn_eps(v),   r = sgn_eps(v_ref),
//                v_f = |v_ref| > v_b ? v_ref : (still ? 0 : v)
// where v_ref = theta_sd' is the reference velocity (friction feed-forward), and
//   sigma in {-1, 0, +1}, the direction of the last motion (0 until the load first moves): +1 once
//     v > v_b, -1 once v < -v_b, and, with position_hysteresis = h > 0 counts, a play operator on the
//     load position (an anchor follows theta_s at a distance h q_s; sigma is the way it last moved),
//     so that a reversal inside the band is seen after h counts;
//   tau in {-1, 0, +1}, the direction of the set point while the reference rests: -1 once
//     e_s > h_e q_s, +1 once e_s < -h_e q_s, held in between (h_e = max(h, 1) counts).
// Count noise below the hystereses and velocity noise below v_b never flip sigma or tau.
//
// Effect on the observer: at standstill s is held (or follows the reference), so (11) is a stable
// first-order filter, mu_hat -> mu_c s - k0 e_s / j, instead of being driven by a sign that flips
// with the count noise; v_f is 0 or the noise-free v_ref there. Away from standstill every mode is the
// paper's form, except that `reference` feeds the reference velocity forward in the viscous term.
//
// Real-time: noexcept, allocation-free, no I/O, a handful of compares; evaluate() is a pure function of
// the state and its inputs, commit() stores its result (the compensator commits only the samples it
// commits). C++17.
#include <cmath>
#include <cstdint>

#include "lash/core/fast_tanh.hpp"
#include "lash/core/math.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

enum class StandstillMode : std::uint8_t { paper = 0, dead_band = 1, reference = 2, hysteresis = 3 };
constexpr schema::EnumName<StandstillMode> kStandstillModeNames[] = {{"paper", StandstillMode::paper},
                                                                     {"dead_band", StandstillMode::dead_band},
                                                                     {"reference", StandstillMode::reference},
                                                                     {"hysteresis", StandstillMode::hysteresis}};

template <typename T>
struct StandstillParams {
  StandstillMode mode = StandstillMode::paper;
  T velocity_band = T(0);        ///< v_b [rad/s]; 0 = band_factor x the velocity resolution v_q
  T band_factor = T(1);          ///< v_b = band_factor v_q when velocity_band = 0 [-]
  T load_quantum = T(0);         ///< q_s, one load-encoder count [rad] (2 pi / counts per rev); 0 = unknown
  T position_hysteresis = T(0);  ///< h [load counts]; 0 = off (tau then uses 1 count)

  /// Field ranges, then: a mode other than paper needs a band (velocity_band, or load_quantum to
  /// derive it), and position_hysteresis needs load_quantum.
  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(schema::check_fields(*this));
    if (mode != StandstillMode::paper && !(velocity_band > T(0)) && !(load_quantum > T(0)))
      return schema::error(*this, velocity_band, "must be > 0 (or load_quantum set) when mode is not paper",
                           static_cast<double>(velocity_band));
    if (position_hysteresis > T(0) && !(load_quantum > T(0)))
      return schema::error(*this, load_quantum, "must be > 0 when position_hysteresis is on",
                           static_cast<double>(load_quantum));
    return {};
  }
  /// The band v_b at sample period Ts with a load velocity estimator of bandwidth w_s [rad/s].
  T band(T Ts, T w_s) const noexcept {
    if (velocity_band > T(0)) return velocity_band;
    const T rate = T(1) / Ts < w_s ? T(1) / Ts : w_s;
    return band_factor * load_quantum * rate;
  }
};

template <class V, class T>
void describe(V& v, StandstillParams<T>& p) {
  v.enumeration({"mode", "", "friction sign near standstill: paper, dead_band, reference or hysteresis"}, p.mode,
                kStandstillModeNames);
  v.number({"velocity_band", "rad/s", "standstill band v_b", schema::nonnegative(),
            "0 = band_factor x load_quantum x min(1/Ts, load filter bandwidth)"},
           p.velocity_band);
  v.number({"band_factor", "", "v_b in units of the velocity resolution", schema::positive()}, p.band_factor);
  v.number({"load_quantum", "rad", "one load-encoder count", schema::nonnegative(), "0 = unknown"}, p.load_quantum);
  v.number({"position_hysteresis", "counts", "load travel that flips a latched sign", schema::nonnegative(),
            "0 = off"},
           p.position_hysteresis);
}

/// The sign s and the velocity v_f of (11) and F_hat, with the latched signs' state.
template <typename T>
class StandstillLogic {
 public:
  struct State {
    T sigma = T(0);   ///< direction of the last motion, -1, 0 or +1
    T anchor = T(0);  ///< play-operator anchor on theta_s [rad]
    T tau = T(0);     ///< direction of the set point, -1, 0 or +1
  };
  struct Out {
    T sgn = T(0);  ///< s
    T v_f = T(0);  ///< v_f [rad/s]
    State next{};
  };

  /// inv_eps = 1 / eps of the law (0: exact sign). Non-real-time; params validated by the caller.
  void configure(const StandstillParams<T>& p, T Ts, T w_s, T inv_eps) noexcept {
    mode_ = p.mode;
    vb_ = p.mode == StandstillMode::paper ? T(0) : p.band(Ts, w_s);
    h_ = p.position_hysteresis * p.load_quantum;
    he_ = (p.position_hysteresis > T(1) ? p.position_hysteresis : T(1)) * p.load_quantum;
    inv_eps_ = inv_eps;
  }
  void reset(T theta_s) noexcept { s_ = State{T(0), theta_s, T(0)}; }
  StandstillMode mode() const noexcept { return mode_; }
  /// The band v_b [rad/s] (0 in paper mode).
  T band() const noexcept { return vb_; }
  const State& state() const noexcept { return s_; }

  /// One sample: load velocity v and position theta_s, reference velocity v_ref and load error e_s.
  /// Pure; commit(out.next) stores the state. Paper mode: s = sgn_eps(v), v_f = v.
  Out evaluate(T v, T theta_s, T v_ref, T e_s) const noexcept {
    Out o;
    o.next = s_;
    const bool still = !(std::fabs(v) > vb_);
    const T moving_v = still ? T(0) : v;
    switch (mode_) {
      case StandstillMode::paper:
        o.sgn = sgn_eps(v);
        o.v_f = v;
        break;
      case StandstillMode::dead_band:
        o.sgn = still ? T(0) : sgn_eps(v);
        o.v_f = moving_v;
        break;
      case StandstillMode::hysteresis: {
        T sigma = s_.sigma, a = s_.anchor;
        if (h_ > T(0)) {
          if (theta_s - a > h_) { a = theta_s - h_; sigma = T(1); }
          else if (a - theta_s > h_) { a = theta_s + h_; sigma = T(-1); }
        }
        if (!still) sigma = v > T(0) ? T(1) : T(-1);
        o.next.sigma = sigma;
        o.next.anchor = a;
        o.sgn = sigma;
        o.v_f = moving_v;
        break;
      }
      case StandstillMode::reference: {
        T tau = s_.tau;
        if (e_s > he_) tau = T(-1);
        else if (e_s < -he_) tau = T(1);
        o.next.tau = tau;
        const T r = sgn_eps(v_ref);
        o.sgn = still ? r + (T(1) - std::fabs(r)) * tau : sgn_eps(v);
        o.v_f = std::fabs(v_ref) > vb_ ? v_ref : moving_v;
        break;
      }
    }
    return o;
  }
  void commit(const State& next) noexcept { s_ = next; }

 private:
  T sgn_eps(T v) const noexcept { return inv_eps_ > T(0) ? fast_tanh(v * inv_eps_) : sign(v); }

  StandstillMode mode_ = StandstillMode::paper;
  T vb_ = T(0), h_ = T(0), he_ = T(0), inv_eps_ = T(0);
  State s_{};
};

}  // namespace lash
