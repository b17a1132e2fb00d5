// Scenario files (TOML) -> lash::sim::Scenario: parsing, --set overrides, presets, the [runs] table; the
// struct reader is in scenario_reader.hpp. Format: docs/scenarios.md. The writers are in scenario_writers.cpp,
// the key listing in scenario_keys.cpp.
//
// ONE SCHEMA PER STRUCT. Each parameter struct declares its fields once, beside the struct, in a
// `describe(V& v, Struct& s)` function (lash/core/schema.hpp):
//
//     v.number({"j0", "rad", "dead-zone magnitude", schema::positive()}, b.j0);
//     v.enumeration({"model", "", "transmission law"}, b.model, kBacklashModelNames);
//     v.table({"backlash", "dead zone"}, p.backlash);          // nested struct -> [plant.backlash]
//
// The same description drives every visitor: Reader (TOML -> struct, with type checks,
// unknown-key detection and suggestions), TomlWriter (struct -> TOML, used for round trips),
// JsonWriter (struct -> run.json) and KeyLister (key paths, units, defaults, ranges); validate() of
// each struct checks the ranges with the same key paths. `--set key=value` overrides are merged into
// the TOML document before reading, so they go through the same table and give the same errors.
//
// To add a key: add the field with its default to the struct and one line to its describe(); the
// reader, the writers, --set, run.json, the suggestions and the range check follow. Document it in
// docs/scenarios.md (tests/unit/test_schema.cpp checks the key table there against the schema).
#include "lash/io/scenario.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <utility>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "lash/control/presets.hpp"
#include "lash/io/error.hpp"
#include "scenario_reader.hpp"
#include "scenario_schema.hpp"
#include "toml_parse.hpp"

namespace lash::io {
namespace {

using detail::all_key_paths;
using detail::describe;
using detail::kBaselineModeNames;
using detail::enum_text;
using detail::join;
using detail::parse_toml;
using detail::quote_str;
using detail::Reader;
using detail::describe_node;
using detail::type_error;
using detail::value_text;


// Top-level keys that are not Scenario fields. `preset` is read before everything else (the preset
// applies before the file's keys); `runs` is an array shorthand or a [runs] table (RunPlan);
// `baseline = "pure_pd"` accompanies the array shorthand.
constexpr std::array<std::string_view, 3> kFileLevelKeys = {"preset", "runs", "baseline"};

// ------------------------------------------------------------------ parsing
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
    rd.enumeration({"baseline", "", ""}, r.baseline_mode, kBaselineModeNames);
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


void validate(const sim::Scenario& scenario) { throw_if_invalid(scenario.validate()); }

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
  validate(out.scenario);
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

}  // namespace lash::io
