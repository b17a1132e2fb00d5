#pragma once
// Sensor and actuator realism for the simulator's sampled mode (docs/realtime.md, "In the simulator").
//
// Every sampled simulation (simulation.sample_rate > 0) runs the RealtimeCompensator. What it reads at
// each controller sample t_k depends on these parameters:
//   ideal sensors (the default; !positions_only()): the plant's exact positions, velocities and load
//     acceleration at t_k (Measurement::has_dtheta_* and has_ddtheta_s set), with no delay: the
//     compensator takes the velocities as measured and the acceleration as measured (law.accel_source
//     = oracle) or from its own dirty-derivative filter on the measured velocity (filter).
//   positions_only(): any non-ideal encoder, a delay, or realtime = true. The SensorModel below reads
//     the two encoders; the compensator gets positions only and estimates velocities (tracking loops
//     with the bandwidths set here) and the acceleration (the law's dirty derivative) itself.
// The actuator clips the command, |U| <= torque_limit, in both cases (also the compensator's U_max,
// so its anti-wind-up acts); a finite limit alone does not make the sensors non-ideal.
//
// At each controller sample k the SensorModel "reads" the two encoders:
//   theta_meas = q floor((theta + n) / q),   q = 2 pi / counts_per_rev,   n ~ N(0, noise_std^2)
// (an incremental encoder counts whole increments: floor, so the reading is up to one count *below*
// the true angle; counts_per_rev = 0 means no quantisation, noise_std = 0 no noise). The noise is drawn
// from one std::mt19937_64 seeded with `seed` (motor then load at every sample): runs are reproducible,
// no wall clock is involved. The reading the controller gets at sample k is the one taken at sample
// k - delay_samples (a ring buffer of delay_samples + 1 readings, allocated once at construction and
// filled with the first reading).
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "lash/realtime/compensator.hpp"
#include "lash/core/math.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash::sim {

struct EncoderParams {
  double counts_per_rev = 0.0;  ///< counts per revolution of this shaft; 0 = ideal (no quantisation)
  double noise_std = 0.0;       ///< Gaussian noise on the angle before quantisation [rad]
  /// Field ranges (describe() below), then: a quantising encoder has at least 4 counts.
  ParamError validate() const noexcept;
  bool ideal() const noexcept { return counts_per_rev == 0.0 && noise_std == 0.0; }
  double quantum() const noexcept { return counts_per_rev > 0.0 ? 2.0 * pi / counts_per_rev : 0.0; }
};

/// Schema of EncoderParams (lash/core/schema.hpp): [sensors.motor], [sensors.load].
template <class V>
void describe(V& v, EncoderParams& e) {
  v.number({"counts_per_rev", "", "counts per revolution of this shaft", schema::nonnegative(), "0 = ideal"},
           e.counts_per_rev);
  v.number({"noise_std", "rad", "Gaussian noise on the angle before quantisation", schema::nonnegative()},
           e.noise_std);
}

inline ParamError EncoderParams::validate() const noexcept {
  LASH_RETURN_IF_INVALID(schema::check_fields(*this));
  if (counts_per_rev > 0.0 && counts_per_rev < 4.0)
    return schema::error(*this, counts_per_rev, "must be >= 4 (or 0 = ideal)", counts_per_rev);
  return {};
}

/// [sensors.standstill]: the compensator's friction sign near standstill (lash/realtime/standstill.hpp,
/// docs/standstill.md). mode = auto picks kAutoStandstillMode for positions-only sensors with a
/// quantising load encoder, and the paper's form otherwise (ideal sensors: exact velocities).
enum class StandstillChoice : std::uint8_t { automatic = 0, paper = 1, dead_band = 2, reference = 3, hysteresis = 4 };
constexpr schema::EnumName<StandstillChoice> kStandstillChoiceNames[] = {{"auto", StandstillChoice::automatic},
                                                                         {"paper", StandstillChoice::paper},
                                                                         {"dead_band", StandstillChoice::dead_band},
                                                                         {"reference", StandstillChoice::reference},
                                                                         {"hysteresis", StandstillChoice::hysteresis}};
