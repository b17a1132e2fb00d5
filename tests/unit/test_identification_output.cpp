// lash/io/identification_output.hpp on hand-made identifications (a two-mass actuator unlike the
// paper's, rigid rotary and linear axes): identification.json fields and nulls, the scenario of the
// identified actuator (plant, controller model j0 = h / 4, TOML round trip, a short simulation), the
// numbers of the Modelica and MuJoCo snippets read back by parsing them, the output folder (all files,
// stale files removed, nothing written on error) and the figure script run on it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "lash/io/identification_output.hpp"
#include "lash/io/output.hpp"
#include "lash/io/scenario.hpp"
#include "lash/model/transmission.hpp"
#include "lash/sim/simulator.hpp"

namespace {

namespace fs = std::filesystem;
using lash::identify::Estimate;
using lash::identify::Identification;

// The hand-made two-mass actuator: 30:1 gear, a small motor, a link of 100 N m/rad with 0.04 rad of play.
constexpr double kJm = 2.0e-3, kFm = 0.01, kK = 100.0, kH = 0.02, kOff = 0.003, kJs = 0.9;
constexpr double kA0 = 1.5, kA1 = 2.2, kA2 = 0.4, kVs = 0.05, kN0 = 30.0;

double tustin(double v) {
  if (v == 0.0) return 0.0;
  const double level = kA0 + (kA1 - kA0) * std::exp(-std::fabs(v) / kVs);
  return (v > 0 ? level : -level) + kA2 * v;
}

Estimate est(const std::string& name, const std::string& unit, double value, double std, bool identifiable = true,
             const std::string& note = "") {
  Estimate e;
  e.name = name;
  e.unit = unit;
  e.value = value;
  e.std = std;
  e.identifiable = identifiable;
  e.note = note;
  return e;
}

Identification two_mass(bool with_diagnostics = true) {
  Identification id;
  id.model = "two-mass";
  id.gear_ratio = kN0;
  id.parameters = {est("Jm", "kg m^2", kJm, 4e-5),
                   est("fm", "N m s/rad", kFm, 1e-3),
                   est("K", "N m/rad", kK, 2.5),
                   est("deadzone_halfwidth", "rad", kH, 4e-4),
                   est("j0", "rad", kH / 4, 1e-4, true, "j0 = h / 4"),
                   est("encoder_offset", "rad", kOff, 1e-4),
                   est("Js", "kg m^2", kJs, 0.02),
                   est("a0", "N m", kA0, 0.05),
                   est("a1", "N m", kA1, 0.1),
                   est("a2", "N m s/rad", kA2, 0.02),
                   est("v_s", "rad/s", kVs, 0.005)};
  id.fit.relative_error_percent = 3.2;
  id.fit.condition_number = 45.0;
  id.fit.residual_std = 0.05;
  id.fit.samples = 2000;
  id.fit.method = "inverse dynamic model, least squares";
  if (with_diagnostics) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0.0, 0.05);
    auto& d = id.diagnostics;
    for (int i = 0; i < 2000; ++i) {
      const double t = 0.01 * i;
      d.t.push_back(t);
      const double tau = 3.0 * std::sin(2.0 * M_PI * 0.2 * t) + 0.5 * std::sin(2.0 * M_PI * 1.3 * t);
      d.torque_predicted.push_back(tau);
      d.torque_measured.push_back(tau + noise(rng));
      const double v = 0.6 * std::sin(2.0 * M_PI * 0.1 * t);
      d.velocity.push_back(v);
      d.friction_samples.push_back(tustin(v) + noise(rng));
      const double x = 0.06 * std::sin(2.0 * M_PI * 0.15 * t);
      d.deflection.push_back(x);
      d.transmitted_samples.push_back(kK * lash::deadzone(x, kH) + 5 * noise(rng));
    }
  }
  return id;
}

Identification rigid(bool linear = false) {
  Identification id;
  id.model = "rigid";
  id.units = linear ? "linear" : "rotary";
  const std::string u = linear ? "kg" : "kg m^2", f = linear ? "N" : "N m", c = linear ? "N s/m" : "N m s/rad";
  id.parameters = {est("J", u, 0.25, 0.002), est("a0", f, 0.8, 0.02), est("a2", c, 0.12, 0.004),
                   est("offset", f, -0.05, 0.01), est("a1", f, std::nan(""), std::nan(""), false, "the log never sticks"),
                   est("v_s", linear ? "m/s" : "rad/s", std::nan(""), std::nan(""), false, "the log never sticks")};
  id.fit.relative_error_percent = 1.1;
  id.fit.condition_number = 12.0;
  id.fit.residual_std = 0.01;
  id.fit.samples = 500;
  id.fit.method = "inverse dynamic model, least squares";
  return id;
}

