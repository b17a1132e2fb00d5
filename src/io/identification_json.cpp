// identification.json (schema lash.identify/1) and the scenario of an identified two-mass actuator
// (lash/io/identification_output.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "identification_detail.hpp"
#include "lash/identify/plant_of.hpp"
#include "lash/io/identification_output.hpp"
#include "lash/io/json_number.hpp"
#include "lash/io/scenario.hpp"

namespace lash::io {
namespace {


std::string scenario_name(const std::string& source) {
  std::string stem = source.empty() ? std::string() : std::filesystem::path(source).stem().string();
  for (char& c : stem) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    if (!ok) c = '_';
  }
  return stem.empty() ? "identified" : "identified-" + stem;
}

}  // namespace

nlohmann::json identification_json(const identify::Identification& id, const std::string& source) {
  nlohmann::json j = nlohmann::json::object();
  j["schema"] = "lash.identify/1";
  j["model"] = id.model;
  j["units"] = id.units;
  if (!source.empty()) j["source"] = source;
  if (id.model == "two-mass") j["gear_ratio"] = json_number(id.gear_ratio);
  nlohmann::json params = nlohmann::json::object();
  for (const auto& e : id.parameters) {
    nlohmann::json p = nlohmann::json::object();
    p["value"] = e.identifiable ? json_number(e.value) : nlohmann::json(nullptr);
    p["std"] = json_number(e.std);
    p["rel_std_percent"] = e.identifiable ? json_number(e.rel_std_percent()) : nlohmann::json(nullptr);
    p["unit"] = e.unit;
    p["identifiable"] = e.identifiable;
    p["note"] = e.note;
    params[e.name] = std::move(p);
  }
  j["parameters"] = std::move(params);
  nlohmann::json fit = nlohmann::json::object();
  fit["relative_error_percent"] = json_number(id.fit.relative_error_percent);
  fit["condition_number"] = json_number(id.fit.condition_number);
  fit["iterations"] = id.fit.iterations;
  fit["residual_std"] = json_number(id.fit.residual_std);
  fit["samples"] = id.fit.samples;
  fit["method"] = id.fit.method;
  j["fit"] = std::move(fit);
  if (id.validation) {
    const identify::Validation& v = *id.validation;
    nlohmann::json val = nlohmann::json::object();
    val["source"] = v.source;
    val["relative_error_percent"] = json_number(v.relative_error_percent);
    val["position_rms_error"] = json_number(v.position_rms_error);
    val["position_max_error"] = json_number(v.position_max_error);
    val["position_method"] = v.position_method;
    j["validation"] = std::move(val);
  }
  return j;
}

std::string scenario_unavailable_reason(const identify::Identification& id) {
  if (id.model != "two-mass")
    return "a " + id.model +
           " identification is not a lash plant (one inertia: no load inertia, link stiffness or backlash; "
           "use --model two-mass with a load encoder for a scenario)";
  if (!(std::isfinite(id.gear_ratio) && id.gear_ratio > 0.0))
    return "the gear ratio must be finite and > 0 (got " + format_number(id.gear_ratio) + ")";
  for (const char* name : {"Jm", "K", "deadzone_halfwidth", "Js"}) {
    const identify::Estimate* e = id.find(name);
    if (!e) return std::string("parameter ") + name + " is missing";
    if (!e->identifiable)
      return std::string("parameter ") + name + " is not identifiable" + (e->note.empty() ? "" : " (" + e->note + ")");
    if (!(std::isfinite(e->value) && e->value > 0.0))
      return std::string("parameter ") + name + " must be finite and > 0 for a lash plant (got " + format_number(e->value) + ")";
  }
  return "";
}

std::optional<sim::Scenario> identified_scenario(const identify::Identification& id, const sim::Scenario& base,
                                                 const std::string& source) {
  if (!scenario_unavailable_reason(id).empty()) return std::nullopt;
  sim::Scenario sc = base;
  try {
    sc.plant = identify::plant_of(id);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("identification", "cannot build the plant", e.what());
  }
  std::string subs;
  for (const char* name : {"fm", "a0", "a2"})
    if (!detail::usable(id, name)) {
      if (std::string(name) == "fm") sc.plant.fm = 0.0;
      if (std::string(name) == "a0") sc.plant.friction.a0 = 0.0;
      if (std::string(name) == "a2") sc.plant.friction.a2 = 0.0;
      detail::note_substitution(subs, std::string(name) + " not identifiable: 0");
    }
  if (!(detail::usable(id, "a1") && detail::usable(id, "v_s"))) {
    sc.plant.friction.a1 = sc.plant.friction.a0;  // plant_of's neutral value, after the a0 substitution
    if (id.find("a1") || id.find("v_s"))
      detail::note_substitution(subs, "Stribeck term not identifiable: a1 = a0, default v_s");
  }
  const double h = sc.plant.backlash.j0;  // the dead zone's half-width (deadzone_halfwidth = j0)
  sc.controller.model = NominalModel<double>::from_plant(sc.plant);
  sc.controller.model.j0 = h / 4.0;
  auto& obs = sc.controller.backlash_observer;
  obs.j0_hat0 = h / 4.0;
  if (obs.projection && obs.j0_upper < obs.j0_hat0) obs.j0_upper = 2.0 * obs.j0_hat0;
  if (obs.projection && obs.j0_lower > obs.j0_hat0) obs.j0_lower = 0.5 * obs.j0_hat0;
  obs.j0_nominal = obs.j0_hat0;  // the sigma-modification pulls toward the identified value
  sc.name = scenario_name(source);
  std::string d = "identified two-mass actuator";
  if (!source.empty()) d += " from " + source;
  if (!id.fit.method.empty()) d += " (" + id.fit.method + ")";
  if (std::isfinite(id.fit.relative_error_percent))
    d += "; relative torque error " + format_number(std::round(id.fit.relative_error_percent * 1000.0) / 1000.0) + " %";
  d += "; controller model j0 = h / 4 = " + format_number(h / 4.0) + " rad (sigmoid equivalent of the dead zone)";
  if (!subs.empty()) d += "; " + subs;
  sc.description = d;
  validate(sc);
  return sc;
}

std::string identified_scenario_toml(const sim::Scenario& scenario) {
  std::string head = "# Scenario of an identified actuator, written by lash identify (docs/scenarios.md).\n";
  std::string desc = scenario.description;
  for (char& c : desc)
    if (c == '\n' || c == '\r') c = ' ';
  head += "# " + desc + "\n";
  head += "# Plant: physical load-torque scaling, exact dead zone of the identified half-width, Tustin friction.\n";
  head += "# Controller, reference, initial state, simulation and sensors: from the base scenario.\n";
  head += "# Check it with `lash stability` and run it with `lash simulate`.\n\n";
  return head + scenario_to_toml(scenario);
}

}  // namespace lash::io
