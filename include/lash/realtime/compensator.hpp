#pragma once
// RealtimeCompensator<T>: the compensating controller of Merzouki et al. (2004) as a fixed-rate,
// discrete-time component for a hardware control loop: encoder positions in, a torque out, every Ts.
// T = float or double. Guide, API tables and figures: docs/realtime.md.
//
//   configure(params)            non-real-time: validates (ParamError "field: reason (got value)") and
//                                precomputes the discretisation. Never allocates, never throws.
//   reset(measurement, ref)      bumpless start: velocity estimators at rest on the measured positions
//                                (or at the measured velocities), observers at their initial values, the
//                                z_d filter on z_d; the first command is the steady command of that state.
//   reset(measurement, ref, U)   bumpless transfer from another controller commanding U: the first
//                                command is U, the difference fades with the z_d filter.
//   step(measurement, ref, out)  one sample into a caller-owned Command; every field of `out` is
//                                overwritten on every path, faults included.
//   step(measurement, ref)       the same, returning the Command by value.
//
// The control law is not re-implemented: every sample calls CompensatingController<T>::evaluate (law
// (31)/(32), observers (11), (35), (38); lash/control/compensating_controller.hpp) on the measured
// positions and the estimated (or measured) velocities [rad, rad/s], then advances the controller state
// xc = [mu_hat, j0_hat, z_f, dz_f, accel] over Ts:
//   mu_hat, j0_hat, accel : forward Euler, x_k+1 = x_k + Ts x'_k (configure() requires j Ts <= 1 and,
//                           for the filtered acceleration, omega_a Ts <= 1; Euler makes the dirty
//                           derivative y_k+1 = y_k + Ts omega_a (v_k - y_k) exact for ramps).
//   z_f, dz_f             : exact zero-order hold of x1' = x2, x2' = wf^2 (z_d - x1) - 2 zeta wf x2 with
//                           z_d held: [x1 x2]_k+1 = Phi [x1 x2]_k + Gamma z_d,k (lash/realtime/zoh.hpp).
// The load acceleration of the law (e_s'' in theta_ed', docs/model.md §5.6) follows `acceleration`,
// which overrides law.accel_source: estimated = the law's dirty derivative (filter); measured =
// Measurement::ddtheta_s (oracle), or the load estimator's a when a sample carries none (or NaN).
//
// Faults (the torque is always finite; states are kept, never poisoned; statuses in status.hpp):
//   motor reading unusable (flag, non-finite, or implausible: EncoderVelocityEstimator::plausible)
//       -> invalid_measurement, safe command `on_invalid` (hold the last U for at most
//          max_hold_samples, then zero; or zero); every state frozen.
//   load reading unusable -> load_encoder_lost, `on_load_lost`: dead_reckoning (default) runs the law
//       on theta_s,last + n Ts v_s,last with the velocity held and mu_hat, j0_hat frozen (the inner
//       loop on theta_e keeps the actuator stiff; docs/realtime.md explains why theta_e / N0 is no
//       substitute); hold / zero: safe command.
//   non-finite reference -> invalid_reference; non-finite law output or next state -> numerical_fault
//   (nothing committed); not configured -> not_configured, U = 0.
// Saturation |U| <= U_max (status saturated) with conditional-integration anti-wind-up: mu_hat is not
// integrated while its rate has the sign of the saturation (dU/dmu_hat > 0), j0_hat not while its
// rate times sgn(dtheta) has it (dU/dj0_hat has the sign of tanh(c_hat dtheta / 2)).
// Subnormals: the estimates and the controller state are flushed to zero below the smallest normal
// number (a load at rest otherwise drives the velocity estimate into the subnormal range, which
// carries no information and is slow on common FPUs); NaN and infinity are left alone.
//
// Real-time contract: step() and reset() are noexcept, allocation-free, do no I/O and take bounded
// time; configure() is noexcept and allocation-free. One object per loop, not thread-safe.
// Two compiled copies of the step: the default configuration (estimated velocities and acceleration,
// tracking loops, the law's DefaultSampledSwitches) runs step_as<DefaultProfile> with every
// configuration branch folded at compile time; any other runs step_generic. Their results are
// bit-identical (test realtime.profile_identity). LASH_RT_GENERIC_ONLY compiles only the generic copy
// (smaller code, a slower default configuration). How the step was shaped for speed:
// docs/performance.md, "Controller step".
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "lash/compensators/alternative_compensation.hpp"
#include "lash/compensators/compensation.hpp"
#include "lash/control/compensating_controller.hpp"
#include "lash/control/controller_params.hpp"
#include "lash/control/reference.hpp"
#include "lash/core/math.hpp"
#include "lash/realtime/command.hpp"
#include "lash/realtime/measurement.hpp"
#include "lash/realtime/params.hpp"
#include "lash/realtime/standstill.hpp"
#include "lash/realtime/status.hpp"
#include "lash/realtime/zoh.hpp"

