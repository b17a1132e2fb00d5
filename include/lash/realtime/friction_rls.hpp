#pragma once
// FrictionRls<T>: online identification of the friction of an axis by recursive least squares, a
// fixed-rate component that runs beside the compensator (docs/realtime.md, "Online friction
// identification"). T = float or double.
//
// Model. The torque the friction must explain, y [N m], against the velocity v [rad/s]:
//   symmetric      y = a0 sign(v) + a2 v + offset           phi = [sign(v), v, 1], theta = [a0, a2, offset]
//   per_direction  v > 0:  y =  a0_pos + a2_pos v            phi = [1, 0, v, 0]
//                  v < 0:  y = -a0_neg + a2_neg v            phi = [0, -1, 0, v], theta = [a0_pos, a0_neg, a2_pos, a2_neg]
// (a0, a0_pos, a0_neg: Coulomb levels [N m], positive for a friction opposing the motion; a2: viscous
// coefficients [N m s/rad]; offset: a constant torque [N m], e.g. gravity or a torque-sensor bias.)
// per_direction has no offset: with velocity-sign regressors the data determine only the two
// intercepts a0_pos + offset and offset - a0_neg, so an offset shows up in it as an asymmetry,
// a0_pos_hat = a0_pos + offset, a0_neg_hat = a0_neg - offset. Likewise the symmetric model separates
// a0 from the offset only when the axis moves in both directions. The model has no Stribeck term:
// choose v_min a few Stribeck velocities (3 v_s leaves e^-3 = 5 % of a1 - a0) so that the samples
// near rest, where the friction curve rises to the static level, do not bias a0.
//
// Where y comes from (the caller passes y and v: update(y, v); or update_from_torque(tau, a, v),
// which forms y = tau - inertia * a with FrictionRlsParams::inertia):
//   rigid axis (J q'' + F(q') = tau):        y = tau - J q'',  v = q'.
//   two-mass actuator, load side (the plant of docs/model.md §2.1: Js theta_s'' + F = S C):
//                                            y = S C_hat - Js theta_s'',  v = theta_s';
//     C_hat is the transmitted torque, from the deflection theta_e - N0 theta_s with the link model
//     (lash/model/transmission.hpp) or from the motor equation, C_hat = U - Jm theta_e'' - fm theta_e'.
//   at the motor, rigid equivalent (stiff link, backlash closed): U = J_eq theta_e'' + fm theta_e' + F/S
//     with J_eq = Jm + Js / (S N0): y = U - J_eq theta_e'', v = theta_e' identifies the friction seen
//     at the motor, a0_m = a0 / S and a2_m = fm + a2 / (S N0). Invalid while the backlash is open
//     (reversals): the dead band and a v_min above the reversal speeds keep those samples out.
//   y and v must describe the same instant. Velocity and acceleration estimates lag the encoders (the
//   tracking loop of EncoderVelocityEstimator by 2 zeta / w - Ts / 2, 6.2 ms at w = 300 rad/s), so a
//   torque formed from positions or from the command must be delayed by as much: beside the
//   compensator at 1 kHz, 6 samples (without the delay a0 comes out 8 % low: the acceleration error
//   correlates with sign(v); test BesideTheCompensatorConvergesToThePlantFriction).
//
// Estimator: exponentially weighted least squares, theta_k = argmin sum_i lambda^(k-i) (y_i - phi_i' theta)^2
// (plus the prior (theta - theta_0)' P0^-1 (theta - theta_0) lambda^k), by the recursion
//   e = y - phi' theta,  s = lambda + phi' P phi,  k = P phi / s,  theta += k e,  P = (P - k phi' P) / lambda,
// evaluated in Bierman's U-D factorised form P = U D U' (U unit upper triangular, D diagonal):
//   f = U' phi, g = D f, alpha_0 = lambda; for j = 1..n: alpha_j = alpha_{j-1} + f_j g_j,
//   D_j <- D_j alpha_{j-1} / (alpha_j lambda), b_j = g_j, and for i < j: U_ij <- U_ij - b_i f_j / alpha_{j-1},
//   b_i <- b_i + U_ij(old) g_j; finally k = b / alpha_n.
// Every alpha_j >= lambda > 0 and D_j stays positive in any floating-point arithmetic (products and
// quotients of positive numbers; an underflow is not committed, below), so P stays symmetric positive
// definite by construction. The covariance form of the same recursion loses that in float once the
// condition number of P nears 1 / eps (~1e7), which a poorly excited axis reaches. Cost: one division
// per parameter and O(n^2) multiplications (n = 3, or 2 per direction); a square root per parameter
// only on the samples where the covariance bound acts.
//   Forgetting: lambda in (0, 1] (memory ~ 1/(1 - lambda) accepted samples; a step in a parameter is
//     tracked with the error decaying as lambda^m after m samples). In per_direction mode a sample
//     updates, and forgets, only the two parameters of its direction; the other direction's estimates
//     and covariance are left as they are (it carries no information about them).
//   Covariance bound: after each update every diagonal element P_ii is held in [p_min, p_max] by the
//     diagonal congruence P <- C P C, C = diag(c), c_i = sqrt(bound / P_ii) for an element outside the
//     interval (1 otherwise): P stays symmetric positive definite and keeps its correlations, and its
//     eigenvalues stay below n p_max. p_max stops the wind-up of P / lambda^k in the directions a poor
//     excitation leaves unexcited (constant velocity, one direction only); p_min (0 = off) keeps every
//     parameter adapting (a floor on the gain) where P would otherwise collapse, e.g. lambda = 1.
//     In U-D form: D_k <- c_k^2 D_k, U_ik <- U_ik c_i / c_k.
//   Dead band: |v| < v_min carries no information on the sign (and is where the Stribeck and stick
//     regimes live): the sample is skipped, nothing changes, no forgetting (P does not wind up at rest).
//   Rejection: a non-finite y or v, or |y| > y_max, |v| > v_max: rejected, nothing changes. An update
//     whose result is not finite (or a D_j below the smallest normal number, overflow of huge finite
//     inputs) is not committed: numerical_fault. No NaN or infinity ever enters theta or P.
// Float (tests/unit/test_friction_rls.cpp): on 5000 noisy samples with lambda = 1 the float estimator
// reaches the batch least-squares solution within 1.1e-6 relative (P0 = 1e4 I), the double one within
// 3.4e-12 (P0 = 1e8 I; within 2e-15 of the batch solution that includes the prior). At constant
// velocity (condition number of P up to 5e6) the float covariance form turns indefinite and then
// non-finite; the U-D form stays positive definite on every sample. Compiled with -ffp-contract=off,
// the float results are bit-identical on Cortex-M4F and x86-64 (firmware/harness.cpp).
//
// Real-time contract: update(), update_from_torque() and reset() are noexcept, allocation-free, do no
// I/O, take bounded time (no data-dependent loop); configure() is noexcept and allocation-free.
// Header-only, C++17, standard library only. One object per loop, not thread-safe.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "lash/core/math.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

