#pragma once
// Validation of an identification on a second log (docs/identification.md, "Validation").
//
// Torque: the identified model's inverse dynamics on `other`, preprocessed exactly as the estimation
// log was (id.preprocessing: the same cutoff, decimation, velocity threshold, torque sampling), against
// the logged torque: 100 |tau - tau_hat| / |tau| on the rows the fit would use (rigid: moving faster than
// the threshold; two-mass: the motor equation, every decimated row). Comparable with id.fit.
//
// Position (Validation::position_method says which):
//   closed loop, when `loop` is given (two-mass only): the scenario that produced `other` (controller,
//     reference, sensors, initial state, simulation settings) is run by lash::sim::simulate with its plant
//     replaced by identify::plant_of(id); the simulated theta_s and theta_e + encoder_offset are
//     interpolated linearly at the log's times (t - t_0 of the log = the simulation's t) and compared
//     with the logged encoders.
//   open loop, otherwise: the identified model driven by the logged torque (rigid: J q'' = tau - F(q') -
//     offset; two-mass: the lash::Plant of plant_of(id)), restarted from the measured state (the
//     filtered positions and their central-difference velocities) every kOpenLoopHorizon seconds, so
//     that the drift of an open-loop integration does not accumulate; fixed-step RK4.
// Errors: RMS and maximum over the compared rows [rad]; position_* is theta_s for a two-mass model (the
// one encoder for a rigid one), motor_position_* theta_e (two-mass).
//
// Throws std::invalid_argument for an identification without the parameters its model needs, a log
// that its preprocessing rejects (named as for the fit), or a closed loop asked for a rigid model.
#include "lash/identify/identification.hpp"
#include "lash/identify/log.hpp"
#include "lash/sim/scenario.hpp"

namespace lash::identify {

/// Restart horizon of the open-loop position comparison [s].
inline constexpr double kOpenLoopHorizon = 0.5;

Validation validate(const Identification& id, const Log& other, const sim::Scenario* loop = nullptr);

}  // namespace lash::identify
