// The output-error refinement (lash/identify/output_error.hpp) on closed-loop logs of an actuator
// unlike the paper's (tests/support/output_error_case.hpp: physical scaling, dead zone, Tustin
// friction, the 1 kHz PD cascade, quantised encoders): from the truth perturbed by 20-30 % back to
// the truth, a start at the truth staying there, cost and torque error falling over the iterations,
// results independent of the thread count, a log grid that is not a whole number of steps, and every
// error path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "lash/identify/output_error.hpp"
#include "support/output_error_case.hpp"

namespace {

using lash::identify::Identification;
using lash::identify::Log;
using lash::identify::OutputErrorIteration;
using lash::identify::OutputErrorOptions;
using lash::identify::refine_output_error;
using lash::test::ActuatorTruth;

const ActuatorTruth kTruth{};

struct Case {
  lash::sim::Scenario loop;
  Log log;
};

Case make_case(double duration, bool noise = false) {
  Case c{lash::test::output_error_loop(duration), {}};
  if (noise) lash::test::add_encoder_noise(c.loop);
  const auto run = lash::sim::simulate(c.loop);
  EXPECT_TRUE(run.ok());
  c.log = lash::test::log_of(c.loop, run);
  return c;
}

/// The 30 s log of the benchmark, made once.
const Case& long_case() {
  static const Case c = make_case(30.0);
  return c;
}

std::map<std::string, double> truth_values() {
  return {{"Jm", kTruth.Jm}, {"fm", kTruth.fm}, {"K", kTruth.K},   {"deadzone_halfwidth", kTruth.h},
          {"Js", kTruth.Js}, {"a0", kTruth.a0}, {"a2", kTruth.a2}, {"a1", kTruth.a1},
          {"v_s", kTruth.v_s}};
}

/// (estimate - truth) / truth [%].
double error_percent(const Identification& id, const std::string& name) {
  const auto* e = id.find(name);
  EXPECT_NE(e, nullptr) << name;
  return e ? 100.0 * (e->value / truth_values().at(name) - 1.0) : 1e9;
}

void print(const Identification& id, const char* label) {
  std::printf("%s: torque error %.3f %%, %zu iterations, condition %.3g\n", label, id.fit.relative_error_percent,
              id.fit.iterations, id.fit.condition_number);
  for (const auto& [name, truth] : truth_values()) {
    const auto* e = id.find(name);
    std::printf("  %-20s %.6g (truth %.6g, %+.3f %%), std %.3g (%.2f %%)\n", name.c_str(), e->value, truth,
                error_percent(id, name), e->std, e->rel_std_percent());
  }
}

TEST(OutputError, RecoversTheActuatorFromAStartOff20To30Percent) {
  const Case& c = long_case();
  std::vector<OutputErrorIteration> history;
  OutputErrorOptions o;
  o.on_iteration = [&history](const OutputErrorIteration& it) { history.push_back(it); };
  const Identification start = lash::test::perturbed_start(1.0);
  const Identification id = refine_output_error(c.log, c.loop, start, o);
  print(id, "from the perturbed start");

  // Measured: Jm +0.20 %, K -0.19 %, h -0.09 %, Js -0.05 %, a0 +0.01 %, a2 -0.18 %, fm +0.3 %,
  // a1 +0.9 %, v_s -4.3 %.
  for (const char* name : {"Jm", "K", "deadzone_halfwidth", "Js", "a0"}) EXPECT_LT(std::fabs(error_percent(id, name)), 2.0) << name;
  EXPECT_LT(std::fabs(error_percent(id, "a2")), 10.0);
  EXPECT_LT(std::fabs(error_percent(id, "fm")), 10.0);
  EXPECT_LT(std::fabs(error_percent(id, "a1")), 10.0);
  EXPECT_LT(std::fabs(error_percent(id, "v_s")), 25.0);
  // The standard deviations cover the errors (3 sigma) and are not vacuous (below 10 %).
  for (const char* name : {"Jm", "K", "deadzone_halfwidth", "Js", "a0", "a2"}) {
    const auto* e = id.find(name);
    EXPECT_TRUE(e->identifiable) << name;
    EXPECT_LT(std::fabs(e->value - truth_values().at(name)), 3.0 * e->std) << name;
    EXPECT_LT(e->rel_std_percent(), 10.0) << name;
  }
  EXPECT_NEAR(id.find("j0")->value, id.find("deadzone_halfwidth")->value / 4.0, 1e-15);
  EXPECT_EQ(id.find("encoder_offset")->value, 0.0);

  // The fit: the start's torque error over the whole log (no iterations) against the result's.
  OutputErrorOptions none;
  none.max_iterations = 0;
  const Identification at_start = refine_output_error(c.log, c.loop, start, none);
  EXPECT_EQ(at_start.fit.iterations, 0u);
  EXPECT_EQ(at_start.find("K")->value, start.find("K")->value);
  EXPECT_GT(at_start.fit.relative_error_percent, 10.0);  // measured 15.3 %
  EXPECT_LT(id.fit.relative_error_percent, 3.0);          // measured 2.25 %: the encoders' quantisation
  EXPECT_EQ(id.fit.method, "output error (closed-loop simulation)");
  EXPECT_EQ(id.fit.samples, c.log.size());
  EXPECT_GT(id.fit.iterations, 5u);
  EXPECT_TRUE(std::isfinite(id.fit.condition_number));
  EXPECT_GE(id.fit.condition_number, 1.0);
  EXPECT_GT(id.fit.residual_std, 0.0);
  ASSERT_EQ(id.diagnostics.torque_predicted.size(), c.log.size());
  EXPECT_EQ(id.diagnostics.torque_measured, c.log.torque);

  // History: three stages on 3, 9 and 30 s; within each the cost falls strictly and so does the torque
  // error (up to 0.01 percentage points: the positions share the cost); a1 and v_s move in the last only.
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(history.back().iteration, id.fit.iterations);
  std::map<std::size_t, double> horizon;
  for (std::size_t k = 1; k < history.size(); ++k) {
    const auto& a = history[k - 1];
    const auto& b = history[k];
    horizon[b.stage] = b.horizon;
    if (a.stage != b.stage) continue;
    EXPECT_LT(b.cost, a.cost) << "iteration " << b.iteration;
    EXPECT_LT(b.torque_error_percent, a.torque_error_percent + 0.01) << "iteration " << b.iteration;
    if (b.stage < 2) {
      for (std::size_t j = 0; j < b.names.size(); ++j) {
        if (std::string(b.names[j]) == "a1" || std::string(b.names[j]) == "v_s") {
          EXPECT_EQ(b.values[j], a.values[j]);
        }
      }
    }
  }
  EXPECT_NEAR(horizon[0], 3.0, 1e-9);
  EXPECT_NEAR(horizon[1], 9.0, 1e-9);
  EXPECT_NEAR(horizon[2], 30.0, 1e-9);
  EXPECT_LT(history.back().torque_error_percent, 0.2 * history.front().torque_error_percent);
}

TEST(OutputError, AStartAtTheTruthStaysThere) {
  const Case& c = long_case();
  const Identification id = refine_output_error(c.log, c.loop, lash::test::perturbed_start(0.0));
  print(id, "from the truth");
  // Measured: Jm, fm, K, h, Js, a0, a2 within 0.3 %, a1 +0.76 %, v_s -3.7 %: the log's quantisation is
  // the only difference between the log and the simulation at the truth.
  for (const char* name : {"Jm", "fm", "K", "deadzone_halfwidth", "Js", "a0", "a2", "a1"})
    EXPECT_LT(std::fabs(error_percent(id, name)), 1.0) << name;
  EXPECT_LT(std::fabs(error_percent(id, "v_s")), 10.0);
}

TEST(OutputError, NoisyEncoders) {
  // Encoder noise (0.3 count on the motor) in the log; the refinement simulates exact readings.
  const Case c = make_case(30.0, true);
  const Identification id = refine_output_error(c.log, c.loop, lash::test::perturbed_start(1.0));
  print(id, "noisy log, from the perturbed start");
  // Measured: Jm +0.17 %, K -0.52 %, h -0.25 %, Js -0.07 %, a0 -0.03 %, a2 -0.33 %.
  for (const char* name : {"Jm", "K", "deadzone_halfwidth", "Js", "a0"}) EXPECT_LT(std::fabs(error_percent(id, name)), 2.0) << name;
  EXPECT_LT(std::fabs(error_percent(id, "a2")), 10.0);
  EXPECT_LT(id.fit.relative_error_percent, 5.0);  // measured 3.9 % (2.25 % without the noise)
}

TEST(OutputError, TheThreadCountDoesNotChangeTheResult) {
  const Case c = make_case(6.0);
  const Identification start = lash::test::perturbed_start(0.8);
  OutputErrorOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.max_iterations = two.max_iterations = 4;
  const Identification a = refine_output_error(c.log, c.loop, start, one);
  const Identification b = refine_output_error(c.log, c.loop, start, two);
  ASSERT_EQ(a.parameters.size(), b.parameters.size());
  EXPECT_GT(a.fit.iterations, 0u);
  EXPECT_EQ(a.fit.iterations, b.fit.iterations);
  for (std::size_t j = 0; j < a.parameters.size(); ++j) {
    EXPECT_EQ(a.parameters[j].value, b.parameters[j].value) << a.parameters[j].name;
    EXPECT_EQ(a.parameters[j].std, b.parameters[j].std) << a.parameters[j].name;
  }
  EXPECT_EQ(a.fit.relative_error_percent, b.fit.relative_error_percent);
  EXPECT_EQ(a.diagnostics.torque_predicted, b.diagnostics.torque_predicted);
}

TEST(OutputError, CentralDifferencesAgreeWithForwardOnes) {
  const Case c = make_case(6.0);
  OutputErrorOptions central;
  central.central_differences = true;
  const Identification f = refine_output_error(c.log, c.loop, lash::test::perturbed_start(0.0));
  const Identification z = refine_output_error(c.log, c.loop, lash::test::perturbed_start(0.0), central);
  for (const char* name : {"Jm", "K", "deadzone_halfwidth", "Js", "a0", "a2"}) {
    EXPECT_LT(std::fabs(error_percent(z, name)), 2.0) << name;
    EXPECT_NEAR(z.find(name)->value, f.find(name)->value, 0.01 * f.find(name)->value) << name;
  }
}

TEST(OutputError, ALogGridThatIsNotAWholeNumberOfSteps) {
  // Rows every integration step (0.25 ms), logged every 1.1 ms (4.4 steps): positions interpolated
  // linearly, the torque the command held at the log's instant, as a logger would record them.
  lash::sim::Scenario loop = lash::test::output_error_loop(6.0);
  lash::sim::Scenario fine = loop;
  fine.simulation.decimation = 1;
  const auto run = lash::sim::simulate(fine);
  ASSERT_TRUE(run.ok());
  const Log rows = lash::test::log_of(fine, run);
  Log log;
  const double dt = loop.simulation.dt, period = 1.1e-3;
  for (std::size_t k = 0; k * period <= 6.0; ++k) {
    const double t = static_cast<double>(k) * period;
    const std::size_t j = std::min(static_cast<std::size_t>(std::floor(t / dt + 1e-9)), rows.size() - 2);
    const double f = t / dt - static_cast<double>(j);
    auto at = [&](const std::vector<double>& v) { return (1.0 - f) * v[j] + f * v[j + 1]; };
    log.t.push_back(t);
    log.motor_position.push_back(at(rows.motor_position));
    log.load_position.push_back(at(rows.load_position));
    log.torque.push_back(f > 1.0 - 1e-9 ? rows.torque[j + 1] : rows.torque[j]);
  }
  const Identification id = refine_output_error(log, loop, lash::test::perturbed_start(0.5));
  print(id, "1.1 ms log grid");
  for (const char* name : {"Jm", "K", "deadzone_halfwidth", "Js", "a0"}) EXPECT_LT(std::fabs(error_percent(id, name)), 3.0) << name;
  EXPECT_LT(std::fabs(error_percent(id, "a2")), 10.0);
  EXPECT_EQ(id.fit.samples, log.size());
}

TEST(OutputError, ParametersTheStartCannotDetermineStayFixed) {
  const Case c = make_case(6.0);
  Identification start = lash::test::perturbed_start(0.5);
  start.find("a1")->identifiable = false;  // as identify_two_mass() reports a log without plateaus
  start.find("v_s")->identifiable = false;
  start.find("fm")->identifiable = false;
  const double a1 = start.find("a1")->value, v_s = start.find("v_s")->value, fm = start.find("fm")->value;
  std::vector<std::string> names;
  OutputErrorOptions o;
  o.max_iterations = 3;
  o.on_iteration = [&names](const OutputErrorIteration& it) {
    names.clear();
    for (const char* n : it.names) names.emplace_back(n);
  };
  const Identification id = refine_output_error(c.log, c.loop, start, o);
  EXPECT_EQ(names, (std::vector<std::string>{"Jm", "K", "deadzone_halfwidth", "Js", "a0", "a2"}));
  EXPECT_EQ(id.find("a1")->value, a1);
  EXPECT_EQ(id.find("v_s")->value, v_s);
  EXPECT_EQ(id.find("fm")->value, fm);
  EXPECT_FALSE(id.find("a1")->identifiable);
  EXPECT_NE(id.find("K")->value, start.find("K")->value);

  // A friction coefficient that starts at 0 is held there (log coordinates), with a note.
  Identification zero = lash::test::perturbed_start(0.0);
  zero.find("fm")->value = 0.0;
  const Identification z = refine_output_error(c.log, c.loop, zero, o);
  EXPECT_EQ(z.find("fm")->value, 0.0);
  EXPECT_NE(z.find("fm")->note.find("held at its start value 0"), std::string::npos);
}

TEST(OutputError, LowPassedComparison) {
  const Case c = make_case(6.0);
  OutputErrorOptions o;
  o.filter_cutoff_hz = 50.0;
  const Identification id = refine_output_error(c.log, c.loop, lash::test::perturbed_start(0.0), o);
  for (const char* name : {"Jm", "K", "deadzone_halfwidth", "Js", "a0"}) EXPECT_LT(std::fabs(error_percent(id, name)), 3.0) << name;
}

/// Expect refine_output_error to throw std::invalid_argument whose message contains `text`.
template <class F>
void expect_error(F&& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning \"" << text << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(OutputError, ErrorPaths) {
  const Case c = make_case(1.0);
  const Identification start = lash::test::perturbed_start(0.0);
  auto refine = [&](const Log& log, const lash::sim::Scenario& loop, const Identification& s,
                    const OutputErrorOptions& o = {}) { return refine_output_error(log, loop, s, o); };

  Log no_load = c.log;
  no_load.load_position.clear();
  expect_error([&] { refine(no_load, c.loop, start); }, "no load encoder");

  Log short_log = c.log;
  for (auto* v : {&short_log.t, &short_log.motor_position, &short_log.load_position, &short_log.torque}) v->resize(10);
  expect_error([&] { refine(short_log, c.loop, start); }, "10 samples; the output-error refinement needs at least 20");

  Log ragged = c.log;
  ragged.torque.pop_back();
  expect_error([&] { refine(ragged, c.loop, start); }, "torque has 1000 samples, t has 1001");

  Log nan = c.log;
  nan.motor_position[17] = std::nan("");
  expect_error([&] { refine(nan, c.loop, start); }, "motor_position row 17 is not finite");

  Log backwards = c.log;
  backwards.t[5] = backwards.t[4];
  expect_error([&] { refine(backwards, c.loop, start); }, "t is not increasing at row 5");

  Log flat = c.log;
  std::fill(flat.torque.begin(), flat.torque.end(), 0.3);
  expect_error([&] { refine(flat, c.loop, start); }, "the torque is constant");

  Identification rigid = start;
  rigid.model = "rigid";
  expect_error([&] { refine(c.log, c.loop, rigid); }, "must be a two-mass identification");

  Identification missing = start;
  missing.parameters.erase(missing.parameters.begin());  // Jm
  expect_error([&] { refine(c.log, c.loop, missing); }, "parameter Jm missing");

  Identification negative = start;
  negative.find("K")->value = -1.0;
  expect_error([&] { refine(c.log, c.loop, negative); }, "the start's K must be > 0");

  Identification nothing = start;
  for (auto& e : nothing.parameters) e.identifiable = false;
  expect_error([&] { refine(c.log, c.loop, nothing); }, "no identifiable plant parameter");

  lash::sim::Scenario bad_grid = c.loop;
  bad_grid.simulation.dt = 3e-4;  // 1 kHz is not a whole number of 0.3 ms steps
  expect_error([&] { refine(c.log, bad_grid, start); }, "loop scenario output-error-case");
  expect_error([&] { refine(c.log, bad_grid, start); }, "simulation.sample_rate");

  lash::sim::Scenario unstable = c.loop;
  unstable.controller.gains.KP1 = 400.0;
  unstable.controller.gains.KD1 = 0.0;
  expect_error([&] { refine(c.log, unstable, start); }, "at the start parameters diverged at t = ");

  OutputErrorOptions o;
  o.relative_step = 0.0;
  expect_error([&] { refine(c.log, c.loop, start, o); }, "option relative_step must be in (0, 0.5) (got 0)");
  o = {};
  o.horizons = {0.5, 0.2, 1.0};
  expect_error([&] { refine(c.log, c.loop, start, o); }, "option horizons must increase");
  o = {};
  o.horizons = {0.5};
  expect_error([&] { refine(c.log, c.loop, start, o); }, "option horizons must end with 1");
  o = {};
  o.torque_weight = 0.0;
  o.position_weight = 0.0;
  expect_error([&] { refine(c.log, c.loop, start, o); }, "both 0");
  o = {};
  o.max_iterations = -1;
  expect_error([&] { refine(c.log, c.loop, start, o); }, "option max_iterations must be >= 0 (got -1)");
  o = {};
  o.filter_cutoff_hz = 600.0;
  expect_error([&] { refine(c.log, c.loop, start, o); }, "option filter_cutoff_hz must be below");
}

}  // namespace