// Branch hints and out-of-line fault paths (GCC/Clang; no-ops elsewhere). #undef'd at the end.
#if defined(__GNUC__) || defined(__clang__)
#define LASH_RT_LIKELY(x) __builtin_expect(!!(x), 1)
#define LASH_RT_UNLIKELY(x) __builtin_expect(!!(x), 0)
#define LASH_RT_COLD __attribute__((cold, noinline))
#define LASH_RT_RESTRICT __restrict__
#define LASH_RT_INLINE __attribute__((always_inline)) inline
#define LASH_RT_NOINLINE __attribute__((noinline))
#else
#define LASH_RT_LIKELY(x) (x)
#define LASH_RT_UNLIKELY(x) (x)
#define LASH_RT_COLD
#define LASH_RT_RESTRICT
#define LASH_RT_INLINE inline
#define LASH_RT_NOINLINE
#endif

namespace lash {

template <typename T>
class RealtimeCompensator {
 public:
  using Params = RealtimeParams<T>;
  using Law = CompensatingController<T>;
  using State = typename Law::State;

  RealtimeCompensator() = default;

  /// Validate and precompute. Non-real-time, but allocation- and exception-free. On failure the
  /// compensator is left unconfigured (step() returns not_configured).
  ConfigureResult configure(const Params& p) noexcept {
    configured_ = false;
    initialised_ = false;
    ConfigureResult r;
    r.error = p.validate();  // key paths from RealtimeParams' schema: "law.gains.KP1", "motor_filter.bandwidth"
    if (!r.error.ok()) return r;
    r.error = alt_.configure(p.compensation, p.sample_period, p.law.model);
    if (!r.error.ok()) {
      r.error.prepend(schema::key_of(p, p.compensation));
      return r;
    }
    p_ = p;
    p_.law.accel_source = p.acceleration == SignalSource::measured ? AccelSource::oracle : AccelSource::filter;
    law_ = Law(p_.law, ExternalSlots{alt_.friction_external(), alt_.backlash_external()});
    motor_.configure(p.motor_filter, p.sample_period, p.max_jump_e);
    load_.configure(p.load_filter, p.sample_period, p.max_jump_s);
    zoh_second_order(p.law.filters.omega_f, p.law.filters.zeta, p.sample_period, Phi_, Gamma_);
    const T eps = p.law.friction_observer.eps;
    standstill_.configure(p.standstill, p.sample_period, p.load_filter.bandwidth, eps > T(0) ? T(1) / eps : T(0));
    default_profile_ = law_.template has_switches<DefaultSampledSwitches>() && !alt_.active() &&
                       p.standstill.mode == StandstillMode::paper &&
                       p.velocity == SignalSource::estimated && p.acceleration == SignalSource::estimated &&
                       motor_.tracking() && load_.tracking();
    configured_ = true;
    return r;
  }

  /// Start closed loop on measurement `m`: bumpless (first command = steady command for that state).
  /// Needs both encoders valid and finite; returns ok, invalid_measurement, load_encoder_lost,
  /// invalid_reference or not_configured (then the compensator stays uninitialised).
  CompensatorStatus reset(const Measurement<T>& m, const ReferenceSample<T>& ref = {}) noexcept;

  /// Bumpless transfer from another controller that is commanding `U_now`: as reset(m, ref), then the
  /// z_d filter state is offset so that the first command equals U_now (U is affine in z_f with slope
  /// KP1/K + k1 - Jm wf^2/K); the difference then moves smoothly with the filter's own dynamics
  /// (critically damped at omega_f: < 1 % after 50 ms at omega_f = 200 rad/s).
  /// Not possible in pure_pd mode (z_f unused): plain reset there.
  CompensatorStatus reset(const Measurement<T>& m, const ReferenceSample<T>& ref, T U_now) noexcept;

