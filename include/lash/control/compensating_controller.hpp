#pragma once
// The adaptive friction/backlash compensating controller of Merzouki et al. (2004), in continuous time.
//
// Law (31) in the motor-side-reference form of docs/model.md §5.4 (identical to (31) for any s_out):
//   U = Jm/K z_f'' + fm/K z_f' + (Jm N0 + Js') theta_sd'' + fm N0 theta_sd'
//       - KP1 (theta_e - theta_eref) - KD1 (theta_e' - theta_eref') - k1 e_z + F_hat'
//   theta_eref  = N0 theta_sd + z_f/K + theta_ed,     theta_eref' = N0 theta_sd' + z_f'/K + theta_ed'
//   theta_ed    = s_out (KD2 e_s' + KP2 e_s)    (32),  theta_ed' = s_out (KD2 e_s'' + KP2 e_s')
//   z_d      = Js theta_sd'' + F_hat - w_hat    (27)   [physical: (Js theta_sd'' + F_hat)/N0 - w_hat, §8.1]
//   z = K (theta_e - N0 theta_s),  e_z = z - z_f,  e_s = theta_s - theta_sd
//   (Js' = Js and F_hat' = F_hat for the paper plant; Js/N0 and F_hat/N0 for the physical plant.)
// z_f, z_f', z_f'' come from the state-variable filter x1' = x2, x2' = wf^2 (z_d - x1) - 2 zeta wf x2
// (docs/model.md §5.6); e_s'' uses theta_s'' from the plant (accel_source = oracle) or a dirty derivative
// a_f = wa (theta_s' - y), y' = a_f (accel_source = filter).
// Observers: friction (11)  mu_hat' = -j mu_hat + j mu_c sgn_eps(theta_s') - k0 e_s,  F_hat = G mu_hat + a2 theta_s'
//            backlash (38)  j0_hat' = -k2 e_s - k3 e_s' (A) | -k2 e_s' - k3 e_s (B),
//                           w_hat = -4 K j0_hat tanh(c_hat dtheta / 2)  (35)
//            bounded j0_hat (docs/model.md §4.4): projection, sigma-modification and the integral form,
//                           BoundedJ0Observer (lash/control/bounded_j0_observer.hpp, which states them);
//                           callers clip the state after every step with project_j0().
//
// Controller state xc = [mu_hat, j0_hat, x1 (= z_f), x2 (= z_f'), y (accel filter)]; with form = integral
// the second slot holds I (ControllerOutput::j0_hat is always the estimate the law uses).
// Units: rad, rad/s, rad/s^2, N m. Immutable: the object holds parameters and derived constants only;
// evaluate() is a pure, noexcept, allocation-free function of (xc, input, reference). C++17.
// Numerics: tanh in sgn_eps and in (35) is lash::fast_tanh (lash/core/fast_tanh.hpp, <= 1.52 ulp, a
// third to a half of the cost of glibc's tanh); sgn_eps(v) is evaluated as tanh(v * (1/eps)) and z_f/K
// as z_f * (1/K), with the reciprocals and the other parameter products precomputed by the constructor.
// The two tanh are nonlinear_terms(), computed once per evaluation (the tanh of (35) is reused by the
// regressor variant of (38)); a sampled caller may compute them first and pass them in.
// Configuration switches (mode, accel source, sign smoothing, c_mode, variant, regressor, projection,
// sigma-modification, form)
// are a LawSwitches value read at run time, or a compile-time type such as DefaultSampledSwitches that
// folds them away (same expressions, bit-identical results).
#include <array>
#include <cmath>

#include "lash/compensators/compensation.hpp"
#include "lash/control/bounded_j0_observer.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/control/reference.hpp"
#include "lash/core/fast_tanh.hpp"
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
  T theta_e = T(0), dtheta_e = T(0);  ///< motor-side reducer position [rad] and velocity [rad/s]
  T theta_s = T(0), dtheta_s = T(0);  ///< load position [rad] and velocity [rad/s]
  T ddtheta_s = T(0);              ///< load acceleration [rad/s^2], used when accel_source = oracle
};

