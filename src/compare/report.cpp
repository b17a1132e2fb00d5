// The table, CSV and JSON of a comparison (lash/compare/report.hpp).
#include "lash/compare/report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lash/io/json_number.hpp"
#include "lash/version.hpp"

namespace lash::compare {
namespace {

std::string csv_num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return std::isfinite(v) ? io::format_csv_number(v, 0) : "";
}
std::string csv_opt(const std::optional<double>& v) { return v ? csv_num(*v) : ""; }

/// A short number for the table: 4 significant digits, "-" when absent.
std::string cell(const std::optional<double>& v) {
  if (!v) return "-";
  if (std::isinf(*v)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", *v);
  return buf;
}

std::string status_text(const sim::RunSummary& s) {
  if (s.completed()) return "completed";
  char buf[64];
  std::snprintf(buf, sizeof buf, "diverged@%.3gs", s.t_end);
  return buf;
}

std::string pad(const std::string& s, std::size_t w) { return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' '); }

struct Column {
  const char* metric;
  const char* header;
};

std::vector<Column> table_columns(bool tracking) {
  if (tracking)
    return {{"max_abs_e_s", "max|e_s| [rad]"}, {"rms_e_s", "rms e_s [rad]"}, {"u_tv_per_s", "TV(U) [N m/s]"}, {"energy", "energy [J]"}};
  return {{"static_error", "static [rad]"}, {"overshoot", "overshoot [%]"}, {"u_std_window", "ripple [N m]"},
          {"u_tv_per_s", "TV(U) [N m/s]"}, {"energy", "energy [J]"}};
}

std::size_t name_width(const CompareDefinition& def) {
  std::size_t w = 8;
  for (const auto& m : def.methods) w = std::max(w, m.name.size() + 2);
  return w;
}

}  // namespace

std::string compare_csv(const CompareDefinition& def, const CompareResult& res, const Scores& sc) {
  std::ostringstream o;
  o << "method,case,sensor,kind,status,t_end,diverged_state";
  for (const auto& n : metric_names()) o << "," << n;
  o << ",accuracy,effort,score,overall,rank,mismatch_samples,mismatch_stable,mismatch_p50,mismatch_p95\n";
  for (std::size_t c = 0; c < def.cases.size(); ++c)
    for (std::size_t s = 0; s < def.sensors.size(); ++s)
      for (std::size_t m = 0; m < def.methods.size(); ++m) {
        const RunResult& r = res.at(def, c, s, m);
        o << def.methods[m].name << "," << def.cases[c].entry.name << "," << def.sensors[s].name << ","
          << (def.cases[c].tracking ? "tracking" : "regulation") << "," << io::to_string(r.summary.status) << ","
          << csv_num(r.summary.t_end) << "," << r.summary.diverged_state;
        for (const auto& n : metric_names())
          o << "," << (r.summary.completed() && r.summary.metrics ? csv_opt(metric_value(*r.summary.metrics, n)) : "");
        const std::size_t row = c * def.sensors.size() + s;
        o << "," << csv_num(sc.accuracy[row][m]) << "," << csv_num(sc.effort[row][m]) << "," << csv_num(sc.row[row][m]) << ","
          << csv_num(sc.overall[m]) << "," << sc.rank[m];
        if (!res.mismatch.empty()) {
          const MismatchResult& mr = res.mismatch[m];
          o << "," << mr.samples << "," << csv_num(mr.fraction_stable) << "," << csv_num(mr.p50) << "," << csv_num(mr.p95);
        } else {
          o << ",,,,";
        }
        o << "\n";
      }
  return o.str();
}

