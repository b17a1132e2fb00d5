// Scenario TOML loader: round trip of every key, presets and their order, --set overrides, and one
// test per class of invalid input (each asserting the message names the key path and the value).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>

#include "lash/control/presets.hpp"
#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"

using lash::io::ConfigError;
using lash::io::Override;
using lash::io::parse_scenario;
using lash::io::parse_scenario_file;
namespace fs = std::filesystem;

namespace {

/// The message of the ConfigError thrown by `f` ("" when nothing is thrown).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string error_of_text(const std::string& text) {
  return error_of([&] { parse_scenario(text, "test.toml"); });
}

/// A scenario where every field differs from its default and is still valid.
lash::sim::Scenario every_field_changed() {
  lash::sim::Scenario s;
  s.name = "round-trip";
  s.description = "every key \"changed\"";
  auto& p = s.plant;
  p.Jm = 0.002; p.fm = 0.001; p.Js = 5.5; p.K = 2.5; p.N0 = 40;
  p.load_torque_scaling = lash::LoadTorqueScaling::physical;
  p.friction.model = lash::FrictionModel::tustin_gauss;
  p.friction.a0 = 7; p.friction.a1 = 9.5; p.friction.a2 = 12; p.friction.v_s = 0.2; p.friction.eps = 2e-3;
  p.friction.stick_band = 1e-3; p.friction.G = 14; p.friction.lambda = 2;
  p.friction.sigma0 = 2e4; p.friction.sigma1 = 150; p.friction.v_d = 0.05; p.friction.z_update = lash::BristleUpdate::exact;
  p.backlash.model = lash::BacklashModel::deadzone; p.backlash.j0 = 0.2;
  p.backlash.deadzone_halfwidth = lash::DeadzoneHalfwidth::four_j0;
  p.backlash.smooth_eps = 0.02; p.backlash.damping = 0.05;
  auto& c = s.controller;
  c.mode = lash::ControllerMode::pure_pd;
  c.outer_loop_sign = 1;
  c.accel_source = lash::AccelSource::filter;
  c.model.Jm = 0.003; c.model.fm = 0.002; c.model.Js = 6.5; c.model.K = 1.5; c.model.N0 = 41; c.model.a0 = 6;
  c.model.a2 = 11; c.model.G = 13; c.model.v_s = 0.3; c.model.j0 = 0.25;
  c.model.load_torque_scaling = lash::LoadTorqueScaling::physical;
  c.gains = {1.5, 0.25, 2.5, 0.125, 0.75};
  c.friction_observer.k0 = 0.5; c.friction_observer.lambda = 3; c.friction_observer.mu_nominal = lash::MuNominal::printed;
  c.friction_observer.mu_hat0 = 0.1; c.friction_observer.eps = 5e-3;
  auto& b = c.backlash_observer;
  b.variant = lash::J0ObserverVariant::B; b.k2 = 0.03; b.k3 = 0.5; b.j0_hat0 = 0.15; b.c_mode = lash::CMode::oracle;
  b.j0_min = 2e-3; b.projection = true; b.j0_lower = 0.01; b.j0_upper = 0.9; b.sigma = 0.5; b.j0_nominal = 0.07; b.sigma_band = 0.02;
  b.form = lash::J0Form::integral;  // excludes regressor = true (validate()): RoundTripOfEveryKey covers it apart
  auto& cp = s.compensation;  // [compensation] (lash/compensators/compensation_params.hpp): needs sample_rate > 0
  cp.friction = lash::FrictionCompensation::integral;
  cp.backlash = lash::BacklashCompensation::none;
  cp.integral.ki = 4.0; cp.integral.limit = 30.0; cp.integral.dead_band = 1e-4;
  c.filters.omega_f = 150; c.filters.zeta = 0.8; c.filters.omega_a = 300;
  auto& r = s.reference;
  r.kind = lash::ReferenceKind::step; r.amplitude = 0.3; r.frequency = 0.2; r.phase = 0.4; r.offset = 0.05; r.t0 = 1.5;
  auto& x = r.excitation;  // [reference.excitation] (lash/control/excitation.hpp)
  x.max_excursion = 0.8; x.acceleration = 1.0; x.rest = 0.25;
  x.reversal_cycles = 2; x.reversal_amplitude = 0.03; x.reversal_velocity = 0.03;
  x.plateau_count = 4; x.plateau_v_min = 0.03; x.plateau_v_max = 0.6; x.plateau_hold = 1.0;
  x.multisine_periods = 2; x.multisine_period = 4.0; x.multisine_f_min = 0.25; x.multisine_f_max = 5.0;
  x.multisine_rms_velocity = 0.04; x.multisine_fade = 0.5;
  s.initial.theta_s = -0.5; s.initial.dtheta_s = 0.01; s.initial.theta_e = -29.0; s.initial.dtheta_e = 0.02;
  s.initial.mu = 0.03;
  auto& m = s.simulation;
  m.duration = 3.0; m.dt = 2e-4; m.sample_rate = 500; m.decimation = 5; m.integrator = lash::sim::Integrator::dopri5;
  m.rtol = 1e-7; m.atol = 1e-8;
  m.max_position = 1e3; m.max_velocity = 1e5; m.max_state = 1e8;
  auto& se = s.sensors;  // [sensors] (lash/sim/sensors.hpp); bandwidths stable at 500 Hz
  se.motor.counts_per_rev = 4096; se.motor.noise_std = 1e-4; se.load.counts_per_rev = 65536;
  se.load.noise_std = 2e-5; se.delay_samples = 2; se.seed = 7; se.torque_limit = 90; se.realtime = true;
  se.motor_filter_bandwidth = 200; se.load_filter_bandwidth = 150;
  se.standstill.mode = lash::sim::StandstillChoice::hysteresis; se.standstill.velocity_band = 0.02;
  se.standstill.band_factor = 1.5; se.standstill.position_hysteresis = 3;
  // [compensation]: the drive-firmware methods (the kinds and integral action are set above)
  cp.feedforward.source = lash::FeedforwardSource::measured; cp.feedforward.shape = lash::FeedforwardShape::tanh;
  cp.feedforward.v_db = 0.02; cp.feedforward.Fc = 7.0; cp.feedforward.Fc_neg = 6.0; cp.feedforward.Fs = 9.0;
  cp.feedforward.v_s = 0.2; cp.feedforward.viscous = 12.0; cp.feedforward.rate_limit = 500.0;
  cp.karnopp.dv = 0.02; cp.karnopp.Fc = 7.5; cp.karnopp.Fs = 10.0; cp.karnopp.v_s = 0.05; cp.karnopp.sigma2 = 15.0;
  cp.dob.g = 4.0; cp.dob.inertia = lash::DobInertia::motor; cp.dob.order = 2;
  // LuGre observer and Friedland-Park observer
  auto& lg = cp.lugre;
  lg.sigma0 = 2e4; lg.sigma1 = 100.0; lg.v_d = 0.05; lg.sigma2 = 12.0; lg.Fc = 7.0; lg.Fs = 9.0; lg.v_s = 0.08;
  lg.k = 1e-3;
  auto& fp = cp.friedland_park;
  fp.k = 20.0; fp.mu = 1.5; fp.eps = 2e-3; fp.a_hat0 = 1.0;
  // backlash inverses
  cp.inverse.gap = 0.3; cp.inverse.hysteresis = 0.2; cp.smooth_inverse.gap = 0.35; cp.smooth_inverse.kappa = 3.0;
  return s;
}

