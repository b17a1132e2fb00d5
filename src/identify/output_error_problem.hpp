#pragma once
// Internal: the residual problem of the output-error refinement (refine_output_error(),
// lash/identify/output_error.hpp, which states the cost, its scales and the horizon stages): the
// checked options, start and log, the parameters refined in log coordinates, and one closed-loop
// simulation at a point reduced to the weighted, normalised residuals on the current horizon.
// output_error.cpp runs Levenberg-Marquardt on it. The constructor throws std::invalid_argument
// naming what is wrong with an option, the start, the log or the loop scenario.
#include <Eigen/Dense>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lash/identify/identification.hpp"
#include "lash/identify/log.hpp"
#include "lash/identify/output_error.hpp"
#include "lash/sim/parallel_for.hpp"
#include "lash/sim/scenario.hpp"
#include "number_text.hpp"
#include "zero_phase_low_pass.hpp"

namespace lash::identify::detail {

/// Fewest log samples the refinement accepts (and the shortest horizon stage).
inline constexpr std::size_t kMinSamples = 20;

/// The Stribeck pair (a1, v_s), refined in the last horizon stage only.
inline bool is_stribeck(const char* name) noexcept {
  return std::string_view(name) == "a1" || std::string_view(name) == "v_s";
}

[[noreturn]] inline void fail(const std::string& what) { throw std::invalid_argument(what); }

inline Eigen::Index idx(std::size_t i) noexcept { return static_cast<Eigen::Index>(i); }

/// One simulation of the loop at some parameters, reduced to what the cost needs.
struct Run {
  bool ok = false;
  double t_end = 0.0;
  std::string diverged_state;  ///< empty when the run completed (or the scenario was invalid)
  Eigen::VectorXd r;           ///< weighted, normalised residuals on the current horizon
  std::vector<double> U;       ///< simulated torque on the log's samples of the horizon [N m]
};

/// The log, the loop and the parameters: simulations and residuals on a horizon (the first
/// `horizon()` samples of the log).
class Problem {
 public:
  Problem(const Log& log, const sim::Scenario& loop, const Identification& start, const OutputErrorOptions& o);

  std::size_t parameters() const noexcept { return index_.size(); }
  const char* name(std::size_t j) const noexcept { return names_[j]; }
  std::size_t index_in_start(std::size_t j) const noexcept { return index_[j]; }
  /// Parameters held at a start value of 0: indices into the start's parameters.
  const std::vector<std::size_t>& held_at_zero() const noexcept { return held_; }
  std::size_t samples() const noexcept { return n_; }
  std::size_t horizon() const noexcept { return h_; }
  double horizon_seconds() const noexcept { return t_[h_ - 1]; }
  std::size_t residuals() const noexcept { return rows_per_signal_ * h_; }
  const std::vector<double>& logged_torque() const noexcept { return U_; }
  const OutputErrorOptions& options() const noexcept { return options_; }
  unsigned threads() const noexcept {
    return sim::worker_count(options_.threads);
  }

  /// Fit the first `samples` log samples from now on.
  void set_horizon(std::size_t samples);

  /// Log coordinates of the start.
  Eigen::VectorXd start_point() const;

  /// The identification (model, gear ratio, parameters) at log coordinates x.
  Identification at(const Eigen::VectorXd& x) const;

  /// The loop on the current horizon with the plant of `id`.
  sim::Scenario scenario(const Identification& id) const;

  /// The loop simulated with the plant at log coordinates x on the current horizon (ok = false when
  /// the scenario is invalid, the run diverges or a residual is not finite).
  Run simulate(const Eigen::VectorXd& x) const;

  /// 100 |U_sim - U| / |U| on the horizon (unfiltered).
  double torque_error_percent(const std::vector<double>& U_sim) const;

  /// RMS of U_sim - U on the horizon [N m].
  double torque_rms_error(const std::vector<double>& U_sim) const;

 private:
  void check_options() const;

  void check_start() const;

  void check_log(const Log& log);

  void choose_parameters();

  void setup_targets(const Log& log, const sim::Scenario& loop);

  void setup_scenario(const sim::Scenario& loop);

  const Identification& start_;
  OutputErrorOptions options_;
  std::string src_;                 ///< " <log source>" or empty, for messages
  std::vector<std::size_t> index_;  ///< refined parameters: indices into start_.parameters
  std::vector<const char*> names_;
  std::vector<std::size_t> held_;
  std::size_t n_ = 0, h_ = 0, rows_per_signal_ = 3;
  std::vector<double> t_, U_, te_, ts_;  ///< log time from 0, torque, bias-corrected positions
  std::vector<double> Uf_, tef_, tsf_;   ///< the same on the horizon, low-passed
  ZeroPhaseLowPass filter_;
  double sU_ = 1.0, se_ = 1.0, ss_ = 1.0, wU_ = 1.0, wp_ = 1.0, v0e_ = 0.0, v0s_ = 0.0;
  sim::Scenario base_;
  bool aligned_ = true, sampled_ = false;
};

}  // namespace lash::identify::detail
