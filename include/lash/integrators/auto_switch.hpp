#pragma once
// AutoSwitchIntegrator<N>: adaptive integration that uses an explicit method while the problem is not
// stiff and the stiff RODAS4 method (lash/integrators/rodas4.hpp) while it is, switching
// automatically; the idea of LSODA (Petzold 1983), with a Runge-Kutta pair in place of Adams/BDF.
//
//   explicit: Dormand-Prince 5(4) (Boost.Odeint runge_kutta_dopri5 under controlled_runge_kutta: local
//             extrapolation, FSAL, so 6 right-hand sides per step; error norm
//             max_i |err_i| / (atol + rtol (|x_i| + h |f_i|)), Odeint's default_error_checker; PI step
//             control, PIStepAdjuster below; 4th-order dense output). Costs no
//             Jacobian and no linear algebra, but is stable only for h rho <= 3.3 (rho = spectral radius
//             of J = df/dx; DOPRI5's stability boundary on the negative real axis).
//   implicit: RODAS4 (L-stable, one Jacobian, one 10 x 10 LU and 6 right-hand sides per step).
//
// Stiffness test, on rho estimated by power iteration on J (warm-started with the previous dominant
// direction, `power_iterations` matrix-vector products; in explicit mode J is evaluated every
// `check_interval` accepted steps, in implicit mode RODAS4's own J of the step, at implicit step
// min_dwell and then every `check_interval` steps):
//   explicit -> implicit  when h rho >= to_implicit (the explicit step is pinned near its stability
//                         boundary, so it follows the stiff mode, not the solution) on `confirm`
//                         consecutive checks;
//   implicit -> explicit  when, after at least `min_dwell` implicit steps, the implicit step satisfies
//                         h rho < to_explicit: then the explicit method is stable at the same step and,
//                         per step, about 3x cheaper here (docs/performance.md).
// A switch that does not pay (back to explicit at the first check, after min_dwell implicit steps)
// doubles `confirm` for the next time (up to 64), so the two methods cannot chatter at a boundary; a
// switch that pays resets it.
//
// For the closed loop of the paper: the load sticking (|theta_s'| below a few eps of the smoothed friction
// sign tanh(v / eps)) makes rho ~ a1 / (eps Js) = 1400 1/s and RODAS4 takes steps of seconds; while the
// load slides rho ~ 500 1/s (the fast closed-loop poles) and the solution itself limits the step to a few
// ms, where Dormand-Prince is cheaper.
//
// Not real-time code; never allocates (fixed-size states). C++20 (Eigen 3.4, Boost.Odeint).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "lash/integrators/rodas4.hpp"

namespace lash::integrators {

/// Step-size controller of the explicit method, plugged into Odeint's controlled_runge_kutta in place
/// of its default (which looks at the current error only): the PI ("stabilised") controller of
/// Hairer, Norsett & Wanner, Solving ODEs I, §II.4, as in their DOPRI5 code:
///   h_new = h / clamp(err^alpha / err_old^beta / 0.9, 1/5, 5),  beta = 0.04,  alpha = 1/5 - 0.75 beta,
/// no increase right after a rejection, and h / min(5, err^alpha / 0.9) after a rejection. The err_old
/// factor damps the accept/reject cycles of an explicit method whose step is held near its stability
/// boundary (on the paper experiment: 40 instead of 166 rejected steps, 8 % fewer right-hand sides at
/// a smaller final error; docs/performance.md).
template <class Value, class Time>
class PIStepAdjuster {
 public:
  using time_type = Time;
  using value_type = Value;

  time_type decrease_step(time_type dt, value_type error, int /*error_order*/) const {
    rejected_ = true;
    return dt / std::min(value_type(5), std::pow(error, alpha) / safe);
  }
  time_type increase_step(time_type dt, value_type error, int /*stepper_order*/) const {
    const value_type e = std::max(error, value_type(1e-10));
    value_type fac = std::pow(e, alpha) / std::pow(err_old_, beta) / safe;
    fac = std::max(value_type(0.2), std::min(value_type(5), fac));
    time_type h = dt / fac;
    if (rejected_ && h > dt) h = dt;
    rejected_ = false;
    err_old_ = std::max(e, value_type(1e-4));
    return h;
  }
  bool check_step_size_limit(time_type) const { return true; }  // no h_max here (AutoSwitch clips)
  time_type get_max_dt() const { return time_type(0); }
 private:
  static constexpr value_type beta = value_type(0.04), alpha = value_type(0.2) - value_type(0.75) * beta,
                              safe = value_type(0.9);
  mutable value_type err_old_ = value_type(1e-4);  // Odeint calls the adjuster through const methods
  mutable bool rejected_ = false;
};

/// Settings of the switching integrator (tolerances are those of StiffSettings, used by both methods).
struct AutoSwitchSettings {
  StiffSettings tolerances{};   ///< rtol, atol, h_initial, h_max, h_min, max_steps (both methods)
  int check_interval = 8;       ///< accepted steps between stiffness checks (both modes)
  int confirm = 2;              ///< consecutive stiff checks before switching to implicit
  int min_dwell = 4;            ///< implicit steps before a switch back is considered
  int power_iterations = 6;     ///< matrix-vector products per spectral-radius estimate
  double to_implicit = 2.8;     ///< switch to implicit when h rho >= this (DOPRI5 boundary 3.3)
  double to_explicit = 8.0;     ///< switch back when the implicit h rho < this (cost ratio x 3.3)
};

/// Counters of one integration.
struct AutoSwitchStats {
  std::size_t explicit_accepted = 0, explicit_rejected = 0;
  std::size_t implicit_accepted = 0, implicit_rejected = 0;
  std::size_t rhs_evaluations = 0;  ///< all, incl. finite-difference Jacobians and the stiffness checks'
  std::size_t jacobians = 0;        ///< incl. the explicit-mode stiffness checks
  std::size_t to_implicit = 0, to_explicit = 0;  ///< switches
  std::size_t accepted() const noexcept { return explicit_accepted + implicit_accepted; }
  std::size_t rejected() const noexcept { return explicit_rejected + implicit_rejected; }
};

template <int N>
class AutoSwitchIntegrator {
 public:
  using State = std::array<double, static_cast<std::size_t>(N)>;
  using Mat = Eigen::Matrix<double, N, N>;

