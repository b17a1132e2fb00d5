#pragma once
// What an alternative compensator reads at a controller sample and what it contributes to the law.
//
// The alternatives (docs/compensators.md) run inside the paper's cascade (RealtimeCompensator,
// lash/realtime/compensator.hpp): the inner PD on the motor-side reference, the outer PD (32), the
// desired link torque z_d (27) and its filter all stay; a method replaces one or more of the paper's
// estimates, or adds a term:
//   F_hat            load-side friction estimate [N m]: replaces G mu_hat + a2 v of the friction
//                    observer (11) in z_d (27) and in the feed-forward of (31)  (friction kinds)
//   w_hat            disturbing-torque estimate [N m]: replaces (35) in z_d      (backlash kinds)
//   theta_e_offset   added to the motor-side reference theta_eref [rad], and dtheta_e_offset to its
//                    rate [rad/s] (a backlash inverse moves the motor across the gap)
//   U_add            added to the command U before saturation [N m] (a disturbance observer)
// Every sample the compensator calls terms() with the sample's inputs (the method's contribution from
// its current state), evaluates the law, then update() with the torque it commands (after
// saturation), which advances the method's state over Ts.
//
// C++17, plain aggregates, no allocation.

namespace lash {

template <typename T>
struct CompensationInputs {
  T theta_e = T(0), dtheta_e = T(0);  ///< motor-side position [rad] and velocity the law uses [rad/s]
  T theta_s = T(0), dtheta_s = T(0);  ///< load position [rad] and velocity the law uses [rad/s]
  T ddtheta_s = T(0);                 ///< load acceleration the law uses [rad/s^2]
  T e_s = T(0), de_s = T(0);          ///< load error theta_s - theta_sd [rad] and its rate [rad/s]
  T theta_sd = T(0), dtheta_sd = T(0), ddtheta_sd = T(0);  ///< reference sample
  T z = T(0);                         ///< link-torque proxy K (theta_e - N0 theta_s) [N m]
  T U_prev = T(0);                    ///< torque commanded over the previous sample [N m]
  T theta_eref = T(0), dtheta_eref = T(0);  ///< the cascade's motor-side reference and its rate, before
                                            ///< any offset (docs/model.md §5.4) [rad, rad/s]
};

template <typename T>
struct CompensationTerms {
  T F_hat = T(0);            ///< load-side friction estimate [N m] (friction kinds)
  T w_hat = T(0);            ///< disturbing-torque estimate [N m] (backlash kinds)
  T theta_e_offset = T(0);   ///< added to theta_eref [rad]
  T dtheta_e_offset = T(0);  ///< added to theta_eref' [rad/s]
  T U_add = T(0);            ///< added to U before saturation [N m]
};

}  // namespace lash
