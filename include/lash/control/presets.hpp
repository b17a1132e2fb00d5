#pragma once
// Configuration presets (docs/model.md §9). A preset is a set of values applied to the parameter structs
// AFTER their defaults and BEFORE any key of a scenario file, so every key stays overridable.
//
// | key                                   | paper_literal  | paper_corrected (default) | physical      |
// |---------------------------------------|----------------|---------------------------|---------------|
// | plant.load_torque_scaling             | paper          | paper                     | physical §8.1 |
// | controller.model.load_torque_scaling  | paper          | paper                     | physical      |
// | controller.outer_loop_sign            | +1 (printed)   | -1 (corrected, §5.5)      | -1            |
// | controller.friction_observer.mu_nominal | printed      | consistent (§3.3)         | consistent    |
// | backlash_observer: variant A, c_mode fixed_initial, projection off, regressor off  (all three)   |
// | plant: friction tustin_level, backlash sigmoid                                     (all three)   |
// | filters.omega_f = 200 rad/s, accel_source = oracle                                 (all three)   |
//
// With paper_literal the outer loop has the printed sign and the base loop is unstable (docs/model.md §5.5):
// simulations show a growing oscillation. `physical` uses the paper's gains, which docs/model.md §8.1 shows
// need retuning for that plant.
//
// Header only, C++17, no exceptions, no allocation: failure is a return value (the io layer turns it
// into a lash::io::ConfigError).
#include <array>
#include <string_view>

#include "lash/control/controller_params.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/model/plant.hpp"

namespace lash {

enum class Preset { paper_literal = 0, paper_corrected = 1, physical = 2 };

/// Preset names as written in scenario files and on the command line, in enum order.
inline constexpr std::array<std::string_view, 3> kPresetNames = {"paper_literal", "paper_corrected", "physical"};
inline constexpr Preset kDefaultPreset = Preset::paper_corrected;

inline constexpr std::string_view preset_name(Preset p) noexcept {
  return kPresetNames[static_cast<std::size_t>(p)];
}

/// Parse a preset name; returns false (and leaves `out` unchanged) for an unknown name.
inline bool parse_preset(std::string_view name, Preset& out) noexcept {
  for (std::size_t i = 0; i < kPresetNames.size(); ++i) {
    if (kPresetNames[i] == name) {
      out = static_cast<Preset>(i);
      return true;
    }
  }
  return false;
}

/// Apply preset `p` to the plant and controller parameters (see the table above).
template <typename T>
inline void apply_preset(Preset p, PlantParams<T>& plant, ControllerParams<T>& ctrl) noexcept {
  const LoadTorqueScaling s = (p == Preset::physical) ? LoadTorqueScaling::physical : LoadTorqueScaling::paper;
  plant.load_torque_scaling = s;
  ctrl.model.load_torque_scaling = s;
  ctrl.outer_loop_sign = (p == Preset::paper_literal) ? T(1) : T(-1);
  ctrl.friction_observer.mu_nominal = (p == Preset::paper_literal) ? MuNominal::printed : MuNominal::consistent;
  // Rows common to all three presets (docs/model.md §9).
  ctrl.backlash_observer.variant = J0ObserverVariant::A;
  ctrl.backlash_observer.c_mode = CMode::fixed_initial;
  ctrl.backlash_observer.projection = false;
  ctrl.backlash_observer.regressor = false;
  plant.friction.model = FrictionModel::tustin_level;
  plant.backlash.model = BacklashModel::sigmoid;
  ctrl.filters.omega_f = T(paper::omega_f);
  ctrl.accel_source = AccelSource::oracle;
}

/// The paper's experiment (docs/model.md §7.2, lash::paper::experiment) where it differs from the
/// defaults (= the simulation, §7.1): link stiffness and dead zone in the plant and in the controller's
/// nominal model, the experiment's gain set, j0_hat(0) = 0.5 j0. The reference (regulation to 0 from
/// -pi/2) and the duration are the caller's (they belong to the scenario, not to the parameters).
template <typename T>
inline void apply_paper_experiment(PlantParams<T>& plant, ControllerParams<T>& ctrl) noexcept {
  namespace e = paper::experiment;
  plant.K = T(e::K);
  plant.backlash.j0 = T(e::j0);
  ctrl.model.K = T(e::K);
  ctrl.model.j0 = T(e::j0);
  ctrl.gains.KP1 = T(e::KP1);
  ctrl.gains.KD1 = T(e::KD1);
  ctrl.gains.KP2 = T(e::KP2);
  ctrl.gains.KD2 = T(e::KD2);
  ctrl.gains.k1 = T(e::k1);
  ctrl.backlash_observer.k2 = T(e::k2);
  ctrl.backlash_observer.k3 = T(e::k3);
  ctrl.backlash_observer.j0_hat0 = T(e::j0_hat0);
}

/// Apply the preset called `name`; returns false (nothing changed) for an unknown name.
template <typename T>
inline bool apply_preset(std::string_view name, PlantParams<T>& plant, ControllerParams<T>& ctrl) noexcept {
  Preset p{};
  if (!parse_preset(name, p)) return false;
  apply_preset(p, plant, ctrl);
  return true;
}

}  // namespace lash
