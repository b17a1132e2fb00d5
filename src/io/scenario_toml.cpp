// Scenario files (TOML) <-> lash::sim::Scenario. Format: docs/scenarios.md.
//
// ONE PLACE PER STRUCT. Each parameter struct has a `describe(V& v, Struct& s)` function below that
// lists its fields with their TOML key:
//
//     v.number("j0", b.j0);                       // double
//     v.integer("decimation", s.decimation);      // int
//     v.boolean("projection", o.projection);      // bool
//     v.enumeration("model", b.model, kBacklashModels);   // enum, spelled by a {name, value} table
//     v.table("backlash", p.backlash);            // nested struct -> [plant.backlash]
//
// The same description drives every visitor: Reader (TOML -> struct, with type checks, unknown-key
// detection and suggestions), TomlWriter (struct -> TOML, used for round trips), JsonWriter (struct ->
// run.json) and KeyLister (the list of key paths). `--set key=value` overrides are merged into the TOML
// document before reading, so they go through the same table and give the same errors.
//
// To add a struct (e.g. a [sensors] table with SensorParams, or torque-saturation keys):
//   1. add the field to lash::sim::Scenario (or the owning struct) with a default and a validate();
//   2. write `template <class V> void describe(V& v, SensorParams<double>& s) { v.number("noise", s.noise); ... }`
//      here (and an enum name table if it has enums);
//   3. add `v.table("sensors", s.sensors);` to describe(V&, sim::Scenario&) (or a v.number(...) line to
//      the owning struct's describe for single keys such as controller.U_max).
// Nothing else changes: reading, writing, --set, run.json and the suggestions follow. Document the
// keys in docs/scenarios.md.
#include "lash/io/scenario.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "lash/control/presets.hpp"
#include "lash/io/config_error.hpp"

