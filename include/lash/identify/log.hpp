#pragma once
// A log of one actuator run, as the identification reads it: uniformly sampled signals in lash's units
// (s, rad or m, N m or N). The io layer fills it from a CSV file (lash/io/log_csv.hpp); tests and the
// simulator's output fill it directly. Optional signals are empty vectors.
#include <cstddef>
#include <string>
#include <vector>

namespace lash::identify {

struct Log {
  std::vector<double> t;               ///< time [s], strictly increasing, uniform within the reader's tolerance
  std::vector<double> motor_position;  ///< theta_e [rad] (rigid model: the one encoder, rad or m)
  std::vector<double> load_position;   ///< theta_s [rad]; empty when the drive has no load encoder
  std::vector<double> torque;          ///< motor torque U [N m] (rigid linear axis: force [N])
  std::vector<double> motor_velocity;  ///< optional measured dtheta_e [rad/s]
  std::vector<double> load_velocity;   ///< optional measured dtheta_s [rad/s]
  std::vector<double> reference;       ///< optional desired load position theta_sd [rad] (lash's own CSVs)
  std::string source;                  ///< where it came from (file name), for messages and reports

  std::size_t size() const noexcept { return t.size(); }
  bool has_load() const noexcept { return !load_position.empty(); }
  /// Mean sample period (t.back() - t.front()) / (size() - 1) [s]; 0 with fewer than 2 samples.
  double sample_period() const noexcept {
    return t.size() < 2 ? 0.0 : (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  }
};

}  // namespace lash::identify