/// Every leaf of `a` that equals the same leaf of `b` (paths), to prove a test changed every key.
void unchanged_leaves(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                      std::vector<std::string>& out) {
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      unchanged_leaves(it.value(), b.at(it.key()), path.empty() ? it.key() : path + "." + it.key(), out);
  } else if (a == b) {
    out.push_back(path);
  }
}

}  // namespace

// ------------------------------------------------------------------ round trip and defaults
TEST(ScenarioIo, RoundTripOfEveryKey) {
  const auto s = every_field_changed();
  const auto original = lash::io::scenario_to_json(s);

  // The test really changes every key.
  std::vector<std::string> same;
  unchanged_leaves(original, lash::io::scenario_to_json(lash::sim::Scenario{}), "", same);
  // The one key that cannot change together with the others: the regressor multiplies the rate of
  // (38), so it is invalid with form = integral. The rate form with the regressor on round-trips too.
  EXPECT_EQ(same, std::vector<std::string>{"controller.backlash_observer.regressor"});
  {
    auto r = s;
    r.controller.backlash_observer.form = lash::J0Form::rate;
    r.controller.backlash_observer.regressor = true;
    const auto json = lash::io::scenario_to_json(r);
    EXPECT_EQ(lash::io::scenario_to_json(parse_scenario(lash::io::scenario_to_toml(r), "regressor.toml")), json);
  }

  const std::string text = lash::io::scenario_to_toml(s);
  // Every key path of the format appears in the written file (runs and preset are file-level keys).
  for (const auto& k : lash::io::known_keys()) {
    if (k == "preset" || k.rfind("runs", 0) == 0) continue;
    const auto leaf = k.substr(k.rfind('.') == std::string::npos ? 0 : k.rfind('.') + 1);
    EXPECT_NE(text.find(leaf + " = "), std::string::npos) << k;
  }
  const auto back = parse_scenario(text, "roundtrip.toml");
  EXPECT_EQ(lash::io::scenario_to_json(back), original) << text;
  // ... whichever preset is given: every key is explicit.
  const auto back_literal = parse_scenario(text, "roundtrip.toml", std::string("paper_literal"));
  EXPECT_EQ(lash::io::scenario_to_json(back_literal), original);
}

