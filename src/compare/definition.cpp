// Comparison files: parsing and checking (lash/compare/definition.hpp).
#include "lash/compare/definition.hpp"

#include <algorithm>
#include <set>

#include "../sweep/toml_fields.hpp"
#include "lash/io/error.hpp"

namespace lash::compare {
namespace {

using io::ConfigError;
using sweep::fields::at_path;
using sweep::fields::check_keys;
using sweep::fields::integer;
using sweep::fields::node_text;
using sweep::fields::number;
using sweep::fields::parse_toml;
using sweep::fields::read_text;
using sweep::fields::text;

constexpr const char* kTopKeys[] = {"name", "description", "seed", "set", "sensors", "method", "case", "sensor", "mismatch"};

/// An array of "key=value" strings as overrides; `key` names the array in messages.
std::vector<io::Override> override_list(const toml::node* n, const std::string& key) {
  std::vector<io::Override> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) throw ConfigError(key, "expected an array of \"key=value\" strings", "got " + node_text(*n));
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const std::string line = text(a->get(i), k);
    const auto eq = line.find('=');
    if (eq == std::string::npos || eq == 0) throw ConfigError(k, "expected key=value", "got \"" + line + "\"");
    out.push_back(io::parse_override(line));
  }
  return out;
}

const toml::array* array_of_tables(const toml::table& doc, const char* key) {
  const toml::node* n = doc.get(key);
  if (!n) return nullptr;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw ConfigError(key, std::string("expected [[") + key + "]] tables", "got " + node_text(*n));
  return a;
}

/// name, description and set of an entry table; `pre` is "method[0]".
Entry read_entry(const toml::table& t, const std::string& pre) {
  Entry e;
  if (!t.get("name")) throw ConfigError(pre + ".name", "missing", "required");
  e.name = text(t.get("name"), pre + ".name");
  if (e.name.empty() || e.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") != std::string::npos)
    throw ConfigError(pre + ".name", "letters, digits, '.', '_' and '-' only (it names files and columns)", "got \"" + e.name + "\"");
  if (const toml::node* d = t.get("description")) e.description = text(d, pre + ".description");
  e.set = override_list(t.get("set"), pre + ".set");
  return e;
}

template <class T, class Name>
void check_unique(const std::vector<T>& v, const char* what, Name name) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!seen.insert(name(v[i])).second)
      throw ConfigError(std::string(what) + "[" + std::to_string(i) + "].name", "duplicate name", "got \"" + name(v[i]) + "\"");
}

std::vector<io::Override> ideal_sensor_overrides() {
  std::vector<io::Override> out;
  for (const auto& k : io::key_table())
    if (k.key.rfind("sensors.", 0) == 0 && !k.default_value.empty()) out.push_back({k.key, k.default_value});
  return out;
}

void read_mismatch(const toml::node* n, CompareDefinition& def) {
  if (!n) return;
  const toml::table* t = n->as_table();
  if (!t) throw ConfigError("mismatch", "expected a table", "got " + node_text(*n));
  check_keys(*t, "mismatch.", {"samples", "spread", "case", "sensor", "keys"});
  MismatchSettings& m = def.mismatch;
  if (const toml::node* s = t->get("samples")) {
    const std::int64_t v = integer(s, "mismatch.samples");
    if (v < 0 || v > 100000) throw ConfigError("mismatch.samples", "must be in [0, 100000]", "got " + std::to_string(v));
    m.samples = static_cast<std::uint64_t>(v);
  }
  if (const toml::node* s = t->get("spread")) m.spread = number(s, "mismatch.spread");
  if (const toml::node* s = t->get("case")) m.case_name = text(s, "mismatch.case");
  if (const toml::node* s = t->get("sensor")) m.sensor = text(s, "mismatch.sensor");
  if (const toml::node* s = t->get("keys")) {
    const toml::array* a = s->as_array();
    if (!a || a->empty()) throw ConfigError("mismatch.keys", "expected a non-empty array of scenario keys", "got " + node_text(*s));
    m.keys.clear();
    for (std::size_t i = 0; i < a->size(); ++i) m.keys.push_back(text(a->get(i), "mismatch.keys[" + std::to_string(i) + "]"));
  }
}

}  // namespace

std::vector<Entry> builtin_sensor_sets() {
  Entry ideal{"ideal", "exact positions and velocities at each sample, no delay, no torque limit", ideal_sensor_overrides()};
  Entry enc{"encoders",
            "4096 / 65536 counts per rev, noise 5e-4 / 2e-5 rad, 1 sample delay, |U| <= 100 N m, estimators 500 / 150 rad/s",
            ideal_sensor_overrides()};
  const std::vector<io::Override> bench = {
      {"sensors.motor.counts_per_rev", "4096.0"}, {"sensors.load.counts_per_rev", "65536.0"},
      {"sensors.motor.noise_std", "5e-4"},        {"sensors.load.noise_std", "2e-5"},
      {"sensors.delay_samples", "1"},             {"sensors.seed", "42"},
      {"sensors.torque_limit", "100.0"},          {"sensors.motor_filter_bandwidth", "500.0"},
      {"sensors.load_filter_bandwidth", "150.0"}};
  enc.set.insert(enc.set.end(), bench.begin(), bench.end());
  return {ideal, enc};
}

