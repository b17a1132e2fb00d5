// One schema drives every consumer: for every field of every parameter struct of a scenario (and of
// RealtimeParams), an out-of-range value is rejected by validate() and by the TOML loader with the
// same key path; the TOML writer and reader round-trip every key; known_keys() and key_table() are
// the schema's keys; docs/scenarios.md carries the schema's key table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lash/core/schema.hpp"
#include "lash/io/error.hpp"
#include "lash/io/scenario.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/sim/scenario.hpp"

namespace {

namespace schema = lash::schema;
using lash::sim::Scenario;

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

enum class Kind { number, integer, boolean, enumeration, optional_number, text };

/// One leaf field of a described struct, found by walking its schema.
struct Leaf {
  std::string path;
  Kind kind;
  schema::Range range;
  std::vector<std::string> names;  ///< enums: the table's names
  std::vector<int> values;         ///< enums: the table's values
};

std::string join(const std::string& prefix, const char* key) { return prefix.empty() ? key : prefix + "." + key; }

struct LeafLister {
  std::string prefix;
  std::vector<Leaf>* out;
  void add(const schema::Field& f, Kind k) { out->push_back({join(prefix, f.key), k, f.range, {}, {}}); }
  template <class T>
  void number(const schema::Field& f, T&) { add(f, Kind::number); }
  template <class I>
  void integer(const schema::Field& f, I&) { add(f, Kind::integer); }
  void boolean(const schema::Field& f, bool&) { add(f, Kind::boolean); }
  template <class E, std::size_t N>
  void enumeration(const schema::Field& f, E&, const schema::EnumName<E> (&names)[N]) {
    add(f, Kind::enumeration);
    for (const auto& n : names) {
      out->back().names.push_back(n.name);
      out->back().values.push_back(static_cast<int>(n.value));
    }
  }
  void optional_number(const schema::Field& f, std::optional<double>&) { add(f, Kind::optional_number); }
  void text(const schema::Field& f, std::string&) { add(f, Kind::text); }
  template <class S>
  void table(const schema::Table& t, S& s) {
    LeafLister sub{join(prefix, t.key), out};
    describe(sub, s);
  }
  template <class F>
  void derive(F&&) {}
};

template <class S>
std::vector<Leaf> leaves() {
  std::vector<Leaf> out;
  LeafLister l{"", &out};
  S s{};
  describe(l, s);
  return out;
}

/// Sets the leaf at `path` to `v` (numbers, integers, enums by value, bools by v != 0) or `text`.
struct Setter {
  std::string prefix;
  std::string path;
  double v = 0.0;
  std::string str;
  bool done = false;
  bool here(const schema::Field& f) { return !done && join(prefix, f.key) == path && (done = true); }
  template <class T>
  void number(const schema::Field& f, T& x) { if (here(f)) x = static_cast<T>(v); }
  template <class I>
  void integer(const schema::Field& f, I& x) { if (here(f)) x = static_cast<I>(v); }
  void boolean(const schema::Field& f, bool& x) { if (here(f)) x = v != 0.0; }
  template <class E, std::size_t N>
  void enumeration(const schema::Field& f, E& x, const schema::EnumName<E> (&)[N]) {
    if (here(f)) x = static_cast<E>(static_cast<int>(v));
  }
  void optional_number(const schema::Field& f, std::optional<double>& x) { if (here(f)) x = v; }
  void text(const schema::Field& f, std::string& x) { if (here(f)) x = str; }
  template <class S>
  void table(const schema::Table& t, S& s) {
    Setter sub{join(prefix, t.key), path, v, str};
    describe(sub, s);
    done = done || sub.done;
  }
  template <class F>
  void derive(F&&) {}
};

template <class S>
void set(S& s, const std::string& path, double v, const std::string& str = "") {
  Setter st{"", path, v, str};
  describe(st, s);
  ASSERT_TRUE(st.done) << path;
}

/// Values outside `r` (the ends themselves when open, beyond them when closed, NaN when any bound).
std::vector<double> bad_values(const schema::Range& r, bool integral) {
  std::vector<double> v;
  if (r.sign) return {0.5, 0.0, 2.0, -1.5};
  if (r.lo_bound == schema::Bound::open) v.insert(v.end(), {r.lo, r.lo - 1.0});
  if (r.lo_bound == schema::Bound::closed) v.push_back(r.lo - 1.0);
  if (r.hi_bound == schema::Bound::open) v.push_back(r.hi);
  if (r.hi_bound == schema::Bound::closed) v.push_back(r.hi + 1.0);
  if (!integral && r.checked()) v.push_back(kNan);
  if (!integral && r.finite && r.hi_bound == schema::Bound::none) v.push_back(kInf);
  if (!integral && r.finite && r.lo_bound == schema::Bound::none) v.push_back(-kInf);
  return v;
}

std::string toml_number(double v, bool integral) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  if (integral) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The ConfigError of loading an empty scenario with one --set override; nullopt when it loads.
std::optional<lash::io::ConfigError> load_error(const std::string& key, const std::string& value) {
  try {
    (void)lash::io::parse_scenario_file("", "<schema-test>", std::nullopt, {lash::io::Override{key, value}});
  } catch (const lash::io::ConfigError& e) {
    return e;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------------
TEST(Schema, EveryOutOfRangeValueIsRejectedByValidateAndByTheLoaderWithTheSameKeyPath) {
  int checked = 0;
  for (const Leaf& leaf : leaves<Scenario>()) {
    if (leaf.kind == Kind::number || leaf.kind == Kind::integer || leaf.kind == Kind::optional_number) {
      const bool integral = leaf.kind == Kind::integer;
      for (double bad : bad_values(leaf.range, integral)) {
        Scenario sc;
        set(sc, leaf.path, bad);
        const lash::ParamError e = sc.validate();
        ASSERT_FALSE(e.ok()) << leaf.path << " = " << bad;
        EXPECT_STREQ(e.field, leaf.path.c_str()) << bad << ": " << e.reason;
        const auto le = load_error(leaf.path, toml_number(bad, integral));
        ASSERT_TRUE(le.has_value()) << leaf.path << " = " << bad << " loads";
        EXPECT_EQ(le->key(), leaf.path) << le->what();
        EXPECT_EQ(le->exit_status(), lash::io::ExitStatus::bad_input);
        ++checked;
      }
    } else if (leaf.kind == Kind::enumeration) {
      Scenario sc;
      set(sc, leaf.path, 97.0);  // not in the name table
      const lash::ParamError e = sc.validate();
      ASSERT_FALSE(e.ok()) << leaf.path;
      EXPECT_STREQ(e.field, leaf.path.c_str());
      EXPECT_EQ(std::string(e.reason).rfind("must be one of " + leaf.names.front(), 0), 0u) << e.reason;
      const auto le = load_error(leaf.path, "\"no_such_value\"");
      ASSERT_TRUE(le.has_value()) << leaf.path;
      EXPECT_EQ(le->key(), leaf.path) << le->what();
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Schema, EveryWrongTypeIsRejectedByTheLoaderWithTheKeyPath) {
  for (const Leaf& leaf : leaves<Scenario>()) {
    const std::string wrong = leaf.kind == Kind::text ? "3" : "[1, 2]";
    const auto le = load_error(leaf.path, wrong);
    ASSERT_TRUE(le.has_value()) << leaf.path;
    EXPECT_EQ(le->key(), leaf.path) << le->what();
    EXPECT_NE(std::string(le->what()).find(": expected "), std::string::npos) << le->what();
  }
}

TEST(Schema, EnumRangesComeFromTheNameTables) {
  lash::FrictionParams<double> f;
  f.model = static_cast<lash::FrictionModel>(6);
  EXPECT_STREQ(f.validate().reason, "must be one of tustin_level, tustin_excess, tustin_gauss, paper_dynamic, lugre, dahl");
  f.model = lash::FrictionModel::paper_dynamic;
  EXPECT_TRUE(f.validate().ok());
  lash::BacklashParams<double> b;
  b.model = lash::BacklashModel::none;  // in the table, so valid and spelled in scenario files
  EXPECT_TRUE(b.validate().ok());
  EXPECT_EQ(lash::io::parse_scenario("[plant.backlash]\nmodel = \"none\"\n", "<t>").plant.backlash.model,
            lash::BacklashModel::none);
}

/// Valid non-default values to try for a leaf (the first ones that keep the scenario valid are used).
std::vector<double> other_values(const Leaf& leaf, double current) {
  std::vector<double> v;
  if (leaf.kind == Kind::enumeration) {
    for (int x : leaf.values) v.push_back(x);
  } else if (leaf.kind == Kind::boolean) {
    v = {current != 0.0 ? 0.0 : 1.0};
  } else if (leaf.kind == Kind::integer) {
    v = {current + 1, current + 2, current - 1};
  } else {
    v = {current * 2, current * 0.5, current + 0.25, 0.25, -0.5, 1.0, -1.0, 4096.0};
  }
  return v;
}

struct Getter {
  std::string prefix;
  std::string path;
  double v = kNan;
  template <class T>
  void number(const schema::Field& f, T& x) { if (join(prefix, f.key) == path) v = static_cast<double>(x); }
  template <class I>
  void integer(const schema::Field& f, I& x) { if (join(prefix, f.key) == path) v = static_cast<double>(x); }
  void boolean(const schema::Field& f, bool& x) { if (join(prefix, f.key) == path) v = x ? 1.0 : 0.0; }
  template <class E, std::size_t N>
  void enumeration(const schema::Field& f, E& x, const schema::EnumName<E> (&)[N]) {
    if (join(prefix, f.key) == path) v = static_cast<double>(static_cast<int>(x));
  }
  void optional_number(const schema::Field& f, std::optional<double>& x) {
    if (join(prefix, f.key) == path) v = x ? *x : 0.0;
  }
  void text(const schema::Field&, std::string&) {}
  template <class S>
  void table(const schema::Table& t, S& s) {
    Getter sub{join(prefix, t.key), path};
    describe(sub, s);
    if (!std::isnan(sub.v)) v = sub.v;
  }
  template <class F>
  void derive(F&&) {}
};

double get(Scenario& s, const std::string& path) {
  Getter g{"", path};
  describe(g, s);
  return g.v;
}

TEST(Schema, TomlWriterAndReaderRoundTripEveryKey) {
  // A sampled base so that the [sensors] keys may be set too.
  Scenario base;
  base.simulation.sample_rate = 1000.0;
  ASSERT_TRUE(base.validate().ok());
  for (const Leaf& leaf : leaves<Scenario>()) {
    int round_trips = 0;
    const double current = get(base, leaf.path);
    std::vector<double> candidates = other_values(leaf, current);
    if (leaf.kind == Kind::text) candidates = {0.0};
    for (double v : candidates) {
      if (leaf.kind != Kind::text && v == current && leaf.kind != Kind::enumeration) continue;
      Scenario sc = base;
      set(sc, leaf.path, v, leaf.path == "name" ? "round-trip" : "free text \"quoted\"");
      if (!sc.validate().ok()) continue;
      const std::string toml = lash::io::scenario_to_toml(sc);
      const Scenario back = lash::io::parse_scenario(toml, "<round-trip>");
      EXPECT_EQ(lash::io::scenario_to_json(back), lash::io::scenario_to_json(sc)) << leaf.path << " = " << v << "\n" << toml;
      ++round_trips;
    }
    EXPECT_GE(round_trips, 1) << leaf.path << ": no valid non-default value found";
  }
}

TEST(Schema, KnownKeysAreTheSchemaKeysPlusTheFileLevelOnes) {
  std::set<std::string> expected{"preset", "runs.baseline", "runs.compensated", "runs.baseline_mode"};
  std::vector<std::string> schema_keys;
  for (const Leaf& l : leaves<Scenario>()) {
    expected.insert(l.path);
    schema_keys.push_back(l.path);
  }
  const auto known = lash::io::known_keys();
  EXPECT_EQ(std::set<std::string>(known.begin(), known.end()), expected);
  EXPECT_EQ(known.size(), expected.size());  // no duplicates
  std::vector<std::string> table_keys;
  for (const auto& k : lash::io::key_table()) table_keys.push_back(k.key);
  EXPECT_EQ(table_keys, schema_keys);
}

TEST(Schema, KeyTableCarriesUnitsDefaultsAndRanges) {
  const auto table = lash::io::key_table();
  auto find = [&](const std::string& key) {
    for (const auto& k : table)
      if (k.key == key) return k;
    ADD_FAILURE() << key;
    return lash::io::KeyInfo{};
  };
  const auto j0 = find("plant.backlash.j0");
  EXPECT_EQ(j0.type, "number");
  EXPECT_EQ(j0.unit, "rad");
  EXPECT_EQ(j0.default_value, "0.1");
  EXPECT_EQ(j0.range, "finite and > 0");
  EXPECT_EQ(find("simulation.rtol").range, "in (0, 1)");
  EXPECT_EQ(find("simulation.decimation").default_value, "10");
  EXPECT_EQ(find("controller.outer_loop_sign").range, "+1 or -1");
  EXPECT_EQ(find("reference.kind").default_value, "\"sine\"");
  EXPECT_EQ(find("reference.kind").range, "one of sine | step | excitation");
  EXPECT_EQ(find("sensors.torque_limit").range, "> 0 (inf = no limit)");
  EXPECT_EQ(find("initial.theta_e").default_value, "");
}

// The compensator's error paths come from RealtimeParams' schema.
TEST(Schema, CompensatorConfigureNamesEveryFieldByItsPath) {
  int checked = 0;
  for (const Leaf& leaf : leaves<lash::RealtimeParams<double>>()) {
    if (leaf.kind != Kind::number && leaf.kind != Kind::enumeration) continue;
    const std::vector<double> bad = leaf.kind == Kind::enumeration ? std::vector<double>{97.0}
                                                                   : bad_values(leaf.range, false);
    for (double v : bad) {
      lash::RealtimeParams<double> p;
      set(p, leaf.path, v);
      const lash::ConfigureResult r = lash::RealtimeCompensator<double>().configure(p);
      ASSERT_FALSE(r.ok()) << leaf.path << " = " << v;
      EXPECT_STREQ(r.error.field, leaf.path.c_str()) << v << ": " << r.error.reason;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Schema, KeyOfFindsFieldsAndTables) {
  lash::PlantParams<double> p;
  EXPECT_STREQ(schema::key_of(p, p.backlash), "backlash");
  EXPECT_STREQ(schema::key_of(p, p.backlash.j0), "j0");
  EXPECT_STREQ(schema::key_of(p, p.Js), "Js");
  const schema::Field f = schema::field_of(p, p.friction.v_s);
  EXPECT_STREQ(f.unit, "rad/s");
  EXPECT_TRUE(f.range.contains(0.1));
  EXPECT_FALSE(f.range.contains(0.0));
  int unrelated = 0;
  EXPECT_EQ(schema::key_of(p, unrelated), nullptr);
}

TEST(ParamError, PrependAndFormat) {
  lash::ParamError e("j0", "must be finite and > 0", -0.1);
  e.prepend("backlash").prepend("plant");
  EXPECT_STREQ(e.field, "plant.backlash.j0");
  char buf[lash::ParamError::kMessageSize];
  e.format(buf, sizeof buf);
  EXPECT_STREQ(buf, "plant.backlash.j0: must be finite and > 0 (got -0.1)");
  e.format(buf, sizeof buf, "scenario");
  EXPECT_STREQ(buf, "scenario.plant.backlash.j0: must be finite and > 0 (got -0.1)");
  const lash::ParamError named("integrator", "must be a fixed-step integrator", 3.0, "rosenbrock4");
  named.format(buf, sizeof buf);
  EXPECT_STREQ(buf, "integrator: must be a fixed-step integrator (got rosenbrock4)");
  lash::ParamError ok;
  EXPECT_TRUE(ok.ok());
  ok.format(buf, sizeof buf);
  EXPECT_STREQ(buf, "ok");
  // A path longer than the buffer is truncated, never overrun.
  lash::ParamError deep("leaf", "r", 1.0);
  for (int i = 0; i < 40; ++i) deep.prepend("table");
  EXPECT_EQ(std::string(deep.field).size(), lash::ParamError::kPathSize - 1);
}

TEST(ErrorHierarchy, ExitStatusesAndOneFormat) {
  const lash::io::ConfigError c("plant.Js", "expected a number", "got string \"abc\"");
  EXPECT_STREQ(c.what(), "plant.Js: expected a number (got string \"abc\")");
  EXPECT_EQ(c.exit_status(), lash::io::ExitStatus::bad_input);
  const lash::io::OutputError o("--out", "cannot create directory", "/proc/lash: No such file or directory");
  EXPECT_EQ(o.exit_status(), lash::io::ExitStatus::output);
  EXPECT_EQ(static_cast<int>(o.exit_status()), 3);
  const lash::io::Error& base = o;
  EXPECT_EQ(base.key(), "--out");
  const lash::io::ConfigError from_param(lash::ParamError("j0", "must be finite and > 0", 0.0), "plant.backlash");
  EXPECT_STREQ(from_param.what(), "plant.backlash.j0: must be finite and > 0 (got 0)");
  EXPECT_EQ(from_param.key(), "plant.backlash.j0");
}

// ---------------------------------------------------------------------------------------------------
// docs/scenarios.md carries the key table generated from the schema, between two markers.
std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

std::string generated_key_table() {
  std::ostringstream os;
  os << "| key | type | default | unit | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : lash::io::key_table()) {
    os << "| `" << k.key << "` | " << k.type << " | " << (k.default_value.empty() ? "–" : "`" + cell(k.default_value) + "`")
       << " | " << (k.unit.empty() ? "–" : cell(k.unit)) << " | " << (k.range.empty() ? "–" : cell(k.range)) << " | "
       << cell(k.description) << " |\n";
  }
  return os.str();
}

TEST(Schema, DocsKeyTableIsTheSchema) {
  const std::string begin = "<!-- key table: generated from the schema (tests/unit/test_schema.cpp) -->\n";
  const std::string end = "<!-- end of key table -->";
  std::ifstream in(std::string(LASH_SOURCE_DIR) + "/docs/scenarios.md");
  ASSERT_TRUE(in) << "docs/scenarios.md";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const auto b = doc.find(begin);
  const auto e = doc.find(end);
  const std::string expected = generated_key_table();
  if (const char* out = std::getenv("LASH_WRITE_KEY_TABLE")) std::ofstream(out) << expected;
  ASSERT_NE(b, std::string::npos) << "marker missing; the table is:\n" << expected;
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), expected)
      << "docs/scenarios.md key table is out of date (LASH_WRITE_KEY_TABLE=FILE writes the new one)";
}

}  // namespace
