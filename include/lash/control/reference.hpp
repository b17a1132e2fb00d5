#pragma once
// Desired load trajectory theta_s^d(t) with its first two derivatives (docs/model.md §7.1, §7.2).
//   sine:        theta_sd = offset + A sin(2 pi f t + phase)
//   step:        theta_sd = offset + A for t >= t0 (regulation: offset 0, A 0 gives theta_sd = 0 for t >= 0)
//                constant is a step with t0 = 0.
//   excitation:  theta_sd = offset + the identification excitation of [reference.excitation]
//                (lash/control/excitation.hpp), starting at t = 0; amplitude, frequency, phase and t0
//                are not used. Neither periodic nor a step: period() is 0.
// Real-time safe, noexcept, C++17.
#include <cmath>

#include "lash/control/excitation.hpp"
#include "lash/control/reference_sample.hpp"
#include "lash/core/math.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"

namespace lash {

enum class ReferenceKind { sine = 0, step = 1, excitation = 2 };
constexpr schema::EnumName<ReferenceKind> kReferenceKindNames[] = {{"sine", ReferenceKind::sine},
                                                                   {"step", ReferenceKind::step},
                                                                   {"excitation", ReferenceKind::excitation}};

template <typename T>
struct ReferenceParams {
  ReferenceKind kind = ReferenceKind::sine;
  T amplitude = T(paper::simulation::amplitude); ///< [rad]
  T frequency = T(paper::simulation::frequency); ///< sine frequency [Hz] (0.1 Hz = 0.2 pi rad/s, docs/model.md §7.1)
  T phase = T(0);         ///< [rad]
  T offset = T(0);        ///< [rad]
  T t0 = T(0);            ///< step time [s]
  ExcitationParams<T> excitation{};  ///< kind = excitation: the trajectory (its fields are always checked)

  /// Field ranges (the excitation's rules included; its multisine peak only for kind = excitation),
  /// then: a sine needs a frequency > 0.
  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(schema::check_fields(*this));
    if (kind == ReferenceKind::excitation) {
      ParamError e = excitation.validate();
      if (!e.ok()) return e.prepend("excitation");
    }
    if (kind == ReferenceKind::sine && !(frequency > T(0)))
      return schema::error(*this, frequency, "must be finite and > 0 for a sine", static_cast<double>(frequency));
    return {};
  }
  /// Period of a sine reference [s] (0 for a step and an excitation, which are not periodic).
  T period() const noexcept { return kind == ReferenceKind::sine ? T(1) / frequency : T(0); }
};

/// Schema of ReferenceParams (lash/core/schema.hpp): [reference].
template <class V, class T>
void describe(V& v, ReferenceParams<T>& r) {
  v.enumeration({"kind", "",
                 "sine: offset + A sin(2 pi f t + phase); step: offset + A for t >= t0; excitation: offset + "
                 "[reference.excitation]"},
                r.kind, kReferenceKindNames);
  v.number({"amplitude", "rad", "A", schema::finite()}, r.amplitude);
  v.number({"frequency", "Hz", "sine frequency", schema::finite()}, r.frequency);
  v.number({"phase", "rad", "sine phase", schema::finite()}, r.phase);
  v.number({"offset", "rad", "constant added to the reference", schema::finite()}, r.offset);
  v.number({"t0", "s", "step time", schema::finite()}, r.t0);
  v.table({"excitation", "kind = excitation: identification trajectory (lash/control/excitation.hpp)"}, r.excitation);
}

template <typename T>
inline ReferenceSample<T> sample_reference(const ReferenceParams<T>& r, T t) noexcept {
  ReferenceSample<T> s;
  if (r.kind == ReferenceKind::sine) {
    const T w = T(2) * pi_v<T> * r.frequency;
    const T ph = w * t + r.phase;
    s.theta_sd = r.offset + r.amplitude * std::sin(ph);
    s.dtheta_sd = r.amplitude * w * std::cos(ph);
    s.ddtheta_sd = -r.amplitude * w * w * std::sin(ph);
  } else if (r.kind == ReferenceKind::excitation) {
    s = sample_excitation(r.excitation, t);
    s.theta_sd += r.offset;
  } else {
    s.theta_sd = r.offset + (t >= r.t0 ? r.amplitude : T(0));
  }
  return s;
}

}  // namespace lash