TEST(ScenarioIo, EmptyFileGivesStructDefaultsWithDefaultPreset) {
  const auto s = parse_scenario("", "<empty>");
  const lash::sim::Scenario d;
  EXPECT_EQ(lash::io::scenario_to_json(s).dump(), lash::io::scenario_to_json(d).dump());
  EXPECT_EQ(s.controller.outer_loop_sign, -1.0);
}

TEST(ScenarioIo, IntegersAcceptedWhereFloatsExpected) {
  const auto s = parse_scenario("[plant]\nJs = 7\nK = 2\n[simulation]\ndecimation = 4\n", "t");
  EXPECT_DOUBLE_EQ(s.plant.Js, 7.0);
  EXPECT_DOUBLE_EQ(s.plant.K, 2.0);
  EXPECT_EQ(s.simulation.decimation, 4);
}

TEST(ScenarioIo, EnumSpellings) {
  const auto s = parse_scenario(
      "[plant.backlash]\nmodel = \"deadzone\"\ndeadzone_halfwidth = \"4j0\"\n"
      "[controller.backlash_observer]\nc_mode = \"true\"\nvariant = \"B\"\n"
      "[simulation]\nintegrator = \"euler\"\n",
      "t");
  EXPECT_EQ(s.plant.backlash.model, lash::BacklashModel::deadzone);
  EXPECT_EQ(s.plant.backlash.deadzone_halfwidth, lash::DeadzoneHalfwidth::four_j0);
  EXPECT_EQ(s.controller.backlash_observer.c_mode, lash::CMode::oracle);
  EXPECT_EQ(s.controller.backlash_observer.variant, lash::J0ObserverVariant::B);
  EXPECT_EQ(s.simulation.integrator, lash::sim::Integrator::euler);
}

TEST(ScenarioIo, NominalModelDefaultsToThePlantAsRead) {
  const auto s = parse_scenario("[plant]\nJs = 5.0\nK = 3\n[plant.backlash]\nj0 = 0.3\n[controller.model]\nK = 2.5\n", "t");
  EXPECT_DOUBLE_EQ(s.controller.model.Js, 5.0);   // from the plant
  EXPECT_DOUBLE_EQ(s.controller.model.j0, 0.3);   // from the plant
  EXPECT_DOUBLE_EQ(s.controller.model.K, 2.5);    // explicit override
}

