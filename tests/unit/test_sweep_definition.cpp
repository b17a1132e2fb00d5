// lash/sweep/definition.hpp, database.hpp, runner.hpp: sweep files (good and bad: ConfigError naming
// the key), samples applied through the scenario loader, the database (resume, a different sweep is
// refused), and identical tables whatever the thread count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lash/io/error.hpp"
#include "lash/sweep/database.hpp"
#include "lash/sweep/definition.hpp"
#include "lash/sweep/runner.hpp"
#include "lash/sweep/sampling.hpp"

namespace {

namespace fs = std::filesystem;
using lash::io::ConfigError;
using lash::sweep::SweepDefinition;

const fs::path kScenarios = LASH_SCENARIO_DIR;

const char* kGood = R"(
base = "paper-experiment.toml"
samples = 12
seed = 3
sampling = "latin"
[set]
"simulation.duration" = 0.3
"simulation.integrator" = "auto"
[parameters."plant.backlash.j0"]
distribution = "relative"
percent = 30
[parameters."plant.K"]
distribution = "uniform"
min = 1.5
max = 2.5
[parameters."plant.friction.model"]
distribution = "grid"
values = ["tustin_level", "tustin_gauss"]
)";

SweepDefinition parse(const std::string& text) { return lash::sweep::parse_sweep(text, "test.toml", kScenarios); }

/// The key of the ConfigError that parsing `text` throws ("" when it does not throw).
std::string error_key(const std::string& text, std::string* message = nullptr) {
  try {
    (void)parse(text);
  } catch (const ConfigError& e) {
    if (message) *message = e.what();
    return e.key();
  }
  return "";
}

fs::path temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lash_sweep_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  fs::remove(p);
  fs::remove(p.string() + "-wal");
  fs::remove(p.string() + "-shm");
  return p;
}

TEST(SweepDefinition, ParsesAGoodFile) {
  const SweepDefinition def = parse(kGood);
  EXPECT_EQ(def.samples, 12u);
  EXPECT_EQ(def.seed, 3u);
  EXPECT_EQ(def.sampling, lash::sweep::Sampling::latin);
  ASSERT_EQ(def.parameters.size(), 3u);
  EXPECT_EQ(def.grid_points, 2u);
  EXPECT_EQ(def.fixed.size(), 2u);
  // the relative distribution's base value is the base scenario's (paper experiment: j0 = 0.48 rad)
  for (const auto& p : def.parameters)
    if (p.key == "plant.backlash.j0") EXPECT_DOUBLE_EQ(p.a, 0.48);
}

TEST(SweepDefinition, SampleValuesReachTheScenario) {
  const SweepDefinition def = parse(kGood);
  for (std::uint64_t i = 0; i < def.samples; ++i) {
    const auto values = lash::sweep::sample_values(def, i);
    const lash::io::ScenarioFile f = def.scenario(values);
    for (std::size_t d = 0; d < def.parameters.size(); ++d) {
      const auto& key = def.parameters[d].key;
      if (key == "plant.backlash.j0") {
        EXPECT_EQ(f.scenario.plant.backlash.j0, values[d].get<double>());
        EXPECT_GE(f.scenario.plant.backlash.j0, 0.48 * 0.7);
        EXPECT_LE(f.scenario.plant.backlash.j0, 0.48 * 1.3);
      }
      if (key == "plant.K") EXPECT_EQ(f.scenario.plant.K, values[d].get<double>());
    }
    EXPECT_EQ(f.scenario.simulation.duration, 0.3);
    EXPECT_EQ(f.scenario.simulation.integrator, lash::sim::Integrator::auto_switch);
  }
}

