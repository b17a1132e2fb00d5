// Gain limits by scan + bisection on the Routh verdict, and 2-D stability maps.
#include "lash/analysis/stability_limits.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace lash::analysis {

namespace {

using Params = ControllerParams<double>;

/// The ControllerParams field a parameter is, or nullptr for the derived ones (j, Gk0).
double* field_of(Params& p, Parameter w) noexcept {
  switch (w) {
    case Parameter::KP1: return &p.gains.KP1;
    case Parameter::KD1: return &p.gains.KD1;
    case Parameter::KP2: return &p.gains.KP2;
    case Parameter::KD2: return &p.gains.KD2;
    case Parameter::k1: return &p.gains.k1;
    case Parameter::k0: return &p.friction_observer.k0;
    case Parameter::k2: return &p.backlash_observer.k2;
    case Parameter::k3: return &p.backlash_observer.k3;
    case Parameter::G: return &p.model.G;
    case Parameter::Js: return &p.model.Js;
    case Parameter::Jm: return &p.model.Jm;
    case Parameter::K: return &p.model.K;
    case Parameter::N0: return &p.model.N0;
    case Parameter::fm: return &p.model.fm;
    case Parameter::lambda: return &p.friction_observer.lambda;
    case Parameter::v_s: return &p.model.v_s;
    case Parameter::j:
    case Parameter::Gk0:
      return nullptr;
  }
  return nullptr;
}

constexpr Parameter kAll[] = {Parameter::KP1, Parameter::KD1, Parameter::KP2, Parameter::KD2, Parameter::k1,
                              Parameter::k0,  Parameter::k2,  Parameter::k3,  Parameter::j,   Parameter::Gk0,
                              Parameter::G,   Parameter::Js,  Parameter::Jm,  Parameter::K,   Parameter::N0,
                              Parameter::fm,  Parameter::lambda, Parameter::v_s};
constexpr std::size_t kCount = sizeof kAll / sizeof kAll[0];

/// The schema of a field parameter (its key is the parameter's name, its range the admissible
/// domain); key == nullptr for the derived ones.
const schema::Field& schema_of(Parameter w) noexcept {
  static const schema::Field none{nullptr, "", "", schema::Range{}, nullptr};
  static const auto table = [] {
    std::array<schema::Field, kCount> t{};
    t.fill(none);
    const Params p;
    for (std::size_t i = 0; i < kCount; ++i)
      if (const double* f = field_of(const_cast<Params&>(p), kAll[i])) t[i] = schema::field_of(p, *f);
    return t;
  }();
  for (std::size_t i = 0; i < kCount; ++i)
    if (kAll[i] == w) return table[i];
  return none;
}

}  // namespace

const char* to_string(Parameter p) noexcept {
  switch (p) {  // derived quantities, not struct fields
    case Parameter::j: return "j";
    case Parameter::Gk0: return "Gk0";
    default: break;
  }
  const char* key = schema_of(p).key;
  return key != nullptr ? key : "?";
}

std::optional<Parameter> parse_parameter(std::string_view name) noexcept {
  for (const Parameter p : kAll)
    if (name == to_string(p)) return p;
  return std::nullopt;
}

const std::vector<Parameter>& all_parameters() {
  static const std::vector<Parameter> v(std::begin(kAll), std::end(kAll));
  return v;
}

const std::vector<Parameter>& gain_parameters() {
  static const std::vector<Parameter> v{Parameter::KP1, Parameter::KD1, Parameter::KP2, Parameter::KD2,
                                        Parameter::k1,  Parameter::k0,  Parameter::k2,  Parameter::k3,
                                        Parameter::j,   Parameter::Gk0};
  return v;
}

double get_parameter(const ControllerParams<double>& p, Parameter w) noexcept {
  switch (w) {
    case Parameter::j: return p.friction_pole();
    case Parameter::Gk0: return p.model.G * p.friction_observer.k0;
    default: break;
  }
  const double* f = field_of(const_cast<Params&>(p), w);
  return f != nullptr ? *f : std::numeric_limits<double>::quiet_NaN();
}