TEST(ScenarioIo, InitialThetaEIsOptional) {
  EXPECT_FALSE(parse_scenario("", "t").initial.theta_e.has_value());
  const auto s = parse_scenario("[initial]\ntheta_e = -3\n", "t");
  ASSERT_TRUE(s.initial.theta_e.has_value());
  EXPECT_DOUBLE_EQ(*s.initial.theta_e, -3.0);
}

// ------------------------------------------------------------------ presets
TEST(ScenarioIo, PresetsFollowSpecSection9) {
  lash::PlantParams<double> p;
  lash::ControllerParams<double> c;
  ASSERT_TRUE(lash::apply_preset("paper_literal", p, c));
  EXPECT_EQ(c.outer_loop_sign, 1.0);
  EXPECT_EQ(c.friction_observer.mu_nominal, lash::MuNominal::printed);
  EXPECT_EQ(p.load_torque_scaling, lash::LoadTorqueScaling::paper);
  ASSERT_TRUE(lash::apply_preset("physical", p, c));
  EXPECT_EQ(c.outer_loop_sign, -1.0);
  EXPECT_EQ(p.load_torque_scaling, lash::LoadTorqueScaling::physical);
  EXPECT_EQ(c.model.load_torque_scaling, lash::LoadTorqueScaling::physical);
  EXPECT_EQ(c.friction_observer.mu_nominal, lash::MuNominal::consistent);
  ASSERT_TRUE(lash::apply_preset("paper_corrected", p, c));
  EXPECT_EQ(p.load_torque_scaling, lash::LoadTorqueScaling::paper);
  EXPECT_FALSE(lash::apply_preset("nonsense", p, c));
}

TEST(ScenarioIo, PresetOrderDefaultsThenPresetThenFileThenCaller) {
  // The file's preset applies, then its keys win over the preset.
  auto f = parse_scenario_file("preset = \"paper_literal\"\n", "t");
  EXPECT_EQ(f.preset, "paper_literal");
  EXPECT_EQ(f.scenario.controller.outer_loop_sign, 1.0);
  f = parse_scenario_file("preset = \"paper_literal\"\n[controller]\nouter_loop_sign = -1\n", "t");
  EXPECT_EQ(f.scenario.controller.outer_loop_sign, -1.0);
  EXPECT_EQ(f.scenario.controller.friction_observer.mu_nominal, lash::MuNominal::printed);
  // The caller's preset (CLI --preset) overrides the file's preset key.
  f = parse_scenario_file("preset = \"paper_literal\"\n", "t", std::string("physical"));
  EXPECT_EQ(f.preset, "physical");
  EXPECT_EQ(f.scenario.controller.outer_loop_sign, -1.0);
  EXPECT_EQ(f.scenario.plant.load_torque_scaling, lash::LoadTorqueScaling::physical);
  EXPECT_EQ(f.scenario.controller.model.load_torque_scaling, lash::LoadTorqueScaling::physical);
}

TEST(ScenarioIo, UnknownPreset) {
  const auto m = error_of_text("preset = \"paper_literl\"\n");
  EXPECT_NE(m.find("preset"), std::string::npos) << m;
  EXPECT_NE(m.find("\"paper_literl\""), std::string::npos) << m;
  const auto m2 = error_of([] { parse_scenario("", "t", std::string("fast")); });
  EXPECT_NE(m2.find("--preset"), std::string::npos) << m2;
  EXPECT_NE(m2.find("\"fast\""), std::string::npos) << m2;
}