/// The command and every internal signal of one evaluation (docs/model.md §7.3 names).
template <typename T>
struct ControllerOutput {
  T U = T(0);                                   ///< control torque [N m]
  T F_hat = T(0), w_hat = T(0);                 ///< friction and disturbing-torque estimates [N m]
  T mu_hat = T(0), j0_hat = T(0), c_hat = T(0); ///< observer states, sigmoid steepness [1/rad]
  T z = T(0), z_d = T(0), z_f = T(0), dz_f = T(0), ddz_f = T(0), e_z = T(0);  ///< [N m, N m/s, N m/s^2]
  T e_s = T(0), de_s = T(0), dde_s = T(0);      ///< load errors
  T ddtheta_s = T(0);                              ///< load acceleration used by the law
  T theta_ed = T(0), dtheta_ed = T(0);                ///< outer-loop output (32)
  T theta_eref = T(0), dtheta_eref = T(0);            ///< motor-side reference (docs/model.md §5.4)
};

struct ControllerIndex {
  static constexpr int mu_hat = 0, j0_hat = 1, z_f = 2, dz_f = 3, accel = 4, size = 5;
};

/// The configuration switches of the law, read by evaluate() from the parameters at run time.
struct LawSwitches {
  bool observers = true;     ///< mode == compensated
  bool pure_pd = false;      ///< mode == pure_pd
  bool accel_filter = false; ///< accel_source == filter
  bool sign_smooth = true;   ///< friction_observer.eps > 0
  bool c_online = false;     ///< backlash_observer.c_mode == online
  bool variant_a = true;     ///< backlash_observer.variant == A
  bool regressor = false;    ///< backlash_observer.regressor
  bool projection = false;   ///< backlash_observer.projection
  bool j0_sigma = false;     ///< backlash_observer.sigma > 0
  bool j0_integral = false;  ///< backlash_observer.form == integral
  // An alternative compensator (lash/compensators/) fills Nonlinear::ext; all three need `observers`.
  bool friction_external = false;  ///< F_hat = ext.F_hat instead of the friction observer (11)
  bool backlash_external = false;  ///< w_hat = ext.w_hat instead of (35)
  bool extra_terms = false;        ///< ext's offsets of theta_eref and ext.U_add are applied
};

/// Which estimates of the law an alternative compensator supplies (RealtimeCompensator sets them).
struct ExternalSlots {
  bool friction = false;  ///< F_hat
  bool backlash = false;  ///< w_hat
};

/// The same switches fixed at compile time, for the default configuration of a sampled loop
/// (compensated, acceleration from the law's own filter, smoothed sign, constant c_hat, variant A,
/// no regressor, no projection, rate form without sigma-modification). A caller that has checked
/// CompensatingController::has_switches() passes it to the template members, and the compiler folds
/// the configuration branches away; the arithmetic is the same expressions in the same order, so the
/// results are bit-identical.
struct DefaultSampledSwitches {
  static constexpr bool observers = true, pure_pd = false, accel_filter = true, sign_smooth = true,
                        c_online = false, variant_a = true, regressor = false, projection = false,
                        j0_sigma = false, j0_integral = false, friction_external = false, backlash_external = false,
                        extra_terms = false;
};

template <typename T>
class CompensatingController {
 public:
  using State = std::array<T, ControllerIndex::size>;
  using Params = ControllerParams<T>;

