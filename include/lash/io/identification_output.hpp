#pragma once
// The outputs of an identification (lash::identify::Identification, lash/identify/identification.hpp):
// the JSON report, a lash scenario of the identified actuator, Modelica and MuJoCo snippets, and the
// data of its figures, written into one output folder:
//
//   DIR/identification.json          identification_json()            (schema lash.identify/1)
//   DIR/scenario.toml                identified_scenario() + scenario_to_toml()  (two-mass only)
//   DIR/model.mo                     modelica_snippet()
//   DIR/mujoco.xml                   mujoco_snippet()
//   DIR/diagnostics/torque.csv                t, torque_measured, torque_predicted, residual     [s, N m]
//   DIR/diagnostics/friction_samples.csv      velocity, friction                                 [rad/s, N m]
//   DIR/diagnostics/friction_curve.csv        velocity, friction
//   DIR/diagnostics/transmission_samples.csv  deflection, torque  (two-mass)                     [rad, N m]
//   DIR/diagnostics/transmission_curve.csv    deflection, torque  (two-mass)
//   DIR/figures/*.png                python/lash_identify_figures.py --dir DIR (run by the caller)
//
// A diagnostics file is written when its data exist: the samples and the torque series come from
// Identification::diagnostics; a curve comes from the diagnostics when they hold one, else it is
// computed from the identified parameters (friction_curve(), transmission_curve()) over the range of
// the samples. Linear rigid axes use m, m/s, N instead of rad, rad/s, N m.
//
// The figure script (lash_identify_figures.py, installed beside lash_figures.py: look it up with
// identification_figure_script_path()) is run as
//   /usr/bin/python3 lash_identify_figures.py --dir DIR [--out DIR/figures] [--dpi 110]
// and draws torque_fit.png (measured vs predicted torque), friction.png (the curve against velocity
// with the samples), transmission.png (transmitted torque against deflection, the dead zone shaded;
// two-mass), residual_histogram.png. Exit status 0 written, 2 bad input (nothing written), 1 failure.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lash/identify/identification.hpp"
#include "lash/io/error.hpp"
#include "lash/sim/scenario.hpp"