  explicit AutoSwitchIntegrator(const AutoSwitchSettings& s = {})
      : s_(s),
        explicit_(make_explicit()),
        implicit_(s.tolerances) {}

  const AutoSwitchSettings& settings() const noexcept { return s_; }

  /// Start at (t0, x0) in explicit mode.
  void initialize(const State& x0, double t0) noexcept {
    explicit_ = make_explicit();  // fresh step-size controller memory
    x_ = x0;
    t_ = t_old_ = t0;
    x_old_ = x_;
    h_ = s_.tolerances.h_initial;
    stiff_ = false;
    last_implicit_ = false;
    need_f_ = true;
    since_check_ = 0;
    stiff_checks_ = 0;
    confirm_ = std::max(1, s_.confirm);
    implicit_steps_ = 0;
    stats_ = {};
    v_.fill(1.0 / std::sqrt(static_cast<double>(N)));
    rho_ = 0.0;
  }

  double time() const noexcept { return last_implicit_ ? implicit_.time() : t_; }
  double previous_time() const noexcept { return last_implicit_ ? implicit_.previous_time() : t_old_; }
  double step_size() const noexcept { return stiff_ ? implicit_.step_size() : h_; }
  /// True while the implicit (RODAS4) method is in use.
  bool implicit_mode() const noexcept { return stiff_; }
  /// The last spectral-radius estimate of df/dx [1/s] (0 before the first check).
  double spectral_radius() const noexcept { return rho_; }

  AutoSwitchStats stats() const noexcept {
    AutoSwitchStats s = stats_;
    if (stiff_) add(s, implicit_.stats());
    return s;
  }

  /// One accepted step (of either method), never beyond t_stop. Returns false when the step size fell
  /// below h_min, max_steps was reached, or the state became non-finite.
  template <class System, class Jacobian>
  bool step(System& sys, Jacobian& jac, double t_stop) {
    if (!(time() < t_stop)) return true;
    return stiff_ ? implicit_step(sys, jac, t_stop) : explicit_step(sys, jac, t_stop);
  }

  /// State at t in [previous_time(), time()] (dense output of the last accepted step).
  void dense_state(double t, State& x) const noexcept {
    if (last_implicit_) {
      implicit_.dense_state(t, x);
    } else if (t_ > t_old_) {
      explicit_.stepper().calc_state(t, x, x_old_, f_old_, t_old_, x_, f_, t_);
    } else {
      x = x_;
    }
  }

  void current_state(State& x) const noexcept {
    if (last_implicit_)
      implicit_.current_state(x);
    else
      x = x_;
  }

 private:
  using Dopri5 = boost::numeric::odeint::runge_kutta_dopri5<State>;
  using Checker = boost::numeric::odeint::default_error_checker<double, typename Dopri5::algebra_type,
                                                                typename Dopri5::operations_type>;
  using Adjuster = PIStepAdjuster<double, double>;
  using Explicit = boost::numeric::odeint::controlled_runge_kutta<Dopri5, Checker, Adjuster>;
  Explicit make_explicit() const { return Explicit(Checker(s_.tolerances.atol, s_.tolerances.rtol, 1.0, 1.0), Adjuster()); }

  static void add(AutoSwitchStats& s, const StiffStats& r) noexcept {
    s.implicit_accepted += r.accepted;
    s.implicit_rejected += r.rejected;
    s.rhs_evaluations += r.rhs_evaluations;
    s.jacobians += r.jacobians;
  }

  static bool finite(const State& x) noexcept {
    for (double v : x)
      if (!std::isfinite(v)) return false;
    return true;
  }

