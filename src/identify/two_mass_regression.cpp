// The regression of identify_two_mass() (two_mass_regression.hpp).
#include "two_mass_regression.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "friction_terms.hpp"
#include "lash/identify/linear_least_squares.hpp"

namespace lash::identify::detail {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

TwoMassRegression::TwoMassRegression(const Prepared& p, double N0) : p_(p), N0_(N0) {
  const std::size_t n = p.size();
  defl_.resize(n);
  for (std::size_t i = 0; i < n; ++i) defl_[i] = p.motor.position[i] - N0 * p.load.position[i];
  const std::vector<char> moving = p.moving_rows(p.load.velocity, p.settings.velocity_threshold);
  for (std::size_t j = 0; j < moving.size(); ++j)
    if (moving[j]) load_rows_.push_back(j);
  m_ = p.rows().size();
  // The columns that do not depend on phi, decimated once.
  acc_e_ = p.decimate(p.motor.acceleration);
  vel_e_ = p.decimate(p.motor.velocity);
  acc_s_ = p.decimate(p.load.acceleration);
  vel_s_ = p.decimate(p.load.velocity);
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = sgn(p.load.velocity[i]);
  sgn_s_ = p.decimate(s);
  U_ = p.decimate(p.torque);
  // The coarse search's approximation: the same signals at the rows without the decimation filter,
  // the torque through the position filter (the regressor's filter).
  acc_e_r_ = p.at_rows(p.motor.acceleration);
  vel_e_r_ = p.at_rows(p.motor.velocity);
  acc_s_r_ = p.at_rows(p.load.acceleration);
  vel_s_r_ = p.at_rows(p.load.velocity);
  defl_r_ = p.at_rows(defl_);
  U_r_ = p.at_rows(filtfilt(p.position_filter, p.torque));
}

void TwoMassRegression::system(const VectorXd& phi, bool stribeck, MatrixXd& A, VectorXd& y) const {
  const std::vector<double> dzd = decimated_dz(phi[kH], phi[kDelta]);
  std::vector<double> str;
  if (stribeck) str = decimated_stribeck(phi[kVs]);
  fill(A, y, acc_e_, vel_e_, dzd, U_, acc_s_, sgn_s_, vel_s_, stribeck ? &str : nullptr);
}

MatrixXd TwoMassRegression::jacobian(const VectorXd& phi, const VectorXd& theta, bool stribeck) const {
  const std::size_t n = p_.size();
  const double h = phi[kH], delta = phi[kDelta];
  std::vector<double>& w = scratch_;
  w.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = defl_[i] - delta;
    w[i] = std::fabs(x) > h ? -sgn(x) : 0.0;  // d DZ / dh
  }
  const std::vector<double> dhd = p_.decimate(w);
  for (std::size_t i = 0; i < n; ++i) w[i] = std::fabs(defl_[i] - delta) > h ? -1.0 : 0.0;  // d DZ / d delta
  const std::vector<double> ddd = p_.decimate(w);
  const Index q = stribeck ? 3 : 2;
  MatrixXd G = MatrixXd::Zero(rows(), q);
  const double K = theta[kK];
  for (std::size_t j = 0; j < m_; ++j) {
    G(static_cast<Index>(j), kH) = wm_ * K * dhd[j];
    G(static_cast<Index>(j), kDelta) = wm_ * K * ddd[j];
  }
  for (std::size_t r = 0; r < load_rows_.size(); ++r) {
    const std::size_t j = load_rows_[r];
    const Index row = static_cast<Index>(m_ + r);
    G(row, kH) = -wl_ * N0_ * K * dhd[j];
    G(row, kDelta) = -wl_ * N0_ * K * ddd[j];
  }
  if (stribeck) {
    for (std::size_t i = 0; i < n; ++i) w[i] = stribeck_shape_dvs(p_.load.velocity[i], phi[kVs]);
    const std::vector<double> dvd = p_.decimate(w);
    for (std::size_t r = 0; r < load_rows_.size(); ++r)
      G(static_cast<Index>(m_ + r), kVs) = wl_ * theta[kExcess] * dvd[load_rows_[r]];
  }
  return G;
}

TwoMassRegression::Coarse::Coarse(const TwoMassRegression& r) : r_(r) {
  const std::size_t m = r.m_, l = r.load_rows_.size();
  const Index n = static_cast<Index>(m + l);
  F_ = MatrixXd::Zero(n, 5);  // Jm, fm | Js, a0, a2
  y_ = VectorXd::Zero(n);
  for (std::size_t j = 0; j < m; ++j) {
    const Index i = static_cast<Index>(j);
    F_(i, 0) = r.wm_ * r.acc_e_r_[j];
    F_(i, 1) = r.wm_ * r.vel_e_r_[j];
    y_[i] = r.wm_ * r.U_r_[j];
  }
  for (std::size_t k = 0; k < l; ++k) {
    const std::size_t j = r.load_rows_[k];
    const Index i = static_cast<Index>(m + k);
    F_(i, 2) = r.wl_ * r.acc_s_r_[j];
    F_(i, 3) = r.wl_ * sgn(r.vel_s_r_[j]);
    F_(i, 4) = r.wl_ * r.vel_s_r_[j];
  }
  scale_ = F_.colwise().norm().cwiseMax(1e-300).cwiseInverse().transpose();
  F_ = F_ * scale_.asDiagonal();
  FF_ = F_.transpose() * F_;
  Fy_ = F_.transpose() * y_;
  yy_ = y_.squaredNorm();
  k_.resize(n);
}

