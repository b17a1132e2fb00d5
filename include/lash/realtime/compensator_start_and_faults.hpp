#pragma once
// RealtimeCompensator<T> off the hot path (declared in lash/realtime/compensator.hpp, which includes
// this file at its end; including this file alone includes that one):
//   start : reset() (bumpless start), reset(m, ref, U_now) (bumpless transfer), begin() (a step()
//           before any successful reset);
//   faults: a rejected reading, a non-finite reference or law output, dead reckoning of a lost load
//           encoder, and the safe command.
// The fault paths are declared cold and out of line, so that they stay off step()'s hot path. None of
// these functions allocates, throws or does I/O; the fault paths write every field of the Command.
#include <cmath>
#include <cstdint>

#include "lash/realtime/compensator.hpp"

namespace lash {

template <typename T>
inline CompensatorStatus RealtimeCompensator<T>::reset(const Measurement<T>& m,
                                                       const ReferenceSample<T>& ref) noexcept {
  if (!configured_) return CompensatorStatus::not_configured;
  if (!all_finite(ref.theta_sd, ref.dtheta_sd, ref.ddtheta_sd)) return CompensatorStatus::invalid_reference;
  if (!m.theta_e_valid || !std::isfinite(m.theta_e)) return CompensatorStatus::invalid_measurement;
  if (!m.theta_s_valid || !std::isfinite(m.theta_s)) return CompensatorStatus::load_encoder_lost;
  const T ve = (m.has_dtheta_e && std::isfinite(m.dtheta_e)) ? m.dtheta_e : T(0);
  const T vs = (m.has_dtheta_s && std::isfinite(m.dtheta_s)) ? m.dtheta_s : T(0);
  motor_.reset(m.theta_e, ve);
  load_.reset(m.theta_s, vs);
  standstill_.reset(m.theta_s);
  ControllerInput<T> in;
  in.theta_e = m.theta_e;
  in.dtheta_e = ve;
  in.theta_s = m.theta_s;
  in.dtheta_s = vs;
  in.ddtheta_s = T(0);
  U_last_ = T(0);
  ext_reset_ = CompensationTerms<T>{};
  if (law_.switches().extra_terms) {
    x_ = law_.initial_state(in, ref);  // the acceleration filter state the inputs read
    const CompensationInputs<T> ci = compensation_inputs(in, ref);
    alt_.reset(ci);
    alt_.terms(ci, ext_reset_);
  }
  x_ = law_.initial_state(in, ref, ext_reset_);
  in_reset_ = in;
  hold_count_ = 0;
  sample_ = 0;
  initialised_ = true;
  return CompensatorStatus::ok;
}

template <typename T>
inline CompensatorStatus RealtimeCompensator<T>::reset(const Measurement<T>& m, const ReferenceSample<T>& ref,
                                                       T U_now) noexcept {
  const CompensatorStatus st = reset(m, ref);
  if (st != CompensatorStatus::ok || !std::isfinite(U_now) || p_.law.mode == ControllerMode::pure_pd) return st;
  ControllerOutput<T> o0, o1;
  State dx{};
  State x1 = x_;
  typename Law::Nonlinear nl = law_.nonlinear_terms(x_, in_reset_);
  nl.ext = ext_reset_;
  law_.evaluate(x_, in_reset_, ref, nl, o0, dx);
  x1[ControllerIndex::z_f] += T(1);
  law_.evaluate(x1, in_reset_, ref, nl, o1, dx);
  const T slope = o1.U - o0.U;
  if (std::isfinite(slope) && std::fabs(slope) > T(1e-6)) {
    const T U_target = clamp_abs(U_now, p_.U_max);
    x_[ControllerIndex::z_f] += (U_target - o0.U) / slope;
  }
  U_last_ = U_now;
  return st;
}

template <typename T>
void RealtimeCompensator<T>::rejected(Command<T>& c, const ReferenceSample<T>& ref, CompensatorStatus st,
                                      std::uint16_t faults, SafeCommand sc,
                                      const typename EncoderVelocityEstimator<T>::Next* motor,
                                      T theta_e) noexcept {
  load_.skip();
  if (reference_rejected(c, ref)) {
    motor_.skip();
    return;
  }
  if (motor != nullptr) motor_.commit(*motor, theta_e); else motor_.skip();
  safe(c, st, faults, sc);
}

template <typename T>
inline bool RealtimeCompensator<T>::reference_rejected(Command<T>& c, const ReferenceSample<T>& ref) noexcept {
  if (all_finite(ref.theta_sd, ref.dtheta_sd, ref.ddtheta_sd)) return false;
  safe(c, CompensatorStatus::invalid_reference, fault::reference_nonfinite, p_.on_invalid);
  return true;
}

template <typename T>
void RealtimeCompensator<T>::nonfinite(Command<T>& c, const ReferenceSample<T>& ref,
                                       std::uint16_t faults) noexcept {
  motor_.skip();
  load_.skip();
  if (reference_rejected(c, ref)) return;
  safe(c, CompensatorStatus::numerical_fault, static_cast<std::uint16_t>(faults | fault::output_nonfinite),
       p_.on_invalid);
}

template <typename T>
bool RealtimeCompensator<T>::begin(const Measurement<T>& m, const ReferenceSample<T>& ref,
                                   Command<T>& c) noexcept {
  if (!configured_) {
    c = Command<T>{};
    return false;
  }
  if (reference_rejected(c, ref)) return false;
  const CompensatorStatus rs = reset(m, ref);
  if (rs == CompensatorStatus::ok) return true;
  const std::uint16_t faults = static_cast<std::uint16_t>(
      check_bits(m.theta_e, m.theta_e_valid, motor_, fault::motor_flag, fault::motor_nonfinite,
                 fault::motor_jump) |
      check_bits(m.theta_s, m.theta_s_valid, load_, fault::load_flag, fault::load_nonfinite, fault::load_jump));
  safe(c, rs, faults, SafeCommand::zero);
  return false;
}

template <typename T>
void RealtimeCompensator<T>::dead_reckon(ControllerInput<T>& in,
                                         typename Law::Nonlinear& nl) const noexcept {
  EncoderVelocityEstimator<T> lf = load_;
  lf.skip();
  in.theta_s = lf.extrapolate();
  in.dtheta_s = lf.velocity();
  in.ddtheta_s = T(0);
  nl = law_.nonlinear_terms(x_, in);
}

template <typename T>
void RealtimeCompensator<T>::safe(Command<T>& c, CompensatorStatus st, std::uint16_t faults,
                                  SafeCommand sc) noexcept {
  T U = T(0);
  if (sc == SafeCommand::hold) {
    if (hold_count_ >= p_.max_hold_samples) {
      faults = static_cast<std::uint16_t>(faults | fault::hold_expired);
    } else {
      U = U_last_;
    }
  }
  if (hold_count_ < 0xFFFFFFF0u) ++hold_count_;
  U_last_ = U;
  c.U = U;
  c.status = st;
  c.saturated = false;
  c.diag = Diagnostics<T>{};
  c.diag.law.mu_hat = x_[ControllerIndex::mu_hat];
  c.diag.law.j0_hat = x_[ControllerIndex::j0_hat];
  c.diag.law.z_f = x_[ControllerIndex::z_f];
  c.diag.law.dz_f = x_[ControllerIndex::dz_f];
  c.diag.law.U = U;
  c.diag.dtheta_e_est = motor_.velocity();
  c.diag.dtheta_s_est = load_.velocity();
  c.diag.faults = faults;
  c.diag.mu_frozen = c.diag.j0_frozen = true;
  c.diag.sample = sample_;
}

}  // namespace lash