  /// One control period, returning the command by value: step(m, ref, out) on a copy of a blank
  /// Command, field for field the same result (a little slower: the copy, docs/performance.md).
  Command<T> step(const Measurement<T>& m, const ReferenceSample<T>& ref) noexcept {
    Command<T> c = blank_;
    step(m, ref, c);
    return c;
  }

  /// One control period, writing the command into a caller-owned Command (the hot-path form: a
  /// driver keeps one Command and passes it every sample). EVERY field of `c` (U, status, saturated
  /// and all of c.diag, law signals included) is overwritten on every path (ok, saturated,
  /// load_encoder_lost, every fault / safe-command status, not_configured), so a reused Command never
  /// carries a value of an earlier sample. `c` must not be, or lie inside, `m`, `ref` or this object.
  /// If reset() has not succeeded yet, the first usable measurement resets.
  void step(const Measurement<T>& m, const ReferenceSample<T>& ref, Command<T>& LASH_RT_RESTRICT c) noexcept {
#if defined(LASH_RT_GENERIC_ONLY)  // one copy of the step (smaller code, e.g. for firmware)
    step_generic(m, ref, c);
#else
    if (LASH_RT_LIKELY(default_profile_)) step_as(DefaultProfile{}, m, ref, c);
    else step_generic(m, ref, c);
#endif
  }

  bool configured() const noexcept { return configured_; }
  /// The default configuration: step() runs its folded copy (unless LASH_RT_GENERIC_ONLY).
  bool default_profile() const noexcept { return default_profile_; }
  bool initialised() const noexcept { return initialised_; }
  const Params& params() const noexcept { return p_; }
  const Law& law() const noexcept { return law_; }
  /// The standstill rule of the friction sign (configured band, latched sign).
  const StandstillLogic<T>& standstill() const noexcept { return standstill_; }
  /// Controller state [mu_hat, j0_hat, z_f, dz_f, accel] (ControllerIndex order).
  const State& state() const noexcept { return x_; }
  /// Last torque actually commanded (what `hold` repeats).
  T last_command() const noexcept { return U_last_; }
  /// The alternative compensators (params().compensation; inactive with the paper's observers).
  const AlternativeCompensation<T>& alternative() const noexcept { return alt_; }
  /// The ZOH matrices of the z_d filter, row-major Phi and Gamma (lash/realtime/zoh.hpp).
  const std::array<T, 4>& zd_filter_phi() const noexcept { return Phi_; }
  const std::array<T, 2>& zd_filter_gamma() const noexcept { return Gamma_; }

 private:
  /// The configuration step_as() is compiled for: the default one, every branch folded at compile
  /// time, or any (the switches read at run time). configure() chooses; results are bit-identical.
  struct DefaultProfile {
    DefaultSampledSwitches law{};
    static constexpr bool measured_velocity = false, measured_acceleration = false, tracking_known = true;
    static constexpr bool standstill_paper = true;
  };
  struct GenericProfile {
    const LawSwitches& law;
    bool measured_velocity, measured_acceleration, standstill_paper;
    static constexpr bool tracking_known = false;
  };
  /// step() for a configuration outside DefaultProfile. Out of line: one copy of the generic code.
  LASH_RT_NOINLINE void step_generic(const Measurement<T>& m, const ReferenceSample<T>& ref,
                                     Command<T>& LASH_RT_RESTRICT c) noexcept {
    step_as(GenericProfile{law_.switches(), p_.velocity == SignalSource::measured,
                           p_.acceleration == SignalSource::measured, standstill_.mode() == StandstillMode::paper},
            m, ref, c);
  }

