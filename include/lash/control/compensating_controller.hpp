#pragma once
// The adaptive friction/backlash compensating controller of Merzouki et al. (2004), in continuous time.
//
// Law (31) in the motor-side-reference form of SPEC §5.4 (identical to (31) for any s_out):
//   U = Jm/K z_f'' + fm/K z_f' + (Jm N0 + Js') th_sd'' + fm N0 th_sd'
//       - KP1 (th_e - th_eref) - KD1 (th_e' - th_eref') - k1 e_z + F_hat'
//   th_eref  = N0 th_sd + z_f/K + th_ed,     th_eref' = N0 th_sd' + z_f'/K + th_ed'
//   th_ed    = s_out (KD2 e_s' + KP2 e_s)    (32),  th_ed' = s_out (KD2 e_s'' + KP2 e_s')
//   z_d      = Js th_sd'' + F_hat - w_hat    (27)   [physical: (Js th_sd'' + F_hat)/N0 - w_hat, §8.1]
//   z = K (th_e - N0 th_s),  e_z = z - z_f,  e_s = th_s - th_sd
//   (Js' = Js and F_hat' = F_hat for the paper plant; Js/N0 and F_hat/N0 for the physical plant.)
// z_f, z_f', z_f'' come from the state-variable filter x1' = x2, x2' = wf^2 (z_d - x1) - 2 zeta wf x2
// (SPEC §5.6); e_s'' uses th_s'' from the plant (accel_source = oracle) or a dirty derivative
// a_f = wa (th_s' - y), y' = a_f (accel_source = filter).
// Observers: friction (11)  mu_hat' = -j mu_hat + j mu_c sgn_eps(th_s') - k0 e_s,  F_hat = G mu_hat + a2 th_s'
//            backlash (38)  j0_hat' = -k2 e_s - k3 e_s' (A) | -k2 e_s' - k3 e_s (B),
//                           w_hat = -4 K j0_hat tanh(c_hat dth / 2)  (35)
//
// Controller state xc = [mu_hat, j0_hat, x1 (= z_f), x2 (= z_f'), y (accel filter)].
// Units: rad, rad/s, rad/s^2, N m. Immutable: the object holds parameters and derived constants only;
// evaluate() is a pure, noexcept, allocation-free function of (xc, input, reference). C++17.
// Numerics: tanh in sgn_eps and in (35) is lash::fast_tanh (lash/model/fast_tanh.hpp, <= 1.5 ulp, about
// half the cost of glibc's tanh); sgn_eps(v) is evaluated as tanh(v * (1/eps)) and z_f/K as z_f * (1/K),
// with the reciprocals and the other parameter products precomputed by the constructor. The tanh of
// (35) is computed once per evaluation and reused by the regressor variant of (38).
#include <array>
#include <cmath>

#include "lash/control/controller_params.hpp"
#include "lash/control/reference.hpp"
#include "lash/model/fast_tanh.hpp"
#include "lash/model/sign.hpp"
#include "lash/model/transmission.hpp"

// evaluate() is always inlined (GCC/Clang): out of line, every input and output goes through memory
// and RealtimeCompensator::step pays about 15 ns more per sample. #undef'd at the end.
#if defined(__GNUC__) || defined(__clang__)
#define LASH_CC_FORCE_INLINE __attribute__((always_inline)) inline
#else
#define LASH_CC_FORCE_INLINE inline
#endif

namespace lash {

/// What the continuous-time controller reads from the plant (measured or estimated).
template <typename T>
struct ControllerInput {
  T th_e = T(0), dth_e = T(0);  ///< motor-side reducer position [rad] and velocity [rad/s]
  T th_s = T(0), dth_s = T(0);  ///< load position [rad] and velocity [rad/s]
  T ddth_s = T(0);              ///< load acceleration [rad/s^2], used when accel_source = oracle
};

/// The command and every internal signal of one evaluation (SPEC §7.3 names).
template <typename T>
struct ControllerOutput {
  T U = T(0);                                   ///< control torque [N m]
  T F_hat = T(0), w_hat = T(0);                 ///< friction and disturbing-torque estimates [N m]
  T mu_hat = T(0), j0_hat = T(0), c_hat = T(0); ///< observer states, sigmoid steepness [1/rad]
  T z = T(0), z_d = T(0), z_f = T(0), dz_f = T(0), ddz_f = T(0), e_z = T(0);  ///< [N m, N m/s, N m/s^2]
  T e_s = T(0), de_s = T(0), dde_s = T(0);      ///< load errors
  T ddth_s = T(0);                              ///< load acceleration used by the law
  T th_ed = T(0), dth_ed = T(0);                ///< outer-loop output (32)
  T th_eref = T(0), dth_eref = T(0);            ///< motor-side reference (SPEC §5.4)
};

struct ControllerIndex {
  static constexpr int mu_hat = 0, j0_hat = 1, z_f = 2, dz_f = 3, accel = 4, size = 5;
};

template <typename T>
class CompensatingController {
 public:
  using State = std::array<T, ControllerIndex::size>;
  using Params = ControllerParams<T>;