  CompensatingController() : CompensatingController(Params{}) {}
  /// Precondition: p.validate().ok() (callers validate first; lash/io/error.hpp reports bad input).
  explicit CompensatingController(const Params& p) noexcept : CompensatingController(p, ExternalSlots{}) {}
  /// The law with the estimates `slots` taken from an alternative compensator (Nonlinear::ext); they
  /// and the extra terms act only in the compensated mode (the other modes have no estimates).
  CompensatingController(const Params& p, ExternalSlots slots) noexcept : p_(p) {
    j_ = p.friction_pole();
    mu_c_ = p.mu_c();
    c_fixed_ = T(1) / (T(2) * p.backlash_observer.j0_hat0);
    c_true_ = T(1) / (T(2) * p.model.j0);
    inv_scale_ = T(1) / load_torque_scale(p.model.load_torque_scaling, p.model.N0);
    sw_.observers = p.mode == ControllerMode::compensated;
    sw_.pure_pd = p.mode == ControllerMode::pure_pd;
    sw_.accel_filter = p.accel_source == AccelSource::filter;
    sw_.c_online = p.backlash_observer.c_mode == CMode::online;
    sw_.sign_smooth = p.friction_observer.eps > T(0);
    sw_.variant_a = p.backlash_observer.variant == J0ObserverVariant::A;
    sw_.regressor = p.backlash_observer.regressor;
    sw_.projection = p.backlash_observer.projection;
    sw_.j0_sigma = p.backlash_observer.sigma > T(0);
    sw_.j0_integral = p.backlash_observer.form == J0Form::integral;
    sw_.friction_external = sw_.observers && slots.friction;
    sw_.backlash_external = sw_.observers && slots.backlash;
    sw_.extra_terms = sw_.observers && (slots.friction || slots.backlash);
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
    c_const_ = p.backlash_observer.c_mode == CMode::oracle ? c_true_ : c_fixed_;
    half_c_const_ = c_const_ / T(2);
    inv_eps_ = sw_.sign_smooth ? T(1) / p.friction_observer.eps : T(0);
    j0_ = BoundedJ0Observer<T>(p.backlash_observer);
  }

  const Params& params() const noexcept { return p_; }
  const LawSwitches& switches() const noexcept { return sw_; }
  /// True when this law's switches are the compile-time ones of S (then S may be passed to the
  /// template members in place of switches()).
  template <typename S>
  bool has_switches() const noexcept {
    return sw_.observers == S::observers && sw_.pure_pd == S::pure_pd && sw_.accel_filter == S::accel_filter &&
           sw_.sign_smooth == S::sign_smooth && sw_.c_online == S::c_online && sw_.variant_a == S::variant_a &&
           sw_.regressor == S::regressor && sw_.projection == S::projection && sw_.j0_sigma == S::j0_sigma &&
           sw_.j0_integral == S::j0_integral && sw_.friction_external == S::friction_external &&
           sw_.backlash_external == S::backlash_external && sw_.extra_terms == S::extra_terms;
  }

  /// Initial controller state for the first input/reference: observers at their initial values,
  /// the z_d filter at rest on z_d(0), the acceleration filter at the initial velocity. `ext`: an
  /// alternative compensator's terms at that sample (the z_d filter starts on the z_d they give).
  State initial_state(const ControllerInput<T>& in, const ReferenceSample<T>& ref,
                      const CompensationTerms<T>& ext = {}) const noexcept {
    State x{};
    x[ControllerIndex::mu_hat] = p_.friction_observer.mu_hat0;
    x[ControllerIndex::j0_hat] = p_.backlash_observer.j0_hat0;
    x[ControllerIndex::dz_f] = T(0);
    x[ControllerIndex::accel] = in.dtheta_s;
    ControllerOutput<T> o;
    o.e_s = in.theta_s - ref.theta_sd;  // the integral form's j0_hat reads it
    x[ControllerIndex::z_f] = T(0);
    Nonlinear nl = nonlinear_terms(sw_, x, in);
    nl.ext = ext;
    compute_zd(sw_, x, ref, nl, o);
    x[ControllerIndex::z_f] = o.z_d;
    return x;
  }

