#pragma once
// The result of an identification: every estimated parameter with its statistics, the quality of the
// fit, and (when asked) the same figures on a second log. Produced by identify_rigid() and
// identify_two_mass() (lash/identify/least_squares_models.hpp), refined by refine_output_error()
// (lash/identify/output_error.hpp), written by lash/io/identification_output.hpp.
//
// Parameter names are fixed (they are the keys of identification.json, schema lash.identify/1):
//   rigid:    J, a0, a2, offset; with asymmetric friction a0_pos, a0_neg, a2_pos, a2_neg in place of
//             a0, a2; with the Stribeck term a1 (static level) and v_s.
//   two-mass: Jm, fm, K, deadzone_halfwidth (motor side), j0 (its sigmoid equivalent, h / 4),
//             encoder_offset, Js, a0, a1, a2, v_s.
// Units follow the plant's conventions (docs/model.md §2): kg m^2, N m, N m s/rad, N m/rad, rad, rad/s
// (rigid linear axis: kg, N, N s/m, m/s).
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lash::identify {

/// Filtering, differentiation and decimation of the log before the regression
/// (docs/identification.md, "Preprocessing"). An identification records the values it used, with
/// the automatic ones resolved, so that validate() treats a second log the same way.
struct Preprocessing {
  double cutoff_hz = 0.0;   ///< zero-phase Butterworth low-pass on the positions [Hz]; 0 = automatic
  int filter_order = 4;     ///< Butterworth order (applied forward and backward: twice the order)
  int decimation = 0;       ///< keep every n-th row after the parallel decimation filter; 0 = automatic
  double velocity_threshold = 0.0;  ///< rows with |velocity| below it are left out of the friction fit [rad/s]; 0 = automatic
  /// true: the torque logged at row k is the command held from t_k to t_k+1 (a sampled controller's
  /// output, lash's own logs); the regression then uses (tau_k-1 + tau_k) / 2, the torque that the
  /// central-difference acceleration at row k sees. false: an instantaneous sample (a measured current).
  bool torque_zero_order_hold = true;
};

/// One identified parameter.
struct Estimate {
  std::string name;
  std::string unit;
  double value = std::numeric_limits<double>::quiet_NaN();
  double std = std::numeric_limits<double>::quiet_NaN();  ///< standard deviation [unit]
  /// false: the data cannot determine this parameter (no excitation of it, or its standard deviation
  /// is of the order of its value); `value` is then not an estimate and is never reported as one.
  bool identifiable = true;
  std::string note;  ///< why it is not identifiable, or how it was derived (e.g. "j0 = h / 4")

  /// 100 std / |value| [%] (NaN when the value is 0 or unknown).
  double rel_std_percent() const noexcept {
    return (std::isfinite(value) && value != 0.0) ? 100.0 * std / std::fabs(value)
                                                    : std::numeric_limits<double>::quiet_NaN();
  }
};

/// Quality of the fit on the estimation log.
struct Fit {
  double relative_error_percent = std::numeric_limits<double>::quiet_NaN();  ///< 100 |tau - tau_hat| / |tau|
  double condition_number = std::numeric_limits<double>::quiet_NaN();        ///< of the (column-scaled) regressor
  double residual_std = std::numeric_limits<double>::quiet_NaN();            ///< [N m]
  std::size_t samples = 0;   ///< rows of the regressor after decimation (output error: log samples)
  std::string method;        ///< e.g. "inverse dynamic model, least squares", "output error"
  std::size_t iterations = 0;  ///< iterative methods (output error): accepted iterations; 0 for direct solutions
};

/// The same figures on a second log (cross-validation).
struct Validation {
  std::string source;
  double relative_error_percent = std::numeric_limits<double>::quiet_NaN();  ///< torque, as Fit
  double position_rms_error = std::numeric_limits<double>::quiet_NaN();      ///< simulated vs measured [rad]
  double position_max_error = std::numeric_limits<double>::quiet_NaN();      ///< [rad]
  // The position above is the load's theta_s for a two-mass model, the one encoder for a rigid one;
  // two-mass only: the motor's theta_e as well.
  double motor_position_rms_error = std::numeric_limits<double>::quiet_NaN();  ///< [rad]
  double motor_position_max_error = std::numeric_limits<double>::quiet_NaN();  ///< [rad]
  std::string position_method;  ///< how the simulated position was obtained (closed loop, open loop, ...)
};

/// Data behind the figures of an identification (all optional; empty vectors = not available).
struct Diagnostics {
  // The regressor rows actually used (after filtering and decimation).
  std::vector<double> t, torque_measured, torque_predicted;  ///< [s], [N m], [N m]
  // Friction: the friction torque the data imply (torque minus the identified inertial and other terms)
  // at each row's velocity, and the identified friction curve on a velocity grid.
  std::vector<double> velocity, friction_samples;             ///< [rad/s], [N m]
  std::vector<double> friction_curve_velocity, friction_curve_torque;
  // Two-mass only: the transmitted torque the motor equation implies against the deflection
  // dtheta - encoder_offset, and the identified dead-zone characteristic on a deflection grid.
  std::vector<double> deflection, transmitted_samples;        ///< [rad], [N m]
  std::vector<double> transmission_curve_deflection, transmission_curve_torque;
};

struct Identification {
  std::string model;        ///< "rigid" or "two-mass"
  std::string units = "rotary";  ///< rigid: "rotary" or "linear"
  double gear_ratio = 1.0;  ///< N0 (two-mass)
  std::vector<Estimate> parameters;
  Fit fit;
  Preprocessing preprocessing{};  ///< the settings used, automatic values resolved
  std::optional<Validation> validation;
  Diagnostics diagnostics;

  /// The parameter called `name`, or nullptr.
  const Estimate* find(std::string_view name) const noexcept {
    for (const auto& e : parameters)
      if (e.name == name) return &e;
    return nullptr;
  }
  Estimate* find(std::string_view name) noexcept {
    for (auto& e : parameters)
      if (e.name == name) return &e;
    return nullptr;
  }
};

}  // namespace lash::identify
