// Sweep files: parsing and checking (lash/sweep/definition.hpp).
#include "lash/sweep/definition.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <set>
#include <sstream>

#include "lash/io/error.hpp"
#include "lash/sweep/sampling.hpp"
#include "toml_fields.hpp"
#include "value_text.hpp"

namespace lash::sweep {
namespace {

using io::ConfigError;
using namespace fields;

constexpr const char* kTopKeys[] = {"base", "samples", "seed", "sampling", "preset", "name", "set", "parameters"};

Parameter read_parameter(const std::string& key, const toml::node& node) {
  const std::string pre = "parameters.\"" + key + "\"";
  const toml::table* t = node.as_table();
  if (!t) throw ConfigError(pre, "expected a table with a distribution", "got " + node_text(node));
  if (!t->get("distribution")) {
    if (key.find('.') == std::string::npos && !t->empty() && t->begin()->second.is_table())
      throw ConfigError(pre + ".distribution", "missing (write a dotted key quoted: [parameters.\"plant.K\"])", "required");
    throw ConfigError(pre + ".distribution", "missing", "required");
  }
  Parameter p;
  p.key = key;
  p.stream = key_stream(key);
  const std::string d = text(t->get("distribution"), pre + ".distribution");
  const std::string f = pre + ".";
  if (d == "uniform" || d == "log_uniform") {
    check_keys(*t, f, {"distribution", "min", "max"});
    p.distribution = d == "uniform" ? Distribution::uniform : Distribution::log_uniform;
    p.a = number(t->get("min"), f + "min");
    p.b = number(t->get("max"), f + "max");
    if (!(p.b > p.a)) throw ConfigError(f + "max", "must be > min", "got " + io::format_number(p.b));
    if (p.distribution == Distribution::log_uniform && !(p.a > 0))
      throw ConfigError(f + "min", "must be > 0 for a log_uniform distribution", "got " + io::format_number(p.a));
  } else if (d == "normal") {
    check_keys(*t, f, {"distribution", "mean", "std"});
    p.distribution = Distribution::normal;
    p.a = number(t->get("mean"), f + "mean");
    p.b = number(t->get("std"), f + "std");
    if (!(p.b > 0)) throw ConfigError(f + "std", "must be > 0", "got " + io::format_number(p.b));
  } else if (d == "relative") {
    check_keys(*t, f, {"distribution", "percent"});
    p.distribution = Distribution::relative;
    p.b = number(t->get("percent"), f + "percent");
    if (!(p.b > 0)) throw ConfigError(f + "percent", "must be > 0", "got " + io::format_number(p.b));
  } else if (d == "grid") {
    check_keys(*t, f, {"distribution", "values", "min", "max", "points"});
    p.distribution = Distribution::grid;
    if (const toml::node* v = t->get("values")) {
      if (t->get("min") || t->get("max") || t->get("points"))
        throw ConfigError(f + "values", "give either values or min, max and points", "got both");
      const toml::array* a = v->as_array();
      if (!a || a->empty()) throw ConfigError(f + "values", "expected a non-empty array", "got " + node_text(*v));
      for (std::size_t i = 0; i < a->size(); ++i) p.values.push_back(scalar(*a->get(i), f + "values[" + std::to_string(i) + "]"));
    } else {
      const double lo = number(t->get("min"), f + "min"), hi = number(t->get("max"), f + "max");
      const std::int64_t n = integer(t->get("points"), f + "points");
      if (n < 1 || n > 1000000) throw ConfigError(f + "points", "must be in [1, 1000000]", "got " + std::to_string(n));
      if (n > 1 && !(hi > lo)) throw ConfigError(f + "max", "must be > min", "got " + io::format_number(hi));
      for (std::int64_t i = 0; i < n; ++i)
        p.values.push_back(n == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1));
    }
  } else {
    throw ConfigError(pre + ".distribution", "expected one of uniform, log_uniform, normal, relative, grid",
                      "got \"" + d + "\"");
  }
  return p;
}

}  // namespace

