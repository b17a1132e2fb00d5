// Every error path of identify_rigid(), identify_two_mass() and validate(): std::invalid_argument with a
// message that names the option or the log problem (and the sample where there is one).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "lash/identify/least_squares_models.hpp"
#include "lash/identify/validation.hpp"
#include "support/identify_logs.hpp"

namespace {

using namespace lash::identify;

void expect_error(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one naming '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << "message: " << e.what();
  }
}

void erase(Identification& id, const char* name) {
  const auto n = std::erase_if(id.parameters, [name](const Estimate& e) { return e.name == name; });
  ASSERT_EQ(n, 1u) << name;
}

const lash::test::Multisine kRef{{{1.0, 0.3, 0.0}, {0.3, 1.1, 1.0}}};

Log rigid(double duration = 6.0) { return lash::test::rigid_log(lash::test::RigidTruth{}, kRef, duration, {}); }

Log two_mass(double duration = 8.0) {
  return lash::test::two_mass_log(lash::test::test_actuator(), kRef, duration, {});
}

TEST(IdentifyErrors, LogProblemsAreNamed) {
  {
    Log l = rigid();
    l.t.resize(10);
    l.motor_position.resize(10);
    l.torque.resize(10);
    expect_error([&] { (void)identify_rigid(l); }, "too few samples");
  }
  {
    Log l = rigid();
    l.torque.pop_back();
    expect_error([&] { (void)identify_rigid(l); }, "torque has");
  }
  {
    Log l = rigid();
    l.motor_position[5] = std::numeric_limits<double>::quiet_NaN();
    expect_error([&] { (void)identify_rigid(l); }, "sample 5: motor_position is not finite");
  }
  {
    Log l = rigid();
    l.torque[7] = std::numeric_limits<double>::infinity();
    expect_error([&] { (void)identify_rigid(l); }, "sample 7: torque is not finite");
  }
  {
    Log l = rigid();
    l.t[100] = l.t[99];
    expect_error([&] { (void)identify_rigid(l); }, "sample 100: time");
  }
  {
    Log l = rigid();
    l.t[200] += 0.5e-3;  // one interval of 1.5 Ts, the next of 0.5 Ts
    expect_error([&] { (void)identify_rigid(l); }, "irregular sampling");
  }
  {
    Log l = rigid();
    for (double& q : l.motor_position) q = 0.25;
    expect_error([&] { (void)identify_rigid(l); }, "no motion");
  }
  {
    Log l = rigid(0.2);  // 201 samples: too short for a 1 Hz filter
    RigidOptions o;
    o.preprocessing.cutoff_hz = 1.0;
    expect_error([&] { (void)identify_rigid(l, o); }, "position filter");
  }
  {
    RigidOptions o;
    o.preprocessing.velocity_threshold = 100.0;  // nothing moves that fast
    expect_error([&] { (void)identify_rigid(rigid(), o); }, "too few rows after preprocessing");
  }
}

TEST(IdentifyErrors, OptionsAreNamed) {
  const Log l = rigid();
  auto with = [&l](auto set, const char* fragment) {
    RigidOptions o;
    set(o.preprocessing);
    expect_error([&] { (void)identify_rigid(l, o); }, fragment);
  };
  with([](Preprocessing& p) { p.cutoff_hz = 600.0; }, "preprocessing.cutoff_hz");
  with([](Preprocessing& p) { p.cutoff_hz = -1.0; }, "preprocessing.cutoff_hz");
  with([](Preprocessing& p) { p.filter_order = 0; }, "preprocessing.filter_order");
  with([](Preprocessing& p) { p.decimation = -2; }, "preprocessing.decimation");
  with([](Preprocessing& p) { p.velocity_threshold = -0.1; }, "preprocessing.velocity_threshold");
  with([](Preprocessing& p) { p.velocity_threshold = std::numeric_limits<double>::quiet_NaN(); },
       "preprocessing.velocity_threshold");
  RigidOptions o;
  o.units = static_cast<Units>(7);
  expect_error([&] { (void)identify_rigid(l, o); }, "units");
}

TEST(IdentifyErrors, TwoMassProblemsAreNamed) {
  const Log l = two_mass();
  for (double n : {0.0, -40.0, std::numeric_limits<double>::quiet_NaN()}) {
    TwoMassOptions o;
    o.gear_ratio = n;
    expect_error([&] { (void)identify_two_mass(l, o); }, "gear_ratio");
  }
  TwoMassOptions o;
  o.gear_ratio = 40.0;
  {
    Log m = l;
    m.load_position.clear();
    expect_error([&] { (void)identify_two_mass(m, o); }, "needs load_position");
  }
  {
    Log m = l;
    m.load_position.resize(m.size() - 3);
    expect_error([&] { (void)identify_two_mass(m, o); }, "load_position has");
  }
  {
    Log m = l;
    for (double& q : m.load_position) q = 0.1;
    expect_error([&] { (void)identify_two_mass(m, o); }, "no motion: the load");
  }
}

TEST(IdentifyErrors, ValidationProblemsAreNamed) {
  TwoMassOptions o;
  o.gear_ratio = 40.0;
  const Log l = two_mass();
  const Identification id = identify_two_mass(l, o);
  {
    Identification bad = id;
    bad.model = "three-mass";
    expect_error([&] { (void)validate(bad, l); }, "unknown model");
  }
  {
    Identification bad = id;
    erase(bad, "K");
    expect_error([&] { (void)validate(bad, l); }, "parameter K");
  }
  {
    Identification bad = id;
    bad.preprocessing = Preprocessing{};
    expect_error([&] { (void)validate(bad, l); }, "not resolved");
  }
  {
    Log m = l;
    m.load_position.clear();
    expect_error([&] { (void)validate(id, m); }, "needs load_position");
  }
  {
    const Identification rid = identify_rigid(rigid());
    Identification bad = rid;
    erase(bad, "J");
    expect_error([&] { (void)validate(bad, rigid()); }, "parameter J");
  }
}

}  // namespace