  CompensatingController() : CompensatingController(Params{}) {}
  /// Precondition: p.validate().ok() (callers validate first; see lash/io/config_error.hpp).
  explicit CompensatingController(const Params& p) noexcept : p_(p) {
    j_ = p.friction_pole();
    mu_c_ = p.mu_c();
    c_fixed_ = T(1) / (T(2) * p.backlash_observer.j0_hat0);
    c_true_ = T(1) / (T(2) * p.model.j0);
    const bool phys = p.model.load_torque_scaling == LoadTorqueScaling::physical;
    inv_scale_ = phys ? T(1) / p.model.N0 : T(1);
    observers_ = p.mode == ControllerMode::compensated;
    pure_pd_ = p.mode == ControllerMode::pure_pd;
    accel_filter_ = p.accel_source == AccelSource::filter;
    const NominalModel<T>& m = p.model;
    inv_K_ = T(1) / m.K;
    Jm_K_ = m.Jm / m.K;
    fm_K_ = m.fm / m.K;
    ff_acc_ = m.Jm * m.N0 + m.Js * inv_scale_;
    ff_vel_ = m.fm * m.N0;
    wf2_ = p.filters.omega_f * p.filters.omega_f;
    two_zeta_wf_ = T(2) * p.filters.zeta * p.filters.omega_f;
    j_mu_c_ = j_ * mu_c_;
    neg_j_ = -j_;
    neg_KP1_ = -p.gains.KP1;
    neg_4K_ = -T(4) * m.K;
    neg_k2_ = -p.backlash_observer.k2;
    c_online_ = p.backlash_observer.c_mode == CMode::online;
    c_const_ = p.backlash_observer.c_mode == CMode::oracle ? c_true_ : c_fixed_;
    sign_smooth_ = p.friction_observer.eps > T(0);
    inv_eps_ = sign_smooth_ ? T(1) / p.friction_observer.eps : T(0);
  }

  const Params& params() const noexcept { return p_; }

  /// Initial controller state for the first input/reference: observers at their initial values,
  /// the z_d filter at rest on z_d(0), the acceleration filter at the initial velocity.
  State initial_state(const ControllerInput<T>& in, const ReferenceSample<T>& ref) const noexcept {
    State x{};
    x[ControllerIndex::mu_hat] = p_.friction_observer.mu_hat0;
    x[ControllerIndex::j0_hat] = p_.backlash_observer.j0_hat0;
    x[ControllerIndex::dz_f] = T(0);
    x[ControllerIndex::accel] = in.dth_s;
    ControllerOutput<T> o;
    x[ControllerIndex::z_f] = T(0);
    (void)compute_zd(x, in, ref, o);
    x[ControllerIndex::z_f] = o.z_d;
    return x;
  }

  /// Evaluate the law: command and signals in `out`, controller-state derivative in `dx`.
  LASH_CC_FORCE_INLINE void evaluate(const State& x, const ControllerInput<T>& in, const ReferenceSample<T>& ref,
                                     ControllerOutput<T>& out, State& dx) const noexcept {
    const Gains<T>& g = p_.gains;
    const NominalModel<T>& m = p_.model;
    const T s_out = p_.outer_loop_sign;

    // Load errors and the acceleration the law uses.
    out.e_s = in.th_s - ref.th_sd;
    out.de_s = in.dth_s - ref.dth_sd;
    const T a_filt = p_.filters.omega_a * (in.dth_s - x[ControllerIndex::accel]);
    out.ddth_s = accel_filter_ ? a_filt : in.ddth_s;
    out.dde_s = out.ddth_s - ref.ddth_sd;

    // Observers and z_d (27); th = tanh(c_hat dth / 2) of (35).
    const T th = compute_zd(x, in, ref, out);

    // z_d derivative filter.
    if (pure_pd_) {
      out.z_f = out.dz_f = out.ddz_f = T(0);
      out.z_d = T(0);
    } else {
      out.z_f = x[ControllerIndex::z_f];
      out.dz_f = x[ControllerIndex::dz_f];
      out.ddz_f = wf2_ * (out.z_d - out.z_f) - two_zeta_wf_ * out.dz_f;
    }

    // Outer loop (32) and motor-side reference (§5.4).
    out.th_ed = s_out * (g.KD2 * out.de_s + g.KP2 * out.e_s);
    out.dth_ed = s_out * (g.KD2 * out.dde_s + g.KP2 * out.de_s);
    out.th_eref = m.N0 * ref.th_sd + out.z_f * inv_K_ + out.th_ed;
    out.dth_eref = m.N0 * ref.dth_sd + out.dz_f * inv_K_ + out.dth_ed;
    out.z = m.K * (in.th_e - m.N0 * in.th_s);
    out.e_z = out.z - out.z_f;

    const T pd = neg_KP1_ * (in.th_e - out.th_eref) - g.KD1 * (in.dth_e - out.dth_eref);
    if (pure_pd_) {
      out.U = pd;
    } else {
      out.U = Jm_K_ * out.ddz_f + fm_K_ * out.dz_f + ff_acc_ * ref.ddth_sd + ff_vel_ * ref.dth_sd + pd -
              g.k1 * out.e_z + out.F_hat * inv_scale_;
    }

    // State derivatives.
    if (observers_) {
      const T sgn = sign_smooth_ ? fast_tanh(in.dth_s * inv_eps_)
                                 : (in.dth_s > T(0) ? T(1) : (in.dth_s < T(0) ? T(-1) : T(0)));
      dx[ControllerIndex::mu_hat] = neg_j_ * out.mu_hat + j_mu_c_ * sgn - p_.friction_observer.k0 * out.e_s;
      dx[ControllerIndex::j0_hat] = j0_hat_rate(out, th);
    } else {
      dx[ControllerIndex::mu_hat] = T(0);
      dx[ControllerIndex::j0_hat] = T(0);
    }
    if (pure_pd_) {
      dx[ControllerIndex::z_f] = T(0);
      dx[ControllerIndex::dz_f] = T(0);
    } else {
      dx[ControllerIndex::z_f] = out.dz_f;
      dx[ControllerIndex::dz_f] = out.ddz_f;
    }
    dx[ControllerIndex::accel] = a_filt;
  }