// The update's block is inlined into update() (GCC/Clang; plain inline elsewhere). #undef'd at the end.
#if defined(__GNUC__) || defined(__clang__)
#define LASH_RLS_INLINE __attribute__((always_inline)) inline
#else
#define LASH_RLS_INLINE inline
#endif

namespace lash {

/// Regressor of FrictionRls: one set of parameters, or Coulomb and viscous terms per direction.
enum class RlsRegressor : std::uint8_t { symmetric = 0, per_direction = 1 };
constexpr schema::EnumName<RlsRegressor> kRlsRegressorNames[] = {{"symmetric", RlsRegressor::symmetric},
                                                                 {"per_direction", RlsRegressor::per_direction}};

/// Outcome of one FrictionRls update (an outcome, not an error).
enum class RlsStatus : std::uint8_t {
  updated = 0,          ///< theta and P advanced
  bounded = 1,          ///< updated, and the covariance bound held a diagonal element of P at p_min or p_max
  skipped = 2,          ///< |v| < v_min (dead band): nothing changed
  rejected = 3,         ///< non-finite input, or |y| > y_max, |v| > v_max: nothing changed
  numerical_fault = 4,  ///< the update's result was not finite: nothing committed
  not_configured = 5    ///< configure() has not succeeded
};

inline constexpr const char* to_string(RlsStatus s) noexcept {
  switch (s) {
    case RlsStatus::updated: return "updated";
    case RlsStatus::bounded: return "bounded";
    case RlsStatus::skipped: return "skipped";
    case RlsStatus::rejected: return "rejected";
    case RlsStatus::numerical_fault: return "numerical_fault";
    case RlsStatus::not_configured: return "not_configured";
  }
  return "?";
}

/// True for the statuses of an accepted sample (theta and P advanced).
inline constexpr bool accepted(RlsStatus s) noexcept { return s == RlsStatus::updated || s == RlsStatus::bounded; }

template <typename T>
struct FrictionRlsParams {
  RlsRegressor regressor = RlsRegressor::symmetric;
  T forgetting = T(0.999);  ///< lambda; memory ~ 1 / (1 - lambda) samples
  T p0 = T(100);            ///< initial covariance P(0) = p0 I [N^2 m^2, or (N m s/rad)^2 for a2]
  T p_min = T(0);           ///< lower bound on diag(P); 0 = off
  T p_max = T(1e4);         ///< upper bound on diag(P)
  T v_min = T(0.01);        ///< dead band: samples with |v| < v_min are skipped [rad/s]
  T v_max = std::numeric_limits<T>::infinity();  ///< samples with |v| > v_max are rejected [rad/s]
  T y_max = std::numeric_limits<T>::infinity();  ///< samples with |y| > y_max are rejected [N m]
  T inertia = T(0);         ///< J of update_from_torque(): y = tau - J a [kg m^2]
  T a0_initial = T(0);      ///< theta(0): a0 (a0_pos and a0_neg per direction) [N m]
  T a2_initial = T(0);      ///< theta(0): a2 (a2_pos and a2_neg per direction) [N m s/rad]
  T offset_initial = T(0);  ///< theta(0): offset (symmetric only) [N m]

