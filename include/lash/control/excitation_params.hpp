#pragma once
// The parameters of the identification excitation (lash/control/excitation.hpp, which states the
// trajectory and its three phases): ExcitationParams with its schema, and the value types that
// describe an excitation's timeline (TimeSpan, ExcitationSchedule, ExcitationPlateau, MultisineBand).
// Include lash/control/excitation.hpp to use them: validate() is defined there (its rules need the
// phases' geometry). C++17, no allocation.
#include <cstddef>
#include <limits>

#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

/// What a reference sample of an excitation belongs to (the `phase` column of `lash excite`).
enum class ExcitationPhase : int { rest = 0, reversals = 1, plateaus = 2, multisine = 3 };

template <typename T>
struct ExcitationParams {
  // shared
  T max_excursion = T(0.5);  ///< E: |theta_sd - offset| <= E over the whole trajectory [rad]
  T acceleration = T(0.5);   ///< a_max of every velocity change of (a) and (b) [rad/s^2]
  T rest = T(0.5);           ///< dwell at rest before each phase, between plateau moves and at the end [s]
  // (a) reversals
  int reversal_cycles = 3;          ///< n_rev back-and-forth cycles; 0 = phase skipped
  T reversal_amplitude = T(0.02);   ///< A_rev [rad]
  T reversal_velocity = T(0.02);    ///< v_rev [rad/s]
  // (b) plateaus
  int plateau_count = 6;            ///< n_p velocities; 0 = phase skipped
  T plateau_v_min = T(0.02);        ///< [rad/s]
  T plateau_v_max = T(0.4);         ///< [rad/s]
  T plateau_hold = T(1.5);          ///< requested hold per direction [s] (shortened to fit E)
  // (c) multisine
  int multisine_periods = 4;        ///< n_ms whole periods at full amplitude; 0 = phase skipped
  T multisine_period = T(5.0);      ///< T_p = 1 / f0 [s]
  T multisine_f_min = T(0.2);       ///< lowest harmonic frequency [Hz]
  T multisine_f_max = T(10.0);      ///< highest harmonic frequency [Hz]
  T multisine_rms_velocity = T(0.05);  ///< RMS of v_ms at full amplitude [rad/s]
  T multisine_fade = T(1.0);        ///< T_f: fade-in and fade-out [s]

  static constexpr int kMaxCycles = 1000;
  static constexpr int kMaxPlateaus = 64;
  static constexpr int kMaxPeriods = 10000;
  static constexpr int kMaxHarmonicIndex = 1000;  ///< k_max <= this (bounds validate()'s scan)
  static constexpr int kMaxHarmonics = 200;       ///< n <= this (bounds the cost of a sample)

  /// Field ranges, then the rules of the phases that are not skipped, the multisine's peak included.
  ParamError validate() const noexcept { return validate_rules(true); }
  /// validate() without the scan of the multisine's peak (the check as a table of [reference]).
  ParamError validate_nested() const noexcept { return validate_rules(false); }

 private:
  ParamError validate_rules(bool scan_peak) const noexcept;
};

/// Schema of ExcitationParams (lash/core/schema.hpp): [reference.excitation].
template <class V, class T>
void describe(V& v, ExcitationParams<T>& p) {
  using schema::closed_interval;
  v.number({"max_excursion", "rad", "E: |theta_sd - offset| <= E", schema::positive()}, p.max_excursion);
  v.number({"acceleration", "rad/s^2", "peak acceleration of every velocity change of the reversals and plateaus",
            schema::positive()},
           p.acceleration);
  v.number({"rest", "s", "dwell at rest before each phase, between plateau moves and at the end",
            schema::nonnegative()},
           p.rest);
  v.integer({"reversal_cycles", "", "slow back-and-forth cycles through the backlash",
             closed_interval(0, ExcitationParams<T>::kMaxCycles), "0 = skipped"},
            p.reversal_cycles);
  v.number({"reversal_amplitude", "rad", "amplitude of the reversal cycles", schema::positive()}, p.reversal_amplitude);
  v.number({"reversal_velocity", "rad/s", "velocity of the reversal cycles", schema::positive()}, p.reversal_velocity);
  v.integer({"plateau_count", "", "constant-velocity plateaus, log-spaced in [plateau_v_min, plateau_v_max]",
             closed_interval(0, ExcitationParams<T>::kMaxPlateaus), "0 = skipped"},
            p.plateau_count);
  v.number({"plateau_v_min", "rad/s", "lowest plateau velocity", schema::positive()}, p.plateau_v_min);
  v.number({"plateau_v_max", "rad/s", "highest plateau velocity", schema::positive()}, p.plateau_v_max);
  v.number({"plateau_hold", "s", "hold per plateau and direction (shortened to fit max_excursion)", schema::positive()},
           p.plateau_hold);
  v.integer({"multisine_periods", "", "whole multisine periods at full amplitude",
             closed_interval(0, ExcitationParams<T>::kMaxPeriods), "0 = skipped"},
            p.multisine_periods);
  v.number({"multisine_period", "s", "multisine period T_p (harmonics of 1/T_p)", schema::positive()}, p.multisine_period);
  v.number({"multisine_f_min", "Hz", "lowest multisine harmonic", schema::positive()}, p.multisine_f_min);
  v.number({"multisine_f_max", "Hz", "highest multisine harmonic", schema::positive()}, p.multisine_f_max);
  v.number({"multisine_rms_velocity", "rad/s", "RMS velocity of the multisine at full amplitude", schema::positive()},
           p.multisine_rms_velocity);
  v.number({"multisine_fade", "s", "multisine fade-in and fade-out", schema::positive()}, p.multisine_fade);
}

/// A time interval [start, end] [s].
template <typename T>
struct TimeSpan {
  T start = T(0);
  T end = T(0);
  T length() const noexcept { return end - start; }
  bool empty() const noexcept { return !(end > start); }
  bool contains(T t) const noexcept { return t >= start && t < end; }
};

/// The phase boundaries of an excitation (absolute times from t = 0). Skipped phases are empty spans
/// at the time they would have started.
template <typename T>
struct ExcitationSchedule {
  TimeSpan<T> reversals, plateaus, multisine;
  T duration = T(0);  ///< total, including the final rest [s]
};

/// One plateau of phase (b): its velocity, its hold and where the two holds lie (absolute times).
template <typename T>
struct ExcitationPlateau {
  T velocity = T(0);      ///< v_i [rad/s] (the negative hold runs at -v_i)
  T hold = T(0);          ///< h_i [s]
  T positive_start = T(0);  ///< the hold at +v_i is [positive_start, positive_start + hold]
  T negative_start = T(0);  ///< the hold at -v_i is [negative_start, negative_start + hold]
  T travel = T(0);        ///< D_i [rad]
};

/// The harmonics of phase (c): k = k_min .. k_max of f0 = 1 / multisine_period (count = 0: none).
/// A band edge within a relative 1e-5 of a harmonic counts as including it.
struct MultisineBand {
  int k_min = 0;
  int k_max = -1;
  int count() const noexcept { return k_max >= k_min ? k_max - k_min + 1 : 0; }
};

namespace detail::excitation {

/// Position [rad], velocity [rad/s] and acceleration [rad/s^2] of the trajectory at one time.
template <typename T>
struct Kin {
  T x = T(0), v = T(0), a = T(0);
};

}  // namespace detail::excitation

}  // namespace lash