namespace lash::io {
namespace {

// ------------------------------------------------------------------ enum spellings
template <typename E>
struct EnumName {
  std::string_view name;
  E value;
};

constexpr std::array<EnumName<FrictionModel>, 4> kFrictionModels{{{"tustin_level", FrictionModel::tustin_level},
                                                                 {"tustin_excess", FrictionModel::tustin_excess},
                                                                 {"tustin_gauss", FrictionModel::tustin_gauss},
                                                                 {"paper_dynamic", FrictionModel::paper_dynamic}}};
constexpr std::array<EnumName<BacklashModel>, 2> kBacklashModels{
    {{"sigmoid", BacklashModel::sigmoid}, {"deadzone", BacklashModel::deadzone}}};
constexpr std::array<EnumName<DeadzoneHalfwidth>, 2> kHalfwidths{
    {{"j0", DeadzoneHalfwidth::j0}, {"4j0", DeadzoneHalfwidth::four_j0}}};
constexpr std::array<EnumName<LoadTorqueScaling>, 2> kScalings{
    {{"paper", LoadTorqueScaling::paper}, {"physical", LoadTorqueScaling::physical}}};
constexpr std::array<EnumName<ControllerMode>, 3> kModes{{{"compensated", ControllerMode::compensated},
                                                         {"observers_off", ControllerMode::observers_off},
                                                         {"pure_pd", ControllerMode::pure_pd}}};
constexpr std::array<EnumName<ControllerMode>, 2> kBaselineModes{
    {{"observers_off", ControllerMode::observers_off}, {"pure_pd", ControllerMode::pure_pd}}};
constexpr std::array<EnumName<AccelSource>, 2> kAccelSources{
    {{"oracle", AccelSource::oracle}, {"filter", AccelSource::filter}}};
constexpr std::array<EnumName<MuNominal>, 2> kMuNominals{
    {{"printed", MuNominal::printed}, {"consistent", MuNominal::consistent}}};
constexpr std::array<EnumName<J0ObserverVariant>, 2> kVariants{
    {{"A", J0ObserverVariant::A}, {"B", J0ObserverVariant::B}}};
constexpr std::array<EnumName<CMode>, 3> kCModes{
    {{"fixed_initial", CMode::fixed_initial}, {"online", CMode::online}, {"true", CMode::oracle}}};
constexpr std::array<EnumName<ReferenceKind>, 2> kReferenceKinds{
    {{"sine", ReferenceKind::sine}, {"step", ReferenceKind::step}}};
constexpr std::array<EnumName<sim::Integrator>, 5> kIntegrators{{{"euler", sim::Integrator::euler},
                                                                 {"rk4", sim::Integrator::rk4},
                                                                 {"dopri5", sim::Integrator::dopri5},
                                                                 {"rosenbrock4", sim::Integrator::rosenbrock4},
                                                                 {"auto", sim::Integrator::auto_switch}}};

template <typename E, std::size_t N>
std::string_view name_of(const std::array<EnumName<E>, N>& names, E v) noexcept {
  for (const auto& n : names)
    if (n.value == v) return n.name;
  return "?";
}

// ------------------------------------------------------------------ the key table (one place)
template <class V>
void describe(V& v, FrictionParams<double>& f) {
  v.enumeration("model", f.model, kFrictionModels);
  v.number("a0", f.a0);
  v.number("a1", f.a1);
  v.number("a2", f.a2);
  v.number("v_s", f.v_s);
  v.number("eps", f.eps);
  v.number("stick_band", f.stick_band);
  v.number("G", f.G);
  v.number("lambda", f.lambda);
}

template <class V>
void describe(V& v, BacklashParams<double>& b) {
  v.enumeration("model", b.model, kBacklashModels);
  v.number("j0", b.j0);
  v.enumeration("deadzone_halfwidth", b.deadzone_halfwidth, kHalfwidths);
}

template <class V>
void describe(V& v, PlantParams<double>& p) {
  v.number("Jm", p.Jm);
  v.number("fm", p.fm);
  v.number("Js", p.Js);
  v.number("K", p.K);
  v.number("N0", p.N0);
  v.enumeration("load_torque_scaling", p.load_torque_scaling, kScalings);
  v.table("friction", p.friction);
  v.table("backlash", p.backlash);
}

template <class V>
void describe(V& v, NominalModel<double>& m) {
  v.number("Jm", m.Jm);
  v.number("fm", m.fm);
  v.number("Js", m.Js);
  v.number("K", m.K);
  v.number("N0", m.N0);
  v.number("a0", m.a0);
  v.number("a2", m.a2);
  v.number("G", m.G);
  v.number("v_s", m.v_s);
  v.number("j0", m.j0);
  v.enumeration("load_torque_scaling", m.load_torque_scaling, kScalings);
}

template <class V>
void describe(V& v, Gains<double>& g) {
  v.number("KP1", g.KP1);
  v.number("KD1", g.KD1);
  v.number("KP2", g.KP2);
  v.number("KD2", g.KD2);
  v.number("k1", g.k1);
}

template <class V>
void describe(V& v, FrictionObserverParams<double>& o) {
  v.number("k0", o.k0);
  v.number("lambda", o.lambda);
  v.enumeration("mu_nominal", o.mu_nominal, kMuNominals);
  v.number("mu_hat0", o.mu_hat0);
  v.number("eps", o.eps);
}

template <class V>
void describe(V& v, BacklashObserverParams<double>& o) {
  v.enumeration("variant", o.variant, kVariants);
  v.number("k2", o.k2);
  v.number("k3", o.k3);
  v.number("j0_hat0", o.j0_hat0);
  v.enumeration("c_mode", o.c_mode, kCModes);
  v.number("j0_min", o.j0_min);
  v.boolean("projection", o.projection);
  v.number("j0_max", o.j0_max);
  v.boolean("regressor", o.regressor);
}

template <class V>
void describe(V& v, FilterParams<double>& f) {
  v.number("omega_f", f.omega_f);
  v.number("zeta", f.zeta);
  v.number("omega_a", f.omega_a);
}

template <class V>
void describe(V& v, ControllerParams<double>& c) {
  v.enumeration("mode", c.mode, kModes);
  v.number("outer_loop_sign", c.outer_loop_sign);
  v.enumeration("accel_source", c.accel_source, kAccelSources);
  v.table("model", c.model);
  v.table("gains", c.gains);
  v.table("friction_observer", c.friction_observer);
  v.table("backlash_observer", c.backlash_observer);
  v.table("filters", c.filters);
}

template <class V>
void describe(V& v, ReferenceParams<double>& r) {
  v.enumeration("kind", r.kind, kReferenceKinds);
  v.number("amplitude", r.amplitude);
  v.number("frequency", r.frequency);
  v.number("phase", r.phase);
  v.number("offset", r.offset);
  v.number("t0", r.t0);
}

template <class V>
void describe(V& v, sim::InitialState& s) {
  v.number("theta_s", s.theta_s);
  v.number("dtheta_s", s.dtheta_s);
  v.optional_number("theta_e", s.theta_e);
  v.number("dtheta_e", s.dtheta_e);
  v.number("mu", s.mu);
}

template <class V>
void describe(V& v, sim::SimulationParams& s) {
  v.number("duration", s.duration);
  v.number("dt", s.dt);
  v.number("sample_rate", s.sample_rate);
  v.integer("decimation", s.decimation);
  v.enumeration("integrator", s.integrator, kIntegrators);
  v.number("rtol", s.rtol);
  v.number("atol", s.atol);
  v.number("max_position", s.max_position);
  v.number("max_velocity", s.max_velocity);
  v.number("max_state", s.max_state);
}

// [sensors]: encoders, delay, actuator limit and the realtime compensator's estimator bandwidths
// (lash/sim/sensors.hpp, docs/realtime.md).
template <class V>
void describe(V& v, sim::EncoderParams& e) {
  v.number("counts_per_rev", e.counts_per_rev);
  v.number("noise_std", e.noise_std);
}

template <class V>
void describe(V& v, sim::SensorParams& s) {
  v.table("motor", s.motor);
  v.table("load", s.load);
  v.integer("delay_samples", s.delay_samples);
  v.integer("seed", s.seed);
  v.number("torque_limit", s.torque_limit);
  v.boolean("realtime", s.realtime);
  v.number("motor_filter_bandwidth", s.motor_filter_bandwidth);
  v.number("load_filter_bandwidth", s.load_filter_bandwidth);
}

template <class V>
void describe(V& v, RunPlan& r) {
  v.boolean("baseline", r.baseline);
  v.boolean("compensated", r.compensated);
  v.enumeration("baseline_mode", r.baseline_mode, kBaselineModes);
}

template <class V>
void describe(V& v, sim::Scenario& s) {
  v.text("name", s.name);
  v.text("description", s.description);
  v.table("plant", s.plant);
  // [controller.model] keys the file does not give default to the plant's values as read.
  v.derive([&s] { s.controller.model = NominalModel<double>::from_plant(s.plant); });
  v.table("controller", s.controller);
  v.table("reference", s.reference);
  v.table("initial", s.initial);
  v.table("simulation", s.simulation);
  v.table("sensors", s.sensors);
}

// Top-level keys that are not Scenario fields. `preset` is read before everything else (the preset
// applies before the file's keys); `runs` is an array shorthand or a [runs] table (RunPlan);
// `baseline = "pure_pd"` accompanies the array shorthand.
constexpr std::array<std::string_view, 3> kFileLevelKeys = {"preset", "runs", "baseline"};

// ------------------------------------------------------------------ helpers
std::string join(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
      const std::size_t sub = prev[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// Closest of `candidates` to `word`, if reasonably close.
std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best && best_d <= limit) return best;
  return std::nullopt;
}

std::string quote_str(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

/// "string \"abc\"", "integer 3", "float 2.5", "boolean true", "array [1, 2]", "table".
std::string describe_node(const toml::node& n) {
  std::ostringstream os;
  switch (n.type()) {
    case toml::node_type::string:
      return "string " + quote_str(n.as_string()->get());
    case toml::node_type::integer:
      os << "integer " << n.as_integer()->get();
      return os.str();
    case toml::node_type::floating_point:
      return "float " + format_number(n.as_floating_point()->get());
    case toml::node_type::boolean:
      return std::string("boolean ") + (n.as_boolean()->get() ? "true" : "false");
    case toml::node_type::array:
      os << "array " << *n.as_array();
      return os.str();
    case toml::node_type::table:
      return "table";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "date/time";
    default:
      return "value";
  }
}

/// Short value text for "unknown key" messages.
std::string value_text(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return quote_str(n.as_string()->get());
    case toml::node_type::integer:
      return std::to_string(n.as_integer()->get());
    case toml::node_type::floating_point:
      return format_number(n.as_floating_point()->get());
    case toml::node_type::boolean:
      return n.as_boolean()->get() ? "true" : "false";
    default:
      return describe_node(n);
  }
}

[[noreturn]] void type_error(const std::string& path, const char* expected, const toml::node& n) {
  throw ConfigError(path, std::string("expected ") + expected, "got " + describe_node(n));
}

// ------------------------------------------------------------------ visitors
/// Lists every key path.
struct KeyLister {
  std::string prefix;
  std::vector<std::string>* out;
  void add(std::string_view k) { out->push_back(join(prefix, k)); }
  void number(std::string_view k, double&) { add(k); }
  void integer(std::string_view k, int&) { add(k); }
  void boolean(std::string_view k, bool&) { add(k); }
  void optional_number(std::string_view k, std::optional<double>&) { add(k); }
  void text(std::string_view k, std::string&) { add(k); }
  template <typename E, std::size_t N>
  void enumeration(std::string_view k, E&, const std::array<EnumName<E>, N>&) { add(k); }
  template <typename S>
  void table(std::string_view k, S& s) {
    KeyLister sub{join(prefix, k), out};
    describe(sub, s);
  }
  template <typename F>
  void derive(F&&) {}
};

std::vector<std::string> all_key_paths() {
  std::vector<std::string> keys;
  KeyLister l{"", &keys};
  sim::Scenario s;
  describe(l, s);
  RunPlan r;
  l.table("runs", r);
  keys.emplace_back("preset");
  return keys;
}

/// Reads one TOML table into a struct. `tbl` may be null (table absent: keep the current values).
struct Reader {
  const toml::table* tbl = nullptr;
  std::string prefix;
  std::vector<std::string> known{};

