#pragma once
// Internal (not installed): parameter look-ups shared by the identification outputs
// (identification_json.cpp, identification_export.cpp, identification_files.cpp).
#include <cmath>
#include <string>

#include "lash/identify/identification.hpp"
#include "lash/io/error.hpp"

namespace lash::io::detail {

/// The estimate `name` when it is identifiable and finite, else nullptr.
inline const identify::Estimate* usable(const identify::Identification& id, const char* name) {
  const identify::Estimate* e = id.find(name);
  return (e && e->identifiable && std::isfinite(e->value)) ? e : nullptr;
}

/// Its value, or `fallback` when not usable.
inline double value_or(const identify::Identification& id, const char* name, double fallback) {
  const identify::Estimate* e = usable(id, name);
  return e ? e->value : fallback;
}

/// The value of a parameter an export cannot do without; ConfigError("identification", ...) otherwise.
inline double required(const identify::Identification& id, const char* name, const char* what) {
  const identify::Estimate* e = id.find(name);
  if (!e) throw ConfigError("identification", std::string(what) + " needs parameter " + name, "it is missing");
  if (!e->identifiable || !std::isfinite(e->value))
    throw ConfigError("identification", std::string(what) + " needs parameter " + name,
                      e->identifiable ? "not finite" : "not identifiable" + (e->note.empty() ? "" : ": " + e->note));
  return e->value;
}

/// The Tustin friction law of an identification, per direction (rigid asymmetric: a0_pos/a0_neg,
/// a2_pos/a2_neg as magnitudes of the levels and slopes for v > 0 and v < 0; otherwise both equal).
struct FrictionLaw {
  double a0_pos = 0.0, a0_neg = 0.0;  ///< Coulomb level [N m]
  double a2_pos = 0.0, a2_neg = 0.0;  ///< viscous slope [N m s/rad]
  bool stribeck = false;              ///< a1 and v_s identifiable
  double a1 = 0.0, v_s = 1.0;         ///< static level [N m], Stribeck velocity [rad/s]
  bool asymmetric = false;
  std::string substitutions;          ///< "a2 not identifiable: 0; ..." (empty when none)

  /// F(v) [N m]: [a0 + (a1 - a0) exp(-|v|/v_s)] sign(v) + a2 v, per direction; F(0) = 0.
  double operator()(double v) const noexcept {
    if (v == 0.0) return 0.0;
    const bool pos = v > 0.0;
    const double a0 = pos ? a0_pos : a0_neg, a2 = pos ? a2_pos : a2_neg;
    double level = a0;
    if (stribeck) level += (a1 - a0) * std::exp(-std::fabs(v) / v_s);
    return (pos ? level : -level) + a2 * v;
  }
  double a0_mean() const noexcept { return 0.5 * (a0_pos + a0_neg); }
  double a2_mean() const noexcept { return 0.5 * (a2_pos + a2_neg); }
  /// Static (break-away) level: a1 with the Stribeck term, else the mean Coulomb level.
  double static_level() const noexcept { return stribeck ? a1 : a0_mean(); }
};

inline void note_substitution(std::string& s, const std::string& text) { s += (s.empty() ? "" : "; ") + text; }

inline FrictionLaw friction_law(const identify::Identification& id) {
  FrictionLaw f;
  auto take = [&](const char* name, double& dst) {
    const identify::Estimate* e = id.find(name);
    if (!e) return false;
    if (const identify::Estimate* u = usable(id, name)) {
      dst = u->value;
    } else {
      dst = 0.0;
      note_substitution(f.substitutions, std::string(name) + " not identifiable: 0");
    }
    return true;
  };
  if (id.find("a0_pos") || id.find("a0_neg")) {
    f.asymmetric = true;
    take("a0_pos", f.a0_pos);
    take("a0_neg", f.a0_neg);
    take("a2_pos", f.a2_pos);
    take("a2_neg", f.a2_neg);
  } else {
    take("a0", f.a0_pos);
    take("a2", f.a2_pos);
    f.a0_neg = f.a0_pos;
    f.a2_neg = f.a2_pos;
  }
  const identify::Estimate* a1 = usable(id, "a1");
  const identify::Estimate* vs = usable(id, "v_s");
  if (a1 && vs && vs->value > 0.0) {
    f.stribeck = true;
    f.a1 = a1->value;
    f.v_s = vs->value;
  } else if (id.find("a1") || id.find("v_s")) {
    note_substitution(f.substitutions, "Stribeck term (a1, v_s) not identifiable: left out (static level a0)");
  }
  return f;
}

}  // namespace lash::io::detail
