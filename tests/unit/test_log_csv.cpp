// lash/io/log_csv.hpp: reading actuator logs. Mapped and automatic layouts (explicit columns in any
// order, 1-based indices, lash's own trajectory CSVs with and without encoder readings, columns named
// like the signals), delimiters, comments, scales and the torque constant, and one test per bad log,
// each checking that the message names the file, the line, the column and the value.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "lash/io/log_csv.hpp"
#include "lash/io/output.hpp"
#include "lash/sim/simulator.hpp"

namespace {

namespace fs = std::filesystem;
using lash::io::ConfigError;
using lash::io::LogReadOptions;
using lash::io::LogSignal;
using lash::io::parse_log_csv;

constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// A log of n rows at 1 kHz: motor position sin(2 pi t), load position 0.1 sin, torque 2 cos, in the
/// column order "junk,tq,pos,t,load" (the delimiter `d`).
std::string make_log(std::size_t n, char d = ',', const std::string& preamble = "") {
  std::string s = preamble + "junk" + d + "tq" + d + "pos" + d + "t" + d + "load\n";
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.001 * static_cast<double>(i);
    s += "x" + std::to_string(i) + d + num(2 * std::cos(2 * kPi * t)) + d + num(std::sin(2 * kPi * t)) + d + num(t) + d +
         num(0.1 * std::sin(2 * kPi * t)) + "\n";
  }
  return s;
}

LogReadOptions mapped(const std::string& columns) {
  LogReadOptions o;
  o.columns = lash::io::parse_column_mapping(columns);
  return o;
}

/// The ConfigError message of f(), or "" when nothing (or something else) is thrown.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.exit_status(), lash::io::ExitStatus::bad_input);
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ConfigError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no exception";
  return "";
}

/// Expect every fragment in the message.
void expect_message(const std::string& msg, const std::vector<std::string>& parts) {
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "missing \"" << p << "\" in: " << msg;
}

/// Replace line `line` (1-based) of `text`.
std::string replace_line(const std::string& text, std::size_t line, const std::string& with) {
  std::size_t pos = 0;
  for (std::size_t i = 1; i < line; ++i) pos = text.find('\n', pos) + 1;
  const std::size_t end = text.find('\n', pos);
  return text.substr(0, pos) + with + text.substr(end);
}

// ------------------------------------------------------------------------------------ good logs
TEST(LogCsv, ExplicitMappingAnyOrderCommentsExtraColumnsAndScales) {
  const std::string text = "# bench log\n\n# exported by a drive\n" + make_log(200) + "\n# trailer\n";
  LogReadOptions o = mapped(" time = t , motor_position=pos,load_position=load,torque=tq");
  o.scales.push_back(lash::io::parse_log_scale("torque=35.15"));
  o.scales.push_back(lash::io::parse_log_scale("time=1e-3"));  // milliseconds -> seconds, say
  o.scales.push_back(lash::io::parse_log_scale("motor_position=+2"));
  const auto f = parse_log_csv(text, "bench.csv", o);
  ASSERT_EQ(f.log.size(), 200u);
  EXPECT_EQ(f.layout, "columns");
  EXPECT_EQ(f.delimiter, ',');
  EXPECT_EQ(f.log.source, "bench.csv");
  for (std::size_t i : {0u, 1u, 57u, 199u}) {
    const double t = 0.001 * static_cast<double>(i);
    EXPECT_DOUBLE_EQ(f.log.t[i], 1e-3 * t);
    EXPECT_DOUBLE_EQ(f.log.motor_position[i], 2 * std::sin(2 * kPi * t));
    EXPECT_DOUBLE_EQ(f.log.load_position[i], 0.1 * std::sin(2 * kPi * t));
    EXPECT_DOUBLE_EQ(f.log.torque[i], 35.15 * 2 * std::cos(2 * kPi * t));
  }
  EXPECT_TRUE(f.log.motor_velocity.empty());
  EXPECT_TRUE(f.log.reference.empty());
  EXPECT_NEAR(f.median_period, 1e-6, 1e-18);
  EXPECT_LT(f.max_period_deviation, 1e-6);
  ASSERT_EQ(f.columns.size(), 4u);  // in LogSignal order
  EXPECT_EQ(f.columns[0].signal, LogSignal::time);
  EXPECT_EQ(f.columns[0].index, 3u);
  EXPECT_EQ(f.columns[3].signal, LogSignal::torque);
  EXPECT_EQ(f.columns[3].column, "tq");
  EXPECT_DOUBLE_EQ(f.columns[3].scale, 35.15);
}

