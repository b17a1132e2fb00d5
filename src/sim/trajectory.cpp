#include "lash/sim/trajectory.hpp"

namespace lash::sim {

const std::array<std::string_view, kColumns>& column_names() noexcept {
  static const std::array<std::string_view, kColumns> names = {
      "t",        "theta_sd", "dtheta_sd", "ddtheta_sd", "theta_s", "dtheta_s", "ddtheta_s",   "theta_e",
      "dtheta_e", "dtheta",   "e_s",       "de_s",       "theta_ed", "theta_eref", "dtheta_eref", "e_e_ref",
      "U",        "C",        "w",         "F",          "F_hat",   "w_hat",    "F_tilde",     "w_tilde",
      "mu_hat",   "j0_hat",   "c_hat",     "z",          "z_d",     "z_f",      "e_z",         "mu",
      "theta_e_meas", "theta_s_meas"};
  return names;
}

const std::array<std::string_view, kColumns>& column_units() noexcept {
  static const std::array<std::string_view, kColumns> units = {
      "s",     "rad", "rad/s", "rad/s^2", "rad", "rad/s", "rad/s^2", "rad",   "rad/s", "rad", "rad",
      "rad/s", "rad", "rad",   "rad/s",   "rad", "N m",   "N m",     "N m",   "N m",   "N m", "N m",
      "N m",   "N m", "-",     "rad",     "1/rad", "N m", "N m",     "N m",   "N m",   "-",
      "rad",   "rad"};
  return units;
}

std::vector<double> Trajectory::column(Column c) const {
  std::vector<double> v;
  v.reserve(rows_.size());
  for (const auto& r : rows_) v.push_back(r[static_cast<std::size_t>(c)]);
  return v;
}

}  // namespace lash::sim
