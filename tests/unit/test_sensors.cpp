// lash/sim/sensors.hpp: encoder quantisation (floor to whole counts), seeded Gaussian noise, a delay
// of whole samples, torque saturation, SensorParams::validate() naming the field, and what the
// compensator is given with ideal sensors and with positions only.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/scenario.hpp"
#include "lash/sim/sensors.hpp"

namespace {

using lash::sim::SensorModel;
using lash::sim::SensorParams;

constexpr double kPi = 3.14159265358979323846;

TEST(Sensors, IdealByDefault) {
  const SensorParams p;
  EXPECT_FALSE(p.active());
  EXPECT_FALSE(p.positions_only());
  EXPECT_TRUE(p.validate().ok());
  SensorModel s(p);
  const auto m = s.sample(1.2345678901, -0.5);
  EXPECT_EQ(m.theta_e, 1.2345678901);
  EXPECT_EQ(m.theta_s, -0.5);
  EXPECT_TRUE(m.theta_e_valid && m.theta_s_valid);
  EXPECT_FALSE(m.has_dtheta_e || m.has_dtheta_s || m.has_ddtheta_s);  // positions only
}

TEST(Sensors, QuantisationFloorsToWholeCounts) {
  SensorParams p;
  p.motor.counts_per_rev = 4096;
  p.load.counts_per_rev = 1000;
  EXPECT_TRUE(p.active());
  SensorModel s(p);
  const double qe = 2 * kPi / 4096, qs = 2 * kPi / 1000;
  const auto m = s.sample(10.5 * qe, -2.25 * qs);
  EXPECT_NEAR(m.theta_e, 10 * qe, 1e-15);
  EXPECT_NEAR(m.theta_s, -3 * qs, 1e-15);  // floor: below the true angle
  for (double th : {0.0, 0.1, 1.0, 3.0, -7.0}) {
    const auto r = s.sample(th, th);
    EXPECT_LE(r.theta_e, th);
    EXPECT_GT(r.theta_e, th - qe);
    EXPECT_NEAR(std::remainder(r.theta_e, qe), 0.0, 1e-12);
  }
}

TEST(Sensors, NoiseIsSeededAndGaussian) {
  SensorParams p;
  p.motor.noise_std = 1e-3;
  p.load.noise_std = 2e-3;
  p.seed = 7;
  SensorModel a(p), b(p);
  p.seed = 8;
  SensorModel c(p);
  double sum = 0, sum2 = 0, sum_s2 = 0;
  bool differs = false;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto ma = a.sample(0.0, 0.0);
    const auto mb = b.sample(0.0, 0.0);
    const auto mc = c.sample(0.0, 0.0);
    ASSERT_EQ(ma.theta_e, mb.theta_e);  // same seed: same stream
    ASSERT_EQ(ma.theta_s, mb.theta_s);
    differs = differs || ma.theta_e != mc.theta_e;
    sum += ma.theta_e;
    sum2 += ma.theta_e * ma.theta_e;
    sum_s2 += ma.theta_s * ma.theta_s;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / n, 0.0, 5 * 1e-3 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 1e-3, 3e-5);
  EXPECT_NEAR(std::sqrt(sum_s2 / n), 2e-3, 6e-5);
}

TEST(Sensors, DelayOfWholeSamples) {
  SensorParams p;
  p.delay_samples = 3;
  SensorModel s(p);
  // The first reading fills the buffer: the controller sees it for the first 4 samples.
  for (int k = 0; k < 10; ++k) {
    const auto m = s.sample(double(k), -double(k));
    const double expect = k < 3 ? 0.0 : double(k - 3);
    EXPECT_EQ(m.theta_e, expect) << k;
    EXPECT_EQ(m.theta_s, -expect) << k;
  }
}

TEST(Sensors, Saturation) {
  EXPECT_EQ(lash::clamp_abs(5.0, 3.0), 3.0);
  EXPECT_EQ(lash::clamp_abs(-5.0, 3.0), -3.0);
  EXPECT_EQ(lash::clamp_abs(1.0, 3.0), 1.0);
  EXPECT_EQ(lash::clamp_abs(1e9, std::numeric_limits<double>::infinity()), 1e9);
}

