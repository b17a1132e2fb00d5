#include "lash/identify/plant_of.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace lash::identify {
namespace {

double required(const Identification& id, const char* name) {
  const Estimate* e = id.find(name);
  if (!e || !std::isfinite(e->value))
    throw std::invalid_argument(std::string("identification: parameter ") + name + " missing or not finite");
  return e->value;
}

}  // namespace

PlantParams<double> plant_of(const Identification& id) {
  if (id.model != "two-mass")
    throw std::invalid_argument("identification: a plant needs a two-mass identification (model is " + id.model + ")");
  PlantParams<double> p;
  p.Jm = required(id, "Jm");
  p.fm = std::max(0.0, required(id, "fm"));
  p.K = required(id, "K");
  p.Js = required(id, "Js");
  p.N0 = id.gear_ratio;
  p.load_torque_scaling = LoadTorqueScaling::physical;
  p.backlash.model = BacklashModel::deadzone;
  p.backlash.deadzone_halfwidth = DeadzoneHalfwidth::j0;
  p.backlash.j0 = required(id, "deadzone_halfwidth");
  p.friction.model = FrictionModel::tustin_level;
  p.friction.a0 = std::max(0.0, required(id, "a0"));
  p.friction.a2 = std::max(0.0, required(id, "a2"));
  const Estimate* a1 = id.find("a1");
  const Estimate* vs = id.find("v_s");
  if (a1 && a1->identifiable && std::isfinite(a1->value) && vs && vs->identifiable && std::isfinite(vs->value) &&
      vs->value > 0.0) {
    p.friction.a1 = std::max(0.0, a1->value);
    p.friction.v_s = vs->value;
  } else {
    p.friction.a1 = p.friction.a0;
  }
  return p;
}

}  // namespace lash::identify