  /// The two transcendental terms of the law, the longest dependency chains of an evaluation:
  ///   th  = tanh(c_hat dtheta / 2), dtheta = theta_e - N0 theta_s     (35; also the regressor of (38))
  ///   sgn = sgn_eps(theta_s')                                (11)
  /// and v_f = theta_s', the velocity of F_hat = G mu_hat + a2 v_f. A sampled caller may replace sgn
  /// and v_f near standstill (lash/realtime/standstill.hpp). sgn and th are 0 when the observers are off. They depend only on xc[j0_hat] and the input, so a
  /// sampled caller can start them before its other bookkeeping (RealtimeCompensator::step does).
  /// `ext` is what an alternative compensator contributes (read only with its switches set).
  struct Nonlinear {
    T th = T(0);
    T sgn = T(0);
    T v_f = T(0);
    CompensationTerms<T> ext{};
  };
  LASH_CC_FORCE_INLINE Nonlinear nonlinear_terms(const State& x, const ControllerInput<T>& in) const noexcept {
    return nonlinear_terms(sw_, x, in);
  }
  template <typename S>
  LASH_CC_FORCE_INLINE Nonlinear nonlinear_terms(const S& sw, const State& x, const ControllerInput<T>& in) const
      noexcept {
    Nonlinear n;
    n.v_f = in.dtheta_s;
    if (sw.observers) {
      // c_hat / 2 (exact: halving) is the factor of dtheta in (35).
      if (!sw.backlash_external)
        n.th = fast_tanh(half_c_hat(sw, x[ControllerIndex::j0_hat]) * (in.theta_e - p_.model.N0 * in.theta_s));
      if (!sw.friction_external)
        n.sgn = sw.sign_smooth ? fast_tanh(in.dtheta_s * inv_eps_) : sign(in.dtheta_s);
    }
    return n;
  }

  /// Evaluate the law: command and signals in `out`, controller-state derivative in `dx`.
  LASH_CC_FORCE_INLINE void evaluate(const State& x, const ControllerInput<T>& in, const ReferenceSample<T>& ref,
                                     ControllerOutput<T>& out, State& dx) const noexcept {
    evaluate(sw_, x, in, ref, nonlinear_terms(sw_, x, in), out, dx);
  }

  /// The same with the transcendental terms given: nl == nonlinear_terms(x, in), or with sgn and v_f
  /// replaced by a standstill rule (lash/realtime/standstill.hpp).
  LASH_CC_FORCE_INLINE void evaluate(const State& x, const ControllerInput<T>& in, const ReferenceSample<T>& ref,
                                     const Nonlinear& nl, ControllerOutput<T>& out, State& dx) const noexcept {
    evaluate(sw_, x, in, ref, nl, out, dx);
  }

  /// The same with the switches given: switches(), or a compile-time S for which has_switches<S>().
  template <typename S>
  LASH_CC_FORCE_INLINE void evaluate(const S& sw, const State& x, const ControllerInput<T>& in,
                                     const ReferenceSample<T>& ref, const Nonlinear& nl, ControllerOutput<T>& out,
                                     State& dx) const noexcept {
    const Gains<T>& g = p_.gains;
    const NominalModel<T>& m = p_.model;

    // Load errors, the acceleration the law uses, z_f, z_f', the outer loop (32), theta_eref.
    motor_reference(sw, x, in, ref, out);
    const T a_filt = p_.filters.omega_a * (in.dtheta_s - x[ControllerIndex::accel]);

    // Observers and z_d (27).
    compute_zd(sw, x, ref, nl, out);

    // z_d derivative filter.
    if (sw.pure_pd) {
      out.ddz_f = T(0);
      out.z_d = T(0);
    } else {
      out.ddz_f = wf2_ * (out.z_d - out.z_f) - two_zeta_wf_ * out.dz_f;
    }

    // An alternative compensator's offset of the motor-side reference.
    if (sw.extra_terms) {
      out.theta_eref += nl.ext.theta_e_offset;
      out.dtheta_eref += nl.ext.dtheta_e_offset;
    }
    out.z = m.K * (in.theta_e - m.N0 * in.theta_s);
    out.e_z = out.z - out.z_f;

    const T pd = neg_KP1_ * (in.theta_e - out.theta_eref) - g.KD1 * (in.dtheta_e - out.dtheta_eref);
    if (sw.pure_pd) {
      out.U = pd;
    } else {
      // Summed so that the term on the longest dependency chain (z_f'' <- z_d <- w_hat <- tanh) is
      // added last: one multiply-add after it instead of seven additions (step() latency).
      const T early = ((fm_K_ * out.dz_f + ff_acc_ * ref.ddtheta_sd) + (ff_vel_ * ref.dtheta_sd + pd)) +
                      (out.F_hat * inv_scale_ - g.k1 * out.e_z);
      out.U = early + Jm_K_ * out.ddz_f;
      if (sw.extra_terms) out.U += nl.ext.U_add;
    }

    // State derivatives.
    if (sw.observers) {
      // The sgn_eps term (the late one) is added last.
      dx[ControllerIndex::mu_hat] = sw.friction_external
                                        ? T(0)
                                        : (neg_j_ * out.mu_hat - p_.friction_observer.k0 * out.e_s) + j_mu_c_ * nl.sgn;
      dx[ControllerIndex::j0_hat] =
          sw.backlash_external ? T(0) : j0_hat_rate(sw, out, nl.th, x[ControllerIndex::j0_hat]);
    } else {
      dx[ControllerIndex::mu_hat] = T(0);
      dx[ControllerIndex::j0_hat] = T(0);
    }
    if (sw.pure_pd) {
      dx[ControllerIndex::z_f] = T(0);
      dx[ControllerIndex::dz_f] = T(0);
    } else {
      dx[ControllerIndex::z_f] = out.dz_f;
      dx[ControllerIndex::dz_f] = out.ddz_f;
    }
    dx[ControllerIndex::accel] = a_filt;
  }

