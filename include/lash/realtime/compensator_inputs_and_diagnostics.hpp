#pragma once
// RealtimeCompensator<T>'s per-sample bookkeeping (declared in lash/realtime/compensator.hpp, which
// includes this file at its end; including this file alone includes that one):
//   compensation_inputs()  what an alternative compensator reads at a sample (CompensationInputs,
//                          lash/compensators/compensation.hpp): the readings the law uses, the law's
//                          load errors and motor-side reference before any offset (motor_reference()),
//                          the reference, the link-torque proxy z = K (theta_e - N0 theta_s) [N m] and
//                          the torque commanded over the previous sample;
//   fill()                 every field of Diagnostics (lash/realtime/command.hpp) but `law`, which
//                          evaluate() writes in place: the inputs the law used, the standstill rule's
//                          sign and velocity, the estimators' velocities, the fault bits, which
//                          observers were frozen and the sample count.
// Both are on step()'s path (inline), noexcept, allocation-free and do no I/O.
#include <cstdint>

#include "lash/realtime/compensator.hpp"

namespace lash {

template <typename T>
inline CompensationInputs<T> RealtimeCompensator<T>::compensation_inputs(const ControllerInput<T>& in,
                                                                         const ReferenceSample<T>& ref) const
    noexcept {
  const NominalModel<T>& m = p_.law.model;
  typename Law::MotorReference o;  // the law's errors and motor-side reference (before any offset)
  law_.motor_reference(law_.switches(), x_, in, ref, o);
  CompensationInputs<T> ci;
  ci.theta_e = in.theta_e;
  ci.dtheta_e = in.dtheta_e;
  ci.theta_s = in.theta_s;
  ci.dtheta_s = in.dtheta_s;
  ci.ddtheta_s = o.ddtheta_s;
  ci.e_s = o.e_s;
  ci.de_s = o.de_s;
  ci.theta_eref = o.theta_eref;
  ci.dtheta_eref = o.dtheta_eref;
  ci.theta_sd = ref.theta_sd;
  ci.dtheta_sd = ref.dtheta_sd;
  ci.ddtheta_sd = ref.ddtheta_sd;
  ci.z = m.K * (in.theta_e - m.N0 * in.theta_s);
  ci.U_prev = U_last_;
  return ci;
}

template <typename T>
inline void RealtimeCompensator<T>::fill(Diagnostics<T>& d, const ControllerInput<T>& in,
                                         const typename Law::Nonlinear& nl, std::uint16_t faults, bool mu_frozen,
                                         bool j0_frozen) const noexcept {
  d.theta_s = in.theta_s;
  d.v_f = nl.v_f;
  d.friction_sign = nl.sgn;
  d.dtheta_e = in.dtheta_e;
  d.dtheta_s = in.dtheta_s;
  d.ddtheta_s = in.ddtheta_s;
  d.dtheta_e_est = motor_.velocity();
  d.dtheta_s_est = load_.velocity();
  d.faults = faults;
  d.mu_frozen = mu_frozen;
  d.j0_frozen = j0_frozen;
  d.sample = sample_;
}

}  // namespace lash
