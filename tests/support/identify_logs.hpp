#pragma once
// Synthetic logs for the identification tests and benchmark: a rigid axis and a two-mass actuator
// (lash::Plant) integrated by fine fixed-step RK4 under a sampled (1 kHz, zero-order hold) PD loop, with
// encoder quantisation (floor to whole counts, as lash/sim/sensors.hpp), Gaussian position noise and
// Gaussian torque measurement noise, all from one seeded std::mt19937_64.
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "lash/identify/log.hpp"
#include "lash/model/plant.hpp"
#include "lash/sim/scenario.hpp"
#include "lash/sim/simulator.hpp"

namespace lash::test {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// A reference position with its first two derivatives.
struct RefSample {
  double q = 0.0, v = 0.0, a = 0.0;
};

/// Sum of sines q = sum A_i sin(2 pi f_i t + phi_i).
struct Multisine {
  std::vector<std::array<double, 3>> terms;  ///< amplitude, frequency [Hz], phase
  RefSample operator()(double t) const {
    RefSample r;
    for (const auto& s : terms) {
      const double w = kTwoPi * s[1], ph = w * t + s[2];
      r.q += s[0] * std::sin(ph);
      r.v += s[0] * w * std::cos(ph);
      r.a -= s[0] * w * w * std::sin(ph);
    }
    return r;
  }
};

/// Constant-velocity plateaus at each speed of `speeds`, forward then backward (levels s1, -s1, s2,
/// -s2, ...), each held for `hold` seconds and entered by a raised-cosine velocity transition of `ramp`
/// seconds from the previous level (the last level before the first). Periodic: the displacements of a
/// cycle cancel.
class Plateaus {
 public:
  Plateaus(const std::vector<double>& speeds, double hold, double ramp) : hold_(hold), ramp_(ramp) {
    for (double s : speeds) {
      levels_.push_back(s);
      levels_.push_back(-s);
    }
  }
  double cycle() const { return (hold_ + ramp_) * static_cast<double>(levels_.size()); }
  RefSample operator()(double t) const {
    const double pi = std::numbers::pi;
    const std::size_t m = levels_.size();
    t = std::fmod(t, cycle());
    double q = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      const double va = levels_[(k + m - 1) % m], vb = levels_[k];
      if (t < ramp_) {
        RefSample r;
        r.v = va + (vb - va) * (1.0 - std::cos(pi * t / ramp_)) / 2.0;
        r.a = (vb - va) * pi / (2.0 * ramp_) * std::sin(pi * t / ramp_);
        r.q = q + va * t + (vb - va) * (t / 2.0 - ramp_ / (2.0 * pi) * std::sin(pi * t / ramp_));
        return r;
      }
      q += (va + vb) * ramp_ / 2.0;
      t -= ramp_;
      if (t < hold_) return RefSample{q + vb * t, vb, 0.0};
      q += vb * hold_;
      t -= hold_;
    }
    return RefSample{q, levels_.front(), 0.0};
  }

 private:
  std::vector<double> levels_;
  double hold_, ramp_;
};

/// The sum of two references.
template <class A, class B>
struct Sum {
  A a;
  B b;
  RefSample operator()(double t) const {
    const RefSample x = a(t), y = b(t);
    return RefSample{x.q + y.q, x.v + y.v, x.a + y.a};
  }
};

/// Encoder reading q floor((theta + n) / q), q = 2 pi / counts (counts 0: no quantisation).
inline double read_encoder(double theta, double counts, double noise_std, std::mt19937_64& rng) {
  std::normal_distribution<double> nd(0.0, 1.0);
  double v = theta;
  if (noise_std > 0.0) v += noise_std * nd(rng);
  if (counts > 0.0) {
    const double q = kTwoPi / counts;
    v = q * std::floor(v / q);
  }
  return v;
}

struct Noise {
  double torque_std = 0.0;      ///< on the logged torque [N m]
  double motor_counts = 0.0;    ///< counts per revolution (0: none)
  double motor_noise = 0.0;     ///< [rad]
  double load_counts = 0.0;
  double load_noise = 0.0;
  double motor_zero = 0.0;      ///< the motor encoder's zero against the load's [rad]: read theta_e + motor_zero
  std::uint64_t seed = 1;
};

// ---------------------------------------------------------------------------------------- rigid axis
/// J q'' = tau - F(q') - offset, F per direction: v > 0: a0p + excess e^{-v/vs} + a2p v,
/// v < 0: -(a0n + excess e^{v/vs}) + a2n v, with the sign smoothed as tanh(v / eps).
struct RigidTruth {
  double J = 0.05, offset = 0.12;
  double a0_pos = 0.8, a0_neg = 0.8, a2_pos = 0.3, a2_neg = 0.3;
  double excess = 0.0, v_s = 0.1;  ///< Stribeck excess a1 - a0 (0: no Stribeck term)
  double eps = 2e-4;
  double friction(double v) const {
    const double s = std::tanh(v / eps);
    if (v >= 0.0) return (a0_pos + excess * std::exp(-v / v_s)) * s + a2_pos * v;
    return (a0_neg + excess * std::exp(v / v_s)) * s + a2_neg * v;
  }
};

