#pragma once
// Excitation reference for system identification: a load trajectory theta_sd(t) (relative to the start
// position; the reference adds its offset) that excites what the two-mass identification needs, in
// three phases run one after the other, each optional and each starting and ending at rest at 0:
//
//   (a) reversals: n_rev slow back-and-forth cycles of amplitude A_rev at velocity v_rev (a triangle
//       wave with smooth reversals), so the motor crosses the dead zone slowly in both directions;
//   (b) plateaus: n_p constant velocities log-spaced in [v_min, v_max],
//           v_i = v_min (v_max / v_min)^(i / (n_p - 1)),  i = 0 .. n_p - 1   (n_p = 1: v_min),
//       each held for h_i in the positive, then in the negative direction (trapezoidal velocity
//       profiles: the position goes out by D_i = v_i (2 v_i / a_max + h_i) and comes back), for the
//       friction curve F(v). The moves start from b = -max_i D_i / 2 (reached and left by a trapezoidal
//       move at v_max or slower), so they use the whole range; the hold is limited by it:
//           h_i = min(hold, (2 E - 2 v_i^2 / a_max) / v_i);
//   (c) multisine: the harmonics k f0 (f0 = 1 / T_p) in [f_min, f_max], j = 1 .. n (k = k_min + j - 1),
//       with equal velocity amplitudes V and Schroeder phases phi_j = -pi j (j - 1) / n (a low crest
//       factor), for the inertias and the stiffness:
//           v_ms(tau) = V sum_j cos(2 pi k tau / T_p + phi_j),  V = rms sqrt(2 / n)
//           x_ms(tau) = V sum_j sin(2 pi k tau / T_p + phi_j) / (2 pi k f0)
//       run for n_ms whole periods at full amplitude between a fade-in and a fade-out of T_f each:
//       theta = w x_ms with w the 7th-order smoothstep 35u^4 - 84u^5 + 70u^6 - 20u^7 (u = s / T_f),
//       so the phase starts and ends at rest with zero acceleration and jerk.
//
// Every velocity change of (a) and (b) is a cycloidal blend over d = 2 |v1 - v0| / a_max:
//   v(s) = v0 + (v1 - v0) (u - sin(2 pi u) / (2 pi)),  u = s / d,
// whose acceleration (v1 - v0)(1 - cos(2 pi u)) / d peaks at exactly a_max and whose jerk is zero at
// both ends. So the whole trajectory has continuous position, velocity, acceleration and jerk,
// |acceleration| <= a_max in (a) and (b), and the excursion |theta| <= E (max_excursion): A_rev <= E,
// max_i D_i / 2 <= E, and the multisine's peak (bounded by multisine_peak_bound()) <= E.
//
// Timeline: rest, (a), rest, (b), rest, (c), rest; a skipped phase (count 0) has duration 0 and
// takes no rest. Before t = 0 and after the end the reference is at rest at 0.
//
// sample_excitation() is closed form (no table, no state): noexcept, no allocation, C++17, float or
// double. Its cost is O(n) trigonometric evaluations in the multisine and O(n_p) in the plateaus.
// validate() also bounds the multisine's peak by a scan of one period (16 k_max points x n harmonics,
// about 16 k_max n / 16 trigonometric calls): run it once at configuration, not per sample. As a
// table of [reference], validate_nested() runs every rule but that scan, and ReferenceParams::validate()
// adds the scan only when the reference is an excitation (so a sine or step scenario does not pay for it).
//
// The pieces: excitation_params.hpp (parameters and timeline types), excitation_moves.hpp (phases (a)
// and (b)), excitation_multisine.hpp (phase (c) and its peak bound); this header puts them on the
// timeline and validates the parameters.
#include <cmath>
#include <cstddef>
#include <limits>

#include "lash/control/excitation_moves.hpp"
#include "lash/control/excitation_multisine.hpp"
#include "lash/control/excitation_params.hpp"
#include "lash/control/reference_sample.hpp"
#include "lash/core/math.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

/// Phase boundaries and total duration.
template <typename T>
inline ExcitationSchedule<T> excitation_schedule(const ExcitationParams<T>& p) noexcept {
  namespace ex = detail::excitation;
  const T d[3] = {ex::Reversals<T>(p).duration(), ex::Plateaus<T>(p).duration(), ex::multisine_duration(p)};
  TimeSpan<T>* spans[3];
  ExcitationSchedule<T> s;
  spans[0] = &s.reversals;
  spans[1] = &s.plateaus;
  spans[2] = &s.multisine;
  T at = T(0);
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    if (d[i] > T(0)) {
      at += p.rest;
      any = true;
    }
    spans[i]->start = at;
    at += d[i];
    spans[i]->end = at;
  }
  s.duration = any ? at + p.rest : T(0);
  return s;
}

/// Total duration of the excitation [s] (0 when every phase is skipped).
template <typename T>
inline T excitation_duration(const ExcitationParams<T>& p) noexcept {
  return excitation_schedule(p).duration;
}

/// The phase that t falls in (rest between and around the phases).
template <typename T>
inline ExcitationPhase excitation_phase(const ExcitationParams<T>& p, T t) noexcept {
  const ExcitationSchedule<T> s = excitation_schedule(p);
  if (s.reversals.contains(t)) return ExcitationPhase::reversals;
  if (s.plateaus.contains(t)) return ExcitationPhase::plateaus;
  if (s.multisine.contains(t)) return ExcitationPhase::multisine;
  return ExcitationPhase::rest;
}