TEST(LogCsv, OneBasedIndicesSemicolonAndTabDelimiters) {
  for (char d : {';', '\t'}) {
    const auto f = parse_log_csv(make_log(150, d), "x.csv", mapped("time=4,motor_position=3,torque=2"));
    ASSERT_EQ(f.log.size(), 150u);
    EXPECT_EQ(f.delimiter, d);
    EXPECT_DOUBLE_EQ(f.log.t[100], 0.1);
    EXPECT_DOUBLE_EQ(f.log.motor_position[100], std::sin(2 * kPi * 0.1));
    EXPECT_DOUBLE_EQ(f.log.torque[100], 2 * std::cos(2 * kPi * 0.1));
    EXPECT_FALSE(f.log.has_load());
  }
  // A header name wins over an index: columns named "2" and "1".
  std::string rows;
  for (int i = 0; i < 120; ++i) rows += num(i * 0.01) + "," + num(std::sin(i * 0.1)) + ",7\n";
  const auto g = parse_log_csv("a,2,1\n" + rows, "n.csv", mapped("time=a,motor_position=2,torque=1"));
  EXPECT_DOUBLE_EQ(g.log.motor_position[10], std::sin(1.0));
  EXPECT_DOUBLE_EQ(g.log.torque[10], 7.0);  // the column named "1", not the first one
}

TEST(LogCsv, QuotedHeaderCrLfBomAndPlusSign) {
  std::string s = "\xEF\xBB\xBF\"time\",\"motor_position\",\"torque\"\r\n";
  for (int i = 0; i < 100; ++i) s += num(i * 0.5) + ", +" + num(0.01 * i) + " ,\"-1.5\"\r\n";
  const auto f = parse_log_csv(s, "q.csv");
  EXPECT_EQ(f.layout, "signal names");
  ASSERT_EQ(f.log.size(), 100u);
  EXPECT_DOUBLE_EQ(f.log.motor_position[99], 0.99);
  EXPECT_DOUBLE_EQ(f.log.torque[3], -1.5);
  EXPECT_DOUBLE_EQ(f.median_period, 0.5);
}

TEST(LogCsv, SignalNamesLayoutReadsEveryNamedSignal) {
  std::string s = "current,time,motor_position,motor_velocity,other\n";
  for (int i = 0; i < 100; ++i) s += num(0.5 + i) + "," + num(i * 1e-3) + "," + num(1e-3 * i * i) + "," + num(2e-3 * i) + ",abc\n";
  LogReadOptions o;
  o.scales.push_back({LogSignal::current, 0.25});  // K_T [N m/A]
  const auto f = parse_log_csv(s, "sig.csv", o);
  EXPECT_EQ(f.layout, "signal names");
  ASSERT_EQ(f.log.size(), 100u);
  EXPECT_DOUBLE_EQ(f.log.torque[10], 0.25 * 10.5);  // U = K_T i
  EXPECT_DOUBLE_EQ(f.log.motor_velocity[10], 0.02);
  EXPECT_TRUE(f.log.load_position.empty());
}

