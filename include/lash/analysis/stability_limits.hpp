#pragma once
// Gain limits and 2-D stability maps of the error system (40) (docs/model.md §6.5).
//
// "Stable" always means: the Routh verdict of the closed-form characteristic polynomial (docs/model.md §6.2,
// lash/analysis/error_system.hpp) is `stable` (all six roots in Re p < 0). Marginal counts as not
// stable. The other parameters stay at their values in the ControllerParams given.
//
// Parameters (one per quantity). Those that are ControllerParams fields take their name and their
// admissible domain from the field's schema (lash/control/controller_params.hpp), so they read as in
// the scenario files and the CLI:
//   KP1 KD1 KP2 KD2 k1        gains (gains.*)
//   k0 k2 k3                  observer gains (friction_observer.k0, backlash_observer.k2/k3)
//   G Js Jm K N0 fm v_s       nominal model (model.*); lambda (friction_observer.lambda)
// Two are derived quantities:
//   j                         friction pole lambda / v_s [1/s]; set by scaling friction_observer.lambda
//   Gk0                       G k0 [N m/(rad s)]; set as k0 = value / model.G
// Admissible domain: range > 0 -> positive, >= 0 -> nonnegative, otherwise real (today: Js Jm K N0 G
// v_s lambda j > 0; k1 any real; all others >= 0).
//
// stability_limits(): scans the admissible domain on a log grid around the nominal value (nominal
// * 10^(+-decades), `points_per_decade` points per decade, plus 0 when admissible; base 1 when the
// nominal is 0; both signs for k1), then bisects every stable/unstable transition to a relative
// width of `rel_tol`. It reports every stable interval found, and the one containing the nominal
// value. A stable island narrower than the grid spacing can be missed (state the grid when quoting).
//
// stability_map(): verdict and max Re of the roots on an n1 x n2 grid (linear or log spacing).
// write_csv() writes the columns p1,p2,stable,max_real_part (header line first).
//
// Not real-time code; never touches files (the CLI writes them).
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "lash/analysis/error_system.hpp"
#include "lash/analysis/routh.hpp"
#include "lash/control/controller_params.hpp"

namespace lash::analysis {

enum class Parameter { KP1, KD1, KP2, KD2, k1, k0, k2, k3, j, Gk0, G, Js, Jm, K, N0, fm, lambda, v_s };

const char* to_string(Parameter p) noexcept;
std::optional<Parameter> parse_parameter(std::string_view name) noexcept;
/// All parameters, in the order above.
const std::vector<Parameter>& all_parameters();
/// The gains scanned by default by `lash stability --limits`: KP1 KD1 KP2 KD2 k1 k0 k2 k3 j Gk0.
const std::vector<Parameter>& gain_parameters();

double get_parameter(const ControllerParams<double>& p, Parameter which) noexcept;
/// Set `which` to `value` (j: lambda = value * v_s; Gk0: k0 = value / G). No validation here.
void set_parameter(ControllerParams<double>& p, Parameter which, double value) noexcept;

enum class DomainKind { positive, nonnegative, real };
DomainKind domain_of(Parameter p) noexcept;

/// Verdict of the error system's characteristic polynomial for p (invalid parameters throw).
Verdict error_system_verdict(const ControllerParams<double>& p, Side side);
/// Same, but false instead of throwing for parameters that fail validate().
bool is_stable(const ControllerParams<double>& p, Side side) noexcept;

/// How an end of a stable interval was found.
enum class BoundKind {
  limit,          ///< a stability boundary (the end itself is not stable), bisected to rel_tol
  domain_closed,  ///< the edge of the admissible domain, stable there (e.g. G k0 = 0)
  domain_open,    ///< the edge of the admissible domain (0), not stable there (e.g. k2 = 0: root at 0)
  scan_end        ///< still stable at the end of the scanned range: no limit found up to there
};
const char* to_string(BoundKind k) noexcept;

struct StableInterval {
  double lo = 0.0, hi = 0.0;
  BoundKind lo_kind = BoundKind::limit, hi_kind = BoundKind::limit;
  bool contains(double v) const noexcept { return v > lo && v < hi ? true : (v == lo || v == hi); }
};

struct LimitOptions {
  double decades = 6.0;        ///< scan nominal * 10^-decades ... nominal * 10^decades
  int points_per_decade = 24;
  double rel_tol = 1e-10;      ///< bisection stops at |hi - lo| <= rel_tol * max(|lo|, |hi|, tiny)
};

struct ParameterLimits {
  Parameter parameter = Parameter::KP1;
  double nominal = 0.0;
  Verdict nominal_verdict = Verdict::stable;
  double scan_lo = 0.0, scan_hi = 0.0;
  std::vector<StableInterval> intervals;           ///< every stable interval found, increasing
  std::optional<StableInterval> around_nominal;    ///< the interval containing the nominal value
};

ParameterLimits stability_limits(const ControllerParams<double>& p, Side side, Parameter which,
                                 const LimitOptions& options = {});

struct MapAxis {
  Parameter parameter = Parameter::KP1;
  double lo = 0.0, hi = 1.0;
  int n = 2;
  bool log = false;             ///< logarithmic spacing (lo, hi > 0)
  std::vector<double> values() const;  ///< throws std::invalid_argument for n < 2, lo >= hi, bad log range
};

struct MapCell {
  double p1 = 0.0, p2 = 0.0;
  Verdict verdict = Verdict::unstable;
  bool valid = true;            ///< false when the parameters failed validate() (then unstable, max Re NaN)
  double max_real_part = 0.0;   ///< of the six roots: the margin of the slowest root
};

struct StabilityMap {
  MapAxis x, y;
  std::vector<MapCell> cells;   ///< x outer, y inner: cells[i * y.n + k]
  int stable_count() const noexcept;
};

StabilityMap stability_map(const ControllerParams<double>& p, Side side, const MapAxis& x, const MapAxis& y);

/// CSV with header "p1,p2,stable,max_real_part" (stable = 1/0; max_real_part "nan" for invalid cells).
void write_csv(std::ostream& os, const StabilityMap& map);

}  // namespace lash::analysis