double TwoMassRegression::Coarse::cost(double h, double delta) {
  const std::size_t m = r_.m_;
  for (std::size_t j = 0; j < m; ++j) k_[static_cast<Index>(j)] = r_.wm_ * dz(r_.defl_r_[j] - delta, h);
  for (std::size_t k = 0; k < r_.load_rows_.size(); ++k)
    k_[static_cast<Index>(m + k)] = -r_.wl_ * r_.N0_ * dz(r_.defl_r_[r_.load_rows_[k]] - delta, h);
  const double kn = k_.norm();
  Eigen::Matrix<double, 6, 6> G;
  Eigen::Matrix<double, 6, 1> b;
  G.topLeftCorner<5, 5>() = FF_;
  b.head<5>() = Fy_;
  if (kn > 0.0) {
    const VectorXd fk = F_.transpose() * k_ / kn;
    G.block<5, 1>(0, 5) = fk;
    G.block<1, 5>(5, 0) = fk.transpose();
    G(5, 5) = 1.0;
    b[5] = k_.dot(y_) / kn;
  } else {  // no deflection outside the dead zone: the K column vanishes
    G.block<5, 1>(0, 5).setZero();
    G.block<1, 5>(5, 0).setZero();
    G(5, 5) = 1.0;
    b[5] = 0.0;
  }
  const Eigen::Matrix<double, 6, 1> theta = G.ldlt().solve(b);
  return yy_ - b.dot(theta);
}

std::pair<double, double> TwoMassRegression::equation_std(const VectorXd& r) const {
  const Index m = static_cast<Index>(m_), l = static_cast<Index>(load_rows_.size());
  const double sm = std::sqrt(r.head(m).squaredNorm() / static_cast<double>(m)) / wm_;
  const double sl = std::sqrt(r.tail(l).squaredNorm() / static_cast<double>(l)) / wl_;
  return {sm, sl};
}

SeparableProblem TwoMassRegression::problem(bool stribeck, const VectorXd& lower, const VectorXd& upper) const {
  SeparableProblem sp;
  sp.system = [this, stribeck](const VectorXd& phi, MatrixXd& A, VectorXd& y) { system(phi, stribeck, A, y); };
  sp.jacobian = [this, stribeck](const VectorXd& phi, const VectorXd& theta) { return jacobian(phi, theta, stribeck); };
  sp.lower = lower;
  sp.upper = upper;
  return sp;
}

std::vector<double> TwoMassRegression::decimated_dz(double h, double delta) const {
  std::vector<double>& z = scratch_;
  z.resize(defl_.size());
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = dz(defl_[i] - delta, h);
  return p_.decimate(z);
}

std::vector<double> TwoMassRegression::decimated_stribeck(double v_s) const {
  std::vector<double>& s = scratch_;
  s.resize(defl_.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = stribeck_shape(p_.load.velocity[i], v_s);
  return p_.decimate(s);
}

void TwoMassRegression::fill(MatrixXd& A, VectorXd& y, const std::vector<double>& acc_e, const std::vector<double>& vel_e,
          const std::vector<double>& dzv, const std::vector<double>& U, const std::vector<double>& acc_s,
          const std::vector<double>& sgn_s, const std::vector<double>& vel_s, const std::vector<double>* str) const {
  const Index cols = str ? 7 : 6;
  A = MatrixXd::Zero(rows(), cols);
  y = VectorXd::Zero(rows());
  for (std::size_t j = 0; j < m_; ++j) {
    const Index r = static_cast<Index>(j);
    A(r, kJm) = wm_ * acc_e[j];
    A(r, kFm) = wm_ * vel_e[j];
    A(r, kK) = wm_ * dzv[j];
    y[r] = wm_ * U[j];
  }
  for (std::size_t k = 0; k < load_rows_.size(); ++k) {
    const std::size_t j = load_rows_[k];
    const Index r = static_cast<Index>(m_ + k);
    A(r, kK) = -wl_ * N0_ * dzv[j];
    A(r, kJs) = wl_ * acc_s[j];
    A(r, kA0) = wl_ * sgn_s[j];
    A(r, kA2) = wl_ * vel_s[j];
    if (str) A(r, kExcess) = wl_ * (*str)[j];
  }
}

}  // namespace lash::identify::detail