/// What auto chooses with encoders (docs/standstill.md: the comparison).
inline constexpr StandstillMode kAutoStandstillMode = StandstillMode::reference;

struct SensorStandstill {
  StandstillChoice mode = StandstillChoice::automatic;
  double velocity_band = 0.0;          ///< [rad/s]; 0 = band_factor x the load velocity resolution
  double band_factor = 1.0;            ///< [-]
  double position_hysteresis = 2.0;    ///< [load counts]; 0 = off
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

template <class V>
void describe(V& v, SensorStandstill& s) {
  v.enumeration({"mode", "", "auto, paper, dead_band, reference or hysteresis (docs/standstill.md)"}, s.mode,
                kStandstillChoiceNames);
  v.number({"velocity_band", "rad/s", "standstill band v_b", schema::nonnegative(),
            "0 = band_factor x load quantum x min(sample rate, load_filter_bandwidth)"},
           s.velocity_band);
  v.number({"band_factor", "", "v_b in units of the load velocity resolution", schema::positive()}, s.band_factor);
  v.number({"position_hysteresis", "counts", "load travel that flips a latched sign", schema::nonnegative(),
            "0 = off"},
           s.position_hysteresis);
}

struct SensorParams {
  EncoderParams motor{};   ///< encoder on theta_e (reducer input / motor shaft)
  EncoderParams load{};    ///< encoder on theta_s (load)
  int delay_samples = 0;   ///< whole controller samples between reading and use
  int seed = 1;            ///< noise generator seed (>= 0; an int so that TOML/JSON carry it exactly)
  double torque_limit = std::numeric_limits<double>::infinity();  ///< actuator |U| limit [N m]
  bool realtime = false;   ///< positions only even with ideal encoders (velocities estimated, no tachometer)
  // RealtimeCompensator estimator settings used by the simulator (lash/realtime/compensator.hpp).
  double motor_filter_bandwidth = 300.0;  ///< tracking-loop bandwidth on theta_e [rad/s]
  double load_filter_bandwidth = 300.0;   ///< tracking-loop bandwidth on theta_s [rad/s]
  SensorStandstill standstill{};          ///< friction sign near standstill

  /// The compensator reads encoder positions only (non-ideal encoder, delay, or realtime = true);
  /// otherwise the sensors are ideal: exact positions, velocities and load acceleration.
  bool positions_only() const noexcept { return realtime || !motor.ideal() || !load.ideal() || delay_samples != 0; }
  /// Any effect at all: positions only or a finite torque limit (both need a sampled controller).
  bool active() const noexcept { return positions_only() || std::isfinite(torque_limit); }
  /// Field ranges (describe() below).
  ParamError validate() const noexcept;

  /// The compensator's standstill rule: [sensors.standstill] with auto resolved and the load
  /// quantum from load.counts_per_rev. Auto: kAutoStandstillMode when positions_only() and the load
  /// encoder quantises (its count sets the band), else the paper's form.
  StandstillParams<double> standstill_params() const noexcept {
    StandstillParams<double> p;
    p.velocity_band = standstill.velocity_band;
    p.band_factor = standstill.band_factor;
    p.load_quantum = load.quantum();
    p.position_hysteresis = p.load_quantum > 0.0 ? standstill.position_hysteresis : 0.0;
    switch (standstill.mode) {
      case StandstillChoice::automatic:
        p.mode = positions_only() && (p.load_quantum > 0.0 || p.velocity_band > 0.0) ? kAutoStandstillMode
                                                                                     : StandstillMode::paper;
        break;
      case StandstillChoice::paper: p.mode = StandstillMode::paper; break;
      case StandstillChoice::dead_band: p.mode = StandstillMode::dead_band; break;
      case StandstillChoice::reference: p.mode = StandstillMode::reference; break;
      case StandstillChoice::hysteresis: p.mode = StandstillMode::hysteresis; break;
    }
    return p;
  }