  template <typename Profile>
  LASH_RT_INLINE void step_as(const Profile& pf, const Measurement<T>& m, const ReferenceSample<T>& ref,
                              Command<T>& LASH_RT_RESTRICT c) noexcept {
    if (LASH_RT_UNLIKELY(!initialised_) && !begin(m, ref, c)) return;  // unconfigured, or the bumpless start
    // The law's inputs and its two tanh are formed first, from the readings as they came; the checks
    // follow. A rejected reading is never committed; with a lost load encoder the inputs (and the
    // terms) are recomputed (dead_reckon).
    using Diff = EncoderVelocityEstimator<T>;
    const typename Diff::Next mn = motor_.next(m.theta_e, Profile::tracking_known || motor_.tracking());
    const typename Diff::Next ln = load_.next(m.theta_s, Profile::tracking_known || load_.tracking());
    const bool use_meas_v = pf.measured_velocity;
    bool vnf_e = false, vnf_s = false, accel_nonfinite = false;
    ControllerInput<T> in;
    in.theta_e = m.theta_e;
    in.dtheta_e = mn.v;
    in.theta_s = m.theta_s;
    in.dtheta_s = ln.v;
    in.ddtheta_s = ln.a;
    if (use_meas_v) {
      if (m.has_dtheta_e) { if (std::isfinite(m.dtheta_e)) in.dtheta_e = m.dtheta_e; else vnf_e = true; }
      if (m.has_dtheta_s) { if (std::isfinite(m.dtheta_s)) in.dtheta_s = m.dtheta_s; else vnf_s = true; }
    }
    if (pf.measured_acceleration && m.has_ddtheta_s) {
      if (std::isfinite(m.ddtheta_s)) in.ddtheta_s = m.ddtheta_s; else accel_nonfinite = true;
    }
    typename Law::Nonlinear nl = law_.nonlinear_terms(pf.law, x_, in);
    typename StandstillLogic<T>::State ss_next{};
    if (!pf.standstill_paper) ss_next = standstill_rule(in, ref, nl);

    // A non-finite reference is not tested here: it makes U non-finite, and the test below sends it
    // to nonfinite(), which reports invalid_reference; the fault paths before that test it first.
    // The fault word is assembled from these flags once, at the end.
    const std::uint16_t fe = check_bits(m.theta_e, m.theta_e_valid, motor_, fault::motor_flag,
                                        fault::motor_nonfinite, fault::motor_jump);
    const std::uint16_t fs = check_bits(m.theta_s, m.theta_s_valid, load_, fault::load_flag,
                                        fault::load_nonfinite, fault::load_jump);
    if (LASH_RT_UNLIKELY(fe != 0)) {
      rejected(c, ref, CompensatorStatus::invalid_measurement, static_cast<std::uint16_t>(fe | fs), p_.on_invalid,
               nullptr, T(0));
      return;
    }
    const bool s_ok = fs == 0;
    const bool motor_resync = motor_.resyncs_next();
    bool load_resync = false;
    bool freeze_obs = false;
    if (LASH_RT_LIKELY(s_ok)) {
      load_resync = load_.resyncs_next();
    } else {
      if (p_.on_load_lost != LoadLossPolicy::dead_reckoning) {
        const SafeCommand sc = p_.on_load_lost == LoadLossPolicy::zero ? SafeCommand::zero : SafeCommand::hold;
        rejected(c, ref, CompensatorStatus::load_encoder_lost,
                 static_cast<std::uint16_t>(fs | (motor_resync ? fault::motor_resync : 0u) |
                                            (vnf_e ? fault::velocity_nonfinite : 0u)),
                 sc, &mn, m.theta_e);
        return;
      }
      dead_reckon(in, nl);
      if (!pf.standstill_paper) (void)standstill_rule(in, ref, nl);
      vnf_s = false;  // the load's measured velocity is not used while its encoder is lost
      accel_nonfinite = false;
      freeze_obs = true;
    }
    const bool velocity_nonfinite = vnf_e || vnf_s;
    std::uint16_t faults = static_cast<std::uint16_t>(
        fs | (static_cast<unsigned>(motor_resync) << 11) | (static_cast<unsigned>(load_resync) << 12) |
        (static_cast<unsigned>(velocity_nonfinite) << 6) | (static_cast<unsigned>(accel_nonfinite) << 7));
    static_assert(fault::motor_resync == 1u << 11 && fault::load_resync == 1u << 12 &&
                      fault::velocity_nonfinite == 1u << 6 && fault::accel_nonfinite == 1u << 7,
                  "fault bit positions");

    CompensationInputs<T> ci;
    if (pf.law.extra_terms) {  // an alternative compensator's terms (off in the default configuration)
      ci = compensation_inputs(in, ref);
      alt_.terms(ci, nl.ext);
    }
    ControllerOutput<T>& out = c.diag.law;  // the law's signals go straight into the diagnostics
    State dx;                               // every element written by evaluate()
    law_.evaluate(pf.law, x_, in, ref, nl, out, dx);
    T U = out.U;
    int sat = 0;
    if (U > p_.U_max) { U = p_.U_max; sat = 1; }
    else if (U < -p_.U_max) { U = -p_.U_max; sat = -1; }

    // Advance the controller state over Ts (see the header comment for the method), as scalars.
    const T Ts = p_.sample_period;
    using I = ControllerIndex;
    const T rate_mu = dx[I::mu_hat];
    const T rate_j0 = dx[I::j0_hat];
    bool mu_frozen = freeze_obs, j0_frozen = freeze_obs;
    if (sat != 0) {  // conditional integration (anti-wind-up)
      const T dtheta = in.theta_e - p_.law.model.N0 * in.theta_s;
      const T sdth = sign(dtheta);
      const T s = static_cast<T>(sat);
      mu_frozen = mu_frozen || s * rate_mu > T(0);
      j0_frozen = j0_frozen || s * rate_j0 * sdth > T(0);
    }
    T mu = x_[I::mu_hat], j0 = x_[I::j0_hat], zf = x_[I::z_f], dzf = x_[I::dz_f];
    if (!mu_frozen) mu += Ts * rate_mu;
    if (!j0_frozen) j0 = law_.project_j0(pf.law, j0 + Ts * rate_j0);
    if (!pf.law.pure_pd) {
      const T x1 = zf, x2 = dzf;
      zf = Phi_[0] * x1 + Phi_[1] * x2 + Gamma_[0] * out.z_d;
      dzf = Phi_[2] * x1 + Phi_[3] * x2 + Gamma_[1] * out.z_d;
    }
    const T acc = x_[I::accel] + Ts * dx[I::accel];
    // The law's command and the next state all finite, or nothing is committed. The derivatives dx
    // need no test of their own: each one that is used enters the next state, and every input of the
    // law (the reference included) reaches U through products with finite constants and sums, which
    // keep a NaN or an infinity non-finite (IEEE arithmetic, as std::isfinite needs too). U and
    // mu_hat are tested on their own, |v| <= max (false for NaN); the four others as one sum, which is
    // finite iff each is, except that finite entries above 1/4 of the largest number count as a fault.
    constexpr T big = std::numeric_limits<T>::max();
    const T rest = (j0 + zf) + (dzf + acc);
    if (LASH_RT_UNLIKELY(!(std::fabs(out.U) <= big) || !(std::fabs(mu) <= big) || !(std::fabs(rest) <= big))) {
      nonfinite(c, ref, faults);
      return;
    }
    x_[I::mu_hat] = flush_subnormal(mu);
    x_[I::j0_hat] = flush_subnormal(j0);
    x_[I::z_f] = flush_subnormal(zf);
    x_[I::dz_f] = flush_subnormal(dzf);
    x_[I::accel] = flush_subnormal(acc);
    motor_.commit(mn, m.theta_e);
    if (LASH_RT_LIKELY(s_ok)) load_.commit(ln, m.theta_s); else load_.skip();
    if (!pf.standstill_paper && s_ok) standstill_.commit(ss_next);
    if (pf.law.extra_terms && s_ok) alt_.update(ci, U);  // frozen while the load encoder is lost
    U_last_ = U;
    hold_count_ = 0;
    ++sample_;

    c.U = U;
    c.saturated = sat != 0;
    c.status = !s_ok ? CompensatorStatus::load_encoder_lost
                     : (sat != 0 ? CompensatorStatus::saturated : CompensatorStatus::ok);
    fill(c.diag, in, nl, faults, mu_frozen, j0_frozen);
  }