template <class Ref>
identify::Log rigid_log(const RigidTruth& p, const Ref& ref, double duration, const Noise& noise,
                        double bandwidth_hz = 8.0, double fs = 1000.0, int substeps = 50) {
  std::mt19937_64 rng(noise.seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  const double Ts = 1.0 / fs, h = Ts / substeps;
  const double wn = kTwoPi * bandwidth_hz;
  const double Kp = p.J * wn * wn, Kd = 2.0 * 0.8 * wn * p.J;
  identify::Log log;
  log.source = "synthetic rigid";
  const std::size_t n = static_cast<std::size_t>(std::lround(duration * fs)) + 1;
  const RefSample r0 = ref(0.0);
  double q = r0.q, v = r0.v, q_prev_meas = r0.q, v_est = r0.v;
  auto acc = [&p](double vv, double tau) { return (tau - p.friction(vv) - p.offset) / p.J; };
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * Ts;
    const double qm = read_encoder(q, noise.motor_counts, noise.motor_noise, rng);
    // Velocity estimate: first-order low-pass (200 Hz) of the backward difference.
    if (k > 0) v_est += (1.0 - std::exp(-kTwoPi * 200.0 * Ts)) * ((qm - q_prev_meas) / Ts - v_est);
    q_prev_meas = qm;
    const RefSample r = ref(t);
    const double tau = p.J * r.a + Kp * (r.q - qm) + Kd * (r.v - v_est);
    log.t.push_back(t);
    log.motor_position.push_back(qm);
    log.torque.push_back(tau + noise.torque_std * nd(rng));
    for (int s = 0; s < substeps; ++s) {  // RK4 with tau held
      const double k1q = v, k1v = acc(v, tau);
      const double k2q = v + 0.5 * h * k1v, k2v = acc(v + 0.5 * h * k1v, tau);
      const double k3q = v + 0.5 * h * k2v, k3v = acc(v + 0.5 * h * k2v, tau);
      const double k4q = v + h * k3v, k4v = acc(v + h * k3v, tau);
      q += h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
      v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return log;
}

// ----------------------------------------------------------------------------------- two-mass actuator
/// A sampled cascade on lash::Plant: motor-side PD towards N0 theta_sd + KPo N0 (theta_sd - theta_s)
/// with the feedforward of both inertias and of the load friction's viscous part; velocities from
/// low-pass filtered backward differences of the encoder readings.
struct TwoMassLoop {
  double motor_bandwidth_hz = 8.0;   ///< inner PD
  double outer_gain = 0.5;           ///< KPo [rad/rad]
  double velocity_filter_hz = 150.0;
  double fs = 1000.0;
  int substeps = 10;
};

template <class Ref>
identify::Log two_mass_log(const PlantParams<double>& pp, const Ref& ref, double duration, const Noise& noise,
                           const TwoMassLoop& loop = {}) {
  std::mt19937_64 rng(noise.seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  const Plant<double> plant(pp);
  const double Ts = 1.0 / loop.fs, h = Ts / loop.substeps;
  const double N0 = pp.N0;
  const double Jeq = pp.Jm + pp.Js / (N0 * N0);  // motor-side inertia of the whole drive
  const double wn = kTwoPi * loop.motor_bandwidth_hz;
  const double Kp = Jeq * wn * wn, Kd = 2.0 * 0.7 * wn * Jeq;
  const double alpha = 1.0 - std::exp(-kTwoPi * loop.velocity_filter_hz * Ts);
  identify::Log log;
  log.source = "synthetic two-mass";
  const std::size_t n = static_cast<std::size_t>(std::lround(duration * loop.fs)) + 1;
  const RefSample r0 = ref(0.0);
  Plant<double>::State x{};
  x[PlantIndex::theta_s] = r0.q;
  x[PlantIndex::theta_e] = N0 * r0.q;
  x[PlantIndex::dtheta_s] = r0.v;
  x[PlantIndex::dtheta_e] = N0 * r0.v;
  double qe_prev = x[0] + noise.motor_zero, ve = x[1];
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * Ts;
    const double qe = read_encoder(x[PlantIndex::theta_e] + noise.motor_zero, noise.motor_counts, noise.motor_noise, rng);
    const double qs = read_encoder(x[PlantIndex::theta_s], noise.load_counts, noise.load_noise, rng);
    if (k > 0) ve += alpha * ((qe - qe_prev) / Ts - ve);
    qe_prev = qe;
    const RefSample r = ref(t);
    const double target = N0 * r.q + loop.outer_gain * N0 * (r.q - qs) + noise.motor_zero;
    const double ff = Jeq * N0 * r.a + (pp.friction.a2 * r.v) / N0;
    const double U = ff + Kp * (target - qe) + Kd * (N0 * r.v - ve);
    log.t.push_back(t);
    log.motor_position.push_back(qe);
    log.load_position.push_back(qs);
    log.torque.push_back(U + noise.torque_std * nd(rng));
    for (int s = 0; s < loop.substeps; ++s) {
      Plant<double>::State k1, k2, k3, k4, y;
      plant.derivatives(x, U, k1);
      for (int i = 0; i < PlantIndex::size; ++i) y[i] = x[i] + 0.5 * h * k1[i];
      plant.derivatives(y, U, k2);
      for (int i = 0; i < PlantIndex::size; ++i) y[i] = x[i] + 0.5 * h * k2[i];
      plant.derivatives(y, U, k3);
      for (int i = 0; i < PlantIndex::size; ++i) y[i] = x[i] + h * k3[i];
      plant.derivatives(y, U, k4);
      for (int i = 0; i < PlantIndex::size; ++i) x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
  }
  return log;
}

/// The test actuator: unlike the paper's (lash/core/paper_constants.hpp) in every parameter.
inline PlantParams<double> test_actuator(BacklashModel model = BacklashModel::deadzone) {
  PlantParams<double> p;
  p.Jm = 3.0e-4;
  p.fm = 2.0e-3;
  p.Js = 0.6;
  p.K = 2.0;
  p.N0 = 40.0;
  p.load_torque_scaling = LoadTorqueScaling::physical;
  p.backlash.model = model;
  p.backlash.deadzone_halfwidth = DeadzoneHalfwidth::j0;
  p.backlash.j0 = model == BacklashModel::deadzone ? 0.03 : 0.003;  // dead zone h = 0.03 / 4 j0 = 0.012 rad
  p.friction.model = FrictionModel::tustin_level;
  p.friction.a0 = 1.2;
  p.friction.a1 = 1.7;
  p.friction.a2 = 2.5;
  p.friction.v_s = 0.15;
  p.friction.eps = 1e-4;
  return p;
}

/// A sampled (1 kHz) scenario of `plant` under the baseline law (observers off: the PD cascade with
/// the nominal model's feedforward, docs/model.md §5.7), encoders quantised and noisy as `noise` says
/// (the compensator then estimates the velocities itself), reference a sine.
inline sim::Scenario baseline_scenario(const PlantParams<double>& plant, const Noise& noise, double amplitude,
                                       double frequency, double duration) {
  sim::Scenario sc;
  sc.name = "identify-test";
  sc.plant = plant;
  sc.controller.mode = ControllerMode::observers_off;
  sc.controller.model = NominalModel<double>::from_plant(plant);
  const double Jeq = plant.Jm + plant.Js / (plant.N0 * plant.N0);
  const double wn = kTwoPi * 8.0;
  sc.controller.gains.KP1 = Jeq * wn * wn;
  sc.controller.gains.KD1 = 2.0 * 0.7 * wn * Jeq;
  sc.controller.gains.KP2 = 0.5 * plant.N0;
  sc.controller.gains.KD2 = 0.0;
  sc.controller.gains.k1 = 0.0;
  sc.reference.kind = ReferenceKind::sine;
  sc.reference.amplitude = amplitude;
  sc.reference.frequency = frequency;
  sc.simulation.duration = duration;
  sc.simulation.dt = 1e-4;
  sc.simulation.sample_rate = 1000.0;
  sc.simulation.decimation = 10;
  sc.sensors.motor.counts_per_rev = noise.motor_counts;
  sc.sensors.motor.noise_std = noise.motor_noise;
  sc.sensors.load.counts_per_rev = noise.load_counts;
  sc.sensors.load.noise_std = noise.load_noise;
  sc.sensors.seed = static_cast<int>(noise.seed);
  return sc;
}

/// The log a bench would record of a simulation: the rows' true positions read by encoders like the
/// controller's (quantised, noisy; an independent draw), the applied torque with measurement noise.
inline identify::Log log_of(const sim::SimulationResult& r, const Noise& noise) {
  std::mt19937_64 rng(noise.seed + 12345u);
  std::normal_distribution<double> nd(0.0, 1.0);
  identify::Log log;
  log.source = "lash simulate";
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    log.t.push_back(r.trajectory.at(i, sim::Column::t));
    log.motor_position.push_back(read_encoder(r.trajectory.at(i, sim::Column::theta_e) + noise.motor_zero,
                                              noise.motor_counts, noise.motor_noise, rng));
    log.load_position.push_back(
        read_encoder(r.trajectory.at(i, sim::Column::theta_s), noise.load_counts, noise.load_noise, rng));
    log.torque.push_back(r.trajectory.at(i, sim::Column::U) + noise.torque_std * nd(rng));
    log.reference.push_back(r.trajectory.at(i, sim::Column::theta_sd));
  }
  return log;
}

}  // namespace lash::test