TEST(SweepDefinition, BadFilesNameTheKey) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kGood;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  std::string msg;
  EXPECT_EQ(error_key(with("seed = 3", "seed = 3\nsampels = 4"), &msg), "sampels");
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
  EXPECT_EQ(error_key(with("[parameters.\"plant.K\"]", "[parameters.\"plant.Kx\"]"), &msg), "plant.Kx");
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
  EXPECT_EQ(error_key(with("\"simulation.duration\" = 0.3", "\"simulation.durration\" = 0.3"), &msg), "simulation.durration");
  EXPECT_EQ(error_key(with("min = 1.5", "min = \"a\"")), "parameters.\"plant.K\".min");
  EXPECT_EQ(error_key(with("min = 1.5", "min = 3.5")), "parameters.\"plant.K\".max");
  EXPECT_EQ(error_key(with("min = 1.5", "mn = 1.5")), "parameters.\"plant.K\".mn");
  EXPECT_EQ(error_key(with("distribution = \"uniform\"", "distribution = \"gaussian\"")), "parameters.\"plant.K\".distribution");
  // valid variants parse: log-uniform over [1.5, 2.5]; a uniform range whose centre (K = 0.5) is valid
  EXPECT_EQ(error_key(with("distribution = \"uniform\"", "distribution = \"log_uniform\"")), "");
  EXPECT_EQ(error_key(with("min = 1.5", "min = -1.5")), "");
  EXPECT_EQ(error_key(with("distribution = \"uniform\"\nmin = 1.5", "distribution = \"log_uniform\"\nmin = -1.5")),
            "parameters.\"plant.K\".min");
  EXPECT_EQ(error_key(with("percent = 30", "percent = -30")), "parameters.\"plant.backlash.j0\".percent");
  EXPECT_EQ(error_key(with("\"plant.backlash.j0\"]\ndistribution = \"relative\"", "\"reference.kind\"]\ndistribution = \"relative\"")),
            "parameters.\"reference.kind\"");  // a string key has no relative value
  EXPECT_EQ(error_key(with("samples = 12\n", "")), "samples");  // required: not every parameter is a grid
  EXPECT_EQ(error_key(with("samples = 12", "samples = 0")), "samples");
  EXPECT_EQ(error_key(with("seed = 3", "seed = \"x\"")), "seed");
  EXPECT_EQ(error_key(with("seed = 3", "")), "seed");
  EXPECT_EQ(error_key(with("base = \"paper-experiment.toml\"", "base = \"nope.toml\""), &msg), "base");
  EXPECT_NE(msg.find("nope.toml"), std::string::npos) << msg;
  EXPECT_EQ(error_key(with("sampling = \"latin\"", "sampling = \"sobol\"")), "sampling");
  EXPECT_EQ(error_key(with("[parameters.\"plant.K\"]", "[parameters.plant.K]")), "parameters.\"plant\".distribution");
  // a grid's first point is checked with the file; a later bad point is an error of its samples
  EXPECT_EQ(error_key(with("values = [\"tustin_level\", \"tustin_gauss\"]", "values = [\"tustin_level\", 3]")), "");
  EXPECT_EQ(error_key(with("values = [\"tustin_level\", \"tustin_gauss\"]", "values = [\"no_such_model\"]")), "plant.friction.model");
  EXPECT_NE(error_key(with("seed = 3", "seed = 3 3")).find("test.toml:"), std::string::npos);  // TOML syntax error
}

TEST(SweepDefinition, SamplesCanBeOmittedForAPureGrid) {
  const SweepDefinition def = parse(R"(
base = "paper-experiment.toml"
seed = 0
[parameters."plant.K"]
distribution = "grid"
min = 1.0
max = 3.0
points = 5
[parameters."plant.friction.model"]
distribution = "grid"
values = ["tustin_level", "tustin_gauss"]
)");
  EXPECT_EQ(def.samples, 10u);
  EXPECT_EQ(def.parameters[0].values.size(), 5u);
  EXPECT_DOUBLE_EQ(def.parameters[0].values[2].get<double>(), 2.0);
}

TEST(SweepDefinition, CanonicalFormCoversEverythingThatChangesSamples) {
  const auto a = parse(kGood).canonical();
  std::string other = kGood;
  other.replace(other.find("seed = 3"), 8, "seed = 4");
  EXPECT_NE(a, parse(other).canonical());
  EXPECT_EQ(a, parse(kGood).canonical());
  EXPECT_NE(a.dump().find("paper-experiment"), std::string::npos);  // the base scenario's text is part of it
}