  const toml::node* find(std::string_view k) {
    known.emplace_back(k);
    return tbl ? tbl->get(k) : nullptr;
  }
  std::string path(std::string_view k) const { return join(prefix, k); }

  void number(std::string_view k, double& x) {
    const toml::node* n = find(k);
    if (!n) return;
    if (auto i = n->as_integer()) {
      x = static_cast<double>(i->get());
    } else if (auto f = n->as_floating_point()) {
      x = f->get();
    } else {
      type_error(path(k), "a number", *n);
    }
  }
  void optional_number(std::string_view k, std::optional<double>& x) {
    const toml::node* n = find(k);
    if (!n) return;
    double v = 0.0;
    number_from(k, *n, v);
    x = v;
  }
  void number_from(std::string_view k, const toml::node& n, double& x) {
    if (auto i = n.as_integer()) {
      x = static_cast<double>(i->get());
    } else if (auto f = n.as_floating_point()) {
      x = f->get();
    } else {
      type_error(path(k), "a number", n);
    }
  }
  void integer(std::string_view k, int& x) {
    const toml::node* n = find(k);
    if (!n) return;
    double v = 0.0;
    if (auto i = n->as_integer()) {
      v = static_cast<double>(i->get());
    } else if (auto f = n->as_floating_point(); f && std::isfinite(f->get()) && std::floor(f->get()) == f->get()) {
      v = f->get();
    } else {
      type_error(path(k), "an integer", *n);
    }
    if (v < static_cast<double>(std::numeric_limits<int>::min()) ||
        v > static_cast<double>(std::numeric_limits<int>::max()))
      throw ConfigError(path(k), "is out of the integer range", "got " + value_text(*n));
    x = static_cast<int>(v);
  }
  void boolean(std::string_view k, bool& x) {
    const toml::node* n = find(k);
    if (!n) return;
    if (auto b = n->as_boolean()) {
      x = b->get();
    } else {
      type_error(path(k), "true or false", *n);
    }
  }
  void text(std::string_view k, std::string& x) {
    const toml::node* n = find(k);
    if (!n) return;
    if (auto s = n->as_string()) {
      x = s->get();
    } else {
      type_error(path(k), "a string", *n);
    }
  }
  template <typename E, std::size_t N>
  void enumeration(std::string_view k, E& x, const std::array<EnumName<E>, N>& names) {
    const toml::node* n = find(k);
    if (!n) return;
    std::string expected = "one of";
    for (std::size_t i = 0; i < N; ++i) expected += std::string(i ? ", " : " ") + quote_str(names[i].name);
    std::string word;
    if (auto s = n->as_string()) {
      word = s->get();
    } else if (auto b = n->as_boolean()) {
      word = b->get() ? "true" : "false";  // c_mode = true (unquoted) is accepted for "true"
    } else {
      type_error(path(k), expected.c_str(), *n);
    }
    for (const auto& e : names) {
      if (e.name == word) {
        x = e.value;
        return;
      }
    }
    throw ConfigError(path(k), "expected " + expected, "got " + describe_node(*n));
  }
  template <typename S>
  void table(std::string_view k, S& s) {
    const toml::node* n = find(k);
    if (n && !n->is_table()) type_error(path(k), "a table", *n);
    Reader sub{n ? n->as_table() : nullptr, path(k)};
    describe(sub, s);
    sub.check_unknown();
  }
  template <typename F>
  void derive(F&& f) {
    f();
  }
  /// Throw for the first key of the table that describe() did not ask for.
  void check_unknown() const {
    if (!tbl) return;
    for (const auto& [key, node] : *tbl) {
      const std::string_view k = key.str();
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      const std::string full = join(prefix, k);
      std::string reason = "unknown key";
      // The same name at another level first (plant.KP1 -> controller.gains.KP1), then the closest
      // key of this table (plant.backlash.jo -> plant.backlash.j0).
      std::optional<std::string> hint;
      for (const auto& p : all_key_paths()) {
        const auto dot = p.rfind('.');
        if (p.substr(dot == std::string::npos ? 0 : dot + 1) == k) {
          hint = p;
          break;
        }
      }
      if (!hint)
        if (auto c = closest(k, known)) hint = join(prefix, *c);
      if (hint) reason += " (did you mean " + *hint + "?)";
      throw ConfigError(full, reason, "got " + value_text(node));
    }
  }
};

/// Struct -> toml::table.
struct TomlWriter {
  toml::table* tbl;
  void number(std::string_view k, double& x) { tbl->insert_or_assign(k, x); }
  void integer(std::string_view k, int& x) { tbl->insert_or_assign(k, static_cast<int64_t>(x)); }
  void boolean(std::string_view k, bool& x) { tbl->insert_or_assign(k, x); }
  void optional_number(std::string_view k, std::optional<double>& x) {
    if (x) tbl->insert_or_assign(k, *x);
  }
  void text(std::string_view k, std::string& x) { tbl->insert_or_assign(k, x); }
  template <typename E, std::size_t N>
  void enumeration(std::string_view k, E& x, const std::array<EnumName<E>, N>& names) {
    tbl->insert_or_assign(k, std::string(name_of(names, x)));
  }
  template <typename S>
  void table(std::string_view k, S& s) {
    toml::table sub;
    TomlWriter w{&sub};
    describe(w, s);
    tbl->insert_or_assign(k, std::move(sub));
  }
  template <typename F>
  void derive(F&&) {}
};

/// Struct -> JSON (same names and nesting).
struct JsonWriter {
  nlohmann::json* j;
  void number(std::string_view k, double& x) {
    (*j)[std::string(k)] = std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(format_number(x));
  }
  void integer(std::string_view k, int& x) { (*j)[std::string(k)] = x; }
  void boolean(std::string_view k, bool& x) { (*j)[std::string(k)] = x; }
  void optional_number(std::string_view k, std::optional<double>& x) {
    (*j)[std::string(k)] = x ? nlohmann::json(*x) : nlohmann::json(nullptr);
  }
  void text(std::string_view k, std::string& x) { (*j)[std::string(k)] = x; }
  template <typename E, std::size_t N>
  void enumeration(std::string_view k, E& x, const std::array<EnumName<E>, N>& names) {
    (*j)[std::string(k)] = std::string(name_of(names, x));
  }
  template <typename S>
  void table(std::string_view k, S& s) {
    nlohmann::json sub = nlohmann::json::object();
    JsonWriter w{&sub};
    describe(w, s);
    (*j)[std::string(k)] = std::move(sub);
  }
  template <typename F>
  void derive(F&&) {}
};

// ------------------------------------------------------------------ parsing
toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError(source + ":" + std::to_string(b.line) + ":" + std::to_string(b.column),
                      "TOML syntax error: " + std::string(e.description()), "");
  }
}

