#pragma once
// A geared actuator unlike the paper's, logged in closed loop, for the output-error refinement's tests
// and benchmark (lash/identify/output_error.hpp).
//
// Plant (physical load-torque scaling, exact dead zone, Tustin friction):
//   N0 = 30, Jm = 2e-4 kg m^2, fm = 1e-3 N m s/rad, K = 5 N m/rad (motor side), h = 0.05 rad (motor
//   side), Js = 0.5 kg m^2, a0 = 2 N m, a1 = 3 N m, a2 = 1.5 N m s/rad, v_s = 0.05 rad/s.
// Loop: the sampled RealtimeCompensator at 1 kHz with the observers off (controller.mode =
//   observers_off: the PD cascade of law (31) with the nominal model's feed-forward, F_hat = w_hat = 0),
//   gains KP1 = 1, KD1 = 0.04, KP2 = 20, KD2 = 0.2, k1 = 0, stable for every plant parameter between
//   0.7 and 1.3 times these values; tracking 0.3 sin(2 pi t) rad; RK4 at dt = 0.25 ms (4 steps per
//   sample), a row per millisecond.
// Encoders: 4096 counts/rev on the motor, 2^18 on the load (the compensator estimates the velocities).
// The log holds what the encoders read, q floor(theta / q) (plus the encoder noise when asked: drawn
// here from its own generator, so the log's noise realisation is not the one the simulated controller
// saw), and the applied torque U.
#include <cmath>
#include <cstddef>
#include <random>
#include <string>

#include "lash/control/presets.hpp"
#include "lash/identify/identification.hpp"
#include "lash/identify/log.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::test {

struct ActuatorTruth {
  double N0 = 30.0, Jm = 2e-4, fm = 1e-3, K = 5.0, h = 0.05, Js = 0.5, a0 = 2.0, a1 = 3.0, a2 = 1.5, v_s = 0.05;
};

/// The closed loop of the actuator above over `duration` seconds.
inline sim::Scenario output_error_loop(double duration, const ActuatorTruth& a = {}) {
  sim::Scenario sc;
  sc.name = "output-error-case";
  apply_preset(Preset::physical, sc.plant, sc.controller);
  PlantParams<double>& p = sc.plant;
  p.N0 = a.N0;
  p.Jm = a.Jm;
  p.fm = a.fm;
  p.K = a.K;
  p.Js = a.Js;
  p.backlash.model = BacklashModel::deadzone;
  p.backlash.deadzone_halfwidth = DeadzoneHalfwidth::j0;
  p.backlash.j0 = a.h;
  p.friction.model = FrictionModel::tustin_level;
  p.friction.a0 = a.a0;
  p.friction.a1 = a.a1;
  p.friction.a2 = a.a2;
  p.friction.v_s = a.v_s;
  sc.controller.model = NominalModel<double>::from_plant(p);
  sc.controller.mode = ControllerMode::observers_off;
  Gains<double>& g = sc.controller.gains;
  g.KP1 = 1.0;
  g.KD1 = 0.04;
  g.KP2 = 20.0;
  g.KD2 = 0.2;
  g.k1 = 0.0;
  sc.reference.kind = ReferenceKind::sine;
  sc.reference.amplitude = 0.3;
  sc.reference.frequency = 1.0;
  sim::SimulationParams& s = sc.simulation;
  s.duration = duration;
  s.sample_rate = 1000.0;
  s.dt = 2.5e-4;
  s.decimation = 4;
  s.integrator = sim::Integrator::rk4;
  sc.sensors.motor.counts_per_rev = 4096.0;
  sc.sensors.load.counts_per_rev = 262144.0;
  sc.sensors.motor_filter_bandwidth = 500.0;
  sc.sensors.load_filter_bandwidth = 300.0;
  return sc;
}

/// Encoder noise of the log and of the loop that produced it: motor, load [rad] (about 0.3 count
/// on the motor encoder).
inline void add_encoder_noise(sim::Scenario& sc, double motor_std = 5e-4, double load_std = 5e-4 / 30.0) {
  sc.sensors.motor.noise_std = motor_std;
  sc.sensors.load.noise_std = load_std;
}

/// The encoder reading of angle theta: q floor((theta + n) / q).
inline double encoder_reading(const sim::EncoderParams& e, double theta, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  double v = theta;
  if (e.noise_std > 0.0) v += e.noise_std * normal(rng);
  const double q = e.quantum();
  return q > 0.0 ? q * std::floor(v / q) : v;
}

/// The log of a run of `sc` on its rows: time, the encoders' readings, the applied torque.
inline identify::Log log_of(const sim::Scenario& sc, const sim::SimulationResult& run, std::uint64_t seed = 7) {
  identify::Log log;
  log.source = "simulated " + sc.name;
  std::mt19937_64 rng(seed);
  const sim::Trajectory& tr = run.trajectory;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    log.t.push_back(tr.at(i, sim::Column::t));
    log.motor_position.push_back(encoder_reading(sc.sensors.motor, tr.at(i, sim::Column::theta_e), rng));
    log.load_position.push_back(encoder_reading(sc.sensors.load, tr.at(i, sim::Column::theta_s), rng));
    log.torque.push_back(tr.at(i, sim::Column::U));
  }
  return log;
}

/// A two-mass identification with the values a's times (1 + scale * the fixed relative errors
/// +25 % Jm, -30 % fm, -25 % K, +30 % h, -20 % Js, +30 % a0, -25 % a2, +20 % a1, -20 % v_s);
/// scale = 0 gives the truth. j0 = h / 4 and encoder_offset = 0 come along as identify_two_mass()
/// reports them.
inline identify::Identification perturbed_start(double scale, const ActuatorTruth& a = {}) {
  identify::Identification id;
  id.model = "two-mass";
  id.gear_ratio = a.N0;
  auto add = [&](const char* name, const char* unit, double value, double rel) {
    identify::Estimate e;
    e.name = name;
    e.unit = unit;
    e.value = value * (1.0 + scale * rel);
    e.std = 0.1 * std::fabs(e.value);
    id.parameters.push_back(e);
  };
  add("Jm", "kg m^2", a.Jm, 0.25);
  add("fm", "N m s/rad", a.fm, -0.30);
  add("K", "N m/rad", a.K, -0.25);
  add("deadzone_halfwidth", "rad", a.h, 0.30);
  add("j0", "rad", id.parameters.back().value / 4.0, 0.0);
  add("encoder_offset", "rad", 0.0, 0.0);
  add("Js", "kg m^2", a.Js, -0.20);
  add("a0", "N m", a.a0, 0.30);
  add("a2", "N m s/rad", a.a2, -0.25);
  add("a1", "N m", a.a1, 0.20);
  add("v_s", "rad/s", a.v_s, -0.20);
  return id;
}

}  // namespace lash::test