void set_parameter(ControllerParams<double>& p, Parameter w, double v) noexcept {
  switch (w) {
    case Parameter::j: p.friction_observer.lambda = v * p.model.v_s; return;
    case Parameter::Gk0: p.friction_observer.k0 = v / p.model.G; return;
    default: break;
  }
  if (double* f = field_of(p, w)) *f = v;
}

DomainKind domain_of(Parameter p) noexcept {
  switch (p) {
    case Parameter::j: return DomainKind::positive;        // lambda / v_s, both > 0
    case Parameter::Gk0: return DomainKind::nonnegative;   // G > 0, k0 >= 0
    default: break;
  }
  const schema::Range& r = schema_of(p).range;
  if (r.lo_bound == schema::Bound::open && r.lo == 0.0) return DomainKind::positive;
  if (r.lo_bound == schema::Bound::closed && r.lo == 0.0) return DomainKind::nonnegative;
  return DomainKind::real;
}

const char* to_string(BoundKind k) noexcept {
  switch (k) {
    case BoundKind::limit: return "limit";
    case BoundKind::domain_closed: return "domain_closed";
    case BoundKind::domain_open: return "domain_open";
    case BoundKind::scan_end: return "scan_end";
  }
  return "?";
}

Verdict error_system_verdict(const ControllerParams<double>& p, Side side) {
  const ErrorSystem es(p, side);
  return assess_stability(es.characteristic_polynomial()).verdict;
}

bool is_stable(const ControllerParams<double>& p, Side side) noexcept {
  try {
    return error_system_verdict(p, side) == Verdict::stable;
  } catch (...) {
    return false;
  }
}

ParameterLimits stability_limits(const ControllerParams<double>& base, Side side, Parameter which,
                                 const LimitOptions& opt) {
  ParameterLimits out;
  out.parameter = which;
  out.nominal = get_parameter(base, which);
  try {
    out.nominal_verdict = error_system_verdict(base, side);
  } catch (const std::invalid_argument&) {
    out.nominal_verdict = Verdict::unstable;
  }
  auto stable_at = [&](double v) {
    ControllerParams<double> q = base;
    set_parameter(q, which, v);
    return is_stable(q, side);
  };
  // Grid of the admissible domain, increasing.
  const DomainKind dom = domain_of(which);
  const double mag = out.nominal != 0.0 ? std::fabs(out.nominal) : 1.0;
  const int nlog = std::max(2, static_cast<int>(std::lround(2.0 * opt.decades * opt.points_per_decade)) + 1);
  std::vector<double> pos;
  for (int i = 0; i < nlog; ++i) pos.push_back(mag * std::pow(10.0, -opt.decades + 2.0 * opt.decades * i / (nlog - 1)));
  if (out.nominal > 0.0) pos.push_back(out.nominal);
  std::vector<double> grid;
  if (dom == DomainKind::real) {
    for (auto it = pos.rbegin(); it != pos.rend(); ++it) grid.push_back(-*it);
    if (out.nominal < 0.0) grid.push_back(out.nominal);
  }
  if (dom != DomainKind::positive) grid.push_back(0.0);
  grid.insert(grid.end(), pos.begin(), pos.end());
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  out.scan_lo = grid.front();
  out.scan_hi = grid.back();

  std::vector<char> st(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) st[i] = stable_at(grid[i]);

  auto bisect = [&](double a, double b) {  // stable(a) != stable(b); returns the boundary
    const bool sa = stable_at(a);
    for (int it = 0; it < 200; ++it) {
      const double tol = opt.rel_tol * std::max({std::fabs(a), std::fabs(b), 1e-300});
      if (std::fabs(b - a) <= tol) break;
      const double m = (a > 0 && b > 0 && b / a > 4.0) ? std::sqrt(a * b) : 0.5 * (a + b);
      if (stable_at(m) == sa) a = m; else b = m;
    }
    return 0.5 * (a + b);
  };

  for (std::size_t i = 0; i < grid.size();) {
    if (!st[i]) { ++i; continue; }
    std::size_t k = i;
    while (k + 1 < grid.size() && st[k + 1]) ++k;
    StableInterval iv;
    if (i == 0) {
      iv.lo = grid[0];
      iv.lo_kind = (dom == DomainKind::nonnegative && grid[0] == 0.0) ? BoundKind::domain_closed : BoundKind::scan_end;
    } else if (grid[i - 1] == 0.0 && dom != DomainKind::real) {
      iv.lo = 0.0;  // stable on (0, ...] down to the first grid point; not stable at 0 itself
      iv.lo_kind = BoundKind::domain_open;
    } else {
      iv.lo = bisect(grid[i], grid[i - 1]);
      iv.lo_kind = BoundKind::limit;
    }
    if (k + 1 == grid.size()) {
      iv.hi = grid[k];
      iv.hi_kind = BoundKind::scan_end;
    } else {
      iv.hi = bisect(grid[k], grid[k + 1]);
      iv.hi_kind = BoundKind::limit;
    }
    out.intervals.push_back(iv);
    i = k + 1;
  }
  for (const auto& iv : out.intervals)
    if (out.nominal >= iv.lo && out.nominal <= iv.hi && out.nominal_verdict == Verdict::stable) out.around_nominal = iv;
  return out;
}