/// Merge one --set override into the document (creating tables along the path).
void insert_override(toml::table& doc, const Override& o) {
  // Split the key path.
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = o.key.find('.', start);
    parts.push_back(o.key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& p : parts)
    if (p.empty()) throw ConfigError("--set " + o.key, "empty component in the key path", o.key + "=" + o.value);

  // The value: TOML first, then a number in any form strtod accepts, then a bare string.
  std::optional<toml::table> parsed;
  try {
    const std::string line = "v = " + o.value;
    parsed = toml::parse(std::string_view(line), std::string_view("--set"));
  } catch (const toml::parse_error&) {
  }
  toml::table* cur = &doc;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked = join(walked, parts[i]);
    toml::node* n = cur->get(parts[i]);
    if (!n) {
      cur->insert_or_assign(parts[i], toml::table{});
      n = cur->get(parts[i]);
    }
    if (!n->is_table()) type_error(walked, "a table", *n);
    cur = n->as_table();
  }
  const std::string& leaf = parts.back();
  if (parsed && parsed->get("v")) {
    cur->insert_or_assign(leaf, std::move(*parsed->get("v")));
    return;
  }
  double d = 0.0;
  const char* first = o.value.data();
  const char* last = first + o.value.size();
  if (auto [ptr, ec] = std::from_chars(first, last, d); ec == std::errc() && ptr == last && !o.value.empty()) {
    cur->insert_or_assign(leaf, d);
  } else {
    cur->insert_or_assign(leaf, o.value);
  }
}