std::string default_metric(bool tracking) { return tracking ? "rms_e_s" : "static_error"; }

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = {"static_error", "overshoot",  "max_abs_e_s", "rms_e_s",
                                                 "u_std_window", "u_tv_per_s", "energy"};
  return names;
}

std::vector<io::Override> CompareDefinition::overrides(std::size_t c, std::size_t s, std::size_t m) const {
  std::vector<io::Override> o = common;
  for (const auto* part : {&cases[c].entry.set, &sensors[s].set, &methods[m].set}) o.insert(o.end(), part->begin(), part->end());
  return o;
}

io::ScenarioFile CompareDefinition::scenario(std::size_t c, std::size_t s, std::size_t m) const {
  try {
    return io::parse_scenario_file(cases[c].base_text, cases[c].base_source, std::nullopt, overrides(c, s, m));
  } catch (const ConfigError& e) {
    throw ConfigError("case \"" + cases[c].entry.name + "\", sensors \"" + sensors[s].name + "\", method \"" +
                          methods[m].name + "\"",
                      e.what(), "");
  }
}

std::size_t CompareDefinition::case_index(std::string_view n) const noexcept {
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i].entry.name == n) return i;
  return std::string::npos;
}

std::size_t CompareDefinition::sensor_index(std::string_view n) const noexcept {
  for (std::size_t i = 0; i < sensors.size(); ++i)
    if (sensors[i].name == n) return i;
  return std::string::npos;
}

void CompareDefinition::check_mismatch(const std::string& origin) const {
  const MismatchSettings& m = mismatch;
  if (!(m.spread > 0.0 && m.spread < 1.0))
    throw ConfigError(origin == "mismatch" ? "mismatch.spread" : "--spread", "must be in (0, 1)", "got " + io::format_number(m.spread));
  if (m.samples == 0) return;
  if (case_index(m.case_name) == std::string::npos)
    throw ConfigError(origin == "mismatch" ? "mismatch.case" : "--mismatch-case", "no such case", "got \"" + m.case_name + "\"");
  if (sensor_index(m.sensor) == std::string::npos)
    throw ConfigError("mismatch.sensor", "not on the sensors axis", "got \"" + m.sensor + "\"");
  // Each key must be a number of the case's scenario.
  const std::size_t c = case_index(m.case_name), s = sensor_index(m.sensor);
  const nlohmann::json j = io::scenario_to_json(scenario(c, s, 0).scenario);
  for (std::size_t i = 0; i < m.keys.size(); ++i) {
    const std::string& key = m.keys[i];
    const nlohmann::json* cur = at_path(j, key);
    if (!cur || !cur->is_number() || key.rfind("plant.", 0) != 0)
      throw ConfigError("mismatch.keys[" + std::to_string(i) + "]", "expected a numeric plant.* key of the scenario",
                        "got \"" + key + "\"");
  }
}