nlohmann::json compare_json(const CompareDefinition& def, const CompareResult& res, const Scores& sc) {
  auto entry = [](const Entry& e) {
    nlohmann::json set = nlohmann::json::array();
    for (const auto& o : e.set) set.push_back(o.key + "=" + o.value);
    return nlohmann::json{{"name", e.name}, {"description", e.description}, {"set", set}};
  };
  nlohmann::json j;
  j["format"] = "lash-compare 1";
  j["lash_version"] = lash::version_string;
  j["name"] = def.name;
  j["description"] = def.description;
  j["source"] = def.source;
  j["seed"] = def.seed;
  nlohmann::json common = nlohmann::json::array();
  for (const auto& o : def.common) common.push_back(o.key + "=" + o.value);
  j["set"] = common;
  for (const auto& m : def.methods) j["methods"].push_back(entry(m));
  for (const auto& s : def.sensors) j["sensors"].push_back(entry(s));
  for (const auto& c : def.cases) {
    nlohmann::json cj = entry(c.entry);
    cj["base"] = c.base_source;
    cj["kind"] = c.tracking ? "tracking" : "regulation";
    cj["metric"] = c.metric;
    j["cases"].push_back(cj);
  }
  j["runs"] = nlohmann::json::array();
  for (std::size_t c = 0; c < def.cases.size(); ++c)
    for (std::size_t s = 0; s < def.sensors.size(); ++s)
      for (std::size_t m = 0; m < def.methods.size(); ++m) {
        const RunResult& r = res.at(def, c, s, m);
        j["runs"].push_back({{"method", def.methods[m].name},
                             {"case", def.cases[c].entry.name},
                             {"sensor", def.sensors[s].name},
                             {"status", std::string(io::to_string(r.summary.status))},
                             {"behaviour", r.summary.behaviour()},
                             {"t_end", io::json_number(r.summary.t_end)},
                             {"diverged_state", r.summary.completed() ? nlohmann::json(nullptr) : nlohmann::json(r.summary.diverged_state)},
                             {"metrics", r.summary.metrics ? io::metrics_to_json(*r.summary.metrics) : nlohmann::json(nullptr)},
                             {"accuracy", io::json_number(sc.accuracy[c * def.sensors.size() + s][m])},
                             {"effort", io::json_number(sc.effort[c * def.sensors.size() + s][m])},
                             {"score", io::json_number(sc.row[c * def.sensors.size() + s][m])}});
      }
  for (std::size_t m = 0; m < def.methods.size(); ++m) {
    nlohmann::json mj = {{"method", def.methods[m].name}, {"overall", io::json_number(sc.overall[m])}, {"rank", sc.rank[m]}};
    if (!sc.robustness.empty()) mj["robustness"] = io::json_number(sc.robustness[m]);
    j["ranking"].push_back(mj);
  }
  if (!res.mismatch.empty()) {
    j["mismatch"] = {{"case", def.mismatch.case_name}, {"sensor", def.mismatch.sensor}, {"samples", def.mismatch.samples},
                     {"spread", def.mismatch.spread}, {"keys", def.mismatch.keys},
                     {"metric", def.cases[def.case_index(def.mismatch.case_name)].metric}};
    for (const auto& mr : res.mismatch)
      j["mismatch"]["methods"].push_back({{"method", def.methods[mr.method_index].name},
                                          {"stable", mr.stable},
                                          {"fraction_stable", mr.fraction_stable},
                                          {"p50", io::json_number(mr.p50)},
                                          {"p95", io::json_number(mr.p95)}});
  }
  return j;
}

