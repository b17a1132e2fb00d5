#pragma once
// Recorded time series of one run: a fixed set of named columns (docs/model.md §7.3 signals; units in
// docs/signals.md). Rows are appended by the simulator at its decimation.
// theta_e_meas, theta_s_meas: the encoder readings the controller used at its latest sample (quantised,
// noisy, delayed as the SensorModel read them) when a sampled controller reads positions only
// (SensorParams::positions_only()); the exact positions theta_e, theta_s otherwise. They are what a
// real log of the bench would hold.
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace lash::sim {

enum class Column : int {
  t, theta_sd, dtheta_sd, ddtheta_sd, theta_s, dtheta_s, ddtheta_s, theta_e, dtheta_e, dtheta, e_s, de_s,
  theta_ed, theta_eref, dtheta_eref, e_e_ref, U, C, w, F, F_hat, w_hat, F_tilde, w_tilde, mu_hat, j0_hat,
  c_hat, z, z_d, z_f, e_z, mu, theta_e_meas, theta_s_meas, count
};
constexpr std::size_t kColumns = static_cast<std::size_t>(Column::count);

/// Column names, in Column order, as written in CSV headers.
const std::array<std::string_view, kColumns>& column_names() noexcept;
/// Unit of each column, e.g. "rad/s".
const std::array<std::string_view, kColumns>& column_units() noexcept;

class Trajectory {
 public:
  using Row = std::array<double, kColumns>;

  void reserve(std::size_t n) { rows_.reserve(n); }
  void push(const Row& r) { rows_.push_back(r); }
  std::size_t size() const noexcept { return rows_.size(); }
  bool empty() const noexcept { return rows_.empty(); }
  const Row& row(std::size_t i) const { return rows_[i]; }
  const std::vector<Row>& rows() const noexcept { return rows_; }
  double at(std::size_t i, Column c) const { return rows_[i][static_cast<std::size_t>(c)]; }
  /// Copy of one column.
  std::vector<double> column(Column c) const;

 private:
  std::vector<Row> rows_;
};

}  // namespace lash::sim
