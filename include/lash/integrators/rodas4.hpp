#pragma once
// Adaptive stiff integrator for the closed loop: a 4th-order L-stable Rosenbrock method with an
// embedded 3rd-order error estimate and 3rd-order dense output.
//
// Method: RODAS4 (Hairer & Wanner, "Solving ODEs II", §IV.7), with the coefficients, error norm and
// step-size controller (Gustafsson predictive control, safety 0.9, factor in [1/5, 6]) of
// Boost.Odeint's rosenbrock4 / rosenbrock4_controller / rosenbrock4_dense_output, except the sign of
// d4 (see the coefficient table: Odeint 1.74 has it wrong). It is re-implemented
// here on fixed-size Eigen matrices because Odeint's version is built on Boost.uBLAS, which does not
// compile as C++20 in Boost 1.74 (std::allocator::construct was removed), and because fixed-size,
// stack-allocated matrices avoid uBLAS's heap-allocated dynamic ones for 10 states. The LU of the
// iteration matrix is lash/integrators/small_lu.hpp (compile-time loop bounds; see there why not Eigen's).
//
//   one step from (t, x) with step h, W = I/(gamma h) - J,  J = df/dx(t, x),  f_t = df/dt(t, x):
//     W g_i = f(t + c_i h, x + sum_j a_ij g_j) + d_i h f_t + sum_j c_ij g_j / h,  i = 1..6
//     x_new = x + sum a_6j g_j + g_6 (stiffly accurate), error estimate err = g_6
//   error norm: sqrt(mean_i (err_i / (atol + rtol max(|x_i|, |x_new_i|)))^2) <= 1 accepts the step.
//
// The Jacobian d f/d x is the caller's (`jac(x, t, J)`, e.g. lash/sim/closed_loop_jacobian.hpp) or
// built by forward differences (FiniteDifferenceJacobian: one extra right-hand-side evaluation per
// state); df/dt is always one forward difference. RHS counts include these evaluations.
//
// Why a stiff method: the smoothed friction sign tanh(v / eps) of the plant and of the friction
// observer has slope 1/eps at v = 0 (eps = 1e-3 rad/s): while the load sticks, d(ddtheta_s)/d(dtheta_s) is
// about -a1/(eps Js) = -1400 1/s, and the fast closed-loop poles are about -480 1/s; an explicit method
// must keep h below ~2e-3 s for stability alone. The implicit stages remove that limit, so the step
// follows the accuracy of the solution only (docs/performance.md).
//
// Not real-time code (it is a simulation tool), but it never allocates: all work arrays are fixed-size
// members. C++20 (Eigen 3.4).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "lash/integrators/small_lu.hpp"

namespace lash::integrators {

/// Tolerances and limits of the adaptive stiff integrator.
struct StiffSettings {
  double rtol = 1e-9;        ///< relative tolerance
  double atol = 1e-9;        ///< absolute tolerance
  double h_initial = 1e-4;   ///< first trial step [s]
  double h_max = 0.0;        ///< largest step [s]; 0 = no limit
  double h_min = 1e-14;      ///< below this the step is declared failed [s]
  std::size_t max_steps = 100000000;  ///< accepted + rejected steps before giving up
};

/// Counters of one integration.
struct StiffStats {
  std::size_t accepted = 0;
  std::size_t rejected = 0;
  std::size_t rhs_evaluations = 0;   ///< including those spent on finite-difference Jacobians
  std::size_t jacobians = 0;
  std::size_t lu_decompositions = 0;
};

/// Forward-difference Jacobian of sys(x, dxdt, t) (N + 2 evaluations including f(x) itself).
struct FiniteDifferenceJacobian {};

/// The next trial step of an adaptive integrator at t: h limited to h_max (when > 0) and stretched or
/// cut to land exactly on t_stop when less than 1e-3 h would otherwise be left (no sliver step).
/// Returns whether h was set to t_stop - t.
inline bool clip_step(double t, double t_stop, double h_max, double& h) noexcept {
  if (h_max > 0.0 && h > h_max) h = h_max;
  if (t + h >= t_stop || t_stop - (t + h) < 1e-3 * h) {
    h = t_stop - t;
    return true;
  }
  return false;
}

/// Forward-difference d f / d x at (x, t) given f = f(x, t), column j from a step
/// sqrt(eps) max(1e-3, |x_j|) in x_j; fills J (element access J(i, j)). Returns the evaluations used (N).
template <int N, class System, class Matrix>
std::size_t finite_difference_jacobian(System& sys, const std::array<double, static_cast<std::size_t>(N)>& x,
                                       const std::array<double, static_cast<std::size_t>(N)>& f, double t,
                                       Matrix& J) noexcept {
  const double sq = std::sqrt(std::numeric_limits<double>::epsilon());
  std::array<double, static_cast<std::size_t>(N)> xp = x, f1{};
  for (std::size_t j = 0; j < static_cast<std::size_t>(N); ++j) {
    const double xj = x[j];
    xp[j] = xj + sq * std::max(1e-3, std::fabs(xj));
    const double hv = xp[j] - xj;  // the increment actually representable
    sys(xp, f1, t);
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i)
      J(static_cast<int>(i), static_cast<int>(j)) = (f1[i] - f[i]) / hv;
    xp[j] = xj;
  }
  return static_cast<std::size_t>(N);
}