  /// The signals of motor_reference() (the fields of ControllerOutput with the same names).
  struct MotorReference {
    T e_s = T(0), de_s = T(0), ddtheta_s = T(0), dde_s = T(0), z_f = T(0), dz_f = T(0);
    T theta_ed = T(0), dtheta_ed = T(0), theta_eref = T(0), dtheta_eref = T(0);
  };
  /// The part of an evaluation that needs neither the observers nor z_d: the load errors e_s, e_s',
  /// e_s'' with the acceleration the law uses, z_f and z_f' from the state (0 in pure_pd), the outer
  /// loop (32) and the motor-side reference theta_eref, theta_eref' of docs/model.md §5.4 without any
  /// alternative's offset, into `out` (a ControllerOutput or a MotorReference). evaluate() starts with
  /// it; a backlash inverse reads the reference from it.
  template <typename S, typename Out>
  LASH_CC_FORCE_INLINE void motor_reference(const S& sw, const State& x, const ControllerInput<T>& in,
                                            const ReferenceSample<T>& ref, Out& out) const noexcept {
    const Gains<T>& g = p_.gains;
    const NominalModel<T>& m = p_.model;
    const T s_out = p_.outer_loop_sign;
    out.e_s = in.theta_s - ref.theta_sd;
    out.de_s = in.dtheta_s - ref.dtheta_sd;
    const T a_filt = p_.filters.omega_a * (in.dtheta_s - x[ControllerIndex::accel]);
    out.ddtheta_s = sw.accel_filter ? a_filt : in.ddtheta_s;
    out.dde_s = out.ddtheta_s - ref.ddtheta_sd;
    if (sw.pure_pd) {
      out.z_f = out.dz_f = T(0);
    } else {
      out.z_f = x[ControllerIndex::z_f];
      out.dz_f = x[ControllerIndex::dz_f];
    }
    out.theta_ed = s_out * (g.KD2 * out.de_s + g.KP2 * out.e_s);
    out.dtheta_ed = s_out * (g.KD2 * out.dde_s + g.KP2 * out.de_s);
    out.theta_eref = m.N0 * ref.theta_sd + out.z_f * inv_K_ + out.theta_ed;
    out.dtheta_eref = m.N0 * ref.dtheta_sd + out.dz_f * inv_K_ + out.dtheta_ed;
  }

  /// Sigmoid steepness c_hat used by the disturbing-torque observer (docs/model.md §4.2).
  T c_hat(T j0_hat) const noexcept {
    if (sw_.c_online) {
      const T jm = p_.backlash_observer.j0_min;
      return T(1) / (T(2) * (j0_hat > jm ? j0_hat : jm));
    }
    return c_const_;  // oracle: c_true_, fixed_initial (and any other value): c_fixed_
  }

  /// c_hat / 2, the factor of dtheta in (35): 1 / (4 max(j0_hat, j0_min)) online, else the constant.
  template <typename S>
  T half_c_hat(const S& sw, T j0_hat) const noexcept {
    if (sw.c_online) {
      const T jm = p_.backlash_observer.j0_min;
      return T(1) / (T(4) * (j0_hat > jm ? j0_hat : jm));
    }
    return half_c_const_;
  }