TEST(Sensors, ValidateNamesTheField) {
  auto msg = [](const SensorParams& p) {
    try {
      lash::io::throw_if_invalid(p.validate(), "sensors");
    } catch (const lash::io::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("ok");
  };
  SensorParams p;
  p.load.counts_per_rev = -1;
  EXPECT_EQ(msg(p), "sensors.load.counts_per_rev: must be finite and >= 0 (0 = ideal) (got -1)");
  p = {};
  p.motor.counts_per_rev = 2;
  EXPECT_EQ(msg(p), "sensors.motor.counts_per_rev: must be >= 4 (or 0 = ideal) (got 2)");
  p = {};
  p.motor.noise_std = -0.1;
  EXPECT_EQ(msg(p), "sensors.motor.noise_std: must be finite and >= 0 (got -0.1)");
  p = {};
  p.delay_samples = -1;
  EXPECT_EQ(msg(p), "sensors.delay_samples: must be in [0, 10000] (got -1)");
  p = {};
  p.torque_limit = 0;
  EXPECT_EQ(msg(p), "sensors.torque_limit: must be > 0 (inf = no limit) (got 0)");
  p = {};
  p.load_filter_bandwidth = 0;
  EXPECT_EQ(msg(p), "sensors.load_filter_bandwidth: must be finite and > 0 (got 0)");
}

TEST(Sensors, IdealSensorsMeasureVelocitiesAndTheOracleAcceleration) {
  lash::ControllerParams<double> law;
  SensorParams p;
  p.torque_limit = 80.0;  // an actuator limit: active, but the sensors stay ideal
  EXPECT_TRUE(p.active());
  EXPECT_FALSE(p.positions_only());
  law.accel_source = lash::AccelSource::oracle;
  auto rp = p.compensator(law, 1e-3);
  EXPECT_EQ(rp.velocity, lash::SignalSource::measured);
  EXPECT_EQ(rp.acceleration, lash::SignalSource::measured);
  EXPECT_EQ(rp.U_max, 80.0);
  EXPECT_EQ(rp.sample_period, 1e-3);
  EXPECT_EQ(rp.motor_filter.bandwidth, 300.0);  // below the cap 0.5 / Ts = 500 rad/s
  law.accel_source = lash::AccelSource::filter;
  rp = p.compensator(law, 1e-3);
  EXPECT_EQ(rp.velocity, lash::SignalSource::measured);
  EXPECT_EQ(rp.acceleration, lash::SignalSource::estimated);  // the law's own dirty derivative
  // The unused estimators are capped at w Ts = 0.5, so that a slow sample rate configures.
  rp = p.compensator(law, 1e-2);
  EXPECT_EQ(rp.motor_filter.bandwidth, 50.0);
  EXPECT_EQ(rp.load_filter.bandwidth, 50.0);
  law.accel_source = lash::AccelSource::oracle;
  EXPECT_TRUE(lash::RealtimeCompensator<double>().configure(p.compensator(law, 1e-2)).ok());
}

TEST(Sensors, NonIdealSensorsGivePositionsOnly) {
  lash::ControllerParams<double> law;  // accel_source = oracle: overridden, no sensor measures it
  for (int which = 0; which < 4; ++which) {
    SensorParams p;
    p.motor_filter_bandwidth = 1000.0;
    if (which == 0) p.motor.counts_per_rev = 4096;
    if (which == 1) p.load.noise_std = 1e-5;
    if (which == 2) p.delay_samples = 1;
    if (which == 3) p.realtime = true;
    EXPECT_TRUE(p.positions_only()) << which;
    const auto rp = p.compensator(law, 5e-4);
    EXPECT_EQ(rp.velocity, lash::SignalSource::estimated) << which;
    EXPECT_EQ(rp.acceleration, lash::SignalSource::estimated) << which;
    EXPECT_EQ(rp.motor_filter.bandwidth, 1000.0) << which;  // as given, no cap
    EXPECT_EQ(rp.U_max, std::numeric_limits<double>::infinity()) << which;
  }
}

TEST(Sensors, EverySampledScenarioMeetsTheCompensatorsLimits) {
  lash::sim::Scenario sc;  // ideal sensors
  sc.simulation.sample_rate = 100.0;
  EXPECT_TRUE(sc.validate().ok());
  sc.controller.accel_source = lash::AccelSource::filter;  // omega_a Ts = 200 * 0.01 = 2 > 1
  try {
    lash::io::validate(sc);
    FAIL() << "expected ConfigError";
  } catch (const lash::io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("too long for the acceleration filter"), std::string::npos) << e.what();
  }
  sc.simulation.sample_rate = 0.0;  // continuous: no sample period, no limit
  EXPECT_TRUE(sc.validate().ok());
}

TEST(Sensors, ScenarioRequiresASampledControllerAndAStableFilter) {
  lash::sim::Scenario sc;
  sc.sensors.load.counts_per_rev = 65536;
  try {
    lash::io::validate(sc);
    FAIL() << "expected ConfigError";
  } catch (const lash::io::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("simulation.sample_rate: must be > 0 when [sensors] are active", 0), 0u)
        << e.what();
  }
  sc.simulation.sample_rate = 1000;
  sc.sensors.motor_filter_bandwidth = 2000;  // w Ts = 2: the tracking loop is unstable at 1 kHz
  try {
    lash::io::validate(sc);
    FAIL() << "expected ConfigError";
  } catch (const lash::io::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("sensors.motor_filter_bandwidth: is too high for the sample period", 0), 0u)
        << e.what();
  }
  sc.sensors.motor_filter_bandwidth = 300;
  EXPECT_NO_THROW(lash::io::validate(sc));
}

}  // namespace