/// lash's own CSVs: no mapping needed. The exact positions when the controller had ideal sensors; the
/// encoder readings (theta_*_meas, multiples of the count) when it read quantised encoders.
TEST(LogCsv, LashTrajectoryCsvsNeedNoMapping) {
  lash::sim::Scenario sc;
  sc.simulation.duration = 0.5;
  sc.simulation.sample_rate = 1000.0;
  const auto exact = lash::sim::simulate(sc);
  ASSERT_TRUE(exact.ok());
  const std::string csv = lash::io::trajectory_csv(exact.trajectory, 17);
  auto o = LogReadOptions{};
  const auto f = parse_log_csv(csv, "compensated.csv", o);
  EXPECT_EQ(f.layout, "lash trajectory (encoder readings)");
  ASSERT_EQ(f.log.size(), exact.trajectory.size());
  for (std::size_t i = 0; i < f.log.size(); i += 37) {
    EXPECT_EQ(f.log.t[i], exact.trajectory.at(i, lash::sim::Column::t));
    EXPECT_EQ(f.log.motor_position[i], exact.trajectory.at(i, lash::sim::Column::theta_e));
    EXPECT_EQ(f.log.load_position[i], exact.trajectory.at(i, lash::sim::Column::theta_s));
    EXPECT_EQ(f.log.torque[i], exact.trajectory.at(i, lash::sim::Column::U));
    EXPECT_EQ(f.log.motor_velocity[i], exact.trajectory.at(i, lash::sim::Column::dtheta_e));
    EXPECT_EQ(f.log.load_velocity[i], exact.trajectory.at(i, lash::sim::Column::dtheta_s));
    EXPECT_EQ(f.log.reference[i], exact.trajectory.at(i, lash::sim::Column::theta_sd));
  }
  ASSERT_EQ(f.columns.size(), 7u);
  EXPECT_EQ(f.columns[1].column, "theta_e_meas");
  EXPECT_EQ(f.columns[2].column, "theta_s_meas");

  // Quantised encoders: the positions read are the readings, not the true angles.
  sc.sensors.motor.counts_per_rev = 2048;
  sc.sensors.load.counts_per_rev = 512;
  const auto q = lash::sim::simulate(sc);
  ASSERT_TRUE(q.ok());
  const auto g = parse_log_csv(lash::io::trajectory_csv(q.trajectory, 17), "q.csv");
  const double qe = sc.sensors.motor.quantum(), qs = sc.sensors.load.quantum();
  std::size_t off_grid = 0;
  for (std::size_t i = 0; i < g.log.size(); ++i) {
    EXPECT_NEAR(std::remainder(g.log.motor_position[i], qe), 0.0, 1e-12) << i;
    EXPECT_NEAR(std::remainder(g.log.load_position[i], qs), 0.0, 1e-12) << i;
    off_grid += g.log.motor_position[i] != q.trajectory.at(i, lash::sim::Column::theta_e) ? 1u : 0u;
  }
  EXPECT_GT(off_grid, g.log.size() / 2);

  // A CSV of the older 32 columns (no encoder-reading columns): the exact positions.
  std::string old_csv;
  for (std::size_t pos = 0; pos < csv.size();) {
    const std::size_t end = csv.find('\n', pos);
    std::string line = csv.substr(pos, end - pos);
    for (int k = 0; k < 2; ++k) line = line.substr(0, line.rfind(','));
    old_csv += line + "\n";
    pos = end + 1;
  }
  const auto h = parse_log_csv(old_csv, "old.csv");
  EXPECT_EQ(h.layout, "lash trajectory");
  EXPECT_EQ(h.columns[1].column, "theta_e");

  // A duration that is not a whole number of recording intervals: the simulator's extra final row
  // (0.5 ms after the one before) is dropped, the rest is uniform.
  sc.simulation.duration = 0.5005;
  const auto r = lash::sim::simulate(sc);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.trajectory.size(), 502u);
  const auto k = parse_log_csv(lash::io::trajectory_csv(r.trajectory), "odd.csv");
  EXPECT_EQ(k.dropped_rows, 1u);
  EXPECT_EQ(k.log.size(), 501u);
  EXPECT_DOUBLE_EQ(k.log.t.back(), 0.5);
}