/// d f / d x at (x, t), f = f(x, t): from `jac(x, t, Js)` (Js: std::array of rows) or, for
/// FiniteDifferenceJacobian, by forward differences. Returns the right-hand-side evaluations used.
template <int N, class System, class Jacobian, class Matrix>
std::size_t system_jacobian(System& sys, Jacobian& jac, const std::array<double, static_cast<std::size_t>(N)>& x,
                            const std::array<double, static_cast<std::size_t>(N)>& f, double t, Matrix& J) noexcept {
  if constexpr (std::is_same_v<Jacobian, FiniteDifferenceJacobian>) {
    return finite_difference_jacobian<N>(sys, x, f, t, J);
  } else {
    constexpr auto n = static_cast<std::size_t>(N);
    std::array<std::array<double, n>, n> Js{};
    jac(x, t, Js);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) J(static_cast<int>(i), static_cast<int>(j)) = Js[i][j];
    return 0;
  }
}

template <int N>
class Rosenbrock4 {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  using State = std::array<double, static_cast<std::size_t>(N)>;

  explicit Rosenbrock4(const StiffSettings& s = {}) noexcept : s_(s) {}

  const StiffSettings& settings() const noexcept { return s_; }
  const StiffStats& stats() const noexcept { return stats_; }

  /// Start at (t0, x0) with the first trial step settings().h_initial (or h0 when > 0); resets stats().
  void initialize(const State& x0, double t0, double h0 = 0.0) noexcept {
    for (int i = 0; i < N; ++i) x_[i] = x0[static_cast<std::size_t>(i)];
    t_ = t0;
    t_old_ = t0;
    x_old_ = x_;
    h_ = h0 > 0.0 ? h0 : s_.h_initial;
    first_step_ = true;
    last_rejected_ = false;
    jac_valid_ = false;
    err_old_ = 0.0;
    h_old_ = 0.0;
    stats_ = {};
  }

  /// Per-state weights of the error norm (default 1; 0 leaves a state out of the step-size control,
  /// e.g. a state that does not feed back into the others).
  void set_error_weights(const State& w) noexcept {
    for (int i = 0; i < N; ++i) w_[i] = w[static_cast<std::size_t>(i)];
  }

  double time() const noexcept { return t_; }
  double previous_time() const noexcept { return t_old_; }
  double step_size() const noexcept { return h_; }

  /// One accepted step (retrying with smaller steps as needed), never beyond t_stop.
  /// `jac(x, t, J)` fills J[i][j] = d f_i / d x_j (std::array of rows), or pass FiniteDifferenceJacobian{}.
  /// Returns false when the step size fell below h_min, max_steps was reached or the state became
  /// non-finite.
  template <class System, class Jacobian>
  bool step(System& sys, Jacobian& jac, double t_stop) noexcept {
    if (!(t_ < t_stop)) return true;
    for (;;) {
      if (stats_.accepted + stats_.rejected >= s_.max_steps) return false;
      double h = h_;
      const bool clipped = clip_step(t_, t_stop, s_.h_max, h);
      if (!(h >= s_.h_min)) return false;
      attempt(sys, jac, h);
      const double err = error_norm();
      if (!std::isfinite(err)) {
        ++stats_.rejected;
        h_ = h / 5.0;
        last_rejected_ = true;
        continue;
      }
      constexpr double safe = 0.9, fac1 = 5.0, fac2 = 1.0 / 6.0;
      double fac = std::max(fac2, std::min(fac1, std::sqrt(std::sqrt(err)) / safe));  // err^(1/4)
      double h_new = h / fac;
      if (err <= 1.0) {
        if (first_step_) {
          first_step_ = false;
        } else {
          double fac_pred = (h_old_ / h) * std::sqrt(std::sqrt(err * err / err_old_)) / safe;
          fac_pred = std::max(fac2, std::min(fac1, fac_pred));
          fac = std::max(fac, fac_pred);
          h_new = h / fac;
        }
        h_old_ = h;
        err_old_ = std::max(0.01, err);
        if (last_rejected_) h_new = std::min(h_new, h);
        last_rejected_ = false;
        // Accept: keep the dense-output data of this step.
        x_old_ = x_;
        t_old_ = t_;
        x_ = x_new_;
        t_ = clipped ? t_stop : t_ + h;
        cont3_ = d21 * g_[0] + d22 * g_[1] + d23 * g_[2] + d24 * g_[3] + d25 * g_[4];
        cont4_ = d31 * g_[0] + d32 * g_[1] + d33 * g_[2] + d34 * g_[3] + d35 * g_[4];
        ++stats_.accepted;
        // A step clipped at t_stop says nothing about the natural step: keep the larger one.
        h_ = clipped ? std::max(h_new, h_) : h_new;
        return true;
      }
      ++stats_.rejected;
      h_ = h_new;
      last_rejected_ = true;
    }
  }

