#pragma once
// One sample of the encoders (and optional velocity / acceleration sensors) as the real-time
// compensator receives it. C++17, plain aggregate.

namespace lash {

/// One sample from the hardware. Positions are the encoder positions (reducer input theta_e and load
/// theta_s) in rad. Velocities and the load acceleration are optional (tachometer, simulator oracle)
/// and used only when the corresponding SignalSource is `measured`.
template <typename T>
struct Measurement {
  T theta_e = T(0);           ///< motor-side (reducer input) position [rad]
  T theta_s = T(0);           ///< load position [rad]
  bool theta_e_valid = true;  ///< false: encoder fault / no new reading
  bool theta_s_valid = true;
  T dtheta_e = T(0), dtheta_s = T(0);  ///< optional velocities [rad/s]
  bool has_dtheta_e = false, has_dtheta_s = false;
  T ddtheta_s = T(0);                  ///< optional load acceleration [rad/s^2]
  bool has_ddtheta_s = false;
};

}  // namespace lash