  /// Field ranges, then p_min <= p0 <= p_max and v_min < v_max.
  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(schema::check_fields(*this));
    if (!(p_min < p_max))
      return schema::error(*this, p_min, "must be < p_max", static_cast<double>(p_min));
    if (!(p0 <= p_max)) return schema::error(*this, p0, "must be <= p_max", static_cast<double>(p0));
    if (!(p0 >= p_min)) return schema::error(*this, p0, "must be >= p_min", static_cast<double>(p0));
    if (!(v_min < v_max)) return schema::error(*this, v_max, "must be > v_min", static_cast<double>(v_max));
    return {};
  }
};

/// Schema of FrictionRlsParams (lash/core/schema.hpp).
template <class V, class T>
void describe(V& v, FrictionRlsParams<T>& p) {
  v.enumeration({"regressor", "", "symmetric [a0, a2, offset] or per_direction [a0_pos, a0_neg, a2_pos, a2_neg]"},
                p.regressor, kRlsRegressorNames);
  v.number({"forgetting", "", "forgetting factor lambda; memory ~ 1 / (1 - lambda) samples",
            schema::Range{0.0, schema::Bound::open, 1.0, schema::Bound::closed, true, false}, "1 = no forgetting"},
           p.forgetting);
  v.number({"p0", "", "initial covariance P(0) = p0 I (parameter units squared)", schema::positive()}, p.p0);
  v.number({"p_min", "", "lower bound on each diagonal element of P", schema::nonnegative(), "0 = off"}, p.p_min);
  v.number({"p_max", "", "upper bound on each diagonal element of P", schema::positive()}, p.p_max);
  v.number({"v_min", "rad/s", "dead band: samples with |v| < v_min are skipped", schema::positive()}, p.v_min);
  v.number({"v_max", "rad/s", "samples with |v| > v_max are rejected", schema::positive_or_infinite(),
            "infinity = off"},
           p.v_max);
  v.number({"y_max", "N m", "samples with |y| > y_max are rejected", schema::positive_or_infinite(),
            "infinity = off"},
           p.y_max);
  v.number({"inertia", "kg m^2", "J of update_from_torque: y = tau - J a", schema::nonnegative()}, p.inertia);
  v.number({"a0_initial", "N m", "initial Coulomb estimate", schema::finite()}, p.a0_initial);
  v.number({"a2_initial", "N m s/rad", "initial viscous estimate", schema::finite()}, p.a2_initial);
  v.number({"offset_initial", "N m", "initial offset estimate (symmetric)", schema::finite()}, p.offset_initial);
}