  /// Sigmoid steepness c_hat used by the disturbing-torque observer (SPEC §4.2).
  T c_hat(T j0_hat) const noexcept {
    if (c_online_) {
      const T jm = p_.backlash_observer.j0_min;
      return T(1) / (T(2) * (j0_hat > jm ? j0_hat : jm));
    }
    return c_const_;  // oracle: c_true_, fixed_initial (and any other value): c_fixed_
  }

  /// Keep j0_hat inside [0, j0_max] when projection is on (used by sampled updates).
  T project_j0(T j0_hat) const noexcept {
    if (!p_.backlash_observer.projection) return j0_hat;
    if (j0_hat < T(0)) return T(0);
    if (j0_hat > p_.backlash_observer.j0_max) return p_.backlash_observer.j0_max;
    return j0_hat;
  }

  T friction_pole() const noexcept { return j_; }
  T mu_c() const noexcept { return mu_c_; }

 private:
  /// F_hat, w_hat (35) and z_d (27) into `out`; returns tanh(c_hat dth / 2) (0 without observers).
  T compute_zd(const State& x, const ControllerInput<T>& in, const ReferenceSample<T>& ref,
               ControllerOutput<T>& out) const noexcept {
    const NominalModel<T>& m = p_.model;
    out.mu_hat = x[ControllerIndex::mu_hat];
    out.j0_hat = x[ControllerIndex::j0_hat];
    out.c_hat = c_hat(out.j0_hat);
    T th = T(0);
    if (observers_) {
      out.F_hat = m.G * out.mu_hat + m.a2 * in.dth_s;
      const T dth = in.th_e - m.N0 * in.th_s;
      th = fast_tanh(out.c_hat * dth / T(2));
      out.w_hat = neg_4K_ * out.j0_hat * th;  // sigmoid_disturbing_torque (lash/model/transmission.hpp)
    } else {
      out.F_hat = T(0);
      out.w_hat = T(0);
    }
    out.z_d = (m.Js * ref.ddth_sd + out.F_hat) * inv_scale_ - out.w_hat;
    return th;
  }

  /// (38), optionally times the regressor th = tanh(c_hat dth / 2), with the projection of SPEC §4.4.
  T j0_hat_rate(const ControllerOutput<T>& out, T th) const noexcept {
    const BacklashObserverParams<T>& b = p_.backlash_observer;
    T r = (b.variant == J0ObserverVariant::A) ? neg_k2_ * out.e_s - b.k3 * out.de_s
                                              : neg_k2_ * out.de_s - b.k3 * out.e_s;
    if (b.regressor) r *= th;
    if (b.projection) {
      if (out.j0_hat <= T(0) && r < T(0)) r = T(0);
      if (out.j0_hat >= b.j0_max && r > T(0)) r = T(0);
    }
    return r;
  }

  Params p_{};
  T j_ = T(10), mu_c_ = T(0.5), c_fixed_ = T(10), c_true_ = T(5), inv_scale_ = T(1);
  // Parameter products and reciprocals used by evaluate() (constructor).
  T inv_K_ = T(1), Jm_K_ = T(0), fm_K_ = T(0), ff_acc_ = T(0), ff_vel_ = T(0), wf2_ = T(0), two_zeta_wf_ = T(0);
  T j_mu_c_ = T(0), inv_eps_ = T(0);
  // Negated gains (-j, -KP1, -4 K, -k2: the leading factors of their products) and the constant c_hat.
  T neg_j_ = T(-10), neg_KP1_ = T(0), neg_4K_ = T(0), neg_k2_ = T(0), c_const_ = T(10);
  bool observers_ = true, pure_pd_ = false, accel_filter_ = false, sign_smooth_ = true, c_online_ = false;
};

}  // namespace lash

#undef LASH_CC_FORCE_INLINE
