// Output writers: atomic writes leave no temporary file, CSV header and values, transmission curve,
// metrics JSON, output-folder checks, and the paper-claims logic on synthetic metrics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lash/io/output.hpp"
#include "lash/io/run_output.hpp"
#include "lash/sim/paper_claims.hpp"

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("lash-output-test-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(path)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

lash::sim::Trajectory small_trajectory() {
  lash::sim::Trajectory t;
  for (int i = 0; i < 5; ++i) {
    lash::sim::Trajectory::Row r{};
    for (std::size_t c = 0; c < r.size(); ++c) r[c] = 0.1 * i + 1e-7 * static_cast<double>(c) + (c == 3 ? 123456.789012 : 0.0);
    t.push(r);
  }
  return t;
}

}  // namespace

TEST(AtomicWrite, WritesContentAndLeavesNoTemporaryFile) {
  TempDir d;
  const fs::path p = d.path / "a.txt";
  lash::io::write_file_atomic(p, "hello\n");
  EXPECT_EQ(slurp(p), "hello\n");
  lash::io::write_file_atomic(p, "replaced");
  EXPECT_EQ(slurp(p), "replaced");
  EXPECT_EQ(d.entries(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicWrite, FailureThrowsNamesThePathAndLeavesNothing) {
  TempDir d;
  const fs::path p = d.path / "no-such-folder" / "a.txt";
  try {
    lash::io::write_file_atomic(p, "x");
    FAIL() << "no exception";
  } catch (const lash::io::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((d.path / "no-such-folder").string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(d.entries().empty());
}

TEST(AtomicWrite, RenameOntoADirectoryFailsAndRemovesTheTemporary) {
  TempDir d;
  fs::create_directories(d.path / "taken" / "inner");
  EXPECT_THROW(lash::io::write_file_atomic(d.path / "taken", "x"), lash::io::OutputError);
  EXPECT_EQ(d.entries(), std::vector<std::string>{"taken"});
}

TEST(OutputDir, CreatesAndProbesWithoutLeavingFiles) {
  TempDir d;
  const fs::path out = d.path / "x" / "y";
  lash::io::prepare_output_dir(out);
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(fs::is_empty(out));
}

TEST(OutputDir, UnderARegularFileIsAnErrorNamingThePath) {
  TempDir d;
  lash::io::write_file_atomic(d.path / "file", "x");
  const fs::path out = d.path / "file" / "out";
  try {
    lash::io::prepare_output_dir(out);
    FAIL() << "no exception";
  } catch (const lash::io::OutputError& e) {  // an output failure: exit status 3 in the CLI
    EXPECT_EQ(e.exit_status(), lash::io::ExitStatus::output);
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("--out:", 0), 0u) << m;
    EXPECT_NE(m.find(out.string()), std::string::npos) << m;
  }
  try {
    lash::io::prepare_output_dir(d.path / "file");
    FAIL() << "no exception";
  } catch (const lash::io::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a directory"), std::string::npos) << e.what();
  }
}

TEST(TrajectoryCsv, HeaderIsTheColumnNamesAndValuesRoundTrip) {
  const auto traj = small_trajectory();
  const std::string csv = lash::io::trajectory_csv(traj);
  const auto lines = split(csv, '\n');
  ASSERT_EQ(lines.size(), traj.size() + 2);  // header, rows, empty after the final newline
  EXPECT_TRUE(lines.back().empty());
  const auto header = split(lines[0], ',');
  ASSERT_EQ(header.size(), lash::sim::kColumns);
  for (std::size_t c = 0; c < header.size(); ++c) EXPECT_EQ(header[c], lash::sim::column_names()[c]);
  EXPECT_EQ(header[0], "t");
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const auto f = split(lines[i + 1], ',');
    ASSERT_EQ(f.size(), lash::sim::kColumns);
    for (std::size_t c = 0; c < f.size(); ++c) {
      const double v = std::stod(f[c]);
      const double ref = traj.row(i)[c];
      EXPECT_NEAR(v, ref, 1e-9 * std::max(1.0, std::fabs(ref))) << "row " << i << " col " << c;
    }
  }
  // 10 significant digits: 123456.789012 -> 123456.789
  EXPECT_NE(lines[1].find(",123456.789,"), std::string::npos) << lines[1];
}

TEST(TrajectoryCsv, NumberFormat) {
  EXPECT_EQ(lash::io::format_csv_number(0.0), "0");
  EXPECT_EQ(lash::io::format_csv_number(-1.5707963267948966), "-1.570796327");
  EXPECT_EQ(lash::io::format_csv_number(1e-12), "1e-12");
  EXPECT_EQ(lash::io::format_csv_number(0.1, 0), "0.1");  // shortest round trip
  EXPECT_EQ(lash::io::format_csv_number(std::nan("")), "");
  EXPECT_EQ(lash::io::format_csv_number(INFINITY), "");
}

TEST(TransmissionCsv, ColumnsAndSpecValues) {
  const std::string csv = lash::io::transmission_csv(16.0, 3201);
  const auto lines = split(csv, '\n');
  EXPECT_EQ(lines[0], "dtheta_over_j0,C_sigmoid_over_Kj0,C_deadzone_j0_over_Kj0,C_deadzone_4j0_over_Kj0");
  ASSERT_EQ(lines.size(), 3201u + 2u);
  // First row: dtheta/j0 = -16; last: +16; row 1600: 0.
  auto row = [&](std::size_t i) {
    std::vector<double> v;
    for (const auto& f : split(lines[i + 1], ',')) v.push_back(std::stod(f));
    return v;
  };
  EXPECT_DOUBLE_EQ(row(0)[0], -16.0);
  EXPECT_DOUBLE_EQ(row(3200)[0], 16.0);
  EXPECT_NEAR(row(1600)[1], 0.0, 1e-12);
  // dtheta = j0 (row 1700): sigmoid C(j0) = 0.0203 K j0 (docs/model.md §9 test 4); dead zone j0 gives 0.
  const auto r = row(1700);
  EXPECT_NEAR(r[0], 1.0, 1e-12);
  EXPECT_NEAR(r[1], 0.0203, 5e-5);
  EXPECT_NEAR(r[2], 0.0, 1e-12);
  EXPECT_NEAR(r[3], 0.0, 1e-12);
  // dtheta = 16 j0: sigmoid 16 - 4 tanh(4), dead zones 15 and 12.
  EXPECT_NEAR(row(3200)[1], 16.0 - 4.0 * std::tanh(4.0), 1e-9);
  EXPECT_NEAR(row(3200)[2], 15.0, 1e-12);
  EXPECT_NEAR(row(3200)[3], 12.0, 1e-12);
}

TEST(MetricsJson, OptionalsAreNullAndStatusIsReported) {
  lash::sim::Metrics m;
  m.kind = "regulation";
  m.static_error = 0.3;
  const auto j = lash::io::metrics_to_json(m);
  EXPECT_EQ(j["kind"], "regulation");
  EXPECT_DOUBLE_EQ(j["static_error"].get<double>(), 0.3);
  EXPECT_TRUE(j["hysteresis_width"].is_null());
  lash::sim::SimulationResult r;
  r.status = lash::sim::RunStatus::diverged;
  r.t_end = 3.5;
  r.diverged_state = "dtheta_e";
  r.diverged_value = INFINITY;
  const auto s = lash::io::run_status_json(r);
  EXPECT_EQ(s["status"], "diverged");
  EXPECT_EQ(s["diverged_state"], "dtheta_e");
  EXPECT_TRUE(s["diverged_value"].is_null());  // never a non-finite number in JSON
  EXPECT_DOUBLE_EQ(s["t_end"].get<double>(), 3.5);
}

TEST(DataPaths, EnvironmentOverrideComesFirst) {
  TempDir d;
  fs::create_directories(d.path / "scenarios");
  ::setenv("LASH_DATA_DIR", d.path.c_str(), 1);
  const auto dir = lash::io::scenario_dir();
  const auto cands = lash::io::figure_script_candidates();
  ::unsetenv("LASH_DATA_DIR");
  ASSERT_TRUE(dir.has_value());
  EXPECT_EQ(*dir, d.path / "scenarios");
  ASSERT_FALSE(cands.empty());
  EXPECT_EQ(cands.front(), d.path / "lash_figures.py");
  // Without the override the source tree is found.
  EXPECT_TRUE(lash::io::scenario_dir().has_value());
}

// ------------------------------------------------------------------ paper claims on synthetic data
namespace {
lash::sim::RunSummary summary(double static_error, double max_e, double width, double tv) {
  lash::sim::RunSummary s;
  lash::sim::Metrics m;
  m.static_error = static_error;
  m.max_abs_e_s = max_e;
  m.hysteresis_width = width;
  m.hysteresis_width_desired = width;
  m.u_tv_per_s = tv;
  m.u_tv_per_s_window = tv / 10;
  s.metrics = m;
  s.envelope_growth = 1.0;
  return s;
}
}  // namespace

TEST(PaperClaims, PassAndFailAndDivergence) {
  lash::sim::ScenarioRuns reg{summary(0.32, 0.33, 0, 30), summary(0.01, 0.01, 0, 20)};
  lash::sim::ScenarioRuns trk{summary(0, 0.3, 0.9, 7), summary(0, 0.1, 0.5, 6)};
  auto claims = lash::sim::evaluate_paper_claims(reg, trk);
  ASSERT_EQ(claims.size(), 5u);
  for (const auto& c : claims) EXPECT_TRUE(c.passed) << c.name;

  reg.baseline->metrics->static_error = 0.5;      // outside [0.2, 0.45]
  trk.compensated->metrics->max_abs_e_s = 0.25;    // not < 0.7 x 0.3
  trk.compensated->status = lash::sim::RunStatus::diverged;
  trk.compensated->t_end = 12.5;
  trk.compensated->diverged_state = "theta_e";
  claims = lash::sim::evaluate_paper_claims(reg, trk);
  EXPECT_FALSE(claims[0].passed);
  EXPECT_FALSE(claims[1].passed);
  EXPECT_NE(claims[1].note.find("diverged at t = 12.5 s in state theta_e"), std::string::npos) << claims[1].note;
  EXPECT_FALSE(claims[4].passed);
}

TEST(PaperClaims, AGrowingOscillationFailsEveryComparison) {
  lash::sim::ScenarioRuns reg{summary(0.32, 0.33, 0, 30), summary(0.01, 0.01, 0, 20)};
  lash::sim::ScenarioRuns trk{summary(0, 0.3, 0.9, 7), summary(0, 0.1, 0.5, 6)};
  trk.compensated->envelope_growth = 3.0;
  const auto claims = lash::sim::evaluate_paper_claims(reg, trk);
  EXPECT_TRUE(claims[0].passed);   // regulation runs are fine
  EXPECT_FALSE(claims[1].passed);  // tracking comparisons are not made on an unstable run
  EXPECT_FALSE(claims[2].passed);
  EXPECT_NE(claims[2].note.find("growing oscillation"), std::string::npos) << claims[2].note;
  EXPECT_FALSE(claims[4].passed);
}

TEST(PaperClaims, GrowingOscillationIsNamed) {
  lash::sim::RunSummary s = summary(0, 1, 1, 1);
  s.envelope_growth = 3.0;
  EXPECT_NE(s.behaviour().find("growing oscillation"), std::string::npos);
  s.envelope_growth = 1.0;
  EXPECT_EQ(s.behaviour(), "completed");
}

TEST(PaperClaims, EnvelopeGrowthOfASyntheticTrajectory) {
  lash::sim::Scenario sc;  // sine, period 10 s
  lash::sim::Trajectory t;
  for (int i = 0; i <= 5000; ++i) {
    lash::sim::Trajectory::Row r{};
    const double time = 0.01 * i;
    r[static_cast<std::size_t>(lash::sim::Column::t)] = time;
    r[static_cast<std::size_t>(lash::sim::Column::e_s)] = std::exp(0.05 * time) * std::sin(2.0 * M_PI * 0.1 * time);
    t.push(r);
  }
  const auto g = lash::sim::envelope_growth(t, sc);
  ASSERT_TRUE(g.has_value());
  // max over [40, 50] / max over [10, 20] = e^{0.05 * 30} up to where the peaks fall.
  EXPECT_NEAR(*g, std::exp(0.05 * 30.0), 0.1 * std::exp(1.5));
}
