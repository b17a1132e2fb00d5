#pragma once
// One sample of the desired load trajectory: position and its first two derivatives. The references
// (lash/control/reference.hpp, lash/control/excitation.hpp) produce it; the controller reads it.
// C++17, no dependencies.

namespace lash {

template <typename T>
struct ReferenceSample {
  T theta_sd = T(0);    ///< desired load position [rad]
  T dtheta_sd = T(0);   ///< desired load velocity [rad/s]
  T ddtheta_sd = T(0);  ///< desired load acceleration [rad/s^2]
};

}  // namespace lash