  /// The backlash-magnitude observer (rate (38), projection, sigma-modification, integral form).
  const BoundedJ0Observer<T>& j0_observer() const noexcept { return j0_; }
  /// Clip the observer state (j0_hat, or I in the integral form) to [j0_lower, j0_upper] when projection
  /// is on: the Euclidean projection after every integration step or controller sample.
  T project_j0(T state) const noexcept { return j0_.project(sw_, state); }
  template <typename S>
  T project_j0(const S& sw, T state) const noexcept {
    return j0_.project(sw, state);
  }
  /// The estimate the law uses from the observer state (BoundedJ0Observer::estimate()). The clip makes
  /// the interval hold for the law at every evaluation, also at the stages of an integrator step that
  /// crosses a bound.
  template <typename S>
  T j0_estimate(const S& sw, T state, T e_s) const noexcept {
    return j0_.estimate(sw, state, e_s);
  }
  /// The sigma-modification term sigma_s (j0_hat - j0_nominal) and its slope (BoundedJ0Observer).
  T j0_leak(T d) const noexcept { return j0_.leak(d); }
  T j0_leak_slope(T d) const noexcept { return j0_.leak_slope(d); }

  T friction_pole() const noexcept { return j_; }
  T mu_c() const noexcept { return mu_c_; }

 private:
  /// F_hat, w_hat (35) and z_d (27) into `out`, with nl.th = tanh(c_hat dtheta / 2) and the friction
  /// velocity nl.v_f (nonlinear_terms()).
  template <typename S>
  void compute_zd(const S& sw, const State& x, const ReferenceSample<T>& ref, const Nonlinear& nl,
                  ControllerOutput<T>& out) const noexcept {
    const NominalModel<T>& m = p_.model;
    out.mu_hat = x[ControllerIndex::mu_hat];
    out.j0_hat = j0_estimate(sw, x[ControllerIndex::j0_hat], out.e_s);
    out.c_hat = sw.c_online ? c_hat(x[ControllerIndex::j0_hat]) : c_const_;  // online: rate form only
    if (sw.observers) {
      out.F_hat = sw.friction_external ? nl.ext.F_hat : m.G * out.mu_hat + m.a2 * nl.v_f;
      // sigmoid_disturbing_torque (lash/model/transmission.hpp)
      out.w_hat = sw.backlash_external ? nl.ext.w_hat : neg_4K_ * out.j0_hat * nl.th;
    } else {
      out.F_hat = T(0);
      out.w_hat = T(0);
    }
    out.z_d = (m.Js * ref.ddtheta_sd + out.F_hat) * inv_scale_ - out.w_hat;
  }

  /// Rate of the observer state (BoundedJ0Observer::rate(), docs/model.md §4.4).
  template <typename S>
  T j0_hat_rate(const S& sw, const ControllerOutput<T>& out, T th, T state) const noexcept {
    return j0_.rate(sw, out.e_s, out.de_s, th, out.j0_hat, state);
  }

  Params p_{};
  T j_ = T(10), mu_c_ = T(0.5), c_fixed_ = T(10), c_true_ = T(5), inv_scale_ = T(1);
  // Parameter products and reciprocals used by evaluate() (constructor).
  T inv_K_ = T(1), Jm_K_ = T(0), fm_K_ = T(0), ff_acc_ = T(0), ff_vel_ = T(0), wf2_ = T(0), two_zeta_wf_ = T(0);
  T j_mu_c_ = T(0), inv_eps_ = T(0);
  // Negated gains (-j, -KP1, -4 K: the leading factors of their products) and the constant c_hat.
  T neg_j_ = T(-10), neg_KP1_ = T(0), neg_4K_ = T(0), c_const_ = T(10), half_c_const_ = T(5);
  BoundedJ0Observer<T> j0_{};
  LawSwitches sw_{};
};

}  // namespace lash

#undef LASH_CC_FORCE_INLINE