TEST(LogCsv, ReadsAFile) {
  const fs::path dir = fs::temp_directory_path() / ("lash_log_csv_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "log.csv";
  std::ofstream(p) << make_log(300);
  const auto log = lash::io::read_log_csv(p, mapped("time=t,motor_position=pos,torque=tq"));
  EXPECT_EQ(log.size(), 300u);
  EXPECT_EQ(log.source, p.string());
  EXPECT_NEAR(log.sample_period(), 1e-3, 1e-15);
  fs::remove_all(dir);
}

// ------------------------------------------------------------------------------------ bad logs
TEST(LogCsvErrors, UnreadableAndEmptyFiles) {
  const fs::path dir = fs::temp_directory_path() / ("lash_log_csv_e" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path missing = dir / "nope.csv";
  expect_message(error_of([&] { lash::io::read_log_csv(missing); }), {missing.string(), "cannot read log file"});
  expect_message(error_of([&] { lash::io::read_log_csv(dir); }), {dir.string(), "cannot read log file", "is a directory"});
  const fs::path empty = dir / "empty.csv";
  std::ofstream(empty).flush();
  expect_message(error_of([&] { lash::io::read_log_csv(empty); }), {empty.string(), "empty log"});
  const fs::path comments = dir / "comments.csv";
  std::ofstream(comments) << "# only\n\n   # comments\n";
  expect_message(error_of([&] { lash::io::read_log_csv(comments); }), {comments.string(), "empty log"});
  fs::remove_all(dir);
}

TEST(LogCsvErrors, MissingHeader) {
  std::string s = "# c\n";
  for (int i = 0; i < 150; ++i) s += num(i * 1e-3) + "," + num(std::sin(i * 0.1)) + ",1\n";
  expect_message(error_of([&] { parse_log_csv(s, "nohead.csv", mapped("time=1,motor_position=2,torque=3")); }),
                 {"nohead.csv:2", "missing header", "got \"0,0,1\""});
}

TEST(LogCsvErrors, MappedColumnMissingFromTheHeader) {
  expect_message(error_of([&] { parse_log_csv(make_log(150), "m.csv", mapped("time=t,motor_position=enc,torque=tq")); }),
                 {"m.csv:1", "mapped column \"enc\"", "motor_position=enc", "not in the header", "header: junk, tq, pos, t, load"});
  expect_message(error_of([&] { parse_log_csv(make_log(150), "m.csv", mapped("time=9,motor_position=pos,torque=tq")); }),
                 {"m.csv:1", "column index 9", "time=9", "the header has 5 columns"});
  std::string dup = replace_line(make_log(150), 1, "junk,tq,pos,t,pos");
  expect_message(error_of([&] { parse_log_csv(dup, "d.csv", mapped("time=t,motor_position=pos,torque=tq")); }),
                 {"d.csv:1", "column \"pos\"", "occurs 2 times", "ambiguous"});
  // No mapping and an unknown header.
  expect_message(error_of([&] { parse_log_csv(make_log(150), "u.csv"); }), {"u.csv:1", "no --columns mapping", "header: junk"});
  // Required signals.
  expect_message(error_of([&] { parse_log_csv(make_log(150), "r.csv", mapped("time=t,torque=tq")); }),
                 {"r.csv:1", "motor_position is not mapped (--columns)"});
  expect_message(error_of([&] { parse_log_csv(make_log(150), "r.csv", mapped("time=t,motor_position=pos")); }),
                 {"r.csv:1", "neither torque nor current is mapped"});
  LogReadOptions need_load = mapped("time=t,motor_position=pos,torque=tq");
  need_load.require_load_position = true;
  expect_message(error_of([&] { parse_log_csv(make_log(150), "r.csv", need_load); }),
                 {"r.csv:1", "load_position is not mapped", "two-mass model needs the load encoder"});
}

TEST(LogCsvErrors, MappingAndScaleText) {
  expect_message(error_of([] { lash::io::parse_column_mapping("time=t,motor_pos=enc,torque=tq"); }),
                 {"--columns", "unknown signal \"motor_pos\"", "known: time, motor_position, load_position, torque",
                  "got \"motor_pos=enc\""});
  expect_message(error_of([] { lash::io::parse_column_mapping("time=t,motor_position"); }),
                 {"--columns", "expected signal=COL", "got \"motor_position\""});
  expect_message(error_of([] { lash::io::parse_column_mapping("time=,torque=x"); }), {"--columns", "non-empty", "got \"time=\""});
  expect_message(error_of([] { lash::io::parse_column_mapping("time=a,time=b"); }), {"--columns", "\"time\" mapped twice"});
  expect_message(error_of([] { lash::io::parse_column_mapping(""); }), {"--columns", "empty mapping"});
  expect_message(error_of([] { lash::io::parse_log_scale("torque=abc"); }),
                 {"--scale", "torque: the factor must be a finite non-zero number", "got \"torque=abc\""});
  expect_message(error_of([] { lash::io::parse_log_scale("torque=0"); }), {"--scale", "non-zero", "got \"torque=0\""});
  expect_message(error_of([] { lash::io::parse_log_scale("torque=inf"); }), {"--scale", "finite"});
  expect_message(error_of([] { lash::io::parse_log_scale("torq=2"); }), {"--scale", "unknown signal \"torq\""});
  expect_message(error_of([] { lash::io::parse_log_scale("2"); }), {"--scale", "expected signal=FACTOR", "got \"2\""});
  // A scale for a signal that is not read, and a signal scaled twice.
  LogReadOptions o = mapped("time=t,motor_position=pos,torque=tq");
  o.scales.push_back({LogSignal::load_velocity, 2.0});
  expect_message(error_of([&] { parse_log_csv(make_log(150), "s.csv", o); }),
                 {"--scale", "\"load_velocity\" is scaled but not read", "load_velocity=2"});
  o.scales = {{LogSignal::torque, 2.0}, {LogSignal::torque, 3.0}};
  expect_message(error_of([&] { parse_log_csv(make_log(150), "s.csv", o); }), {"--scale", "\"torque\" scaled twice", "torque=3"});
}

TEST(LogCsvErrors, CurrentNeedsATorqueConstantAndExcludesTorque) {
  expect_message(error_of([&] { parse_log_csv(make_log(150), "c.csv", mapped("time=t,motor_position=pos,current=tq")); }),
                 {"--scale", "current is mapped but has no torque constant", "--scale current=K_T"});
  LogReadOptions o = mapped("time=t,motor_position=pos,current=tq,torque=load");
  o.scales.push_back({LogSignal::current, 0.1});
  expect_message(error_of([&] { parse_log_csv(make_log(150), "c.csv", o); }),
                 {"c.csv:1", "both torque and current are mapped", "map one"});
  o = mapped("time=t,motor_position=pos,current=tq");
  o.scales.push_back({LogSignal::current, 0.1});
  const auto f = parse_log_csv(make_log(150), "c.csv", o);
  EXPECT_DOUBLE_EQ(f.log.torque[0], 0.2);  // 0.1 N m/A * 2 A
}

/// A bad cell at data row 42: file line 44 (two comment lines and the header come first), so the
/// message's line number counts the file's lines, comments and blank lines included.
TEST(LogCsvErrors, BadCellsNameTheLineAndTheColumn) {
  const std::string base = make_log(150, ',', "# a\n\n");  // header on line 3, data row i on line 4 + i
  const auto o = mapped("time=t,motor_position=pos,torque=tq");
  auto with_row_40 = [&](const std::string& row) { return replace_line(base, 44, row); };
  expect_message(error_of([&] { parse_log_csv(with_row_40("x,1.0,abc,0.04,0"), "b.csv", o); }),
                 {"b.csv:44: column \"pos\" (motor_position): not a number (got \"abc\")"});
  expect_message(error_of([&] { parse_log_csv(with_row_40("x,NaN,0.1,0.04,0"), "b.csv", o); }),
                 {"b.csv:44: column \"tq\" (torque): not finite (NaN or inf) (got \"NaN\")"});
  expect_message(error_of([&] { parse_log_csv(with_row_40("x,1,-inf,0.04,0"), "b.csv", o); }),
                 {"b.csv:44: column \"pos\" (motor_position): not finite", "got \"-inf\""});
  expect_message(error_of([&] { parse_log_csv(with_row_40("x,1,1e999,0.04,0"), "b.csv", o); }),
                 {"b.csv:44: column \"pos\"", "not finite", "got \"1e999\""});
  expect_message(error_of([&] { parse_log_csv(with_row_40("x,1, ,0.04,0"), "b.csv", o); }),
                 {"b.csv:44: column \"pos\" (motor_position): empty cell"});
  expect_message(error_of([&] { parse_log_csv(with_row_40("x,1,+-2,0.04,0"), "b.csv", o); }),
                 {"b.csv:44: column \"pos\"", "not a number", "got \"+-2\""});
  // A bad cell in a column that is not read is ignored.
  EXPECT_EQ(parse_log_csv(with_row_40("anything,1,0.5,0.04,nan"), "b.csv", o).log.motor_position[40], 0.5);
  // Underflow is a number (0 or subnormal), not an error.
  EXPECT_EQ(parse_log_csv(with_row_40("x,1,1e-400,0.04,0"), "b.csv", o).log.motor_position[40], 0.0);
}

TEST(LogCsvErrors, RowsWithTheWrongNumberOfFields) {
  const std::string base = make_log(150);
  const auto o = mapped("time=t,motor_position=pos,torque=tq");
  expect_message(error_of([&] { parse_log_csv(replace_line(base, 11, "x,1,0.5,0.009"), "f.csv", o); }),
                 {"f.csv:11", "has 4 fields, the header has 5", "delimiter ','", "got \"x,1,0.5,0.009\""});
  expect_message(error_of([&] { parse_log_csv(replace_line(base, 11, "x,1,0.5,0.009,0,9"), "f.csv", o); }),
                 {"f.csv:11", "has 6 fields, the header has 5"});
}

TEST(LogCsvErrors, TimeMustIncreaseStrictly) {
  const std::string base = make_log(150);
  const auto o = mapped("time=t,motor_position=pos,torque=tq");
  // Data row 60 (line 62) repeats line 61 (t = 0.059), then goes backwards.
  const std::size_t l61 = [&] {
    std::size_t p = 0;
    for (int i = 1; i < 61; ++i) p = base.find('\n', p) + 1;
    return p;
  }();
  const std::string line61 = base.substr(l61, base.find('\n', l61) - l61);
  expect_message(error_of([&] { parse_log_csv(replace_line(base, 62, line61), "t.csv", o); }),
                 {"t.csv:62: column \"t\" (time): duplicated time (the same as line 61)", "got 0.059"});
  expect_message(error_of([&] { parse_log_csv(replace_line(base, 62, "x,1,0.5,0.0585,0"), "t.csv", o); }),
                 {"t.csv:62: column \"t\" (time): time not increasing (line 61 has 0.059)", "got 0.0585"});
}

TEST(LogCsvErrors, IrregularSamplingBeyondTheTolerance) {
  const std::string base = make_log(150);
  auto o = mapped("time=t,motor_position=pos,torque=tq");
  // Row 80 at 0.08002 instead of 0.080: the interval from row 79 is 1.02 ms (2 % off the 1 ms median).
  const std::string jitter = replace_line(base, 82, "x,1,0.5,0.08002,0");
  expect_message(error_of([&] { parse_log_csv(jitter, "j.csv", o); }),
                 {"j.csv:82: column \"t\" (time): irregular sampling", "interval from line 81 is 0.00102 s",
                  "2 % from the median period 0.001 s (tolerance 1 %)", "got t = 0.08002"});
  o.sampling_tolerance = 0.025;  // 2.5 %: accepted
  const auto f = parse_log_csv(jitter, "j.csv", o);
  EXPECT_NEAR(f.max_period_deviation, 0.02, 1e-9);
  // A gap (a lost sample) is irregular too.
  std::string gap = base;
  gap = replace_line(gap, 82, "#");  // row 80 commented out: a 2 ms interval
  o.sampling_tolerance = 0.01;
  expect_message(error_of([&] { parse_log_csv(gap, "g.csv", o); }),
                 {"g.csv:83", "irregular sampling", "interval from line 81 is 0.002 s", "100 %"});
}

TEST(LogCsvErrors, TooFewSamples) {
  const auto o = mapped("time=t,motor_position=pos,torque=tq");
  expect_message(error_of([&] { parse_log_csv(make_log(99), "few.csv", o); }),
                 {"few.csv: too few samples: 99 data rows, at least 100 needed"});
  expect_message(error_of([&] { parse_log_csv(make_log(0), "few.csv", o); }), {"few.csv", "0 data rows"});
  auto lenient = o;
  lenient.min_samples = 50;
  EXPECT_EQ(parse_log_csv(make_log(99), "few.csv", lenient).log.size(), 99u);
}

TEST(LogCsvErrors, NoMotion) {
  std::string s = "t,enc,tq\n# comment\n";
  for (int i = 0; i < 200; ++i) s += num(i * 1e-3) + "," + num(1.5 + (i % 2 ? 2e-4 : 0.0)) + ",0.3\n";
  const auto o = mapped("time=t,motor_position=enc,torque=tq");
  expect_message(error_of([&] { parse_log_csv(s, "still.csv", o); }),
                 {"still.csv: column \"enc\" (motor_position): no motion", "spans 0.0002", "lines 3-202",
                  "minimum motion 0.001", "got min 1.5, max 1.5002"});
  auto fine = o;
  fine.min_motion = 1e-4;
  EXPECT_EQ(parse_log_csv(s, "still.csv", fine).log.size(), 200u);
  // The threshold applies after scaling (e.g. encoder counts -> rad).
  auto scaled = o;
  scaled.scales.push_back({LogSignal::motor_position, 10.0});
  EXPECT_EQ(parse_log_csv(s, "still.csv", scaled).log.size(), 200u);
}

TEST(LogCsvErrors, OptionsAreChecked) {
  auto o = mapped("time=t,motor_position=pos,torque=tq");
  o.sampling_tolerance = -0.1;
  expect_message(error_of([&] { parse_log_csv(make_log(150), "o.csv", o); }), {"sampling tolerance", "got -0.1"});
}

}  // namespace