std::vector<double> MapAxis::values() const {
  if (n < 2) throw std::invalid_argument(std::string("map axis ") + to_string(parameter) + ": need n >= 2");
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
    throw std::invalid_argument(std::string("map axis ") + to_string(parameter) + ": need finite lo < hi");
  if (log && !(lo > 0.0))
    throw std::invalid_argument(std::string("map axis ") + to_string(parameter) + ": log spacing needs lo > 0");
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    v[static_cast<std::size_t>(i)] = log ? lo * std::pow(hi / lo, t) : lo + (hi - lo) * t;
  }
  v.back() = hi;
  return v;
}

int StabilityMap::stable_count() const noexcept {
  int c = 0;
  for (const auto& cell : cells) c += cell.verdict == Verdict::stable;
  return c;
}

StabilityMap stability_map(const ControllerParams<double>& p, Side side, const MapAxis& x, const MapAxis& y) {
  if (x.parameter == y.parameter) throw std::invalid_argument("map axes must be two different parameters");
  StabilityMap m;
  m.x = x;
  m.y = y;
  const auto xv = x.values(), yv = y.values();
  m.cells.reserve(xv.size() * yv.size());
  for (double a : xv)
    for (double b : yv) {
      ControllerParams<double> q = p;
      set_parameter(q, x.parameter, a);
      set_parameter(q, y.parameter, b);
      MapCell c;
      c.p1 = a;
      c.p2 = b;
      if (!q.validate().ok()) {
        c.valid = false;
        c.verdict = Verdict::unstable;
        c.max_real_part = std::numeric_limits<double>::quiet_NaN();
      } else {
        const Polynomial P = ErrorSystem(q, side).characteristic_polynomial();
        c.verdict = assess_stability(P).verdict;
        c.max_real_part = max_real_part(P.roots());
      }
      m.cells.push_back(c);
    }
  return m;
}

void write_csv(std::ostream& os, const StabilityMap& map) {
  os << "p1,p2,stable,max_real_part\n";
  char buf[128];
  for (const auto& c : map.cells) {
    if (std::isnan(c.max_real_part))
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%d,nan\n", c.p1, c.p2, c.verdict == Verdict::stable ? 1 : 0);
    else
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%d,%.17g\n", c.p1, c.p2, c.verdict == Verdict::stable ? 1 : 0,
                    c.max_real_part);
    os << buf;
  }
}

}  // namespace lash::analysis