namespace lash::io {

/// identification.json:
///   {"schema": "lash.identify/1", "model": "rigid" | "two-mass", "units": "rotary" | "linear",
///    "source": the log (when given), "gear_ratio": N0 (two-mass only),
///    "parameters": {name: {"value", "std", "rel_std_percent", "unit", "identifiable", "note"}},
///    "fit": {"relative_error_percent", "condition_number", "residual_std", "samples", "method", "iterations"},
///    "validation": {"source", "relative_error_percent", "position_rms_error", "position_max_error",
///                   "position_method"} (only when id.validation is set)}
/// (JSON objects: keys in sorted order, as nlohmann::json keeps them.) A parameter that is not identifiable has "value" and
/// "rel_std_percent" null and "identifiable" false (its "std", when finite, says how badly it is
/// determined); every NaN or infinite number is null.
nlohmann::json identification_json(const identify::Identification& id, const std::string& source = {});

/// Why identified_scenario() cannot give a scenario for `id`, or "" when it can: a rigid identification
/// has no second inertia, link stiffness or backlash, so it is not a lash plant (docs/model.md §2);
/// a two-mass one needs Jm, K, deadzone_halfwidth and Js identified (finite and identifiable).
std::string scenario_unavailable_reason(const identify::Identification& id);

/// The scenario of the identified actuator, or std::nullopt when scenario_unavailable_reason() is not
/// empty. It is `base` (controller gains and observers, reference, initial state, simulation, sensors)
/// with
///   plant = identify::plant_of(id): physical load-torque scaling, the exact dead zone of half-width h
///     (backlash.model = deadzone, deadzone_halfwidth = j0, backlash.j0 = h), Tustin friction;
///     fm, a0 or a2 flagged not identifiable are set to 0 (no such term) and said so in the description;
///   controller.model = NominalModel::from_plant(plant) with j0 = h / 4: the controller's dead-zone
///     observer uses the sigmoid form (eq. 35, w_hat = -4 K j0 tanh(c dtheta / 2)), whose asymptotic
///     offset 4 j0 equals the exact dead zone's h; NominalModel::j0 is what c_mode = true uses;
///   controller.backlash_observer.j0_hat0 = h / 4 (the observer starts at the identified value, so
///     c_hat = 1 / (2 j0_hat0) matches the identified play; with projection on, j0_upper is raised to
///     2 j0_hat0 if it was below j0_hat0, and j0_lower lowered to j0_hat0 / 2 if it was above j0_hat0; with
///     sigma-modification on, j0_nominal = j0_hat0);
///   name = "identified-<stem of source>" (characters other than letters, digits, '.', '_', '-'
///     replaced by '_'; "identified" without a source), description naming the source, the fit and
///     every substitution.
/// The result passes io::validate() whenever `base` does with a plant of this kind. Throws
/// ConfigError naming the key when it does not (e.g. the base's sample rate is too slow for it).
std::optional<sim::Scenario> identified_scenario(const identify::Identification& id, const sim::Scenario& base,
                                                 const std::string& source = {});

/// scenario.toml text: a comment block (source, fit, substitutions) then scenario_to_toml(scenario).
std::string identified_scenario_toml(const sim::Scenario& scenario);

/// A Modelica model (Modelica Standard Library 4.x, Modelica.Mechanics.Rotational; Translational for a
/// linear rigid axis) of the identified actuator, with a comment block stating the units and every
/// approximation.
///   two-mass: flange_motor -> Inertia motorInertia(J = Jm) -> ElastoBacklash link(c = K, d = 0,
///     b = 2 h, phi_rel0 = -encoder_offset) -> IdealGear gear(ratio = N0) -> Inertia loadInertia(J = Js)
///     -> BearingFriction loadFriction(tau_pos = Tustin table, peak = 1) -> flange_load;
///     Damper motorDamper(d = fm) from the motor inertia to a Fixed housing.
///     The ElastoBacklash sits on the motor side of the gear, where lash's deflection
///     dtheta = theta_e - N0 theta_s is measured, so c = K and b = 2 h directly (Modelica: no torque for
///     |phi_rel - phi_rel0| <= b / 2, phi_rel = flange_b.phi - flange_a.phi = -(dtheta)); IdealGear
///     multiplies the torque by the ratio, which is lash's physical load-torque scaling S = N0.
///   rigid: flange -> Inertia (J) -> BearingFriction -> flange, and ConstantTorque(tau_constant =
///     -offset); linear: Translational Mass(m = J), SupportFriction(f_pos = ...), ConstantForce.
/// Friction table {w, tau}: w = 0 at the static level (a1 with the Stribeck term, else a0), then the
/// Tustin curve a0 + (a1 - a0) exp(-w / v_s) + a2 w at w = v_s {0.25, 0.5, 1, 1.5, 2, 3, 5, 10}
/// (without the Stribeck term: w = 0 and 1 rad/s); Modelica interpolates linearly and continues the
/// last segment (slope a2 within exp(-5) (a1 - a0) / (5 v_s)) beyond it. peak = 1: the static level is
/// the curve's value at w = 0.
/// A parameter not identifiable enters as 0 (fm, a2, offset, encoder_offset) or is left out (Stribeck:
/// then a1 = a0), and the comment says so. Throws ConfigError("identification", ...) when a parameter
/// the model needs (two-mass: Jm, K, deadzone_halfwidth, Js; rigid: J) is missing or not finite.
std::string modelica_snippet(const identify::Identification& id);

/// A MuJoCo model (MJCF) of the identified actuator as one joint and one motor, in a complete
/// <mujoco> document (cut out the <body> and <actuator> parts to reuse them), with a comment stating
/// units and approximations. MuJoCo has no backlash or link compliance: the two-mass actuator becomes
/// one rigid hinge at the load,
///   body inertia Js (diaginertia Js Js Js, centre of mass on the axis, so gravity exerts no torque;
///     mass 1 kg is a placeholder that does not enter the hinge's dynamics),
///   armature = Jm N0^2 (MuJoCo adds it to the joint's diagonal of the inertia matrix: the reflected
///     rotor inertia), damping = a2 + fm N0^2 (a force linear in the joint velocity),
///   frictionloss = a0 (dry friction of the constraint solver: a single level, so no Stribeck peak),
///   <motor gear = N0>: ctrl is the motor torque U [N m]; the joint torque is gear * ctrl = N0 U and the
///     actuator length gear * q = theta_e (rigid link).
/// Rigid rotary: hinge with body inertia J, armature 0, damping a2, frictionloss a0, gear 1; linear:
/// slide along x (horizontal), mass J. Asymmetric friction enters as the mean of the two directions;
/// the constant offset has no MJCF attribute (apply -offset as qfrc_applied) and is stated in the
/// comment. Throws ConfigError as modelica_snippet().
std::string mujoco_snippet(const identify::Identification& id);

/// The identified load friction F(v) [N m] at each velocity (rigid: the one friction law, without the
/// offset). Parameters not identifiable are taken as 0 (a1: as a0).
std::vector<double> friction_curve(const identify::Identification& id, const std::vector<double>& velocity);
/// Two-mass: C = K DZ(dtheta; h) at each deflection (dtheta measured from the backlash centre,
/// i.e. dtheta - encoder_offset of the log). Empty for a rigid identification.
std::vector<double> transmission_curve(const identify::Identification& id, const std::vector<double>& deflection);

struct IdentificationOutputOptions {
  std::string source;                 ///< the estimation log (file name): JSON "source", scenario name
  std::optional<sim::Scenario> base;  ///< base of scenario.toml; none: sim::Scenario{} (docs/scenarios.md defaults)
  int significant_digits = 12;        ///< of the diagnostics CSVs
};

/// What write_identification_outputs() wrote.
struct IdentificationOutputs {
  std::vector<std::filesystem::path> files;  ///< every file written, in the order of the list at the top
  std::optional<sim::Scenario> scenario;     ///< the scenario written as scenario.toml
  std::string scenario_note;                 ///< why there is no scenario.toml ("" when there is one)
};

/// DIR and DIR/diagnostics created and probed for writability (call before a long computation).
/// Throws OutputError.
void prepare_identification_outputs(const std::filesystem::path& dir);

/// Compute every output in memory, then write them all with write_files_atomic() (lash/io/output.hpp):
/// each file goes to a temporary beside its destination first and only when all are written are they
/// renamed into place, so a write error (OutputError, exit status 3: disk full, no permission) leaves
/// no partial file and no destination touched. Creates DIR and DIR/diagnostics if needed. Inputs that
/// cannot be turned into outputs throw ConfigError before anything is written; diagnostics vectors of
/// unequal lengths throw std::invalid_argument (a bug of the producer). A diagnostics file of a
/// previous run that this run does not write (e.g. transmission_*.csv after a rigid run) is removed
/// after the renames, so the folder describes this identification only.
IdentificationOutputs write_identification_outputs(const std::filesystem::path& dir, const identify::Identification& id,
                                                   const IdentificationOutputOptions& options = {});

/// lash_identify_figures.py beside the figure script (figure_script_candidates(), lash/io/output.hpp),
/// if found.
std::optional<std::filesystem::path> identification_figure_script_path();

}  // namespace lash::io