fs::path temp_dir(const std::string& tag) {
  const fs::path p = fs::temp_directory_path() / ("lash_idout_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Relative closeness for numbers printed with 12 significant digits.
void expect_close(double got, double want, const std::string& what) {
  EXPECT_NEAR(got, want, 1e-11 * std::max(1.0, std::fabs(want))) << what;
}

// ------------------------------------------------------------------------------------------- JSON
TEST(IdentificationJson, SchemaFieldsAndStatistics) {
  const auto j = lash::io::identification_json(two_mass(), "logs/bench.csv");
  EXPECT_EQ(j["schema"], "lash.identify/1");
  EXPECT_EQ(j["model"], "two-mass");
  EXPECT_EQ(j["units"], "rotary");
  EXPECT_EQ(j["source"], "logs/bench.csv");
  EXPECT_EQ(j["gear_ratio"], kN0);
  ASSERT_EQ(j["parameters"].size(), 11u);
  const auto& K = j["parameters"]["K"];
  EXPECT_EQ(K["value"], kK);
  EXPECT_EQ(K["std"], 2.5);
  EXPECT_DOUBLE_EQ(K["rel_std_percent"].get<double>(), 2.5);  // 100 * 2.5 / 100
  EXPECT_EQ(K["unit"], "N m/rad");
  EXPECT_EQ(K["identifiable"], true);
  EXPECT_EQ(j["parameters"]["j0"]["note"], "j0 = h / 4");
  EXPECT_DOUBLE_EQ(j["parameters"]["deadzone_halfwidth"]["rel_std_percent"].get<double>(), 2.0);
  // Every parameter is there (nlohmann::json keeps object keys sorted).
  for (const char* k : {"Jm", "fm", "K", "deadzone_halfwidth", "j0", "encoder_offset", "Js", "a0", "a1", "a2", "v_s"})
    EXPECT_TRUE(j["parameters"].contains(k)) << k;
  for (const char* k : {"value", "std", "rel_std_percent", "unit", "identifiable", "note"})
    EXPECT_TRUE(K.contains(k)) << k;
  const auto& fit = j["fit"];
  EXPECT_EQ(fit["relative_error_percent"], 3.2);
  EXPECT_EQ(fit["condition_number"], 45.0);
  EXPECT_EQ(fit["residual_std"], 0.05);
  EXPECT_EQ(fit["samples"], 2000);
  EXPECT_EQ(fit["method"], "inverse dynamic model, least squares");
  EXPECT_FALSE(j.contains("validation"));
}

TEST(IdentificationJson, NotIdentifiableIsNullNeverANumber) {
  Identification id = rigid();
  id.find("a0")->identifiable = false;  // a value that looks known, flagged
  id.find("a0")->note = "std of the order of the value";
  id.find("J")->std = std::numeric_limits<double>::infinity();
  id.fit.condition_number = std::nan("");
  const auto j = lash::io::identification_json(id);
  EXPECT_FALSE(j.contains("gear_ratio"));  // rigid
  EXPECT_FALSE(j.contains("source"));
  const auto& a0 = j["parameters"]["a0"];
  EXPECT_TRUE(a0["value"].is_null());
  EXPECT_TRUE(a0["rel_std_percent"].is_null());
  EXPECT_EQ(a0["identifiable"], false);
  EXPECT_EQ(a0["std"], 0.02);  // how badly it is determined
  EXPECT_EQ(a0["note"], "std of the order of the value");
  const auto& a1 = j["parameters"]["a1"];
  EXPECT_TRUE(a1["value"].is_null() && a1["std"].is_null() && a1["rel_std_percent"].is_null());
  EXPECT_EQ(a1["identifiable"], false);
  EXPECT_TRUE(j["parameters"]["J"]["std"].is_null());               // inf -> null
  EXPECT_TRUE(j["parameters"]["J"]["rel_std_percent"].is_null());   // 100 inf / J
  EXPECT_TRUE(j["fit"]["condition_number"].is_null());              // NaN -> null
  // No NaN or inf anywhere in the text (JSON has none).
  const std::string text = lash::io::json_text(j);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
}

TEST(IdentificationJson, ValidationWhenPresent) {
  Identification id = two_mass(false);
  lash::identify::Validation v;
  v.source = "other.csv";
  v.relative_error_percent = 4.5;
  v.position_rms_error = 1e-3;
  v.position_max_error = 4e-3;
  v.position_method = "closed loop";
  id.validation = v;
  const auto j = lash::io::identification_json(id);
  ASSERT_TRUE(j.contains("validation"));
  EXPECT_EQ(j["validation"]["source"], "other.csv");
  EXPECT_EQ(j["validation"]["relative_error_percent"], 4.5);
  EXPECT_EQ(j["validation"]["position_rms_error"], 1e-3);
  EXPECT_EQ(j["validation"]["position_max_error"], 4e-3);
  EXPECT_EQ(j["validation"]["position_method"], "closed loop");
}

// --------------------------------------------------------------------------------------- scenario
TEST(IdentifiedScenario, PlantControllerModelAndName) {
  const lash::sim::Scenario base;
  const auto sc = lash::io::identified_scenario(two_mass(), base, "/data/bench log #2.csv");
  ASSERT_TRUE(sc.has_value());
  EXPECT_EQ(sc->name, "identified-bench_log__2");
  EXPECT_NE(sc->description.find("/data/bench log #2.csv"), std::string::npos) << sc->description;
  EXPECT_NE(sc->description.find("3.2 %"), std::string::npos) << sc->description;
  const auto& p = sc->plant;
  EXPECT_EQ(p.Jm, kJm);
  EXPECT_EQ(p.fm, kFm);
  EXPECT_EQ(p.K, kK);
  EXPECT_EQ(p.Js, kJs);
  EXPECT_EQ(p.N0, kN0);
  EXPECT_EQ(p.load_torque_scaling, lash::LoadTorqueScaling::physical);
  EXPECT_EQ(p.backlash.model, lash::BacklashModel::deadzone);
  EXPECT_DOUBLE_EQ(p.backlash.halfwidth(), kH);
  EXPECT_EQ(p.friction.model, lash::FrictionModel::tustin_level);
  EXPECT_EQ(p.friction.a0, kA0);
  EXPECT_EQ(p.friction.a1, kA1);
  EXPECT_EQ(p.friction.a2, kA2);
  EXPECT_EQ(p.friction.v_s, kVs);
  // The controller believes the identified plant, with the sigmoid-equivalent j0 = h / 4.
  const auto& m = sc->controller.model;
  EXPECT_EQ(m.Jm, kJm);
  EXPECT_EQ(m.K, kK);
  EXPECT_EQ(m.Js, kJs);
  EXPECT_EQ(m.N0, kN0);
  EXPECT_EQ(m.a0, kA0);
  EXPECT_EQ(m.a2, kA2);
  EXPECT_EQ(m.v_s, kVs);
  EXPECT_EQ(m.load_torque_scaling, lash::LoadTorqueScaling::physical);
  EXPECT_DOUBLE_EQ(m.j0, kH / 4);
  EXPECT_DOUBLE_EQ(sc->controller.backlash_observer.j0_hat0, kH / 4);
  // The rest is the base's.
  EXPECT_EQ(sc->controller.gains.KP1, base.controller.gains.KP1);
  EXPECT_EQ(sc->reference.period(), base.reference.period());
  EXPECT_EQ(sc->simulation.duration, base.simulation.duration);
}

TEST(IdentifiedScenario, RoundTripsThroughTomlAndSimulates) {
  lash::sim::Scenario base;
  base.simulation.duration = 1.0;
  base.simulation.sample_rate = 1000.0;
  base.sensors.torque_limit = 50.0;  // (with the paper's gains this actuator needs measured velocities)
  const auto sc = lash::io::identified_scenario(two_mass(), base, "bench.csv");
  ASSERT_TRUE(sc.has_value());
  const std::string toml = lash::io::identified_scenario_toml(*sc);
  EXPECT_EQ(toml.rfind("# Scenario of an identified actuator", 0), 0u);
  const fs::path dir = temp_dir("toml");
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.toml") << toml;
  const auto back = lash::io::load_scenario(dir / "scenario.toml");
  lash::io::validate(back);
  EXPECT_EQ(lash::io::scenario_to_json(back), lash::io::scenario_to_json(*sc));  // every key
  EXPECT_DOUBLE_EQ(back.controller.model.j0, kH / 4);
  EXPECT_DOUBLE_EQ(back.plant.backlash.halfwidth(), kH);
  const auto r = lash::sim::simulate(back);
  ASSERT_TRUE(r.ok()) << r.diverged_state;
  EXPECT_EQ(r.trajectory.size(), 1001u);
  // The dead zone is the identified one: C = K DZ(dtheta; h) on every row.
  for (std::size_t i = 0; i < r.trajectory.size(); i += 50)
    EXPECT_NEAR(r.trajectory.at(i, lash::sim::Column::C),
                kK * lash::deadzone(r.trajectory.at(i, lash::sim::Column::dtheta), kH), 1e-9);
  fs::remove_all(dir);
}

TEST(IdentifiedScenario, SubstitutionsAndUnavailableCases) {
  Identification id = two_mass(false);
  id.find("fm")->identifiable = false;
  id.find("a1")->identifiable = false;
  const auto sc = lash::io::identified_scenario(id, lash::sim::Scenario{});
  ASSERT_TRUE(sc.has_value());
  EXPECT_EQ(sc->name, "identified");
  EXPECT_EQ(sc->plant.fm, 0.0);
  EXPECT_EQ(sc->plant.friction.a1, kA0);  // no Stribeck peak
  EXPECT_NE(sc->description.find("fm not identifiable: 0"), std::string::npos) << sc->description;
  EXPECT_NE(sc->description.find("Stribeck term not identifiable"), std::string::npos) << sc->description;

  EXPECT_FALSE(lash::io::identified_scenario(rigid(), lash::sim::Scenario{}).has_value());
  EXPECT_NE(lash::io::scenario_unavailable_reason(rigid()).find("not a lash plant"), std::string::npos);
  Identification noK = two_mass(false);
  noK.find("K")->identifiable = false;
  noK.find("K")->note = "no contact in the log";
  EXPECT_FALSE(lash::io::identified_scenario(noK, lash::sim::Scenario{}).has_value());
  EXPECT_EQ(lash::io::scenario_unavailable_reason(noK), "parameter K is not identifiable (no contact in the log)");
  EXPECT_EQ(lash::io::scenario_unavailable_reason(two_mass(false)), "");
  // A base that cannot run this plant: the error names the key.
  lash::sim::Scenario slow;
  slow.simulation.sample_rate = 100.0;
  slow.controller.accel_source = lash::AccelSource::filter;  // omega_a Ts = 2 > 1
  try {
    (void)lash::io::identified_scenario(two_mass(false), slow);
    FAIL() << "expected ConfigError";
  } catch (const lash::io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("acceleration filter"), std::string::npos) << e.what();
  }
}

// --------------------------------------------------------------------------------------- Modelica
/// Component declarations "Modelica....Components.Inertia motorInertia(J = 0.002) ..." -> name ->
/// {type, modifiers}.
struct Component {
  std::string type;
  std::map<std::string, std::string> mods;
};
std::map<std::string, Component> modelica_components(const std::string& text) {
  std::map<std::string, Component> out;
  const std::regex decl(R"(Modelica\.Mechanics\.(?:Rotational|Translational)\.(?:Components|Sources)\.(\w+) (\w+)(?:\((.*)\))?(?: "[^"]*")?;)");
  const std::regex mod(R"((\w+) = (\[[^\]]*\]|[^,]+))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), decl); it != std::sregex_iterator(); ++it) {
    Component c;
    c.type = (*it)[1];
    const std::string args = (*it)[3];
    for (auto m = std::sregex_iterator(args.begin(), args.end(), mod); m != std::sregex_iterator(); ++m)
      c.mods[(*m)[1]] = (*m)[2];
    out[(*it)[2]] = c;
  }
  return out;
}
double number(const std::map<std::string, std::string>& mods, const std::string& key) {
  const auto it = mods.find(key);
  if (it == mods.end()) {
    ADD_FAILURE() << "no modifier " << key;
    return std::nan("");
  }
  return std::stod(it->second);
}
std::vector<std::vector<double>> table(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::string body = text.substr(1, text.size() - 2);
  std::stringstream rs(body);
  std::string row;
  while (std::getline(rs, row, ';')) {
    std::vector<double> r;
    std::stringstream cs(row);
    std::string cell;
    while (std::getline(cs, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

TEST(ModelicaSnippet, TwoMassNumbers) {
  const std::string mo = lash::io::modelica_snippet(two_mass(false));
  const auto c = modelica_components(mo);
  ASSERT_EQ(c.size(), 7u) << mo;
  EXPECT_EQ(c.at("motorInertia").type, "Inertia");
  expect_close(number(c.at("motorInertia").mods, "J"), kJm, "Jm");
  EXPECT_EQ(c.at("motorDamper").type, "Damper");
  expect_close(number(c.at("motorDamper").mods, "d"), kFm, "fm");
  EXPECT_EQ(c.at("link").type, "ElastoBacklash");
  expect_close(number(c.at("link").mods, "c"), kK, "c = K");
  expect_close(number(c.at("link").mods, "b"), 2 * kH, "b = 2 h");
  expect_close(number(c.at("link").mods, "phi_rel0"), -kOff, "phi_rel0 = -offset");
  EXPECT_EQ(number(c.at("link").mods, "d"), 0.0);
  EXPECT_EQ(c.at("gear").type, "IdealGear");
  expect_close(number(c.at("gear").mods, "ratio"), kN0, "ratio");
  EXPECT_EQ(c.at("loadInertia").type, "Inertia");
  expect_close(number(c.at("loadInertia").mods, "J"), kJs, "Js");
  EXPECT_EQ(c.at("housing").type, "Fixed");
  EXPECT_EQ(c.at("loadFriction").type, "BearingFriction");
  EXPECT_EQ(number(c.at("loadFriction").mods, "peak"), 1.0);
  const auto t = table(c.at("loadFriction").mods.at("tau_pos"));
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[0][0], 0.0);
  expect_close(t[0][1], kA1, "static level a1 at w = 0");
  const double k[] = {0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0};
  for (std::size_t i = 1; i < t.size(); ++i) {
    ASSERT_EQ(t[i].size(), 2u);
    expect_close(t[i][0], k[i - 1] * kVs, "w");
    expect_close(t[i][1], tustin(t[i][0]), "Tustin at w");
    EXPECT_GT(t[i][0], t[i - 1][0]);
  }
  // The chain motor -> link -> gear -> load -> friction, fm to the housing.
  for (const char* s : {"connect(flange_motor, motorInertia.flange_a);", "connect(motorInertia.flange_b, link.flange_a);",
                        "connect(link.flange_b, gear.flange_a);", "connect(gear.flange_b, loadInertia.flange_a);",
                        "connect(loadInertia.flange_b, loadFriction.flange_a);", "connect(motorDamper.flange_b, housing.flange);",
                        "model LashIdentifiedActuator", "end LashIdentifiedActuator;"})
    EXPECT_NE(mo.find(s), std::string::npos) << s;
  // The comment states units and the approximations.
  for (const char* s : {"SI units", "total play", "d = 0", "physical load-torque scaling", "Damper", "peak = 1"})
    EXPECT_NE(mo.find(s), std::string::npos) << s;
}

TEST(ModelicaSnippet, RigidRotaryAndLinear) {
  const std::string mo = lash::io::modelica_snippet(rigid());
  const auto c = modelica_components(mo);
  ASSERT_EQ(c.size(), 3u) << mo;
  expect_close(number(c.at("inertia").mods, "J"), 0.25, "J");
  expect_close(number(c.at("offsetTorque").mods, "tau_constant"), 0.05, "-offset");
  EXPECT_EQ(c.at("offsetTorque").type, "ConstantTorque");
  const auto t = table(c.at("friction").mods.at("tau_pos"));
  ASSERT_EQ(t.size(), 2u);  // no Stribeck term: w = 0 and 1 rad/s
  expect_close(t[0][1], 0.8, "a0 at w = 0");
  expect_close(t[1][0], 1.0, "w");
  expect_close(t[1][1], 0.8 + 0.12, "a0 + a2");
  EXPECT_NE(mo.find("Stribeck term (a1, v_s) not identifiable"), std::string::npos);

  const std::string lin = lash::io::modelica_snippet(rigid(true));
  const auto l = modelica_components(lin);
  EXPECT_EQ(l.at("mass").type, "Mass");
  expect_close(number(l.at("mass").mods, "m"), 0.25, "m");
  EXPECT_EQ(l.at("friction").type, "SupportFriction");
  EXPECT_TRUE(l.at("friction").mods.count("f_pos"));
  EXPECT_EQ(l.at("offsetForce").type, "ConstantForce");
  EXPECT_NE(lin.find("Modelica.Mechanics.Translational.Components.Mass mass("), std::string::npos);
}

TEST(ModelicaSnippet, MissingParameterIsAConfigError) {
  Identification id = two_mass(false);
  id.find("Js")->identifiable = false;
  try {
    (void)lash::io::modelica_snippet(id);
    FAIL();
  } catch (const lash::io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs parameter Js (not identifiable"), std::string::npos) << e.what();
  }
}

// ----------------------------------------------------------------------------------------- MuJoCo
/// A small XML reader for the snippet: elements with their attributes, comments skipped, every
/// element closed in order (a malformed document fails the test).
struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::vector<std::string> path;  ///< enclosing element names
};
std::vector<Element> parse_xml(const std::string& s) {
  std::vector<Element> out;
  std::vector<std::string> stack;
  std::size_t i = 0;
  const std::regex attr(R"re(\s*([A-Za-z_][\w.-]*)="([^"<&]*)")re");
  while ((i = s.find('<', i)) != std::string::npos) {
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t e = s.find("-->", i + 4);
      EXPECT_NE(e, std::string::npos) << "unterminated comment";
      if (e == std::string::npos) return out;
      EXPECT_EQ(s.substr(i + 4, e - i - 4).find("--"), std::string::npos) << "'--' inside a comment";
      i = e + 3;
      continue;
    }
    const std::size_t e = s.find('>', i);
    EXPECT_NE(e, std::string::npos);
    if (e == std::string::npos) return out;
    std::string tag = s.substr(i + 1, e - i - 1);
    i = e + 1;
    if (!tag.empty() && tag[0] == '/') {
      EXPECT_FALSE(stack.empty());
      if (stack.empty()) return out;
      EXPECT_EQ(tag.substr(1), stack.back()) << "mismatched close tag";
      stack.pop_back();
      continue;
    }
    const bool empty = !tag.empty() && tag.back() == '/';
    if (empty) tag.pop_back();
    Element el;
    const std::size_t sp = tag.find_first_of(" \t\n");
    el.name = tag.substr(0, sp);
    el.path = stack;
    std::string rest = sp == std::string::npos ? "" : tag.substr(sp);
    std::smatch m;
    while (std::regex_search(rest, m, attr, std::regex_constants::match_continuous)) {
      EXPECT_FALSE(el.attrs.count(m[1])) << "duplicate attribute " << m[1];
      el.attrs[m[1]] = m[2];
      rest = m.suffix();
    }
    EXPECT_TRUE(std::regex_match(rest, std::regex(R"(\s*)"))) << "unparsed text in <" << el.name << ">: " << rest;
    out.push_back(el);
    if (!empty) stack.push_back(el.name);
  }
  EXPECT_TRUE(stack.empty()) << "unclosed elements";
  return out;
}
const Element& only(const std::vector<Element>& els, const std::string& name) {
  const Element* found = nullptr;
  int count = 0;
  for (const auto& e : els)
    if (e.name == name) {
      found = &e;
      ++count;
    }
  EXPECT_EQ(count, 1) << name;
  static const Element none;
  return found ? *found : none;
}
double attr(const Element& e, const std::string& a) {
  const auto it = e.attrs.find(a);
  if (it == e.attrs.end()) {
    ADD_FAILURE() << e.name << " has no attribute " << a;
    return std::nan("");
  }
  return std::stod(it->second);
}

TEST(MujocoSnippet, TwoMassReflectedQuantities) {
  const std::string xml = lash::io::mujoco_snippet(two_mass(false));
  const auto els = parse_xml(xml);
  ASSERT_FALSE(els.empty());
  EXPECT_EQ(els.front().name, "mujoco");
  const Element& joint = only(els, "joint");
  EXPECT_EQ(joint.path, (std::vector<std::string>{"mujoco", "worldbody", "body"}));
  EXPECT_EQ(joint.attrs.at("type"), "hinge");
  EXPECT_EQ(joint.attrs.at("name"), "lash_joint");
  expect_close(attr(joint, "armature"), kJm * kN0 * kN0, "armature = Jm N0^2 = 1.8");
  expect_close(attr(joint, "damping"), kA2 + kFm * kN0 * kN0, "damping = a2 + fm N0^2 = 9.4");
  expect_close(attr(joint, "frictionloss"), kA0, "frictionloss = a0");
  EXPECT_NEAR(attr(joint, "armature"), 1.8, 1e-12);
  EXPECT_NEAR(attr(joint, "damping"), 9.4, 1e-12);
  const Element& inertial = only(els, "inertial");
  std::istringstream di(inertial.attrs.at("diaginertia"));
  double i1, i2, i3;
  di >> i1 >> i2 >> i3;
  expect_close(i3, kJs, "Js about the hinge axis z");
  EXPECT_EQ(inertial.attrs.at("pos"), "0 0 0");
  const Element& motor = only(els, "motor");
  EXPECT_EQ(motor.path, (std::vector<std::string>{"mujoco", "actuator"}));
  EXPECT_EQ(motor.attrs.at("joint"), "lash_joint");
  expect_close(attr(motor, "gear"), kN0, "gear = N0");
  for (const char* s : {"no backlash", "armature = Jm N0^2", "damping = a2 + fm N0^2", "frictionloss = a0", "Stribeck",
                        "gear * ctrl = N0 U"})
    EXPECT_NE(xml.find(s), std::string::npos) << s;
}

TEST(MujocoSnippet, RigidAxes) {
  const auto rot = parse_xml(lash::io::mujoco_snippet(rigid()));
  const Element& j = only(rot, "joint");
  EXPECT_EQ(j.attrs.at("type"), "hinge");
  EXPECT_EQ(attr(j, "armature"), 0.0);
  expect_close(attr(j, "damping"), 0.12, "a2");
  expect_close(attr(j, "frictionloss"), 0.8, "a0");
  expect_close(attr(only(rot, "motor"), "gear"), 1.0, "gear 1");
  const std::string lin_xml = lash::io::mujoco_snippet(rigid(true));
  EXPECT_NE(lin_xml.find("qfrc_applied"), std::string::npos);  // the offset is stated, not dropped
  const auto lin = parse_xml(lin_xml);
  EXPECT_EQ(only(lin, "joint").attrs.at("type"), "slide");
  expect_close(attr(only(lin, "inertial"), "mass"), 0.25, "mass = J");
  // Asymmetric friction: the means.
  Identification asym = rigid();
  asym.parameters = {est("J", "kg m^2", 0.25, 0.0), est("a0_pos", "N m", 0.8, 0.0), est("a0_neg", "N m", 0.6, 0.0),
                     est("a2_pos", "N m s/rad", 0.1, 0.0), est("a2_neg", "N m s/rad", 0.2, 0.0)};
  const auto a = parse_xml(lash::io::mujoco_snippet(asym));
  expect_close(attr(only(a, "joint"), "frictionloss"), 0.7, "mean a0");
  expect_close(attr(only(a, "joint"), "damping"), 0.15, "mean a2");
}

// ------------------------------------------------------------------------------------ curves
TEST(IdentificationCurves, FrictionAndTransmission) {
  const Identification id = two_mass(false);
  const std::vector<double> v = {-1.0, -0.05, -1e-3, 0.0, 1e-3, 0.05, 1.0};
  const auto F = lash::io::friction_curve(id, v);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_DOUBLE_EQ(F[i], tustin(v[i])) << v[i];
  const std::vector<double> x = {-0.05, -0.02, 0.0, 0.01, 0.03};
  const auto C = lash::io::transmission_curve(id, x);
  const double want[] = {-0.03 * kK, 0.0, 0.0, 0.0, 0.01 * kK};
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(C[i], want[i], 1e-9) << x[i];
  EXPECT_TRUE(lash::io::transmission_curve(rigid(), x).empty());
  const auto Fr = lash::io::friction_curve(rigid(), {0.5, -0.5});
  EXPECT_DOUBLE_EQ(Fr[0], 0.8 + 0.06);
  EXPECT_DOUBLE_EQ(Fr[1], -0.8 - 0.06);
}

// ---------------------------------------------------------------------------------- output folder
std::vector<std::vector<double>> read_csv(const fs::path& p, std::vector<std::string>& header) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  header.clear();
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

TEST(IdentificationOutputs, WritesEveryFileAndRemovesStaleOnes) {
  const fs::path dir = temp_dir("all");
  lash::io::IdentificationOutputOptions o;
  o.source = "bench.csv";
  const auto w = lash::io::write_identification_outputs(dir, two_mass(), o);
  ASSERT_EQ(w.files.size(), 9u);
  EXPECT_TRUE(w.scenario_note.empty());
  ASSERT_TRUE(w.scenario.has_value());
  for (const auto& f : w.files) EXPECT_TRUE(fs::is_regular_file(f)) << f;
  EXPECT_EQ(nlohmann::json::parse(read(dir / "identification.json")), lash::io::identification_json(two_mass(), "bench.csv"));
  EXPECT_EQ(read(dir / "model.mo"), lash::io::modelica_snippet(two_mass()));
  EXPECT_EQ(read(dir / "mujoco.xml"), lash::io::mujoco_snippet(two_mass()));
  const auto sc = lash::io::load_scenario(dir / "scenario.toml");
  EXPECT_EQ(sc.name, "identified-bench");
  EXPECT_EQ(sc.plant.K, kK);

  std::vector<std::string> h;
  const auto torque = read_csv(dir / "diagnostics/torque.csv", h);
  EXPECT_EQ(h, (std::vector<std::string>{"t", "torque_measured", "torque_predicted", "residual"}));
  ASSERT_EQ(torque.size(), 2000u);
  const auto id = two_mass();
  EXPECT_NEAR(torque[123][1], id.diagnostics.torque_measured[123], 1e-11 * 4);
  EXPECT_NEAR(torque[123][3], id.diagnostics.torque_measured[123] - id.diagnostics.torque_predicted[123], 1e-11);
  // The friction curve was not in the diagnostics: computed from the parameters over the samples' range.
  const auto fc = read_csv(dir / "diagnostics/friction_curve.csv", h);
  EXPECT_EQ(h, (std::vector<std::string>{"velocity", "friction"}));
  ASSERT_EQ(fc.size(), 801u);
  EXPECT_NEAR(fc.front()[0], -0.6, 1e-3);
  for (const auto& r : fc) EXPECT_NEAR(r[1], tustin(r[0]), 1e-10 * std::max(1.0, std::fabs(r[1])));
  const auto tc = read_csv(dir / "diagnostics/transmission_curve.csv", h);
  ASSERT_EQ(tc.size(), 801u);
  EXPECT_NEAR(tc.back()[0], 0.06, 1e-4);
  for (const auto& r : tc) EXPECT_NEAR(r[1], kK * lash::deadzone(r[0], kH), 1e-8);
  EXPECT_EQ(read_csv(dir / "diagnostics/transmission_samples.csv", h).size(), 2000u);
  EXPECT_EQ(h, (std::vector<std::string>{"deflection", "torque"}));

  // A rigid run into the same folder: no scenario, no transmission files (the old ones removed).
  const auto r = lash::io::write_identification_outputs(dir, rigid());
  EXPECT_FALSE(r.scenario.has_value());
  EXPECT_NE(r.scenario_note.find("not a lash plant"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "scenario.toml"));
  EXPECT_FALSE(fs::exists(dir / "diagnostics/transmission_curve.csv"));
  EXPECT_FALSE(fs::exists(dir / "diagnostics/transmission_samples.csv"));
  EXPECT_FALSE(fs::exists(dir / "diagnostics/torque.csv"));  // no diagnostics in rigid()
  EXPECT_TRUE(fs::exists(dir / "diagnostics/friction_curve.csv"));  // computed from a0, a2
  EXPECT_EQ(nlohmann::json::parse(read(dir / "identification.json"))["model"], "rigid");
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  fs::remove_all(dir);
}

TEST(IdentificationOutputs, NothingWrittenOnError) {
  // The folder cannot be created (a file is in the way): OutputError, nothing written.
  const fs::path base = temp_dir("err");
  fs::create_directories(base);
  std::ofstream(base / "file") << "x";
  try {
    (void)lash::io::write_identification_outputs(base / "file" / "out", two_mass());
    FAIL() << "expected OutputError";
  } catch (const lash::io::OutputError& e) {
    EXPECT_EQ(e.exit_status(), lash::io::ExitStatus::output);
  }
  // diagnostics/ is a file: the folder is refused before any file is written.
  const fs::path dir = base / "out";
  fs::create_directories(dir);
  std::ofstream(dir / "diagnostics") << "x";
  EXPECT_THROW((void)lash::io::write_identification_outputs(dir, two_mass()), lash::io::OutputError);
  EXPECT_FALSE(fs::exists(dir / "identification.json"));
  fs::remove(dir / "diagnostics");
  // One temporary cannot be created (a folder of its name is in the way): every other temporary is
  // removed and no destination is touched (the previous identification.json stays as it was).
  std::ofstream(dir / "identification.json") << "previous";
  fs::create_directories(dir / ("mujoco.xml.tmp." + std::to_string(::getpid())));
  EXPECT_THROW((void)lash::io::write_identification_outputs(dir, two_mass()), lash::io::OutputError);
  EXPECT_EQ(read(dir / "identification.json"), "previous");
  EXPECT_FALSE(fs::exists(dir / "model.mo"));
  EXPECT_FALSE(fs::exists(dir / "scenario.toml"));
  EXPECT_FALSE(fs::exists(dir / ("model.mo.tmp." + std::to_string(::getpid()))));
  EXPECT_FALSE(fs::exists(dir / ("identification.json.tmp." + std::to_string(::getpid()))));
  fs::remove_all(dir / ("mujoco.xml.tmp." + std::to_string(::getpid())));
  // Diagnostics of unequal lengths: a bug of the producer, refused before writing.
  Identification bad = two_mass();
  bad.diagnostics.torque_predicted.pop_back();
  EXPECT_THROW((void)lash::io::write_identification_outputs(dir, bad), std::invalid_argument);
  EXPECT_EQ(read(dir / "identification.json"), "previous");
  // An export that cannot be made (Jm not identified): ConfigError, nothing written.
  Identification noJm = two_mass();
  noJm.find("Jm")->identifiable = false;
  EXPECT_THROW((void)lash::io::write_identification_outputs(dir, noJm), lash::io::ConfigError);
  EXPECT_EQ(read(dir / "identification.json"), "previous");
  EXPECT_FALSE(fs::exists(dir / "model.mo"));
  fs::remove_all(base);
}

// ---------------------------------------------------------------------------------- figure script
int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return rc == -1 ? -1 : (WIFEXITED(rc) ? WEXITSTATUS(rc) : 128);
}

bool is_png(const fs::path& p) {
  const std::string s = read(p);
  return s.size() > 1000 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(IdentificationFigures, ScriptDrawsThePngs) {
  const std::string py = "/usr/bin/python3";
  if (run(py + " -c 'import numpy, matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << py << " cannot import numpy and matplotlib";
  const auto script = lash::io::identification_figure_script_path();
  ASSERT_TRUE(script.has_value());
  EXPECT_EQ(fs::canonical(*script), fs::canonical(fs::path(LASH_SOURCE_DIR) / "python/lash_identify_figures.py"));
  const fs::path dir = temp_dir("fig");
  lash::io::IdentificationOutputOptions o;
  o.source = "bench.csv";
  (void)lash::io::write_identification_outputs(dir, two_mass(), o);
  const std::string cmd = py + " '" + script->string() + "' --dir '" + dir.string() + "' >'" + (dir / "log.txt").string() + "' 2>&1";
  ASSERT_EQ(run(cmd), 0) << read(dir / "log.txt");
  for (const char* f : {"torque_fit.png", "friction.png", "transmission.png", "residual_histogram.png"})
    EXPECT_TRUE(is_png(dir / "figures" / f)) << f << "\n" << read(dir / "log.txt");
  // A rigid identification with no torque series: only the friction figure; the others removed.
  (void)lash::io::write_identification_outputs(dir, rigid());
  ASSERT_EQ(run(cmd), 0) << read(dir / "log.txt");
  EXPECT_TRUE(is_png(dir / "figures/friction.png"));
  EXPECT_FALSE(fs::exists(dir / "figures/transmission.png"));
  EXPECT_FALSE(fs::exists(dir / "figures/torque_fit.png"));
  // Bad input: exit 2, nothing written.
  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  EXPECT_EQ(run(py + " '" + script->string() + "' --dir '" + empty.string() + "' >/dev/null 2>&1"), 2);
  EXPECT_FALSE(fs::exists(empty / "figures"));
  fs::remove_all(dir);
}

}  // namespace