/// The estimates by name. symmetric: a0_pos = a0_neg = a0, a2_pos = a2_neg = a2; per_direction:
/// offset = 0 (absorbed into a0_pos and a0_neg, see the header comment).
template <typename T>
struct FrictionEstimate {
  T a0_pos = T(0), a0_neg = T(0);  ///< Coulomb levels for v > 0 and v < 0 [N m]
  T a2_pos = T(0), a2_neg = T(0);  ///< viscous coefficients [N m s/rad]
  T offset = T(0);                 ///< [N m]
  /// The identified friction torque at velocity v (sign(0) = 0: the offset).
  T friction(T v) const noexcept {
    if (v > T(0)) return a0_pos + a2_pos * v + offset;
    if (v < T(0)) return -a0_neg + a2_neg * v + offset;
    return offset;
  }
};

template <typename T>
class FrictionRls {
 public:
  using Params = FrictionRlsParams<T>;
  static constexpr std::size_t kMaxParams = 4;
  using Vector = std::array<T, kMaxParams>;
  /// Parameter indices: symmetric [a0, a2, offset]; per_direction [a0_pos, a0_neg, a2_pos, a2_neg].
  struct Index {
    static constexpr std::size_t a0 = 0, a2 = 1, offset = 2;
    static constexpr std::size_t a0_pos = 0, a0_neg = 1, a2_pos = 2, a2_neg = 3;
  };

  FrictionRls() = default;

  /// Validate (ParamError "field: reason (got value)") and reset(). Non-real-time, but allocation-
  /// and exception-free. On failure the estimator is left unconfigured (update() returns not_configured).
  ParamError configure(const Params& p) noexcept {
    configured_ = false;
    ParamError e = p.validate();
    if (!e.ok()) {
      reset();
      return e;
    }
    p_ = p;
    n_ = p.regressor == RlsRegressor::per_direction ? 4 : 3;
    inv_lambda_ = T(1) / p.forgetting;
    configured_ = true;
    reset();
    return e;
  }

  /// theta = theta(0) (the *_initial fields), P = p0 I, counters zero.
  void reset() noexcept {
    theta_.fill(T(0));
    d_.fill(T(0));
    pdiag_.fill(T(0));
    for (auto& row : u_) row.fill(T(0));
    updates_ = skipped_ = rejected_ = 0;
    residual_ = T(0);
    if (!configured_) return;
    if (p_.regressor == RlsRegressor::per_direction) {
      theta_ = {p_.a0_initial, p_.a0_initial, p_.a2_initial, p_.a2_initial};
    } else {
      theta_ = {p_.a0_initial, p_.a2_initial, p_.offset_initial, T(0)};
    }
    for (std::size_t i = 0; i < n_; ++i) d_[i] = pdiag_[i] = p_.p0;
  }

  /// One sample: the friction torque y [N m] at velocity v [rad/s].
  RlsStatus update(T y, T v) noexcept {
    if (!configured_) return RlsStatus::not_configured;
    if (!std::isfinite(y) || !std::isfinite(v) || std::fabs(y) > p_.y_max || std::fabs(v) > p_.v_max) {
      ++rejected_;
      return RlsStatus::rejected;
    }
    if (std::fabs(v) < p_.v_min) {
      ++skipped_;
      return RlsStatus::skipped;
    }
    // The block of parameters this sample informs (increasing indices) and its regressor on them.
    if (p_.regressor == RlsRegressor::symmetric)
      return update_block<Index::a0, Index::a2, Index::offset>({v > T(0) ? T(1) : T(-1), v, T(1)}, y);
    if (v > T(0)) return update_block<Index::a0_pos, Index::a2_pos>({T(1), v}, y);
    return update_block<Index::a0_neg, Index::a2_neg>({T(-1), v}, y);
  }