CompareDefinition parse_compare(std::string_view text_in, const std::string& source, const std::filesystem::path& scenario_dir) {
  const toml::table doc = parse_toml(text_in, source);
  for (const auto& [k, v] : doc) {
    bool known = false;
    for (const char* a : kTopKeys) known = known || k.str() == a;
    if (!known)
      throw ConfigError(std::string(k.str()),
                        "unknown key (a comparison file has name, description, seed, set, sensors, [[method]], [[case]], "
                        "[[sensor]], [mismatch])",
                        "got " + node_text(v));
  }
  CompareDefinition def;
  def.source = source;
  def.name = std::filesystem::path(source).stem().string();
  if (const toml::node* n = doc.get("name")) def.name = text(n, "name");
  if (def.name.empty()) def.name = "compare";
  if (const toml::node* n = doc.get("description")) def.description = text(n, "description");
  if (const toml::node* n = doc.get("seed")) {
    const std::int64_t s = integer(n, "seed");
    if (s < 0) throw ConfigError("seed", "must be >= 0", "got " + std::to_string(s));
    def.seed = static_cast<std::uint64_t>(s);
  }
  def.common = override_list(doc.get("set"), "set");

  const toml::array* methods = array_of_tables(doc, "method");
  if (!methods || methods->empty()) throw ConfigError("method", "missing (at least one [[method]])", "required");
  for (std::size_t i = 0; i < methods->size(); ++i) {
    const std::string pre = "method[" + std::to_string(i) + "]";
    const toml::table& t = *methods->get(i)->as_table();
    check_keys(t, pre + ".", {"name", "description", "set"});
    def.methods.push_back(read_entry(t, pre));
  }
  check_unique(def.methods, "method", [](const Entry& e) { return e.name; });

  const toml::array* cases = array_of_tables(doc, "case");
  if (!cases || cases->empty()) throw ConfigError("case", "missing (at least one [[case]])", "required");
  for (std::size_t i = 0; i < cases->size(); ++i) {
    const std::string pre = "case[" + std::to_string(i) + "]";
    const toml::table& t = *cases->get(i)->as_table();
    check_keys(t, pre + ".", {"name", "description", "base", "set", "metric"});
    Case c;
    c.entry = read_entry(t, pre);
    if (!t.get("base")) throw ConfigError(pre + ".base", "missing (a scenario file, relative to the scenarios folder)", "required");
    std::filesystem::path base = text(t.get("base"), pre + ".base");
    if (base.is_relative()) base = scenario_dir / base;
    c.base_source = base.lexically_normal().string();
    c.base_text = read_text(base, pre + ".base");
    if (const toml::node* m = t.get("metric")) {
      c.metric = text(m, pre + ".metric");
      const auto& names = metric_names();
      if (std::find(names.begin(), names.end(), c.metric) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        throw ConfigError(pre + ".metric", "expected one of " + list, "got \"" + c.metric + "\"");
      }
    }
    def.cases.push_back(std::move(c));
  }
  check_unique(def.cases, "case", [](const Case& c) { return c.entry.name; });

  std::vector<Entry> available = builtin_sensor_sets();
  if (const toml::array* sensors = array_of_tables(doc, "sensor")) {
    for (std::size_t i = 0; i < sensors->size(); ++i) {
      const std::string pre = "sensor[" + std::to_string(i) + "]";
      const toml::table& t = *sensors->get(i)->as_table();
      check_keys(t, pre + ".", {"name", "description", "set"});
      Entry e = read_entry(t, pre);
      // On top of the ideal set, so that a base scenario's own [sensors] never leaks into it.
      std::vector<io::Override> set = ideal_sensor_overrides();
      set.insert(set.end(), e.set.begin(), e.set.end());
      e.set = std::move(set);
      auto same = std::find_if(available.begin(), available.end(), [&](const Entry& a) { return a.name == e.name; });
      if (same != available.end()) *same = std::move(e);
      else available.push_back(std::move(e));
    }
  }
  if (const toml::node* n = doc.get("sensors")) {
    const toml::array* a = n->as_array();
    if (!a || a->empty()) throw ConfigError("sensors", "expected a non-empty array of sensor set names", "got " + node_text(*n));
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string k = "sensors[" + std::to_string(i) + "]";
      const std::string name = text(a->get(i), k);
      auto it = std::find_if(available.begin(), available.end(), [&](const Entry& e) { return e.name == name; });
      if (it == available.end()) {
        std::string list;
        for (const auto& e : available) list += (list.empty() ? "" : ", ") + e.name;
        throw ConfigError(k, "unknown sensor set (known: " + list + ")", "got \"" + name + "\"");
      }
      if (def.sensor_index(name) != std::string::npos) throw ConfigError(k, "listed twice", "got \"" + name + "\"");
      def.sensors.push_back(*it);
    }
  } else {
    def.sensors.push_back(available.front());  // ideal
  }

  // Every run's scenario, once: a bad override is reported now, naming the run and the key.
  for (std::size_t c = 0; c < def.cases.size(); ++c) {
    for (std::size_t s = 0; s < def.sensors.size(); ++s)
      for (std::size_t m = 0; m < def.methods.size(); ++m) {
        const io::ScenarioFile f = def.scenario(c, s, m);
        if (s == 0 && m == 0) {
          Case& k = def.cases[c];
          k.tracking = f.scenario.is_tracking();
          if (k.metric.empty()) k.metric = default_metric(k.tracking);
          if (k.tracking && (k.metric == "static_error" || k.metric == "overshoot"))
            throw ConfigError("case[" + std::to_string(c) + "].metric", "a tracking case has no " + k.metric, "got \"" + k.metric + "\"");
        }
      }
  }

  read_mismatch(doc.get("mismatch"), def);
  if (def.mismatch.case_name.empty()) def.mismatch.case_name = def.cases.front().entry.name;
  if (def.mismatch.sensor.empty()) def.mismatch.sensor = def.sensors.front().name;
  def.check_mismatch();
  return def;
}

CompareDefinition load_compare(const std::filesystem::path& path, const std::filesystem::path& scenario_dir) {
  const std::string text = read_text(path, "comparison file");
  return parse_compare(text, path.string(), scenario_dir);
}

}  // namespace lash::compare