// ------------------------------------------------------------------ runs
TEST(ScenarioIo, Runs) {
  auto f = parse_scenario_file("", "t");
  EXPECT_TRUE(f.runs.baseline && f.runs.compensated);
  EXPECT_EQ(f.runs.baseline_mode, lash::ControllerMode::observers_off);
  f = parse_scenario_file("runs = [\"compensated\"]\n", "t");
  EXPECT_FALSE(f.runs.baseline);
  EXPECT_TRUE(f.runs.compensated);
  f = parse_scenario_file("[runs]\nbaseline_mode = \"pure_pd\"\n", "t");
  const auto runs = lash::io::expand_runs(f);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].name, "baseline");
  EXPECT_EQ(runs[0].scenario.controller.mode, lash::ControllerMode::pure_pd);
  EXPECT_EQ(runs[1].scenario.controller.mode, lash::ControllerMode::compensated);
  // The brief forms: a mode for the baseline, in the table or next to the array.
  f = parse_scenario_file("[runs]\nbaseline = \"pure_pd\"\n", "t");
  EXPECT_TRUE(f.runs.baseline);
  EXPECT_EQ(f.runs.baseline_mode, lash::ControllerMode::pure_pd);
  f = parse_scenario_file("runs = [\"baseline\"]\nbaseline = \"pure_pd\"\n", "t");
  EXPECT_TRUE(f.runs.baseline);
  EXPECT_FALSE(f.runs.compensated);
  EXPECT_EQ(f.runs.baseline_mode, lash::ControllerMode::pure_pd);
  EXPECT_NE(error_of_text("baseline = \"pd\"\n").find("baseline: expected one of"), std::string::npos);
  auto m = error_of_text("runs = [\"before\"]\n");
  EXPECT_NE(m.find("runs"), std::string::npos);
  EXPECT_NE(m.find("\"before\""), std::string::npos) << m;
  m = error_of_text("[runs]\nbaseline_mode = \"compensated\"\n");
  EXPECT_NE(m.find("runs.baseline_mode"), std::string::npos) << m;
}

// ------------------------------------------------------------------ --set overrides
TEST(ScenarioIo, OverridesUseTheSameKeyTable) {
  const std::vector<Override> o = {lash::io::parse_override("plant.K=3"),
                                   lash::io::parse_override("plant.friction.model=tustin_gauss"),
                                   lash::io::parse_override("controller.backlash_observer.projection=true"),
                                   lash::io::parse_override("simulation.duration=2"),
                                   lash::io::parse_override("initial.theta_s=-.5")};
  const auto f = parse_scenario_file("[plant]\nK = 1\n", "t", std::nullopt, o);
  EXPECT_DOUBLE_EQ(f.scenario.plant.K, 3.0);
  EXPECT_DOUBLE_EQ(f.scenario.controller.model.K, 3.0);
  EXPECT_EQ(f.scenario.plant.friction.model, lash::FrictionModel::tustin_gauss);
  EXPECT_TRUE(f.scenario.controller.backlash_observer.projection);
  EXPECT_DOUBLE_EQ(f.scenario.simulation.duration, 2.0);
  EXPECT_DOUBLE_EQ(f.scenario.initial.theta_s, -0.5);

  auto m = error_of([] { parse_scenario_file("", "t", std::nullopt, {lash::io::parse_override("plant.Js=abc")}); });
  EXPECT_EQ(m, "plant.Js: expected a number (got string \"abc\")");
  m = error_of([] { parse_scenario_file("", "t", std::nullopt, {lash::io::parse_override("plant.jz=1")}); });
  EXPECT_NE(m.find("plant.jz: unknown key"), std::string::npos) << m;
  m = error_of([] { parse_scenario_file("", "t", std::nullopt, {lash::io::parse_override("plant.K=-2")}); });
  EXPECT_EQ(m, "plant.K: must be finite and > 0 (got -2)");
  m = error_of([] { lash::io::parse_override("plant.K"); });
  EXPECT_NE(m.find("--set"), std::string::npos) << m;
  EXPECT_NE(m.find("plant.K"), std::string::npos) << m;
}

// ------------------------------------------------------------------ invalid parameters
struct BadValue {
  const char* text;
  const char* key;
  const char* value;
};

void PrintTo(const BadValue& b, std::ostream* os) { *os << "key " << b.key; }

class InvalidParameter : public ::testing::TestWithParam<BadValue> {};

/// Test names from the key path: "plant_backlash_j0_2" (index keeps them unique).
std::string bad_value_name(const ::testing::TestParamInfo<BadValue>& info) {
  std::string n;
  for (const char* c = info.param.key; *c && *c != ':' && *c != ' '; ++c) n += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
  return n + "_" + std::to_string(info.index);
}