  /// Replace the friction sign and velocity of `nl` by the standstill rule (observers on only; off,
  /// the law reads neither); returns the rule's next state for the commit.
  typename StandstillLogic<T>::State standstill_rule(const ControllerInput<T>& in, const ReferenceSample<T>& ref,
                                                     typename Law::Nonlinear& nl) const noexcept {
    const typename StandstillLogic<T>::Out o =
        standstill_.evaluate(in.dtheta_s, in.theta_s, ref.dtheta_sd, in.theta_s - ref.theta_sd);
    if (p_.law.mode == ControllerMode::compensated) nl.sgn = o.sgn;
    nl.v_f = o.v_f;
    return o.next;
  }

  // The sample's bookkeeping (defined in compensator_inputs_and_diagnostics.hpp).
  /// What an alternative compensator reads at this sample (lash/compensators/compensation.hpp).
  inline CompensationInputs<T> compensation_inputs(const ControllerInput<T>& in, const ReferenceSample<T>& ref) const
      noexcept;

  /// Everything in the diagnostics but `law` (which evaluate() wrote in place).
  inline void fill(Diagnostics<T>& d, const ControllerInput<T>& in, const typename Law::Nonlinear& nl,
                   std::uint16_t faults, bool mu_frozen, bool j0_frozen) const noexcept;