bool safe_name(const std::string& s) {
  if (s.empty() || s == "." || s == ".." || s.size() > 200) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
}

/// `runs`: absent (both runs), an array of run names, or a [runs] table (RunPlan). `baseline_mode`
/// is the top-level `baseline = "observers_off" | "pure_pd"` that may accompany the array form.
RunPlan read_runs(const toml::node* n, const toml::node* baseline_mode) {
  RunPlan r;
  if (baseline_mode) {
    if (n && n->is_table())
      throw ConfigError("baseline", "belongs in the [runs] table (runs.baseline_mode) when [runs] is a table",
                        "got " + value_text(*baseline_mode));
    toml::table tmp;
    tmp.insert_or_assign("baseline", *baseline_mode);
    Reader rd{&tmp, ""};
    rd.enumeration("baseline", r.baseline_mode, kBaselineModes);
  }
  if (!n) return r;
  if (const toml::array* a = n->as_array()) {
    r.baseline = r.compensated = false;
    if (a->empty()) throw ConfigError("runs", "must name at least one run (\"baseline\", \"compensated\")", "got []");
    for (const auto& e : *a) {
      const auto* s = e.as_string();
      if (s && s->get() == "baseline") {
        r.baseline = true;
      } else if (s && s->get() == "compensated") {
        r.compensated = true;
      } else {
        throw ConfigError("runs", "expected an array of \"baseline\" and/or \"compensated\"", "got " + describe_node(e));
      }
    }
    return r;
  }
  if (!n->is_table()) type_error("runs", "an array of run names or a table", *n);
  // `baseline = "pure_pd"` (a mode instead of true/false) means: run the baseline, with that mode.
  toml::table t = *n->as_table();
  if (const toml::node* b = t.get("baseline"); b && b->is_string()) {
    const std::string mode = b->as_string()->get();
    t.insert_or_assign("baseline", true);
    if (t.get("baseline_mode")) throw ConfigError("runs.baseline", "gives the mode twice (also runs.baseline_mode)", "got " + quote_str(mode));
    t.insert_or_assign("baseline_mode", mode);
  }
  Reader rd{&t, "runs"};
  describe(rd, r);
  rd.check_unknown();
  if (!r.baseline && !r.compensated) throw ConfigError("runs", "disables every run", "baseline = false, compensated = false");
  return r;
}

}  // namespace