TEST_P(InvalidParameter, MessageNamesKeyAndValue) {
  const auto& b = GetParam();
  const std::string m = error_of_text(b.text);
  ASSERT_FALSE(m.empty()) << "no error for: " << b.text;
  EXPECT_EQ(m.rfind(b.key, 0), 0u) << m;  // the message starts with the key path
  EXPECT_NE(m.find(b.value), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(
    OutOfRange, InvalidParameter,
    ::testing::Values(BadValue{"[plant]\nJs = 0\n", "plant.Js:", "got 0"},
                      BadValue{"[plant]\nJs = -7.5\n", "plant.Js:", "got -7.5"},
                      BadValue{"[plant]\nJm = -0.001\n", "plant.Jm:", "got -0.001"},
                      BadValue{"[plant]\nK = 0\n", "plant.K:", "got 0"},
                      BadValue{"[plant]\nK = -1\n", "plant.K:", "got -1"},
                      BadValue{"[plant]\nN0 = 0\n", "plant.N0:", "got 0"},
                      BadValue{"[plant]\nN0 = nan\n", "plant.N0:", "got nan"},
                      BadValue{"[plant.backlash]\nj0 = 0\n", "plant.backlash.j0:", "got 0"},
                      BadValue{"[plant.backlash]\nj0 = -0.1\n", "plant.backlash.j0:", "got -0.1"},
                      BadValue{"[simulation]\ndt = 0\n", "simulation.dt:", "got 0"},
                      BadValue{"[simulation]\ndt = -1e-4\n", "simulation.dt:", "got -0.0001"},
                      BadValue{"[simulation]\ndt = 1e-4\nsample_rate = 3000\n", "simulation.sample_rate:", "got 3000"},
                      BadValue{"[simulation]\ndt = 1e-4\nsample_rate = 20000\n", "simulation.sample_rate:", "got 20000"},
                      BadValue{"[simulation]\ndecimation = 0\n", "simulation.decimation:", "got 0"},
                      BadValue{"[controller]\nouter_loop_sign = 0.5\n", "controller.outer_loop_sign:", "got 0.5"},
                      BadValue{"[controller.model]\nJs = -1\n", "controller.model.Js:", "got -1"},
                      BadValue{"[controller.backlash_observer]\nj0_hat0 = 0\n", "controller.backlash_observer.j0_hat0:", "got 0"},
                      BadValue{"[plant.friction]\nv_s = 0\n", "plant.friction.v_s:", "got 0"},
                      BadValue{"[reference]\nfrequency = 0\n", "reference.frequency:", "got 0"}), bad_value_name);

INSTANTIATE_TEST_SUITE_P(
    WrongType, InvalidParameter,
    ::testing::Values(BadValue{"[plant]\nJs = \"abc\"\n", "plant.Js: expected a number", "(got string \"abc\")"},
                      BadValue{"[plant]\nK = true\n", "plant.K: expected a number", "got boolean true"},
                      BadValue{"[simulation]\ndecimation = 2.5\n", "simulation.decimation: expected an integer", "got float 2.5"},
                      BadValue{"[controller.backlash_observer]\nprojection = 1\n",
                               "controller.backlash_observer.projection: expected true or false", "got integer 1"},
                      BadValue{"name = 3\n", "name: expected a string", "got integer 3"},
                      BadValue{"plant = 3\n", "plant: expected a table", "got integer 3"},
                      BadValue{"[plant]\nfriction = [1, 2]\n", "plant.friction: expected a table", "got array [ 1, 2 ]"}), bad_value_name);

INSTANTIATE_TEST_SUITE_P(
    UnknownEnum, InvalidParameter,
    ::testing::Values(BadValue{"[plant.friction]\nmodel = \"coulomb\"\n", "plant.friction.model:", "got string \"coulomb\""},
                      BadValue{"[plant.backlash]\ndeadzone_halfwidth = \"2j0\"\n", "plant.backlash.deadzone_halfwidth:",
                               "\"2j0\""},
                      BadValue{"[controller]\nmode = \"pd\"\n", "controller.mode:", "\"pd\""},
                      BadValue{"[controller.backlash_observer]\nc_mode = \"oracle\"\n",
                               "controller.backlash_observer.c_mode:", "\"oracle\""},
                      BadValue{"[simulation]\nintegrator = \"rk45\"\n", "simulation.integrator:", "\"rk45\""}), bad_value_name);

INSTANTIATE_TEST_SUITE_P(
    UnknownKey, InvalidParameter,
    ::testing::Values(BadValue{"[plant.backlash]\njo = 0.2\n", "plant.backlash.jo: unknown key", "got 0.2"},
                      BadValue{"[plantt]\nK = 1\n", "plantt: unknown key (did you mean plant?)", "table"},
                      BadValue{"[plant]\nk2 = 0.1\n", "plant.k2: unknown key", "got 0.1"},
                      BadValue{"titel = \"x\"\n", "titel: unknown key", "\"x\""}), bad_value_name);

TEST(ScenarioIo, UnknownKeySuggestsClosestKey) {
  auto m = error_of_text("[plant.backlash]\njo = 0.2\n");
  EXPECT_EQ(m, "plant.backlash.jo: unknown key (did you mean plant.backlash.j0?) (got 0.2)");
  // A key that exists only at another level points there.
  m = error_of_text("[plant]\nKP1 = 3\n");
  EXPECT_NE(m.find("did you mean controller.gains.KP1?"), std::string::npos) << m;
}

TEST(ScenarioIo, UnknownEnumListsTheChoices) {
  const auto m = error_of_text("[plant.friction]\nmodel = \"coulomb\"\n");
  EXPECT_EQ(m,
            "plant.friction.model: expected one of \"tustin_level\", \"tustin_excess\", \"tustin_gauss\", "
            "\"paper_dynamic\", \"lugre\", \"dahl\" (got string \"coulomb\")");
}

TEST(ScenarioIo, BadScenarioName) {
  const auto m = error_of_text("name = \"a/b\"\n");
  EXPECT_EQ(m.rfind("name:", 0), 0u) << m;
  EXPECT_NE(m.find("\"a/b\""), std::string::npos) << m;
}

TEST(ScenarioIo, SyntaxErrorHasLineAndColumn) {
  const auto m = error_of_text("[plant]\nJs = 7.5\nK = = 1\n");
  EXPECT_EQ(m.rfind("test.toml:3:", 0), 0u) << m;
  EXPECT_NE(m.find("TOML syntax error"), std::string::npos) << m;
}

TEST(ScenarioIo, MissingFile) {
  const fs::path p = fs::temp_directory_path() / "lash-no-such-dir" / "missing.toml";
  const auto m = error_of([&] { lash::io::load_scenario(p); });
  EXPECT_EQ(m.rfind("scenario file: cannot read (" + p.string(), 0), 0u) << m;
}

TEST(ScenarioIo, DirectoryIsNotAFile) {
  const auto m = error_of([] { lash::io::load_scenario(fs::temp_directory_path()); });
  EXPECT_NE(m.find("scenario file: cannot read"), std::string::npos) << m;
  EXPECT_NE(m.find(fs::temp_directory_path().string()), std::string::npos) << m;
}

TEST(ScenarioIo, LoadFromDiskAndDefaultNameIsTheStem) {
  const fs::path p = fs::temp_directory_path() / ("lash-io-test-" + std::to_string(::getpid()) + ".toml");
  {
    std::ofstream(p) << "[plant]\nK = 2\n";
  }
  const auto f = lash::io::load_scenario_file(p);
  fs::remove(p);
  EXPECT_EQ(f.scenario.name, p.stem().string());
  EXPECT_DOUBLE_EQ(f.scenario.plant.K, 2.0);
}

// ------------------------------------------------------------------ shipped scenarios
TEST(ShippedScenarios, PaperSimulationMatchesSpec71) {
  const auto f = lash::io::load_scenario_file(fs::path(LASH_SCENARIO_DIR) / "paper-simulation.toml");
  const auto& s = f.scenario;
  EXPECT_EQ(s.name, "paper-simulation");
  EXPECT_EQ(f.preset, "paper_corrected");
  EXPECT_DOUBLE_EQ(s.controller.gains.KP1, 15);
  EXPECT_DOUBLE_EQ(s.controller.gains.KD1, 0.5);
  EXPECT_DOUBLE_EQ(s.controller.gains.KP2, 15);
  EXPECT_DOUBLE_EQ(s.controller.gains.KD2, 0.3);
  EXPECT_DOUBLE_EQ(s.plant.K, 1);
  EXPECT_DOUBLE_EQ(s.plant.Jm, 0.000972);
  EXPECT_DOUBLE_EQ(s.plant.fm, 0.00043);
  EXPECT_DOUBLE_EQ(s.plant.Js, 7.5);
  EXPECT_DOUBLE_EQ(s.plant.N0, 59);
  EXPECT_DOUBLE_EQ(s.plant.backlash.j0, 0.1);
  EXPECT_DOUBLE_EQ(s.controller.backlash_observer.k2, 0.01);
  EXPECT_EQ(s.reference.kind, lash::ReferenceKind::sine);
  EXPECT_DOUBLE_EQ(s.reference.amplitude, 0.5);
  EXPECT_DOUBLE_EQ(s.reference.frequency, 0.1);
  EXPECT_DOUBLE_EQ(s.simulation.duration, 50);
  EXPECT_DOUBLE_EQ(s.simulation.dt, 1e-4);
  EXPECT_EQ(s.simulation.decimation, 10);
  EXPECT_EQ(s.controller.outer_loop_sign, -1.0);
}

TEST(ShippedScenarios, PaperExperimentMatchesSpec72) {
  const auto s = lash::io::load_scenario(fs::path(LASH_SCENARIO_DIR) / "paper-experiment.toml");
  EXPECT_EQ(s.name, "paper-experiment");
  EXPECT_DOUBLE_EQ(s.controller.gains.KP1, 1);
  EXPECT_DOUBLE_EQ(s.controller.gains.KD1, 0.01);
  EXPECT_DOUBLE_EQ(s.controller.gains.KP2, 10);
  EXPECT_DOUBLE_EQ(s.controller.gains.KD2, 5);
  EXPECT_DOUBLE_EQ(s.plant.K, 2);
  EXPECT_DOUBLE_EQ(s.controller.model.K, 2);
  EXPECT_DOUBLE_EQ(s.plant.backlash.j0, 0.48);
  EXPECT_DOUBLE_EQ(s.controller.backlash_observer.k2, 0.02);
  EXPECT_DOUBLE_EQ(s.controller.backlash_observer.j0_hat0, 0.24);
  EXPECT_EQ(s.reference.kind, lash::ReferenceKind::step);
  EXPECT_DOUBLE_EQ(s.initial.theta_s, -1.5707963267948966);
  EXPECT_DOUBLE_EQ(s.simulation.duration, 20);
}

TEST(ShippedScenarios, PresetFromTheCommandLineIsNotUndoneByTheFile) {
  for (const char* f : {"paper-simulation.toml", "paper-experiment.toml"}) {
    const auto s = lash::io::load_scenario(fs::path(LASH_SCENARIO_DIR) / f, std::string("paper_literal"));
    EXPECT_EQ(s.controller.outer_loop_sign, 1.0) << f;
    EXPECT_EQ(s.controller.friction_observer.mu_nominal, lash::MuNominal::printed) << f;
    const auto p = lash::io::load_scenario(fs::path(LASH_SCENARIO_DIR) / f, std::string("physical"));
    EXPECT_EQ(p.plant.load_torque_scaling, lash::LoadTorqueScaling::physical) << f;
  }
}

TEST(ShippedScenarios, EveryShippedFileLoads) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(LASH_SCENARIO_DIR)) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    EXPECT_NO_THROW(lash::io::load_scenario(e.path())) << e.path();
    EXPECT_EQ(lash::io::load_scenario(e.path()).name, e.path().stem().string());
  }
  EXPECT_GE(n, 2);
}