std::string_view to_string(Distribution d) noexcept {
  switch (d) {
    case Distribution::uniform: return "uniform";
    case Distribution::log_uniform: return "log_uniform";
    case Distribution::normal: return "normal";
    case Distribution::relative: return "relative";
    case Distribution::grid: return "grid";
  }
  return "?";
}

std::string_view to_string(Sampling s) noexcept { return s == Sampling::latin ? "latin" : "random"; }

nlohmann::json SweepDefinition::canonical() const {
  nlohmann::json j;
  j["format"] = "lash-sweep 1";
  j["base_text"] = base_text;
  j["preset"] = preset ? nlohmann::json(*preset) : nlohmann::json(nullptr);
  j["samples"] = samples;
  j["seed"] = seed;
  j["sampling"] = std::string(to_string(sampling));
  nlohmann::json set = nlohmann::json::object();
  for (const auto& o : fixed) set[o.key] = o.value;
  j["set"] = set;
  nlohmann::json ps = nlohmann::json::array();
  for (const auto& p : parameters) {
    nlohmann::json q;
    q["key"] = p.key;
    q["distribution"] = std::string(to_string(p.distribution));
    if (p.distribution == Distribution::grid) {
      q["values"] = p.values;
    } else {
      q["a"] = p.a;
      q["b"] = p.b;
    }
    q["integer"] = p.integer;
    ps.push_back(q);
  }
  j["parameters"] = ps;
  return j;
}

io::ScenarioFile SweepDefinition::scenario(const std::vector<nlohmann::json>& values) const {
  std::vector<io::Override> overrides = fixed;
  for (std::size_t d = 0; d < parameters.size(); ++d) overrides.push_back({parameters[d].key, toml_value_text(values[d])});
  return io::parse_scenario_file(base_text, base_source, preset, overrides);
}