// ------------------------------------------------------------------ public API
std::string_view to_string(ControllerMode m) noexcept { return name_of(kModes, m); }
std::string_view to_string(sim::Integrator i) noexcept { return name_of(kIntegrators, i); }

std::vector<std::string> known_keys() { return all_key_paths(); }

Override parse_override(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos)
    throw ConfigError("--set", "expected key.path=value", "got " + quote_str(text));
  Override o{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
  while (!o.key.empty() && std::isspace(static_cast<unsigned char>(o.key.back()))) o.key.pop_back();
  while (!o.key.empty() && std::isspace(static_cast<unsigned char>(o.key.front()))) o.key.erase(o.key.begin());
  if (o.key.empty()) throw ConfigError("--set", "empty key", "got " + quote_str(text));
  return o;
}

ScenarioFile parse_scenario_file(std::string_view text, const std::string& source,
                                 const std::optional<std::string>& preset, const std::vector<Override>& overrides) {
  toml::table doc = parse_toml(text, source);
  for (const auto& o : overrides) insert_override(doc, o);

  ScenarioFile out;
  out.source = source;

  // 1. preset: the caller's, else the file's `preset` key, else the default.
  std::string name(lash::preset_name(kDefaultPreset));
  std::string preset_key = "preset";
  if (const toml::node* n = doc.get("preset")) {
    if (!n->is_string()) type_error("preset", "a string", *n);
    name = n->as_string()->get();
  }
  if (preset) {
    name = *preset;
    preset_key = "--preset";
  }
  Preset p{};
  if (!parse_preset(name, p)) {
    std::string expected = "expected one of";
    for (std::size_t i = 0; i < kPresetNames.size(); ++i)
      expected += std::string(i ? ", " : " ") + quote_str(kPresetNames[i]);
    throw ConfigError(preset_key, expected, "got " + quote_str(name));
  }
  apply_preset(p, out.scenario.plant, out.scenario.controller);
  out.preset = name;

  // 2. the file's keys (and the overrides merged into them).
  Reader rd{&doc, ""};
  for (auto k : kFileLevelKeys) rd.known.emplace_back(k);
  describe(rd, out.scenario);
  rd.check_unknown();
  out.runs = read_runs(doc.get("runs"), doc.get("baseline"));

  if (!doc.get("name")) {
    // Default name: the file's stem.
    std::filesystem::path sp(source);
    if (!sp.stem().empty() && source.front() != '<') out.scenario.name = sp.stem().string();
  }
  if (!safe_name(out.scenario.name))
    throw ConfigError("name", "must be non-empty and contain only letters, digits, '.', '_' and '-' (used as a folder name)",
                      "got " + quote_str(out.scenario.name));

  // 3. ranges.
  out.scenario.validate();
  return out;
}

