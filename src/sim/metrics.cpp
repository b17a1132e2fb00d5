#include "lash/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lash/core/paper_constants.hpp"

namespace lash::sim {

Metrics compute_metrics(const Trajectory& traj, const Scenario& sc) {
  if (traj.empty()) throw std::invalid_argument("compute_metrics: empty trajectory");
  Metrics m;
  const bool tracking = sc.is_tracking();
  const bool excitation = sc.reference.kind == ReferenceKind::excitation;
  m.kind = tracking ? "tracking" : (excitation ? "excitation" : "regulation");
  const double t_end = traj.at(traj.size() - 1, Column::t);
  const double t_begin = traj.at(0, Column::t);
  // An excitation has neither a period nor a final set point: its window is the whole run.
  const double span = tracking ? 2.0 * sc.reference.period() : paper::claims::steady_window;
  m.window_end = t_end;
  m.window_start = excitation ? t_begin : std::max(t_begin, t_end - span);

  double sum_sq = 0.0, sum_abs = 0.0, tv = 0.0, tv_w = 0.0;
  double ymin = INFINITY, ymax = -INFINITY, area = 0.0, area_d = 0.0;
  std::size_t n = 0;
  double u_sum = 0.0, u_min = INFINITY, u_max = -INFINITY;
  const double U_ref = traj.at(traj.size() - 1, Column::U);  // shift: the variance without cancellation
  double u_sq = 0.0;
  const double N0 = sc.plant.N0;
  // Regulation: the step from theta_s(t0) to the target, and the largest excursion beyond it.
  const double target = sc.reference.offset + sc.reference.amplitude;
  bool step_seen = false;
  double step = 0.0, beyond = 0.0;
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const double t = traj.at(i, Column::t);
    const double U = traj.at(i, Column::U);
    m.max_abs_U = std::max(m.max_abs_U, std::fabs(U));
    if (i > 0) {
      const double dU = std::fabs(U - traj.at(i - 1, Column::U));
      tv += dU;
      if (traj.at(i - 1, Column::t) >= m.window_start) tv_w += dU;
      const double p0 = std::fabs(traj.at(i - 1, Column::U) * traj.at(i - 1, Column::dtheta_e));
      const double p1 = std::fabs(U * traj.at(i, Column::dtheta_e));
      m.energy += 0.5 * (p0 + p1) * (t - traj.at(i - 1, Column::t));
    }
    if (!tracking && !excitation && t >= sc.reference.t0) {
      const double y = traj.at(i, Column::theta_s);
      if (!step_seen) {
        step_seen = true;
        step = target - y;
      }
      beyond = std::max(beyond, (step >= 0 ? 1.0 : -1.0) * (y - target));
    }
    if (t < m.window_start) continue;
    u_sum += U - U_ref;
    u_sq += (U - U_ref) * (U - U_ref);
    u_min = std::min(u_min, U);
    u_max = std::max(u_max, U);
    const double e = traj.at(i, Column::e_s);
    m.max_abs_e_s = std::max(m.max_abs_e_s, std::fabs(e));
    sum_sq += e * e;
    sum_abs += std::fabs(e);
    ++n;
    const double y = traj.at(i, Column::theta_s);
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
    if (i > 0 && traj.at(i - 1, Column::t) >= m.window_start) {
      // trapezoid of x dy along the path (the loop is closed over whole periods)
      const double x0 = traj.at(i - 1, Column::theta_e) / N0, x1 = traj.at(i, Column::theta_e) / N0;
      const double y0 = traj.at(i - 1, Column::theta_s);
      area += 0.5 * (x0 + x1) * (y - y0);
      area_d += 0.5 * (traj.at(i - 1, Column::theta_sd) + traj.at(i, Column::theta_sd)) * (y - y0);
    }
  }
  m.rms_e_s = n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
  if (n) {
    const double mean = u_sum / static_cast<double>(n);
    m.u_std_window = std::sqrt(std::max(0.0, u_sq / static_cast<double>(n) - mean * mean));
    m.u_p2p_window = u_max - u_min;
  }
  const double dur = t_end - t_begin;
  m.u_tv_per_s = dur > 0 ? tv / dur : 0.0;
  const double wdur = m.window_end - m.window_start;
  m.u_tv_per_s_window = wdur > 0 ? tv_w / wdur : 0.0;
  if (tracking) {
    m.hysteresis_area = std::fabs(area);
    m.hysteresis_width = (ymax > ymin) ? std::fabs(area) / (ymax - ymin) : 0.0;
    m.hysteresis_width_desired = (ymax > ymin) ? std::fabs(area_d) / (ymax - ymin) : 0.0;
  } else if (!excitation) {
    m.static_error = n ? sum_abs / static_cast<double>(n) : 0.0;
    if (step_seen && step != 0.0) m.overshoot = 100.0 * beyond / std::fabs(step);
  }
  const auto& last = traj.row(traj.size() - 1);
  m.final_e_s = last[static_cast<std::size_t>(Column::e_s)];
  m.final_j0_hat = last[static_cast<std::size_t>(Column::j0_hat)];
  m.final_mu_hat = last[static_cast<std::size_t>(Column::mu_hat)];
  return m;
}

}  // namespace lash::sim