  /// update(tau - inertia * a, v): the applied torque tau [N m] minus the inertial torque of the axis
  /// (acceleration a [rad/s^2], FrictionRlsParams::inertia). A non-finite tau or a is rejected.
  RlsStatus update_from_torque(T tau, T a, T v) noexcept {
    if (!configured_) return RlsStatus::not_configured;
    if (!std::isfinite(tau) || !std::isfinite(a)) {
      ++rejected_;
      return RlsStatus::rejected;
    }
    return update(tau - p_.inertia * a, v);
  }

  bool configured() const noexcept { return configured_; }
  const Params& params() const noexcept { return p_; }
  /// Number of parameters: 3 (symmetric) or 4 (per_direction).
  std::size_t size() const noexcept { return n_; }
  /// theta in the layout of Index (the first size() entries).
  const Vector& theta() const noexcept { return theta_; }
  /// The estimates by name.
  FrictionEstimate<T> estimates() const noexcept {
    FrictionEstimate<T> r;
    if (p_.regressor == RlsRegressor::per_direction) {
      r.a0_pos = theta_[Index::a0_pos];
      r.a0_neg = theta_[Index::a0_neg];
      r.a2_pos = theta_[Index::a2_pos];
      r.a2_neg = theta_[Index::a2_neg];
    } else {
      r.a0_pos = r.a0_neg = theta_[Index::a0];
      r.a2_pos = r.a2_neg = theta_[Index::a2];
      r.offset = theta_[Index::offset];
    }
    return r;
  }
  /// The diagonal of P (the first size() entries), as bounded: the parameters' variances up to the
  /// noise variance of y (P is the inverse of the weighted information matrix, in units of theta^2
  /// per unit of y^2).
  const Vector& covariance() const noexcept { return pdiag_; }
  /// The U-D factors of P = U diag(d) U' on the first size() indices: U unit upper triangular, its
  /// strict upper triangle in u_factor()[i][j], i < j (zero between the two directions of per_direction).
  const std::array<Vector, kMaxParams>& u_factor() const noexcept { return u_; }
  const Vector& d_factor() const noexcept { return d_; }
  /// Accepted samples (updated or bounded) since reset().
  std::uint32_t updates() const noexcept { return updates_; }
  /// Samples in the dead band since reset().
  std::uint32_t skipped() const noexcept { return skipped_; }
  /// Rejected samples (rejected or numerical_fault) since reset().
  std::uint32_t rejected() const noexcept { return rejected_; }
  /// A-priori error y - phi' theta of the last accepted sample [N m].
  T residual() const noexcept { return residual_; }