std::string compare_table(const CompareDefinition& def, const CompareResult& res, const Scores& sc) {
  std::ostringstream o;
  const std::size_t nw = name_width(def);
  const std::size_t runs = def.cases.size() * def.sensors.size() * def.methods.size();
  o << "lash compare " << def.name << ": " << def.methods.size() << " methods x " << def.cases.size() << " cases x "
    << def.sensors.size() << " sensor sets (" << runs << " runs)\n";
  for (std::size_t c = 0; c < def.cases.size(); ++c)
    for (std::size_t s = 0; s < def.sensors.size(); ++s) {
      const Case& k = def.cases[c];
      o << "\n" << k.entry.name << " (" << (k.tracking ? "tracking" : "regulation") << ", "
        << std::filesystem::path(k.base_source).filename().string() << "), sensors " << def.sensors[s].name << "\n";
      const auto cols = table_columns(k.tracking);
      o << "  " << pad("method", nw) << pad("status", 16);
      for (const auto& col : cols) o << pad(col.header, 15);
      o << pad("accuracy", 10) << pad("effort", 9) << "score\n";
      for (std::size_t m = 0; m < def.methods.size(); ++m) {
        const RunResult& r = res.at(def, c, s, m);
        o << "  " << pad(def.methods[m].name, nw) << pad(status_text(r.summary), 16);
        for (const auto& col : cols)
          o << pad(cell(r.summary.completed() && r.summary.metrics ? metric_value(*r.summary.metrics, col.metric) : std::nullopt), 15);
        const std::size_t row = c * def.sensors.size() + s;
        o << pad(cell(sc.accuracy[row][m]), 10) << pad(cell(sc.effort[row][m]), 9) << cell(sc.row[row][m]) << "\n";
      }
    }
  if (!res.mismatch.empty()) {
    const Case& k = def.cases[def.case_index(def.mismatch.case_name)];
    o << "\nmismatch: " << def.mismatch.samples << " plants per method (Latin hypercube, +-" << cell(100 * def.mismatch.spread)
      << " % on";
    for (const auto& key : def.mismatch.keys) o << " " << key;
    o << "), case " << k.entry.name << ", sensors " << def.mismatch.sensor << ", metric " << k.metric << "\n";
    o << "  " << pad("method", nw) << pad("stable", 10) << pad("p50", 12) << pad("p95", 12) << "ratio\n";
    for (const auto& mr : res.mismatch)
      o << "  " << pad(def.methods[mr.method_index].name, nw) << pad(cell(100 * mr.fraction_stable) + " %", 10)
        << pad(cell(mr.p50), 12) << pad(cell(mr.p95), 12) << cell(sc.robustness[mr.method_index]) << "\n";
  }
  o << "\noverall (geometric mean of the row scores" << (res.mismatch.empty() ? "" : " and the robustness ratio")
    << "; 1 = best everywhere)\n";
  std::vector<std::size_t> order(def.methods.size());
  for (std::size_t m = 0; m < def.methods.size(); ++m) order[sc.rank[m] - 1] = m;
  for (std::size_t m : order)
    o << "  " << sc.rank[m] << ". " << pad(def.methods[m].name, nw) << cell(sc.overall[m])
      << (def.methods[m].description.empty() ? "" : "   " + def.methods[m].description) << "\n";
  return o.str();
}

std::string traces_csv(const CompareDefinition& def, const CompareResult& res) {
  std::ostringstream o;
  o << "case,sensor,method,t,e_s,theta_s,U\n";
  for (const auto& r : res.runs) {
    const std::string pre =
        def.cases[r.case_index].entry.name + "," + def.sensors[r.sensor_index].name + "," + def.methods[r.method_index].name + ",";
    for (std::size_t i = 0; i < r.trace.t.size(); ++i)
      o << pre << io::format_csv_number(r.trace.t[i], 8) << "," << io::format_csv_number(r.trace.e_s[i], 8) << ","
        << io::format_csv_number(r.trace.theta_s[i], 8) << "," << io::format_csv_number(r.trace.U[i], 8) << "\n";
  }
  return o.str();
}

std::vector<io::FileContent> compare_files(const std::filesystem::path& out, const CompareDefinition& def,
                                           const CompareResult& res, const Scores& sc) {
  return {{out / "compare.csv", compare_csv(def, res, sc)},
          {out / "compare.json", io::json_text(compare_json(def, res, sc))},
          {out / "compare.txt", compare_table(def, res, sc)},
          {out / "compare_traces.csv", traces_csv(def, res)}};
}

void write_compare_outputs(const std::filesystem::path& out, const CompareDefinition& def, const CompareResult& res,
                           const Scores& sc) {
  io::write_files_atomic(compare_files(out, def, res, sc));
}

}  // namespace lash::compare