std::string run_to_csv(const SweepDefinition& def, const fs::path& db_path, unsigned threads) {
  lash::sweep::SweepDatabase db = lash::sweep::SweepDatabase::open(db_path, def);
  lash::sweep::RunOptions o;
  o.threads = threads;
  o.commit_interval = 0.01;
  const lash::sweep::Progress p = lash::sweep::run_sweep(def, db, o);
  EXPECT_TRUE(p.finished);
  std::ostringstream ss;
  db.export_csv(ss);
  return ss.str();
}

TEST(SweepRunner, OneAndTwoThreadsGiveTheSameTable) {
  const SweepDefinition def = parse(kGood);
  const std::string one = run_to_csv(def, temp_path("one.db"), 1);
  const std::string two = run_to_csv(def, temp_path("two.db"), 2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 13);  // header + 12 rows
  EXPECT_NE(one.find("compensated.static_error"), std::string::npos);
  // a row is what run_sample computes for its index
  const lash::sweep::SampleResult r5 = lash::sweep::run_sample(def, 5);
  EXPECT_EQ(r5.status, lash::sweep::SampleStatus::ok);
  EXPECT_NE(one.find("\n5,ok,,"), std::string::npos);
  EXPECT_EQ(lash::sweep::SampleResult::from_json(r5.to_json()).to_json(), r5.to_json());
}

TEST(SweepDatabase, ResumesWithTheMissingIndicesAndRefusesAnotherSweep) {
  const SweepDefinition def = parse(kGood);
  const fs::path p = temp_path("resume.db");
  {
    lash::sweep::SweepDatabase db = lash::sweep::SweepDatabase::open(p, def);
    db.insert({lash::sweep::run_sample(def, 2), lash::sweep::run_sample(def, 7)});
    EXPECT_EQ(db.count(), 2u);
    // storing a sample twice is refused, and the batch is rolled back whole
    EXPECT_THROW(db.insert({lash::sweep::run_sample(def, 3), lash::sweep::run_sample(def, 2)}), lash::io::OutputError);
    EXPECT_EQ(db.count(), 2u);
  }
  lash::sweep::SweepDatabase db = lash::sweep::SweepDatabase::open(p, def);
  const auto missing = db.missing(def.samples);
  EXPECT_EQ(missing, (std::vector<std::uint64_t>{0, 1, 3, 4, 5, 6, 8, 9, 10, 11}));
  std::string other = kGood;
  other.replace(other.find("seed = 3"), 8, "seed = 4");
  try {
    (void)lash::sweep::SweepDatabase::open(p, parse(other));
    FAIL() << "a database of another sweep was opened";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "--db");
    EXPECT_NE(std::string(e.what()).find("different sweep"), std::string::npos);
  }
  // a file that is not a sweep database
  const fs::path junk = temp_path("junk.db");
  { std::ofstream(junk) << "not sqlite"; }
  EXPECT_THROW((void)lash::sweep::SweepDatabase::open(junk, def), lash::io::Error);
}

TEST(SweepSample, OutOfRangeValuesAreErrorsOfTheSampleNotOfTheFile) {
  const SweepDefinition def = parse(R"(
base = "paper-experiment.toml"
samples = 200
seed = 1
[set]
"simulation.duration" = 0.05
[parameters."plant.backlash.j0"]
distribution = "normal"
mean = 0.1
std = 0.1
)");
  int errors = 0;
  for (std::uint64_t i = 0; i < def.samples; ++i) {
    const auto r = lash::sweep::run_sample(def, i);
    if (r.values[0].get<double>() <= 0) {
      EXPECT_EQ(r.status, lash::sweep::SampleStatus::error);
      EXPECT_NE(r.message.find("plant.backlash.j0"), std::string::npos) << r.message;
      EXPECT_TRUE(r.baseline.is_null());
      ++errors;
    } else {
      EXPECT_EQ(r.status, lash::sweep::SampleStatus::ok) << r.message;
    }
  }
  // P(normal(0.1, 0.1) <= 0) = 0.159: about 32 of 200 (sd 5)
  EXPECT_GT(errors, 12);
  EXPECT_LT(errors, 55);
}

}  // namespace