 private:
  /// The Bierman update on the parameters I... (increasing indices) with regressor phi on them, into
  /// local copies; committed only if finite. The indices are template arguments, so that every access
  /// to the state is at a constant offset.
  template <std::size_t... I>
  LASH_RLS_INLINE RlsStatus update_block(const std::array<T, sizeof...(I)>& phi, T y) noexcept {
    constexpr std::size_t M = sizeof...(I);
    constexpr std::size_t m = M;
    constexpr std::array<std::size_t, M> idx = {I...};
    std::array<T, M> f{}, g{}, k{}, dn{}, th{}, pd{}, c{};
    std::array<std::array<T, M>, M> un{};  // strict upper triangle used
    T e = y;
    for (std::size_t j = 0; j < m; ++j) {
      T fj = phi[j];
      for (std::size_t i = 0; i < j; ++i) fj += u_[idx[i]][idx[j]] * phi[i];
      f[j] = fj;
      g[j] = d_[idx[j]] * fj;
      e -= phi[j] * theta_[idx[j]];
    }
    const T lambda = p_.forgetting;
    T alpha = lambda;
    T inv_alpha_prev = inv_lambda_;
    for (std::size_t j = 0; j < m; ++j) {
      const T alpha_prev = alpha;
      alpha = alpha_prev + f[j] * g[j];
      const T inv_alpha = T(1) / alpha;
      dn[j] = d_[idx[j]] * (alpha_prev * inv_alpha) * inv_lambda_;
      k[j] = g[j];
      const T pj = -f[j] * inv_alpha_prev;
      for (std::size_t i = 0; i < j; ++i) {
        const T uij = u_[idx[i]][idx[j]];
        un[i][j] = uij + k[i] * pj;
        k[i] += uij * g[j];
      }
      inv_alpha_prev = inv_alpha;
    }
    // k holds P phi * alpha_n: the gain is k / alpha_n.
    for (std::size_t j = 0; j < m; ++j) th[j] = theta_[idx[j]] + k[j] * inv_alpha_prev * e;

    // Covariance bound: P_ii = D_i + sum_{k>i} U_ik^2 D_k (P = U D U' on the block), held in [p_min, p_max].
    bool bounded = false;
    for (std::size_t i = 0; i < m; ++i) {
      T pii = dn[i];
      for (std::size_t j = i + 1; j < m; ++j) pii += un[i][j] * un[i][j] * dn[j];
      T r = T(1);  // c_i^2
      if (pii > p_.p_max) r = p_.p_max / pii;
      else if (pii < p_.p_min) r = p_.p_min / pii;
      bounded = bounded || r != T(1);
      pd[i] = pii * r;
      c[i] = r;
    }
    if (bounded) {
      for (std::size_t j = 0; j < m; ++j) {
        const T cj2 = c[j];
        dn[j] *= cj2;
        c[j] = std::sqrt(cj2);
      }
      for (std::size_t j = 0; j < m; ++j)
        for (std::size_t i = 0; i < j; ++i) un[i][j] *= c[i] / c[j];
    }

    // Commit only a finite result with a positive normal D (then P is positive definite). One sum
    // tests every value: it is finite iff each term is (a NaN or an infinity stays non-finite through
    // sums), except that finite terms above 1/16 of the largest number may overflow it, which counts
    // as a fault too.
    // (Three partial sums: short dependency chains.)
    T sum_th = e, sum_pd = T(0), sum_u = T(0);
    bool d_ok = true;
    for (std::size_t j = 0; j < m; ++j) {
      sum_th += th[j];
      sum_pd += pd[j];
      for (std::size_t i = 0; i < j; ++i) sum_u += un[i][j];
      d_ok = d_ok && dn[j] >= std::numeric_limits<T>::min() && dn[j] <= std::numeric_limits<T>::max();
    }
    const bool ok = d_ok && std::fabs((sum_th + sum_pd) + sum_u) <= std::numeric_limits<T>::max();
    if (!ok) {
      ++rejected_;
      return RlsStatus::numerical_fault;
    }
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t J = idx[j];
      theta_[J] = th[j];
      d_[J] = dn[j];
      pdiag_[J] = pd[j];
      for (std::size_t i = 0; i < j; ++i) u_[idx[i]][J] = un[i][j];
    }
    residual_ = e;
    ++updates_;
    return bounded ? RlsStatus::bounded : RlsStatus::updated;
  }

  Params p_{};
  std::size_t n_ = 3;
  T inv_lambda_ = T(1);
  Vector theta_{};
  Vector d_{};      ///< D of P = U D U'
  Vector pdiag_{};  ///< diag(P) after the bound
  std::array<Vector, kMaxParams> u_{};  ///< strict upper triangle of U (unit diagonal implied)
  T residual_ = T(0);
  std::uint32_t updates_ = 0, skipped_ = 0, rejected_ = 0;
  bool configured_ = false;
};

}  // namespace lash

#undef LASH_RLS_INLINE