  /// 0 when the reading is usable, else the one fault bit saying why.
  static std::uint16_t check_bits(T theta, bool valid, const EncoderVelocityEstimator<T>& f,
                                  std::uint16_t b_flag, std::uint16_t b_nonfinite, std::uint16_t b_jump) noexcept {
    if (!valid) return b_flag;
    if (!std::isfinite(theta)) return b_nonfinite;
    if (!f.plausible(theta)) return b_jump;
    return 0;
  }

  // The start and fault paths (defined in compensator_start_and_faults.hpp), off the hot path.
  /// A rejected sample (motor reading unusable, or the load's with the hold / zero policy): when the
  /// reference is non-finite too, invalid_reference wins (as it would have had it been tested first).
  /// Both estimators skip the sample, except that the motor's accepts its reading `theta_e` with the
  /// estimates `*motor` when that is given (load lost, hold / zero). Out of line.
  LASH_RT_COLD inline void rejected(Command<T>& c, const ReferenceSample<T>& ref, CompensatorStatus st,
                             std::uint16_t faults, SafeCommand sc,
                             const typename EncoderVelocityEstimator<T>::Next* motor, T theta_e) noexcept;

  /// A non-finite reference: the safe command with invalid_reference and fault::reference_nonfinite
  /// (the estimators are the caller's business), and true; false when the reference is finite.
  bool reference_rejected(Command<T>& c, const ReferenceSample<T>& ref) noexcept;

  /// The law's command or next state is non-finite: invalid_reference when the reference is, else
  /// numerical_fault with fault::output_nonfinite. Nothing is committed. Out of line.
  LASH_RT_COLD inline void nonfinite(Command<T>& c, const ReferenceSample<T>& ref, std::uint16_t faults) noexcept;

  /// step() before the first successful reset(): not_configured, or invalid_reference, or the bumpless
  /// start reset(m, ref) (true: go on with the step; when it fails, the safe command (zero) with the
  /// reasons, and false). Out of line (once per start).
  LASH_RT_COLD inline bool begin(const Measurement<T>& m, const ReferenceSample<T>& ref, Command<T>& c) noexcept;

  /// Load encoder lost, dead_reckoning: the law runs on the dead-reckoned load position, the held
  /// velocity and zero acceleration; its transcendental terms follow. Out of line.
  LASH_RT_COLD inline void dead_reckon(ControllerInput<T>& in, typename Law::Nonlinear& nl) const noexcept;

  /// Safe command: hold the last command (at most max_hold_samples in a row, then zero) or zero.
  /// No state is advanced. Out of line: the fault paths stay off step()'s hot path.
  LASH_RT_COLD inline void safe(Command<T>& c, CompensatorStatus st, std::uint16_t faults, SafeCommand sc) noexcept;

  Params p_{};
  Law law_{};
  EncoderVelocityEstimator<T> motor_{}, load_{};
  std::array<T, 4> Phi_{};
  std::array<T, 2> Gamma_{};
  State x_{};
  StandstillLogic<T> standstill_{};
  AlternativeCompensation<T> alt_{};
  ControllerInput<T> in_reset_{};
  CompensationTerms<T> ext_reset_{};  ///< the alternative's terms at the last reset()
  T U_last_ = T(0);
  std::uint32_t hold_count_ = 0;
  std::uint32_t sample_ = 0;
  bool configured_ = false;
  bool initialised_ = false;
  bool default_profile_ = false;  ///< step() runs step_as(DefaultProfile) (configure())
  Command<T> blank_{};  ///< the by-value step() starts from a copy of it (docs/performance.md)
};

}  // namespace lash

#include "lash/realtime/compensator_inputs_and_diagnostics.hpp"
#include "lash/realtime/compensator_start_and_faults.hpp"

#undef LASH_RT_LIKELY
#undef LASH_RT_UNLIKELY
#undef LASH_RT_COLD
#undef LASH_RT_RESTRICT
#undef LASH_RT_INLINE
#undef LASH_RT_NOINLINE
