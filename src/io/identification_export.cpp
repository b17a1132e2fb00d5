// Modelica and MuJoCo snippets of an identified actuator, and its friction and transmission curves
// (lash/io/identification_output.hpp).
#include <cmath>
#include <string>
#include <vector>

#include "identification_detail.hpp"
#include "lash/io/identification_output.hpp"
#include "lash/model/transmission.hpp"

namespace lash::io {
namespace {

std::string n(double v) { return format_number(v); }

bool linear(const identify::Identification& id) { return id.model != "two-mass" && id.units == "linear"; }

/// Text safe inside a comment of either language: no line breaks, no "--" (XML), no "*/".
std::string comment_safe(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  for (std::size_t p; (p = s.find("--")) != std::string::npos;) s.replace(p, 2, "- -");
  for (std::size_t p; (p = s.find("*/")) != std::string::npos;) s.replace(p, 2, "* /");
  return s;
}

/// The friction table {w, tau} for BearingFriction / SupportFriction (w >= 0).
std::vector<std::pair<double, double>> friction_table(const detail::FrictionLaw& f) {
  std::vector<std::pair<double, double>> t;
  // Modelica's table is one-sided (symmetric): the mean of the two directions.
  detail::FrictionLaw sym = f;
  sym.a0_pos = sym.a0_neg = f.a0_mean();
  sym.a2_pos = sym.a2_neg = f.a2_mean();
  t.emplace_back(0.0, sym.static_level());
  if (sym.stribeck) {
    for (double k : {0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0}) t.emplace_back(k * sym.v_s, sym(k * sym.v_s));
  } else {
    t.emplace_back(1.0, sym(1.0));
  }
  return t;
}

std::string table_text(const std::vector<std::pair<double, double>>& t) {
  std::string s = "[";
  for (std::size_t i = 0; i < t.size(); ++i) s += (i ? "; " : "") + n(t[i].first) + ", " + n(t[i].second);
  return s + "]";
}

std::string header_line(const identify::Identification& id, const std::string& lead) {
  std::string s = lead + " " + id.model + " model";
  if (!id.fit.method.empty()) s += ", " + id.fit.method;
  if (std::isfinite(id.fit.relative_error_percent)) s += ", relative torque error " + n(id.fit.relative_error_percent) + " %";
  return comment_safe(s);
}

std::string modelica_two_mass(const identify::Identification& id) {
  const double Jm = detail::required(id, "Jm", "the Modelica model");
  const double K = detail::required(id, "K", "the Modelica model");
  const double h = detail::required(id, "deadzone_halfwidth", "the Modelica model");
  const double Js = detail::required(id, "Js", "the Modelica model");
  const double N0 = id.gear_ratio;
  if (!(std::isfinite(N0) && N0 > 0.0))
    throw ConfigError("identification", "the Modelica model needs a finite gear ratio > 0", "got " + n(N0));
  std::string subs;
  const double fm = detail::value_or(id, "fm", 0.0);
  if (!detail::usable(id, "fm")) detail::note_substitution(subs, "fm not identifiable: 0");
  const double offset = detail::value_or(id, "encoder_offset", 0.0);
  if (id.find("encoder_offset") && !detail::usable(id, "encoder_offset"))
    detail::note_substitution(subs, "encoder_offset not identifiable: 0");
  const detail::FrictionLaw f = detail::friction_law(id);
  if (!f.substitutions.empty()) detail::note_substitution(subs, f.substitutions);
  const auto table = friction_table(f);

  std::string s;
  s += "// " + header_line(id, "Identified by lash:") + ".\n";
  s += "// Modelica Standard Library 4.x, Modelica.Mechanics.Rotational. SI units: J [kg.m2], c [N.m/rad],\n";
  s += "// b and phi_rel0 [rad], d [N.m.s/rad], ratio [1], tau_pos rows {w [rad/s], tau [N.m]}.\n";
  s += "// Drive flange_motor with the motor torque U (e.g. Modelica.Mechanics.Rotational.Sources.Torque);\n";
  s += "// motorInertia.phi is theta_e and loadInertia.phi is theta_s, angles of the log's encoders.\n";
  s += "// Structure and approximations:\n";
  s += "//  * The ElastoBacklash sits on the motor side of the gear, where lash measures the deflection\n";
  s += "//    dtheta = theta_e - N0 theta_s: c = K, b = 2 h = " + n(2.0 * h) + " rad is the total play (h = " + n(h) +
       " rad\n";
  s += "//    the identified dead-zone half-width), and phi_rel = flange_b.phi - flange_a.phi = -dtheta, so\n";
  s += "//    phi_rel0 = -encoder_offset puts the centre of the play where the log has it.\n";
  s += "//  * d = 0: lash's plant has no contact damping (C = K DZ(dtheta; h)); Modelica's ElastoBacklash\n";
  s += "//    with d = 0 is that characteristic (during initialization it smooths it near the play).\n";
  s += "//  * IdealGear(ratio = N0): flange_a.phi = N0 flange_b.phi and the load gets N0 times the link\n";
  s += "//    torque, which is lash's physical load-torque scaling (S = N0).\n";
  s += "//  * Motor viscous friction fm: a Damper from the motor inertia to the housing.\n";
  s += "//  * Load friction (Tustin, F = [a0 + (a1 - a0) exp(-|w|/v_s)] sign(w) + a2 w): BearingFriction with\n";
  s += "//    tau_pos sampled from the curve, first row w = 0 at the static level, peak = 1; Modelica\n";
  s += "//    interpolates linearly and continues the last segment. Its stuck/sliding switching replaces\n";
  s += "//    lash's sign smoothing (eps).\n";
  if (!subs.empty()) s += "//  * " + comment_safe(subs) + ".\n";
  s += "model LashIdentifiedActuator \"Geared actuator with backlash, identified by lash\"\n";
  s += "  Modelica.Mechanics.Rotational.Interfaces.Flange_a flange_motor \"motor shaft: apply the motor torque U here\";\n";
  s += "  Modelica.Mechanics.Rotational.Interfaces.Flange_b flange_load \"load shaft\";\n";
  s += "  Modelica.Mechanics.Rotational.Components.Inertia motorInertia(J = " + n(Jm) + ") \"Jm [kg.m2]\";\n";
  s += "  Modelica.Mechanics.Rotational.Components.Damper motorDamper(d = " + n(fm) + ") \"fm [N.m.s/rad]\";\n";
  s += "  Modelica.Mechanics.Rotational.Components.Fixed housing;\n";
  s += "  Modelica.Mechanics.Rotational.Components.ElastoBacklash link(c = " + n(K) + ", d = 0, b = " + n(2.0 * h) +
       ", phi_rel0 = " + n(offset == 0.0 ? 0.0 : -offset) + ") \"K [N.m/rad], total play 2 h [rad]\";\n";
  s += "  Modelica.Mechanics.Rotational.Components.IdealGear gear(ratio = " + n(N0) + ") \"N0\";\n";
  s += "  Modelica.Mechanics.Rotational.Components.Inertia loadInertia(J = " + n(Js) + ") \"Js [kg.m2]\";\n";
  s += "  Modelica.Mechanics.Rotational.Components.BearingFriction loadFriction(tau_pos = " + table_text(table) +
       ", peak = 1) \"load friction {w [rad/s], tau [N.m]}\";\n";
  s += "equation\n";
  s += "  connect(flange_motor, motorInertia.flange_a);\n";
  s += "  connect(motorInertia.flange_b, motorDamper.flange_a);\n";
  s += "  connect(motorDamper.flange_b, housing.flange);\n";
  s += "  connect(motorInertia.flange_b, link.flange_a);\n";
  s += "  connect(link.flange_b, gear.flange_a);\n";
  s += "  connect(gear.flange_b, loadInertia.flange_a);\n";
  s += "  connect(loadInertia.flange_b, loadFriction.flange_a);\n";
  s += "  connect(loadFriction.flange_b, flange_load);\n";
  s += "end LashIdentifiedActuator;\n";
  return s;
}

std::string modelica_rigid(const identify::Identification& id) {
  const double J = detail::required(id, "J", "the Modelica model");
  const bool lin = linear(id);
  std::string subs;
  const double offset = detail::value_or(id, "offset", 0.0);
  if (id.find("offset") && !detail::usable(id, "offset")) detail::note_substitution(subs, "offset not identifiable: 0");
  const detail::FrictionLaw f = detail::friction_law(id);
  if (!f.substitutions.empty()) detail::note_substitution(subs, f.substitutions);
  const auto table = friction_table(f);
  const std::string lib = lin ? "Modelica.Mechanics.Translational" : "Modelica.Mechanics.Rotational";

  std::string s;
  s += "// " + header_line(id, "Identified by lash:") + (lin ? " (linear axis)" : "") + ".\n";
  if (lin) {
    s += "// Modelica Standard Library 4.x, Modelica.Mechanics.Translational. SI units: m [kg], f_pos rows\n";
    s += "// {v [m/s], f [N]}, f_constant [N]. Drive flange with the force of the log (Sources.Force).\n";
  } else {
    s += "// Modelica Standard Library 4.x, Modelica.Mechanics.Rotational. SI units: J [kg.m2], tau_pos rows\n";
    s += "// {w [rad/s], tau [N.m]}, tau_constant [N.m]. Drive flange with the torque of the log (Sources.Torque).\n";
  }
  s += "// The rigid model J q'' + F(q') + offset = tau:\n";
  s += "//  * friction F: " + std::string(lin ? "SupportFriction f_pos" : "BearingFriction tau_pos") +
       " sampled from the identified curve, first row at\n";
  s += "//    the static level, peak = 1; linear interpolation, the last segment continued.\n";
  if (f.asymmetric)
    s += "//  * The table is symmetric: direction-dependent a0_pos/a0_neg, a2_pos/a2_neg enter as their means.\n";
  s += "//  * offset: a constant " + std::string(lin ? "force f_constant" : "torque tau_constant") + " = -offset.\n";
  if (!subs.empty()) s += "//  * " + comment_safe(subs) + ".\n";
  s += "model LashIdentifiedAxis \"Rigid axis identified by lash\"\n";
  if (lin) {
    s += "  " + lib + ".Interfaces.Flange_a flange \"apply the drive force here\";\n";
    s += "  " + lib + ".Components.Mass mass(m = " + n(J) + ") \"J [kg]\";\n";
    s += "  " + lib + ".Components.SupportFriction friction(f_pos = " + table_text(table) +
         ", peak = 1) \"{v [m/s], f [N]}\";\n";
    s += "  " + lib + ".Sources.ConstantForce offsetForce(f_constant = " + n(offset == 0.0 ? 0.0 : -offset) +
         ") \"-offset [N]\";\n";
    s += "equation\n";
    s += "  connect(flange, mass.flange_a);\n";
    s += "  connect(mass.flange_b, friction.flange_a);\n";
    s += "  connect(mass.flange_b, offsetForce.flange);\n";
  } else {
    s += "  " + lib + ".Interfaces.Flange_a flange \"apply the drive torque here\";\n";
    s += "  " + lib + ".Components.Inertia inertia(J = " + n(J) + ") \"J [kg.m2]\";\n";
    s += "  " + lib + ".Components.BearingFriction friction(tau_pos = " + table_text(table) +
         ", peak = 1) \"{w [rad/s], tau [N.m]}\";\n";
    s += "  " + lib + ".Sources.ConstantTorque offsetTorque(tau_constant = " + n(offset == 0.0 ? 0.0 : -offset) +
         ") \"-offset [N.m]\";\n";
    s += "equation\n";
    s += "  connect(flange, inertia.flange_a);\n";
    s += "  connect(inertia.flange_b, friction.flange_a);\n";
    s += "  connect(inertia.flange_b, offsetTorque.flange);\n";
  }
  s += "end LashIdentifiedAxis;\n";
  return s;
}

}  // namespace

std::string modelica_snippet(const identify::Identification& id) {
  return id.model == "two-mass" ? modelica_two_mass(id) : modelica_rigid(id);
}

std::string mujoco_snippet(const identify::Identification& id) {
  const bool two = id.model == "two-mass";
  const bool lin = linear(id);
  const detail::FrictionLaw f = detail::friction_law(id);
  std::string subs = f.substitutions;
  double inertia = 0.0, armature = 0.0, damping = f.a2_mean(), gear = 1.0;
  double Jm = 0.0, fm = 0.0, N0 = 1.0;
  if (two) {
    Jm = detail::required(id, "Jm", "the MuJoCo model");
    inertia = detail::required(id, "Js", "the MuJoCo model");
    N0 = id.gear_ratio;
    if (!(std::isfinite(N0) && N0 > 0.0))
      throw ConfigError("identification", "the MuJoCo model needs a finite gear ratio > 0", "got " + n(N0));
    fm = detail::value_or(id, "fm", 0.0);
    if (!detail::usable(id, "fm")) detail::note_substitution(subs, "fm not identifiable: 0");
    armature = Jm * N0 * N0;
    damping = f.a2_mean() + fm * N0 * N0;
    gear = N0;
  } else {
    inertia = detail::required(id, "J", "the MuJoCo model");
  }
  const double frictionloss = f.a0_mean();
  const std::string unit_q = lin ? "m" : "rad", unit_f = lin ? "N" : "N m";

  std::string s = "<mujoco model=\"lash_identified\">\n";
  s += "  <!--\n";
  s += "    " + header_line(id, "Identified by lash:") + ".\n";
  s += "    Units: SI. The joint coordinate q is " + std::string(two ? "the load angle theta_s [rad]" : lin ? "the axis position [m]" : "the axis angle [rad]") +
       "; ctrl is the " + (two ? "motor torque U [N m]" : lin ? "drive force [N]" : "drive torque [N m]") + ".\n";
  if (two) {
    s += "    MuJoCo has no backlash and no link compliance: the two-mass actuator is one rigid hinge at the\n";
    s += "    load (K = " + n(detail::value_or(id, "K", std::nan(""))) + " N m/rad and the dead-zone half-width h = " +
         n(detail::value_or(id, "deadzone_halfwidth", std::nan(""))) + " rad are left out).\n";
    s += "    Body inertia Js = " + n(inertia) + " kg m2 about the hinge (diaginertia Js Js Js, centre of mass on the\n";
    s += "    axis, so gravity exerts no torque; mass 1 kg is a placeholder that does not enter the hinge).\n";
    s += "    armature = Jm N0^2 = " + n(Jm) + " * " + n(N0) + "^2: the rotor inertia reflected through the gear,\n";
    s += "    which MuJoCo adds to the joint's diagonal of the inertia matrix.\n";
    s += "    damping = a2 + fm N0^2 = " + n(f.a2_mean()) + " + " + n(fm) + " * " + n(N0) +
         "^2 [N m s/rad]: force linear in the joint velocity.\n";
    s += "    motor gear = N0: the joint torque is gear * ctrl = N0 U (lash's physical scaling) and the\n";
    s += "    actuator length gear * q is the motor angle of the rigid link.\n";
  } else {
    s += "    Body " + std::string(lin ? "mass J = " + n(inertia) + " kg on a slide along x (horizontal, so gravity does not act on it)"
                                       : "inertia J = " + n(inertia) + " kg m2 about the hinge (centre of mass on the axis)") +
         "; armature 0.\n";
    s += "    damping = a2 = " + n(f.a2_mean()) + " [" + unit_f + " s/" + unit_q + "]; motor gear = 1.\n";
    if (id.find("offset"))
      s += "    The constant offset " + n(detail::value_or(id, "offset", 0.0)) + " " + unit_f +
           " has no MJCF attribute: apply -offset as qfrc_applied.\n";
  }
  s += "    frictionloss = a0 = " + n(frictionloss) + " " + unit_f +
       ": the dry friction of MuJoCo's constraint solver, one level for\n";
  s += "    sticking and sliding, so a Stribeck peak (a1 > a0) is not represented" +
       std::string(f.stribeck ? " (a1 = " + n(f.a1) + ", v_s = " + n(f.v_s) + ")" : "") + ".\n";
  if (f.asymmetric) s += "    Direction-dependent friction enters as the mean of the two directions.\n";
  if (!subs.empty()) s += "    " + comment_safe(subs) + ".\n";
  s += "  -->\n";
  s += "  <worldbody>\n";
  s += "    <body name=\"lash_load\">\n";
  if (lin) {
    s += "      <inertial pos=\"0 0 0\" mass=\"" + n(inertia) + "\" diaginertia=\"" + n(inertia) + " " + n(inertia) + " " +
         n(inertia) + "\"/>\n";
    s += "      <joint name=\"lash_joint\" type=\"slide\" axis=\"1 0 0\" armature=\"" + n(armature) + "\" damping=\"" +
         n(damping) + "\" frictionloss=\"" + n(frictionloss) + "\"/>\n";
  } else {
    s += "      <inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"" + n(inertia) + " " + n(inertia) + " " + n(inertia) + "\"/>\n";
    s += "      <joint name=\"lash_joint\" type=\"hinge\" axis=\"0 0 1\" armature=\"" + n(armature) + "\" damping=\"" +
         n(damping) + "\" frictionloss=\"" + n(frictionloss) + "\"/>\n";
  }
  s += "    </body>\n";
  s += "  </worldbody>\n";
  s += "  <actuator>\n";
  s += "    <motor name=\"lash_motor\" joint=\"lash_joint\" gear=\"" + n(gear) + "\"/>\n";
  s += "  </actuator>\n";
  s += "</mujoco>\n";
  return s;
}

std::vector<double> friction_curve(const identify::Identification& id, const std::vector<double>& velocity) {
  const detail::FrictionLaw f = detail::friction_law(id);
  std::vector<double> out;
  out.reserve(velocity.size());
  for (double v : velocity) out.push_back(f(v));
  return out;
}

std::vector<double> transmission_curve(const identify::Identification& id, const std::vector<double>& deflection) {
  std::vector<double> out;
  if (id.model != "two-mass") return out;
  const double K = detail::value_or(id, "K", std::nan(""));
  const double h = detail::value_or(id, "deadzone_halfwidth", std::nan(""));
  if (!std::isfinite(K) || !std::isfinite(h)) return out;
  out.reserve(deflection.size());
  for (double d : deflection) out.push_back(K * lash::deadzone(d, h));
  return out;
}

}  // namespace lash::io