ScenarioFile load_scenario_file(const std::filesystem::path& path, const std::optional<std::string>& preset,
                                const std::vector<Override>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError("scenario file", "cannot read", path.string() + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw ConfigError("scenario file", "cannot read", path.string() + (err ? std::string(": ") + std::strerror(err) : ""));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError("scenario file", "cannot read", path.string());
  return parse_scenario_file(ss.str(), path.string(), preset, overrides);
}

sim::Scenario parse_scenario(std::string_view text, const std::string& source, const std::optional<std::string>& preset) {
  return parse_scenario_file(text, source, preset).scenario;
}

sim::Scenario load_scenario(const std::filesystem::path& path, const std::optional<std::string>& preset) {
  return load_scenario_file(path, preset).scenario;
}

std::vector<NamedRun> expand_runs(const ScenarioFile& file) {
  std::vector<NamedRun> runs;
  if (file.runs.baseline) {
    NamedRun r{"baseline", file.scenario};
    r.scenario.controller.mode = file.runs.baseline_mode;
    runs.push_back(std::move(r));
  }
  if (file.runs.compensated) {
    NamedRun r{"compensated", file.scenario};
    r.scenario.controller.mode = ControllerMode::compensated;
    runs.push_back(std::move(r));
  }
  return runs;
}

std::string scenario_to_toml(const sim::Scenario& scenario) {
  sim::Scenario s = scenario;
  toml::table t;
  TomlWriter w{&t};
  describe(w, s);
  std::ostringstream os;
  os << t << "\n";
  return os.str();
}

nlohmann::json scenario_to_json(const sim::Scenario& scenario) {
  sim::Scenario s = scenario;
  nlohmann::json j = nlohmann::json::object();
  JsonWriter w{&j};
  describe(w, s);
  return j;
}

}  // namespace lash::io
