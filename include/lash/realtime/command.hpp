#pragma once
// What RealtimeCompensator::step() writes every sample: the torque, the status and the diagnostics.
// C++17, plain aggregates.
#include <cstdint>

#include "lash/control/compensating_controller.hpp"
#include "lash/realtime/status.hpp"

namespace lash {

template <typename T>
struct Diagnostics {
  ControllerOutput<T> law{};   ///< every signal of the law at this sample (law.U is before saturation)
  T theta_s = T(0);            ///< load position the law used (measured or dead-reckoned) [rad]
  T dtheta_e = T(0);           ///< motor velocity the law used [rad/s]
  T dtheta_s = T(0);           ///< load velocity the law used [rad/s]
  T ddtheta_s = T(0);          ///< load acceleration supplied to the law (oracle input) [rad/s^2]
  T dtheta_e_est = T(0), dtheta_s_est = T(0);  ///< filter estimates (even when measured ones are used)
  T v_f = T(0);                ///< load velocity of the friction estimate F_hat (standstill rule) [rad/s]
  T friction_sign = T(0);      ///< sign s the friction observer (11) used (standstill rule) [-]
  std::uint16_t faults = 0;    ///< fault:: bits
  bool mu_frozen = false;      ///< mu_hat not integrated this sample (saturation, load loss, fault)
  bool j0_frozen = false;
  std::uint32_t sample = 0;    ///< samples since reset()
};

template <typename T>
struct Command {
  T U = T(0);                                             ///< torque to apply [N m], always finite
  CompensatorStatus status = CompensatorStatus::not_configured;
  bool saturated = false;                                 ///< |U| was clipped (also with other statuses)
  Diagnostics<T> diag{};
  constexpr bool ok() const noexcept { return status == CompensatorStatus::ok; }
};

}  // namespace lash