/// Plateau i (0 .. plateau_count - 1) of phase (b): velocity, hold, the two hold intervals.
template <typename T>
inline ExcitationPlateau<T> excitation_plateau(const ExcitationParams<T>& p, int i) noexcept {
  namespace ex = detail::excitation;
  ExcitationPlateau<T> r;
  if (i < 0 || i >= p.plateau_count) return r;
  const ex::Plateaus<T> pl(p);
  r.velocity = ex::plateau_velocity(p, i);
  r.hold = ex::plateau_hold(p, r.velocity);
  r.travel = ex::move_travel(r.velocity, r.hold, p.acceleration);
  const T ramp = T(2) * r.velocity / p.acceleration;
  const T start = excitation_schedule(p).plateaus.start + pl.pair_start(i);
  r.positive_start = start + ramp;
  r.negative_start = start + ex::move_duration(r.velocity, r.hold, p.acceleration) + p.rest + ramp;
  return r;
}

/// The excitation at time t: theta_sd [rad], dtheta_sd [rad/s], ddtheta_sd [rad/s^2], relative to
/// the start position (0 before t = 0 and after the end). Closed form; noexcept, no allocation.
template <typename T>
inline ReferenceSample<T> sample_excitation(const ExcitationParams<T>& p, T t) noexcept {
  namespace ex = detail::excitation;
  const ExcitationSchedule<T> s = excitation_schedule(p);
  ex::Kin<T> k;
  if (s.reversals.contains(t)) k = ex::Reversals<T>(p).at(t - s.reversals.start);
  else if (s.plateaus.contains(t)) k = ex::Plateaus<T>(p).at(t - s.plateaus.start);
  else if (s.multisine.contains(t)) k = ex::multisine_phase(p, t - s.multisine.start);
  ReferenceSample<T> r;
  r.theta_sd = k.x;
  r.dtheta_sd = k.v;
  r.ddtheta_sd = k.a;
  return r;
}

template <typename T>
ParamError ExcitationParams<T>::validate_rules(bool scan_peak) const noexcept {
  namespace ex = detail::excitation;
  LASH_RETURN_IF_INVALID(schema::check_fields(*this));
  if (reversal_cycles <= 0 && plateau_count <= 0 && multisine_periods <= 0)
    return schema::error(*this, reversal_cycles, "no phase: reversal_cycles, plateau_count and multisine_periods are all 0",
                         0.0);
  if (reversal_cycles > 0) {
    if (reversal_amplitude > max_excursion)
      return schema::error(*this, reversal_amplitude, "must be <= max_excursion", static_cast<double>(reversal_amplitude));
    if (reversal_amplitude < ex::Reversals<T>::min_amplitude(reversal_velocity, acceleration))
      return schema::error(*this, reversal_amplitude,
                           "too small for the reversal ramps: needs >= (2 + 4/pi^2) reversal_velocity^2 / acceleration",
                           static_cast<double>(reversal_amplitude));
  }
  if (plateau_count > 0) {
    if (plateau_v_min > plateau_v_max)
      return schema::error(*this, plateau_v_min, "must be <= plateau_v_max", static_cast<double>(plateau_v_min));
    if (!(plateau_v_max * plateau_v_max < acceleration * max_excursion))
      return schema::error(*this, plateau_v_max,
                           "leaves no constant-velocity hold within max_excursion: needs plateau_v_max^2 < acceleration * "
                           "max_excursion",
                           static_cast<double>(plateau_v_max));
  }
  if (multisine_periods > 0) {
    if (multisine_f_min > multisine_f_max)
      return schema::error(*this, multisine_f_min, "must be <= multisine_f_max", static_cast<double>(multisine_f_min));
    const MultisineBand b = ex::band(*this);
    if (b.count() <= 0)
      return schema::error(*this, multisine_f_max,
                           "no harmonic of 1/multisine_period in [multisine_f_min, multisine_f_max]",
                           static_cast<double>(multisine_f_max));
    if (b.k_max > kMaxHarmonicIndex)
      return schema::error(*this, multisine_f_max, "multisine_f_max * multisine_period must be <= 1000",
                           static_cast<double>(multisine_f_max));
    if (b.count() > kMaxHarmonics)
      return schema::error(*this, multisine_f_max, "more than 200 harmonics in [multisine_f_min, multisine_f_max]",
                           static_cast<double>(multisine_f_max));
    if (!scan_peak) return {};
    const T peak = multisine_peak_bound(*this);
    const T tol = T(1000) * std::numeric_limits<T>::epsilon();
    if (peak > max_excursion * (T(1) + tol)) {
      char why[ParamError::kReasonSize];
      std::size_t at = text::append(why, sizeof why, 0, "makes the multisine's peak (up to ");
      at = text::append_number(why, sizeof why, at, static_cast<double>(peak));
      at = text::append(why, sizeof why, at, " rad) exceed max_excursion (");
      at = text::append_number(why, sizeof why, at, static_cast<double>(max_excursion));
      text::append(why, sizeof why, at, " rad)");
      return schema::error(*this, multisine_rms_velocity, why, static_cast<double>(multisine_rms_velocity));
    }
  }
  return {};
}

}  // namespace lash