  /// rho(J) by warm-started power iteration; the geometric mean of the last two growth factors also
  /// converges for a dominant complex pair.
  template <class Matrix>
  double spectral_radius_of(const Matrix& J) noexcept {
    constexpr auto n = static_cast<std::size_t>(N);
    double prev = 0.0, last = 0.0;
    for (int k = 0; k < s_.power_iterations; ++k) {
      std::array<double, n> w{};
      for (std::size_t j = 0; j < n; ++j) {  // w = J v, column by column (compile-time bounds)
        const double vj = v_[j];
        for (std::size_t i = 0; i < n; ++i) w[i] += J(static_cast<int>(i), static_cast<int>(j)) * vj;
      }
      double g = 0.0;
      for (double wi : w) g += wi * wi;
      g = std::sqrt(g);
      if (!(g > 0.0) || !std::isfinite(g)) {  // J v = 0 (or non-finite): restart from another direction
        v_.fill(1.0 / std::sqrt(static_cast<double>(N)));
        return last;
      }
      for (std::size_t i = 0; i < n; ++i) v_[i] = w[i] / g;
      prev = last;
      last = g;
    }
    return prev > 0.0 ? std::sqrt(prev * last) : last;
  }

  template <class System, class Jacobian>
  bool explicit_step(System& sys, Jacobian& jac, double t_stop) {
    auto counted = [&sys, this](const State& x, State& dx, double t) {
      ++stats_.rhs_evaluations;
      sys(x, dx, t);
    };
    if (need_f_) {
      counted(x_, f_, t_);
      need_f_ = false;
    }
    const StiffSettings& tol = s_.tolerances;
    for (;;) {
      if (stats_.accepted() + stats_.rejected() >= tol.max_steps) return false;
      double h = h_;
      const bool clipped = clip_step(t_, t_stop, tol.h_max, h);
      if (!(h >= tol.h_min)) return false;
      const double h_tried = h;
      double t = t_;
      const auto r = explicit_.try_step(counted, x_, f_, t, x_new_, f_new_, h);
      if (r != boost::numeric::odeint::success || !finite(x_new_)) {
        ++stats_.explicit_rejected;
        h_ = (r == boost::numeric::odeint::success) ? h_tried / 5.0 : h;
        continue;
      }
      x_old_ = x_;
      f_old_ = f_;
      t_old_ = t_;
      x_ = x_new_;
      f_ = f_new_;
      t_ = clipped ? t_stop : t;
      ++stats_.explicit_accepted;
      last_implicit_ = false;
      h_ = clipped ? std::max(h, h_) : h;  // h is Odeint's proposal for the next step
      if (++since_check_ >= s_.check_interval) {
        since_check_ = 0;
        Mat J;
        stats_.rhs_evaluations += system_jacobian<N>(sys, jac, x_, f_, t_, J);
        ++stats_.jacobians;
        rho_ = spectral_radius_of(J);
        stiff_checks_ = (h_tried * rho_ >= s_.to_implicit) ? stiff_checks_ + 1 : 0;
        if (stiff_checks_ >= confirm_ && t_ < t_stop) {
          stiff_checks_ = 0;
          stiff_ = true;
          ++stats_.to_implicit;
          implicit_steps_ = 0;
          implicit_.initialize(x_, t_, h_tried);
          since_check_ = 0;
        }
      }
      return true;
    }
  }

  template <class System, class Jacobian>
  bool implicit_step(System& sys, Jacobian& jac, double t_stop) {
    last_implicit_ = true;
    if (!implicit_.step(sys, jac, t_stop)) return false;
    ++implicit_steps_;
    // Checks at implicit steps min_dwell, min_dwell + check_interval, ...
    if (implicit_steps_ < s_.min_dwell || (implicit_steps_ - s_.min_dwell) % s_.check_interval != 0) return true;
    rho_ = spectral_radius_of(implicit_.jacobian_matrix());
    const double h = implicit_.time() - implicit_.previous_time();
    if (h * rho_ < s_.to_explicit && implicit_.time() < t_stop) {
      // Back to explicit. The step just taken stays the last one for time() and dense_state().
      implicit_.current_state(x_);
      t_ = implicit_.time();
      add(stats_, implicit_.stats());
      ++stats_.to_explicit;
      // Back at the first check: the switch to implicit did not pay, so ask for more evidence next time.
      confirm_ = implicit_steps_ == s_.min_dwell ? std::min(64, 2 * confirm_) : std::max(1, s_.confirm);
      stiff_ = false;
      need_f_ = true;
      since_check_ = 0;
      explicit_ = make_explicit();  // the PI memory of the previous explicit phase is stale
      h_ = std::min(implicit_.step_size(), 0.9 * 3.3 / std::max(rho_, 1e-300));
    }
    return true;
  }

  AutoSwitchSettings s_;
  Explicit explicit_;
  Rosenbrock4<N> implicit_;
  State x_{}, x_old_{}, x_new_{}, f_{}, f_old_{}, f_new_{};
  State v_{};  // unit vector: the last dominant direction of J
  double t_ = 0.0, t_old_ = 0.0, h_ = 1e-4, rho_ = 0.0;
  bool stiff_ = false, last_implicit_ = false, need_f_ = true;  // mode of the next step / of the last one
  int since_check_ = 0, stiff_checks_ = 0, confirm_ = 2;
  int implicit_steps_ = 0;
  AutoSwitchStats stats_{};
};

}  // namespace lash::integrators
