#pragma once
// Internal: the preprocessing shared by the least-squares models and the validation
// (docs/identification.md, "Preprocessing"): checks of the log, the zero-phase low-pass of the
// positions, their central-difference derivatives, the torque as the regression sees it, the parallel
// decimation and the rows left out of the friction fit.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "lash/identify/identification.hpp"
#include "lash/identify/log.hpp"
#include "lash/identify/signal_processing.hpp"
#include "number_text.hpp"

namespace lash::identify::detail {

/// One encoder after the low-pass and the central differences (full rate).
struct Channel {
  std::vector<double> position;      ///< filtered [rad]
  std::vector<double> velocity;      ///< [rad/s]
  std::vector<double> acceleration;  ///< [rad/s^2]
  double noise_std = 0.0;            ///< rms(raw - filtered) [rad]: quantisation and noise
  double velocity_noise_std = 0.0;   ///< what noise_std (white) gives on the velocity [rad/s]
  double speed_p99 = 0.0;            ///< 99th percentile of |velocity| inside the edges [rad/s]
};

struct Prepared {
  Preprocessing settings;  ///< resolved (no automatic value left)
  double sample_period = 0.0;  ///< [s]
  std::vector<double> t;
  Channel motor;
  Channel load;    ///< empty unless the model needs the load encoder
  std::vector<double> torque;  ///< as the regression sees it (zero-order hold: (tau_k-1 + tau_k) / 2)
  LowPass position_filter;
  std::size_t position_halfwidth = 0;
  Decimator decimator;
  /// Rows within this many samples of a row the friction model cannot describe (|v| below the
  /// threshold) are affected by it through the two filters: position + decimation halfwidths at 1 %.
  std::size_t dilation = 0;

  const std::vector<std::size_t>& rows() const noexcept { return decimator.rows(); }
  std::size_t size() const noexcept { return t.size(); }
  /// A full-rate column through the decimation filter, at rows().
  std::vector<double> decimate(std::span<const double> column) const { return decimator.apply(column); }
  /// A full-rate signal sampled at rows() (no filter).
  std::vector<double> at_rows(std::span<const double> x) const;
  /// Per decimated row: 1 unless a full-rate row within +-dilation has |velocity| < threshold.
  std::vector<char> moving_rows(std::span<const double> velocity, double threshold) const;
};

enum class Encoders { motor, motor_and_load };

/// Checks the log (sizes, finite values, increasing and uniform time, motion) and preprocesses it.
/// `settings` may hold automatic values (0); the result's are resolved. The velocity threshold is set
/// from the motor velocity (Encoders::motor) or the load velocity (motor_and_load).
Prepared prepare(const Log& log, const Preprocessing& settings, Encoders encoders);

/// The same with every setting given (validation: the identification's own settings).
Prepared prepare_resolved(const Log& log, const Preprocessing& resolved, Encoders encoders);

/// Throws std::invalid_argument when fewer than `needed` rows are left for `what`.
void require_rows(std::size_t have, std::size_t needed, const std::string& what);


}  // namespace lash::identify::detail
