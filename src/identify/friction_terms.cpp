#include "friction_terms.hpp"

#include <algorithm>
#include <limits>

namespace lash::identify::detail {

StribeckSupport stribeck_support(const Prepared& p, const Channel& c, std::span<const char> used, double v_s) {
  StribeckSupport s;
  const auto& rows = p.rows();
  const std::size_t n = c.position.size();
  const std::size_t w = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(kPlateauWindow / p.sample_period)));
  const double wt = static_cast<double>(w) * p.sample_period;
  const double v_lo = p.settings.velocity_threshold, v_hi = kStribeckRange * v_s;
  double smin = std::numeric_limits<double>::infinity(), smax = 0.0;
  std::size_t used_rows = 0;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    if (!used[j]) continue;
    ++used_rows;
    const std::size_t i = rows[j];
    if (i < w || i + w >= n) continue;
    const double v = c.velocity[i];
    const double speed = std::fabs(v);
    if (speed < v_lo || speed > v_hi) continue;
    const double vl = (c.position[i] - c.position[i - w]) / wt;
    const double vr = (c.position[i + w] - c.position[i]) / wt;
    if (sgn(vl) != sgn(v) || sgn(vr) != sgn(v)) continue;
    if (std::fabs(vl - vr) > kPlateauTolerance * speed) continue;
    ++s.plateau_rows;
    smin = std::min(smin, speed);
    smax = std::max(smax, speed);
  }
  if (s.plateau_rows > 0) {
    s.speed_min = smin;
    s.speed_max = smax;
  }
  const std::size_t needed = std::max(kPlateauMinRows, used_rows / 100);
  if (s.plateau_rows < needed) {
    s.note = "the log has " + std::to_string(s.plateau_rows) + " rows at constant velocity between the threshold " +
             number(v_lo) + " and 3 v_s = " + number(v_hi) + " (needs " + std::to_string(needed) +
             "): add constant-velocity plateaus at low speed";
    return s;
  }
  if (smax < kPlateauMinSpread * smin) {
    s.note = "the constant-velocity rows below 3 v_s span speeds " + number(smin) + " to " + number(smax) +
             " only (needs a factor 2): add plateaus at several low speeds";
    return s;
  }
  s.ok = true;
  return s;
}

void flag_negative(std::initializer_list<Estimate*> group) {
  const Estimate* bad = nullptr;
  for (const Estimate* e : group)
    if (e->identifiable && e->value < 0.0) bad = e;
  if (!bad) return;
  for (Estimate* e : group) {
    if (!e->identifiable) continue;
    e->identifiable = false;
    e->note = bad->name + " came out negative (" + number(bad->value) + " " + bad->unit +
              "): the model does not explain this log, so these values are fit artefacts (a friction curve needs "
              "constant-velocity plateaus: lash excite)";
  }
}

void flag_by_std(Estimate& e, double scale) {
  if (!e.identifiable) return;
  const double ref = std::max(std::fabs(e.value), scale);
  if (!std::isfinite(e.value) || !std::isfinite(e.std)) {
    e.identifiable = false;
    e.note = "not determined by this log (the regressor does not resolve it)";
    return;
  }
  if (!(e.std <= 0.01 * kMaxRelativeStdPercent * ref)) {
    e.identifiable = false;
    const double pct = ref > 0.0 ? 100.0 * e.std / ref : std::numeric_limits<double>::infinity();
    e.note = "standard deviation " + number(pct) + " % of " + (scale > std::fabs(e.value) ? "its scale" : "its value") +
             " (more than 30 %): not determined by this log";
  }
}

Estimate make_estimate(const std::string& name, const std::string& unit, double value, double std) {
  Estimate e;
  e.name = name;
  e.unit = unit;
  e.value = value;
  e.std = std;
  return e;
}

Estimate not_identifiable(const std::string& name, const std::string& unit, const std::string& note) {
  Estimate e;
  e.name = name;
  e.unit = unit;
  e.identifiable = false;
  e.note = note;
  return e;
}

}  // namespace lash::identify::detail