  /// State at t in [previous_time(), time()] from the dense output of the last accepted step.
  void dense_state(double t, State& x) const noexcept {
    const double h = t_ - t_old_;
    const double s = h > 0.0 ? (t - t_old_) / h : 1.0;
    const double s1 = 1.0 - s;
    for (int i = 0; i < N; ++i)
      x[static_cast<std::size_t>(i)] = x_old_[i] * s1 + s * (x_[i] + s1 * (cont3_[i] + s * cont4_[i]));
  }

  void current_state(State& x) const noexcept {
    for (int i = 0; i < N; ++i) x[static_cast<std::size_t>(i)] = x_[i];
  }

  /// d f / d x at the start of the last attempted step (valid after the first step()).
  const Mat& jacobian_matrix() const noexcept { return J_; }

 private:
  template <class System>
  void rhs(System& sys, const Vec& x, Vec& dx, double t) noexcept {
    State xs, ds;
    for (int i = 0; i < N; ++i) xs[static_cast<std::size_t>(i)] = x[i];
    sys(xs, ds, t);
    for (int i = 0; i < N; ++i) dx[i] = ds[static_cast<std::size_t>(i)];
    ++stats_.rhs_evaluations;
  }

  template <class System, class Jacobian>
  void jacobian(System& sys, Jacobian& jac, double t) noexcept {
    ++stats_.jacobians;
    State xs, fs;
    for (int i = 0; i < N; ++i) {
      xs[static_cast<std::size_t>(i)] = x_[i];
      fs[static_cast<std::size_t>(i)] = dxdt_[i];
    }
    stats_.rhs_evaluations += system_jacobian<N>(sys, jac, xs, fs, t, J_);
    // df/dt by one forward difference (the closed loop depends on t through the reference only).
    const double ht = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::fabs(t));
    Vec f1;
    rhs(sys, x_, f1, t + ht);
    dfdt_ = (f1 - dxdt_) / ht;
  }

  template <class System, class Jacobian>
  void attempt(System& sys, Jacobian& jac, double h) noexcept {
    // The Jacobian and f(x) at the step start are reused when a rejected step is retried.
    if (!have_jacobian_at_start()) {
      rhs(sys, x_, dxdt_, t_);
      jacobian(sys, jac, t_);
      jac_t_ = t_;
      jac_valid_ = true;
    }
    W_ = -J_;
    W_.diagonal().array() += 1.0 / (gamma * h);
    lu_.factor(W_);
    ++stats_.lu_decompositions;
    Vec tmp, fnew;
    auto solve = [this](Vec& v, const Vec& b) noexcept {
      v = b;
      lu_.solve_in_place(v);
    };
    solve(g_[0], dxdt_ + h * d1 * dfdt_);
    tmp = x_ + a21 * g_[0];
    rhs(sys, tmp, fnew, t_ + c2 * h);
    solve(g_[1], fnew + h * d2 * dfdt_ + (c21 / h) * g_[0]);
    tmp = x_ + a31 * g_[0] + a32 * g_[1];
    rhs(sys, tmp, fnew, t_ + c3 * h);
    solve(g_[2], fnew + h * d3 * dfdt_ + (c31 * g_[0] + c32 * g_[1]) / h);
    tmp = x_ + a41 * g_[0] + a42 * g_[1] + a43 * g_[2];
    rhs(sys, tmp, fnew, t_ + c4 * h);
    solve(g_[3], fnew + h * d4 * dfdt_ + (c41 * g_[0] + c42 * g_[1] + c43 * g_[2]) / h);
    tmp = x_ + a51 * g_[0] + a52 * g_[1] + a53 * g_[2] + a54 * g_[3];
    rhs(sys, tmp, fnew, t_ + h);
    solve(g_[4], fnew + (c51 * g_[0] + c52 * g_[1] + c53 * g_[2] + c54 * g_[3]) / h);
    tmp += g_[4];
    rhs(sys, tmp, fnew, t_ + h);
    solve(err_, fnew + (c61 * g_[0] + c62 * g_[1] + c63 * g_[2] + c64 * g_[3] + c65 * g_[4]) / h);
    x_new_ = tmp + err_;
  }

  bool have_jacobian_at_start() const noexcept { return jac_valid_ && jac_t_ == t_; }

  double error_norm() const noexcept {
    double e = 0.0;
    for (int i = 0; i < N; ++i) {
      const double sk = s_.atol + s_.rtol * std::max(std::fabs(x_[i]), std::fabs(x_new_[i]));
      const double r = w_[i] * err_[i] / sk;
      e += r * r;
    }
    return std::sqrt(e / N);
  }

  // RODAS4 coefficients (Hairer & Wanner; as in Boost.Odeint default_rosenbrock_coefficients).
  static constexpr double gamma = 0.25;
  // d4 < 0 as in Hairer's rodas.f (D4 = -0.3620000000000023D-01). Boost 1.74's table has +0.0362:
  // harmless for autonomous systems, but with a time-dependent reference (the sine of the paper
  // simulation) the df/dt terms are then wrong and the method loses its order (test_integrators,
  // Prothero-Robinson problem: 2.6 million steps instead of a few hundred).
  static constexpr double d1 = 0.25, d2 = -0.1043, d3 = 0.1035, d4 = -0.3620000000000023e-01;
  static constexpr double c2 = 0.386, c3 = 0.21, c4 = 0.63;
  static constexpr double c21 = -0.5668800000000000e+01, a21 = 0.1544000000000000e+01;
  static constexpr double c31 = -0.2430093356833875e+01, c32 = -0.2063599157091915e+00;
  static constexpr double a31 = 0.9466785280815826e+00, a32 = 0.2557011698983284e+00;
  static constexpr double c41 = -0.1073529058151375e+00, c42 = -0.9594562251023355e+01,
                          c43 = -0.2047028614809616e+02;
  static constexpr double a41 = 0.3314825187068521e+01, a42 = 0.2896124015972201e+01,
                          a43 = 0.9986419139977817e+00;
  static constexpr double c51 = 0.7496443313967647e+01, c52 = -0.1024680431464352e+02,
                          c53 = -0.3399990352819905e+02, c54 = 0.1170890893206160e+02;
  static constexpr double a51 = 0.1221224509226641e+01, a52 = 0.6019134481288629e+01,
                          a53 = 0.1253708332932087e+02, a54 = -0.6878860361058950e+00;
  static constexpr double c61 = 0.8083246795921522e+01, c62 = -0.7981132988064893e+01,
                          c63 = -0.3152159432874371e+02, c64 = 0.1631930543123136e+02,
                          c65 = -0.6058818238834054e+01;
  static constexpr double d21 = 0.1012623508344586e+02, d22 = -0.7487995877610167e+01,
                          d23 = -0.3480091861555747e+02, d24 = -0.7992771707568823e+01,
                          d25 = 0.1025137723295662e+01;
  static constexpr double d31 = -0.6762803392801253e+00, d32 = 0.6087714651680015e+01,
                          d33 = 0.1643084320892478e+02, d34 = 0.2476722511418386e+02,
                          d35 = -0.6594389125716872e+01;

  StiffSettings s_;
  StiffStats stats_{};
  Vec x_ = Vec::Zero(), x_old_ = Vec::Zero(), x_new_ = Vec::Zero(), err_ = Vec::Zero();
  Vec dxdt_ = Vec::Zero(), dfdt_ = Vec::Zero(), cont3_ = Vec::Zero(), cont4_ = Vec::Zero();
  std::array<Vec, 5> g_{};
  Vec w_ = Vec::Ones();
  Mat J_ = Mat::Zero(), W_ = Mat::Zero();
  SmallLU<N> lu_{};
  double t_ = 0.0, t_old_ = 0.0, h_ = 1e-4, h_old_ = 0.0, err_old_ = 0.0, jac_t_ = 0.0;
  bool first_step_ = true, last_rejected_ = false, jac_valid_ = false;
};

}  // namespace lash::integrators
