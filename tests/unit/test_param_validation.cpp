// One test per invalid parameter: Scenario::validate() names the field by its full key path and
// the offending value, and the io layer turns it into the same message as an exception.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"
#include "lash/sim/scenario.hpp"

namespace {

struct BadCase {
  const char* key;          ///< expected key path in the message
  double value;             ///< expected value in the message
  std::function<void(lash::sim::Scenario&)> spoil;
};

const double kNan = std::numeric_limits<double>::quiet_NaN();

class InvalidParameter : public ::testing::TestWithParam<BadCase> {};

TEST_P(InvalidParameter, MessageNamesKeyAndValue) {
  const BadCase& c = GetParam();
  lash::sim::Scenario sc;
  ASSERT_TRUE(sc.validate().ok());
  ASSERT_NO_THROW(lash::io::validate(sc));
  c.spoil(sc);
  const lash::ParamError pe = sc.validate();
  ASSERT_FALSE(pe.ok()) << c.key;
  EXPECT_STREQ(pe.field, c.key);
  if (std::isfinite(c.value)) EXPECT_EQ(pe.value, c.value);
  else EXPECT_TRUE(std::isnan(pe.value));
  try {
    lash::io::validate(sc);
    FAIL() << "no error for " << c.key;
  } catch (const lash::io::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(std::string(c.key) + ": ", 0), 0u) << msg;
    EXPECT_EQ(e.key(), c.key);
    EXPECT_EQ(e.exit_status(), lash::io::ExitStatus::bad_input);
    if (std::isfinite(c.value)) EXPECT_NE(msg.find("(got " + lash::io::format_number(c.value) + ")"), std::string::npos) << msg;
    else EXPECT_NE(msg.find("(got nan)"), std::string::npos) << msg;
    char buf[lash::ParamError::kMessageSize];
    pe.format(buf, sizeof buf);
    EXPECT_EQ(msg, buf);  // one formatter
  }
}

using S = lash::sim::Scenario;
INSTANTIATE_TEST_SUITE_P(
    EveryField, InvalidParameter,
    ::testing::Values(
        BadCase{"plant.Jm", 0.0, [](S& s) { s.plant.Jm = 0.0; }},
        BadCase{"plant.Jm", -1e-3, [](S& s) { s.plant.Jm = -1e-3; }},
        BadCase{"plant.fm", -0.1, [](S& s) { s.plant.fm = -0.1; }},
        BadCase{"plant.Js", -7.5, [](S& s) { s.plant.Js = -7.5; }},
        BadCase{"plant.K", 0.0, [](S& s) { s.plant.K = 0.0; }},
        BadCase{"plant.N0", kNan, [](S& s) { s.plant.N0 = kNan; }},
        BadCase{"plant.friction.a0", -8.0, [](S& s) { s.plant.friction.a0 = -8.0; }},
        BadCase{"plant.friction.a1", -1.0, [](S& s) { s.plant.friction.a1 = -1.0; }},
        BadCase{"plant.friction.a2", -16.0, [](S& s) { s.plant.friction.a2 = -16.0; }},
        BadCase{"plant.friction.v_s", 0.0, [](S& s) { s.plant.friction.v_s = 0.0; }},
        BadCase{"plant.friction.eps", -1e-3, [](S& s) { s.plant.friction.eps = -1e-3; }},
        BadCase{"plant.friction.stick_band", -1.0, [](S& s) { s.plant.friction.stick_band = -1.0; }},
        BadCase{"plant.friction.G", 0.0, [](S& s) { s.plant.friction.G = 0.0; }},
        BadCase{"plant.friction.lambda", -1.0, [](S& s) { s.plant.friction.lambda = -1.0; }},
        BadCase{"plant.backlash.j0", 0.0, [](S& s) { s.plant.backlash.j0 = 0.0; }},
        BadCase{"plant.backlash.j0", -0.1, [](S& s) { s.plant.backlash.j0 = -0.1; }},
        BadCase{"controller.outer_loop_sign", 0.5, [](S& s) { s.controller.outer_loop_sign = 0.5; }},
        BadCase{"controller.model.Js", 0.0, [](S& s) { s.controller.model.Js = 0.0; }},
        BadCase{"controller.model.K", -1.0, [](S& s) { s.controller.model.K = -1.0; }},
        BadCase{"controller.model.G", 0.0, [](S& s) { s.controller.model.G = 0.0; }},
        BadCase{"controller.model.v_s", 0.0, [](S& s) { s.controller.model.v_s = 0.0; }},
        BadCase{"controller.gains.KP1", -15.0, [](S& s) { s.controller.gains.KP1 = -15.0; }},
        BadCase{"controller.gains.KD2", -0.3, [](S& s) { s.controller.gains.KD2 = -0.3; }},
        BadCase{"controller.gains.k1", kNan, [](S& s) { s.controller.gains.k1 = kNan; }},
        BadCase{"controller.friction_observer.k0", -1.0, [](S& s) { s.controller.friction_observer.k0 = -1.0; }},
        BadCase{"controller.friction_observer.lambda", 0.0, [](S& s) { s.controller.friction_observer.lambda = 0.0; }},
        BadCase{"controller.backlash_observer.k2", -0.01, [](S& s) { s.controller.backlash_observer.k2 = -0.01; }},
        BadCase{"controller.backlash_observer.j0_hat0", 0.0, [](S& s) { s.controller.backlash_observer.j0_hat0 = 0.0; }},
        BadCase{"controller.backlash_observer.j0_hat0", 2.0,
                [](S& s) {
                  s.controller.backlash_observer.projection = true;
                  s.controller.backlash_observer.j0_hat0 = 2.0;
                }},
        BadCase{"controller.filters.omega_f", 0.0, [](S& s) { s.controller.filters.omega_f = 0.0; }},
        BadCase{"controller.filters.zeta", -1.0, [](S& s) { s.controller.filters.zeta = -1.0; }},
        BadCase{"reference.frequency", 0.0, [](S& s) { s.reference.frequency = 0.0; }},
        BadCase{"reference.amplitude", kNan, [](S& s) { s.reference.amplitude = kNan; }},
        BadCase{"initial.theta_s", kNan, [](S& s) { s.initial.theta_s = kNan; }},
        BadCase{"simulation.dt", 0.0, [](S& s) { s.simulation.dt = 0.0; }},
        BadCase{"simulation.dt", -1e-4, [](S& s) { s.simulation.dt = -1e-4; }},
        BadCase{"simulation.duration", 0.0, [](S& s) { s.simulation.duration = 0.0; }},
        BadCase{"simulation.sample_rate", 3000.0, [](S& s) { s.simulation.sample_rate = 3000.0; }},
        BadCase{"simulation.sample_rate", 20000.0, [](S& s) { s.simulation.sample_rate = 20000.0; }},
        BadCase{"simulation.decimation", 0.0, [](S& s) { s.simulation.decimation = 0; }},
        BadCase{"simulation.max_position", -1.0, [](S& s) { s.simulation.max_position = -1.0; }}));