SweepDefinition parse_sweep(std::string_view text_in, const std::string& source, const std::filesystem::path& base_dir) {
  const toml::table doc = parse_toml(text_in, source);
  for (const auto& [k, v] : doc) {
    bool known = false;
    for (const char* a : kTopKeys) known = known || k.str() == a;
    if (!known)
      throw ConfigError(std::string(k.str()),
                        "unknown key (a sweep file has base, samples, seed, sampling, preset, name, [set], [parameters])",
                        "got " + node_text(v));
  }
  SweepDefinition def;
  def.source = source;
  if (!doc.get("base")) throw ConfigError("base", "missing (the base scenario file)", "required");
  std::filesystem::path base = text(doc.get("base"), "base");
  if (base.is_relative()) base = base_dir / base;
  def.base_source = base.lexically_normal().string();
  def.base_text = read_text(base, "base");
  if (const toml::node* n = doc.get("preset")) def.preset = text(n, "preset");
  def.name = std::filesystem::path(source).stem().string();
  if (const toml::node* n = doc.get("name")) def.name = text(n, "name");
  if (def.name.empty()) def.name = "sweep";
  const std::int64_t seed = doc.get("seed") ? integer(doc.get("seed"), "seed") : 0;
  if (!doc.get("seed")) throw ConfigError("seed", "missing (an integer: sample i depends on (seed, i))", "required");
  if (seed < 0) throw ConfigError("seed", "must be >= 0", "got " + std::to_string(seed));
  def.seed = static_cast<std::uint64_t>(seed);
  if (const toml::node* n = doc.get("sampling")) {
    const std::string s = text(n, "sampling");
    if (s == "random") def.sampling = Sampling::random;
    else if (s == "latin") def.sampling = Sampling::latin;
    else throw ConfigError("sampling", "expected \"random\" or \"latin\"", "got \"" + s + "\"");
  }

  if (const toml::node* n = doc.get("set")) {
    const toml::table* t = n->as_table();
    if (!t) throw ConfigError("set", "expected a table of key = value", "got " + node_text(*n));
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      if (v.is_table()) throw ConfigError("set." + key, "expected a value (write a dotted key quoted: \"plant.K\" = 2)", "got a table");
      if (v.is_array()) {
        std::ostringstream ss;
        ss << *v.as_array();
        def.fixed.push_back({key, ss.str()});
      } else {
        def.fixed.push_back({key, toml_value_text(scalar(v, "set." + key))});
      }
    }
  }

  // The base with the fixed overrides: every [set] key is checked here (ConfigError naming it).
  const io::ScenarioFile base_file = io::parse_scenario_file(def.base_text, def.base_source, def.preset, def.fixed);
  const nlohmann::json base_json = io::scenario_to_json(base_file.scenario);
  std::set<std::string> integer_keys;
  for (const auto& k : io::key_table())
    if (k.type == "integer") integer_keys.insert(k.key);

  if (const toml::node* n = doc.get("parameters")) {
    const toml::table* t = n->as_table();
    if (!t) throw ConfigError("parameters", "expected a table of [parameters.\"key\"] tables", "got " + node_text(*n));
    for (const auto& [k, v] : *t) {
      Parameter p = read_parameter(std::string(k.str()), v);
      p.integer = integer_keys.count(p.key) > 0;
      if (p.distribution == Distribution::relative) {
        const nlohmann::json* bv = at_path(base_json, p.key);
        if (!bv) {
          // Not a key of the base: let the loader name it ("unknown key (did you mean ...?)").
          std::vector<io::Override> probe = def.fixed;
          probe.push_back({p.key, "1.0"});
          (void)io::parse_scenario_file(def.base_text, def.base_source, def.preset, probe);
        }
        if (!bv || !bv->is_number())
          throw ConfigError("parameters.\"" + p.key + "\"", "a relative distribution needs a numeric key of the base scenario",
                            bv ? "got " + bv->dump() : "no such number in the base");
        p.a = bv->get<double>();
      }
      def.parameters.push_back(std::move(p));
    }
  }
  if (def.parameters.empty()) throw ConfigError("parameters", "missing (at least one swept key)", "required");
  bool all_grid = true;
  for (const auto& p : def.parameters) {
    if (p.distribution == Distribution::grid) {
      if (def.grid_points > (std::uint64_t{1} << 40) / p.values.size())
        throw ConfigError("parameters.\"" + p.key + "\".values", "the grid has too many points", "more than 2^40");
      def.grid_points *= p.values.size();
    } else {
      all_grid = false;
    }
  }
  if (const toml::node* n = doc.get("samples")) {
    const std::int64_t s = integer(n, "samples");
    if (s < 1 || s > (std::int64_t{1} << 40)) throw ConfigError("samples", "must be in [1, 2^40]", "got " + std::to_string(s));
    def.samples = static_cast<std::uint64_t>(s);
  } else if (all_grid) {
    def.samples = def.grid_points;
  } else {
    throw ConfigError("samples", "missing (required unless every parameter is a grid)", "required");
  }

  // Every swept key through the scenario loader, at the centre of its distribution (a grid: its first
  // point): an unknown key, a value of the wrong type or a centre out of range is reported here, with
  // the key's name (ConfigError from the loader).
  for (const auto& p : def.parameters) {
    std::vector<io::Override> one = def.fixed;
    const nlohmann::json v = p.distribution == Distribution::grid ? p.values.front() : value_at(p, 0.5);
    one.push_back({p.key, toml_value_text(v)});
    (void)io::parse_scenario_file(def.base_text, def.base_source, def.preset, one);
  }
  return def;
}

SweepDefinition load_sweep(const std::filesystem::path& path) {
  const std::string text = read_text(path, "sweep file");
  return parse_sweep(text, path.string(), path.parent_path());
}

}  // namespace lash::sweep