  /// The compensator parameters the simulator uses with law `law` at sample period Ts.
  /// Positions only: velocities and acceleration estimated. Ideal sensors: velocities measured, the
  /// acceleration measured for law.accel_source = oracle and filtered for filter; the estimators then
  /// run for the diagnostics only, their bandwidths capped at 0.5 / Ts (w Ts = 0.5: stable, so that any
  /// sample rate configures).
  RealtimeParams<double> compensator(const ControllerParams<double>& law, double Ts) const noexcept {
    RealtimeParams<double> p;
    p.law = law;
    p.sample_period = Ts;
    p.motor_filter.bandwidth = motor_filter_bandwidth;
    p.load_filter.bandwidth = load_filter_bandwidth;
    p.U_max = torque_limit;
    p.standstill = standstill_params();
    if (positions_only()) {
      p.velocity = SignalSource::estimated;
      p.acceleration = SignalSource::estimated;
    } else {
      p.velocity = SignalSource::measured;
      p.acceleration = law.accel_source == AccelSource::oracle ? SignalSource::measured : SignalSource::estimated;
      const double w_max = 0.5 / Ts;
      if (p.motor_filter.bandwidth > w_max) p.motor_filter.bandwidth = w_max;
      if (p.load_filter.bandwidth > w_max) p.load_filter.bandwidth = w_max;
    }
    return p;
  }
};


/// Schema of SensorParams (lash/core/schema.hpp): [sensors].
template <class V>
void describe(V& v, SensorParams& s) {
  v.table({"motor", "encoder on theta_e"}, s.motor);
  v.table({"load", "encoder on theta_s"}, s.load);
  v.integer({"delay_samples", "", "whole controller samples between reading and use", schema::closed_interval(0, 10000)},
            s.delay_samples);
  v.integer({"seed", "", "noise generator seed", schema::at_least(0)}, s.seed);
  v.number({"torque_limit", "N m", "actuator |U| limit", schema::positive_or_infinite(), "inf = no limit"},
           s.torque_limit);
  v.boolean({"realtime", "", "positions only even with ideal encoders (velocities estimated)"}, s.realtime);
  v.number({"motor_filter_bandwidth", "rad/s", "compensator tracking-loop bandwidth on theta_e", schema::positive()},
           s.motor_filter_bandwidth);
  v.number({"load_filter_bandwidth", "rad/s", "compensator tracking-loop bandwidth on theta_s", schema::positive()},
           s.load_filter_bandwidth);
  v.table({"standstill", "friction sign near standstill (docs/standstill.md)"}, s.standstill);
}

inline ParamError SensorParams::validate() const noexcept { return schema::check_fields(*this); }

/// The two encoders of the simulated bench (not real-time code: it lives on the simulator side).
class SensorModel {
 public:
  explicit SensorModel(const SensorParams& p)
      : p_(p), rng_(static_cast<std::uint64_t>(p.seed)), ring_(static_cast<std::size_t>(p.delay_samples) + 1u) {}

  /// Read both encoders at one controller sample (true angles in) and return the reading the
  /// controller receives now (delayed by delay_samples).
  Measurement<double> sample(double theta_e, double theta_s) {
    Measurement<double> m;
    m.theta_e = read(p_.motor, theta_e);
    m.theta_s = read(p_.load, theta_s);
    if (!primed_) {
      for (auto& r : ring_) r = m;
      primed_ = true;
    }
    ring_[head_] = m;
    head_ = (head_ + 1u) % ring_.size();
    return ring_[head_];  // the oldest entry: written delay_samples samples ago
  }
  const SensorParams& params() const noexcept { return p_; }

 private:
  double read(const EncoderParams& e, double theta) {
    double v = theta;
    if (e.noise_std > 0.0) v += e.noise_std * normal_(rng_);
    const double q = e.quantum();
    if (q > 0.0) v = q * std::floor(v / q);
    return v;
  }

  SensorParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Measurement<double>> ring_;
  std::size_t head_ = 0;
  bool primed_ = false;
};

}  // namespace lash::sim