TEST(ValidParameters, SampleRatesTheStepServes) {
  lash::sim::Scenario sc;
  for (double fs : {10000.0, 5000.0, 1000.0, 2500.0, 100.0}) {
    sc.simulation.sample_rate = fs;
    EXPECT_TRUE(sc.validate().ok()) << fs;
    EXPECT_EQ(sc.simulation.steps_per_sample(), static_cast<int>(std::lround(1e4 / fs)));
  }
}

// With [sensors] active, the compensator's errors are reported under the scenario key that sets
// the offending value.
TEST(SensorScenario, CompensatorErrorsNameTheScenarioKey) {
  lash::sim::Scenario sc;
  sc.sensors.realtime = true;
  sc.simulation.sample_rate = 1000.0;
  ASSERT_TRUE(sc.validate().ok());
  sc.simulation.integrator = lash::sim::Integrator::rosenbrock4;
  lash::ParamError e = sc.validate();
  EXPECT_STREQ(e.field, "simulation.integrator");
  char buf[lash::ParamError::kMessageSize];
  e.format(buf, sizeof buf);
  EXPECT_NE(std::string(buf).find("(got rosenbrock4)"), std::string::npos) << buf;
  sc.simulation.integrator = lash::sim::Integrator::rk4;
  sc.sensors.load_filter_bandwidth = 5000.0;
  EXPECT_STREQ(sc.validate().field, "sensors.load_filter_bandwidth");
  sc.sensors.load_filter_bandwidth = 20.0;
  sc.sensors.motor_filter_bandwidth = 20.0;
  sc.simulation.sample_rate = 100.0;  // Ts = 10 ms: omega_a Ts = 2, the acceleration filter is unstable
  e = sc.validate();
  EXPECT_STREQ(e.field, "simulation.sample_rate");
  EXPECT_EQ(std::string(e.reason).rfind("gives the realtime compensator a sample_period that is too long for the "
                                        "acceleration filter", 0),
            0u)
      << e.reason;
  EXPECT_DOUBLE_EQ(e.value, 0.01);
}

}  // namespace
