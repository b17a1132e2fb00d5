#pragma once
// The sampled-data closed loop: the plant linearised at an operating point, exactly discretised under a
// zero-order hold of the torque, in feedback with the linearised discrete update of the controller as
// RealtimeCompensator<double> runs it (lash/realtime/compensator.hpp). One discrete-time system
//
//   X_k+1 = Phi X_k,     X = [plant x_p | controller x_c | velocity estimators | delay line]
//
// with, at every sample k (T = sample period):
//   reading     theta_e, theta_s = the plant positions at t_k (ideal sensors: also the exact velocities
//               and, for an oracle acceleration, the exact load acceleration (S C - F) / Js);
//   estimators  (encoders only) per shaft, state (p, v), innovation e = theta - p - T v:
//                 tracking:          p' = p + T v + T kp e,  v' = v + T ki e,  a = ki e   (kp = 2 zeta w, ki = w^2)
//                 dirty_derivative:  p' = theta + (1 - w T)(p - theta),  v' = (p' - p) / T,  a = (v' - v) / T
//               (lash/realtime/encoder_velocity_estimator.hpp; the law reads v' and a);
//   law         U, z_d and the rates x_c' of CompensatingController::evaluate on those inputs, linearised
//               by central differences of the law object the compensator holds (so the analysis reads
//               the code, not a copy of its equations);
//   update      mu_hat, j0_hat, accel: x + T x'  (forward Euler);  [z_f, dz_f]' = Phi_f [z_f, dz_f] + Gamma_f z_d
//               with the compensator's own ZOH matrices (lash/realtime/zoh.hpp);
//   delay       the torque computed at t_k is applied over [t_k+d, t_k+d+1) (d = delay samples: 0 = at once,
//               as the simulator's sampled loop; 1 = one-sample computation delay);
//   plant       x_p' = e^{A_p T} x_p + (integral_0^T e^{A_p s} ds) B_p u  (exact ZOH, matrix exponential of
//               the augmented [[A_p, B_p], [0, 0]] T), A_p, B_p central differences of Plant::derivatives.
//
// Operating point: steady sliding on one side of the dead zone (the linearisation of the continuous
// analysis, docs/stability.md): load velocity v (default max(10 v_s, 1000 eps), sign of the side),
// deflection dtheta = +-80 max(j0, j0_hat0, h) so every tanh and sign of plant and law is saturated,
// observers at mu_hat = mu_c sgn v, j0_hat = j0_hat0, reference a ramp at v. There the loop is affine and
// its Jacobian is the same at every such point.
//
// States that never change (the plant's friction state for a friction model without one; the observer
// states with the observers off; the z_d filter in pure_pd mode) are dropped: each would add an
// eigenvalue z = 1 that is a held constant, not a mode (the matrix is block triangular in them).
//
// The loop broken at the torque input: X_k+1 = A X_k + B u_k, y_k = C X_k (y = the torque the controller
// applies at k; Phi = A + B C), loop gain L(z) = -C (zI - A)^{-1} B, so 1 + L = 0 on the closed-loop poles.
//
// The continuous counterpart (continuous_matrix): the same plant and law with the law evaluated
// continuously on the exact plant signals (what lash simulate integrates with sample_rate = 0), states
// [x_p | x_c]. With ideal sensors and d = 0 the sampled eigenvalues tend to e^{pT} of its eigenvalues p.
//
// Not real-time code. sampled_loop() throws std::invalid_argument for invalid parameters (message
// "key: reason (got value)").
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lash/analysis/error_system.hpp"
#include "lash/model/plant.hpp"
#include "lash/realtime/params.hpp"

namespace lash::analysis {

struct SampledLoopOptions {
  int delay = 1;                 ///< samples from reading to torque (computation + reading delay) [-]
  Side side = Side::positive;    ///< operating point: dtheta >> 0 (positive) or << 0
  double velocity = std::numeric_limits<double>::quiet_NaN();  ///< |load velocity| [rad/s]; NaN = default
};

struct SampledLoop {
  double T = 0.0;                ///< sample period [s]
  int delay = 0;
  Eigen::MatrixXd Phi;           ///< closed-loop transition matrix
  Eigen::MatrixXd A, B, C;       ///< open loop at the torque input (B: n x 1, C: 1 x n)
  std::vector<std::string> states;  ///< names of the rows of Phi
  Eigen::MatrixXd Acont;         ///< continuous closed loop [x_p | x_c] (same dropped states)
  std::vector<std::string> continuous_states;
  double velocity = 0.0;         ///< operating-point load velocity [rad/s]
  double deflection = 0.0;       ///< operating-point dtheta [rad]
  bool estimated_velocities = false;
};

/// Build the sampled loop of plant `plant` and compensator parameters `rt` (rt.sample_period = T).
SampledLoop sampled_loop(const PlantParams<double>& plant, const RealtimeParams<double>& rt,
                         const SampledLoopOptions& opt = {});

/// One eigenvalue: z, its continuous equivalent p = log(z) / T (principal branch; none for z = 0) and
/// the damping zeta = -Re p / |p| and natural frequency |p| of that mode.
struct SampledMode {
  std::complex<double> z;
  std::complex<double> p;
  double damping = 0.0;
  double natural_frequency = 0.0;  ///< [rad/s]
  bool at_origin = false;          ///< z = 0: a pure delay, no continuous equivalent
};

enum class SampledVerdict { stable, marginal, unstable };
const char* to_string(SampledVerdict v) noexcept;

struct LoopMargins {
  double gain_margin = std::numeric_limits<double>::infinity();  ///< factor on the loop gain to instability (> 1)
  double gain_margin_frequency = std::numeric_limits<double>::quiet_NaN();  ///< [rad/s]
  double gain_reduction_margin = 0.0;  ///< factor (< 1) below which the loop goes unstable; 0 = none
  double phase_margin = std::numeric_limits<double>::infinity();  ///< [deg], smallest over the gain crossovers
  double crossover_frequency = std::numeric_limits<double>::quiet_NaN();  ///< of that crossover [rad/s]
  double delay_margin = std::numeric_limits<double>::infinity();  ///< extra delay to instability [s]
  double modulus_margin = 0.0;      ///< min |1 + L| over the grid
  double modulus_frequency = 0.0;   ///< [rad/s]
  int open_loop_unstable = 0;       ///< eigenvalues of A with |z| > 1 + 1e-6
  int open_loop_on_circle = 0;      ///< eigenvalues of A within 1e-6 of the unit circle (integrators)
};

struct FrequencyResponse {
  std::vector<double> omega;               ///< [rad/s], log-spaced up to the Nyquist frequency pi / T
  std::vector<std::complex<double>> L;     ///< loop gain L(e^{j omega T})
};

struct SampledAnalysis {
  std::vector<SampledMode> modes;  ///< every eigenvalue of Phi, by decreasing |z|
  double spectral_radius = 0.0;
  SampledVerdict verdict = SampledVerdict::unstable;
  SampledMode slowest;             ///< the largest |z| (not at the origin)
  LoopMargins margins;
  FrequencyResponse response;
  std::vector<std::complex<double>> continuous;  ///< eigenvalues of Acont
};

/// Eigenvalues, verdict (|z| < 1 - 1e-9 stable, within 1e-9 of 1 marginal), slowest mode, frequency
/// response on `n_freq` log-spaced points from omega_min to pi / T, margins.
SampledAnalysis analyse_sampled(const SampledLoop& loop, int n_freq = 2000, double omega_min = 1e-2);

/// The loop gain at one frequency [rad/s].
std::complex<double> loop_gain(const SampledLoop& loop, double omega);

}  // namespace lash::analysis
