#pragma once
// Internal: the regression of identify_two_mass() (two_mass_model.cpp, which states the two equations):
// the log's prepared signals as the columns of the stacked motor and load equations, weighted, with
// the separable problem over phi = [h, delta, (v_s)] for the exact system (decimation filter
// included) and the coarse grid search over (h, delta) on an approximate system.
#include <Eigen/Dense>
#include <cstddef>
#include <utility>
#include <vector>

#include "lash/model/transmission.hpp"
#include "preprocessing.hpp"
#include "separable.hpp"

namespace lash::identify::detail {

/// Columns of the linear parameters theta and entries of the nonlinear ones phi.
enum TwoMassLinear : Eigen::Index { kJm = 0, kFm, kK, kJs, kA0, kA2, kExcess };
enum TwoMassNonlinear : Eigen::Index { kH = 0, kDelta, kVs };

/// The exact dead zone DZ(x; h) = x - h sat(x / h) (lash/model/transmission.hpp).
inline double dz(double x, double h) noexcept { return lash::deadzone(x, h); }

/// The regression data and the separable problem of the two equations stacked.
class TwoMassRegression {
 public:
  TwoMassRegression(const Prepared& p, double N0);

  std::size_t motor_rows() const noexcept { return m_; }
  std::size_t load_rows() const noexcept { return load_rows_.size(); }
  Eigen::Index rows() const noexcept { return static_cast<Eigen::Index>(m_ + load_rows_.size()); }
  const std::vector<double>& deflection_at_rows() const noexcept { return defl_r_; }
  const std::vector<std::size_t>& load_row_index() const noexcept { return load_rows_; }

  void set_weights(double wm, double wl) noexcept {
    wm_ = wm;
    wl_ = wl;
  }
  double motor_weight() const noexcept { return wm_; }
  double load_weight() const noexcept { return wl_; }

  /// Weighted exact system at phi (stribeck: with the a1 - a0 column and phi[kVs]).
  void system(const Eigen::VectorXd& phi, bool stribeck, Eigen::MatrixXd& A, Eigen::VectorXd& y) const;

  /// d(A theta)/dphi, weighted.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& phi, const Eigen::VectorXd& theta, bool stribeck) const;

  /// The coarse search on the approximate system (no decimation filter, no Stribeck term): the cost
  /// at every (h, delta) of the grid. Only the K column depends on (h, delta), so the normal equations
  /// of the column-scaled fixed columns are formed once and bordered by that column at each point.
  class Coarse {
   public:
    explicit Coarse(const TwoMassRegression& r);
    double cost(double h, double delta);

   private:
    const TwoMassRegression& r_;
    Eigen::MatrixXd F_, FF_;
    Eigen::VectorXd y_, Fy_, k_, scale_;
    double yy_ = 0.0;
  };
  Coarse coarse() const { return Coarse(*this); }

  /// Unweighted residual std of the motor and the load equation for residual r of the weighted system.
  std::pair<double, double> equation_std(const Eigen::VectorXd& r) const;

  SeparableProblem problem(bool stribeck, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) const;

  // The decimated signals, for the diagnostics.
  const std::vector<double>& U() const noexcept { return U_; }
  const std::vector<double>& acc_e() const noexcept { return acc_e_; }
  const std::vector<double>& vel_e() const noexcept { return vel_e_; }
  const std::vector<double>& acc_s() const noexcept { return acc_s_; }
  std::vector<double> decimated_dz(double h, double delta) const;

 private:
  std::vector<double> decimated_stribeck(double v_s) const;

  void fill(Eigen::MatrixXd& A, Eigen::VectorXd& y, const std::vector<double>& acc_e, const std::vector<double>& vel_e,
            const std::vector<double>& dzv, const std::vector<double>& U, const std::vector<double>& acc_s,
            const std::vector<double>& sgn_s, const std::vector<double>& vel_s, const std::vector<double>* str) const;

  const Prepared& p_;
  double N0_;
  double wm_ = 1.0, wl_ = 1.0;
  std::size_t m_ = 0;
  std::vector<std::size_t> load_rows_;
  std::vector<double> defl_;
  std::vector<double> acc_e_, vel_e_, acc_s_, vel_s_, sgn_s_, U_;
  std::vector<double> acc_e_r_, vel_e_r_, acc_s_r_, vel_s_r_, defl_r_, U_r_;
  mutable std::vector<double> scratch_;  ///< a full-rate column before decimation, reused
};

}  // namespace lash::identify::detail
