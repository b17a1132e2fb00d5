// Scores and ranks of a comparison (lash/compare/score.hpp).
#include "lash/compare/score.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lash::compare {
namespace {

/// exp(mean(log r)) of positive ratios.
double geometric_mean(const std::vector<double>& r) {
  if (r.empty()) return 1.0;
  double s = 0.0;
  for (double x : r) s += std::log(x);
  return std::exp(s / static_cast<double>(r.size()));
}

/// Ratios of `v` (one per method, empty optional = failed) to the best, floors applied.
std::vector<double> ratios(const std::vector<std::optional<double>>& v, double floor) {
  double best = INFINITY;
  for (const auto& x : v)
    if (x && std::isfinite(*x)) best = std::min(best, std::max(*x, floor));
  std::vector<double> r;
  for (const auto& x : v) r.push_back(x && std::isfinite(*x) ? std::max(*x, floor) / best : kFailedRatio);
  return r;
}

}  // namespace

const std::vector<ScoredMetric>& scored_metrics(bool tracking) {
  static const std::vector<ScoredMetric> regulation = {{"static_error", 1e-4, true},
                                                       {"overshoot", 1.0, true},
                                                       {"u_std_window", 1e-3, false},
                                                       {"u_tv_per_s", 1.0, false},
                                                       {"energy", 0.01, false}};
  static const std::vector<ScoredMetric> track = {
      {"max_abs_e_s", 1e-4, true}, {"rms_e_s", 1e-4, true}, {"u_tv_per_s", 1.0, false}, {"energy", 0.01, false}};
  return tracking ? track : regulation;
}

double metric_floor(const std::string& name) {
  for (bool t : {false, true})
    for (const auto& m : scored_metrics(t))
      if (name == m.name) return m.floor;
  return 1e-4;
}

Scores score(const CompareDefinition& def, const CompareResult& res) {
  Scores sc;
  const std::size_t M = def.methods.size();
  for (std::size_t c = 0; c < def.cases.size(); ++c)
    for (std::size_t s = 0; s < def.sensors.size(); ++s) {
      std::vector<std::vector<double>> acc(M), eff(M);
      for (const auto& metric : scored_metrics(def.cases[c].tracking)) {
        std::vector<std::optional<double>> v;
        for (std::size_t m = 0; m < M; ++m) {
          const RunResult& r = res.at(def, c, s, m);
          v.push_back(r.summary.completed() && r.summary.metrics ? metric_value(*r.summary.metrics, metric.name) : std::nullopt);
        }
        // A metric that applies to no completed run (a zero step has no overshoot) is left out.
        bool any = false;
        for (std::size_t m = 0; m < M; ++m) any = any || v[m].has_value();
        if (!any) continue;
        const auto r = ratios(v, metric.floor);
        for (std::size_t m = 0; m < M; ++m)
          (metric.accuracy ? acc : eff)[m].push_back(res.at(def, c, s, m).summary.completed() ? r[m] : kFailedRatio);
      }
      std::vector<double> row, a, e;
      for (std::size_t m = 0; m < M; ++m) {
        a.push_back(geometric_mean(acc[m]));
        e.push_back(geometric_mean(eff[m]));
        row.push_back(std::pow(a.back(), 2.0 / 3.0) * std::pow(e.back(), 1.0 / 3.0));
      }
      sc.row.push_back(std::move(row));
      sc.accuracy.push_back(std::move(a));
      sc.effort.push_back(std::move(e));
    }
  if (!res.mismatch.empty()) {
    std::vector<std::optional<double>> p95;
    for (const auto& mr : res.mismatch) p95.push_back(std::isfinite(mr.p95) ? std::optional<double>(mr.p95) : std::nullopt);
    sc.robustness = ratios(p95, metric_floor(def.cases[def.case_index(def.mismatch.case_name)].metric));
  }
  for (std::size_t m = 0; m < M; ++m) {
    std::vector<double> all;
    for (const auto& row : sc.row) all.push_back(row[m]);
    if (!sc.robustness.empty()) all.push_back(sc.robustness[m]);
    sc.overall.push_back(geometric_mean(all));
  }
  std::vector<std::size_t> order(M);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sc.overall[a] < sc.overall[b]; });
  sc.rank.assign(M, 0);
  for (std::size_t k = 0; k < M; ++k) sc.rank[order[k]] = k + 1;
  return sc;
}

}  // namespace lash::compare
