#pragma once
// Parameters of the compensating controller (docs/model.md §3-§5, §9). Plain aggregates with a default on every
// field (the paper_corrected preset with the paper's simulation gains) and validate() naming the field.
// C++17, no allocation, usable on embedded targets.
#include "lash/core/math.hpp"
#include "lash/core/paper_constants.hpp"
#include "lash/core/param_error.hpp"
#include "lash/core/schema.hpp"
#include "lash/model/plant.hpp"

namespace lash {

/// Which controller runs (docs/model.md §5.7).
enum class ControllerMode {
  compensated = 0,    ///< law (31) with both observers
  observers_off = 1,  ///< "before compensation": same law with F_hat = w_hat = 0
  pure_pd = 2         ///< U = -KP1 (theta_e - theta_eref) - KD1 (theta_e' - theta_eref'), z_d = 0
};
constexpr schema::EnumName<ControllerMode> kControllerModeNames[] = {{"compensated", ControllerMode::compensated},
                                                                     {"observers_off", ControllerMode::observers_off},
                                                                     {"pure_pd", ControllerMode::pure_pd}};
enum class MuNominal { printed = 0, consistent = 1 };        ///< docs/model.md §3.3
constexpr schema::EnumName<MuNominal> kMuNominalNames[] = {{"printed", MuNominal::printed},
                                                           {"consistent", MuNominal::consistent}};
enum class J0ObserverVariant { A = 0, B = 1 };               ///< docs/model.md §4.3
constexpr schema::EnumName<J0ObserverVariant> kJ0ObserverVariantNames[] = {{"A", J0ObserverVariant::A},
                                                                           {"B", J0ObserverVariant::B}};
/// How j0_hat is formed (docs/model.md §4.4): integrating (38) (rate), or as the integral form
/// j0_hat = I - k_p e_s with I' = -k_i e_s, which needs no e_s' (integral).
enum class J0Form { rate = 0, integral = 1 };
constexpr schema::EnumName<J0Form> kJ0FormNames[] = {{"rate", J0Form::rate}, {"integral", J0Form::integral}};
enum class CMode { fixed_initial = 0, online = 1, oracle = 2 };  ///< docs/model.md §4.2
/// The oracle is spelled "true" in scenario files (c_hat from the true j0).
constexpr schema::EnumName<CMode> kCModeNames[] = {
    {"fixed_initial", CMode::fixed_initial}, {"online", CMode::online}, {"true", CMode::oracle}};
enum class AccelSource { oracle = 0, filter = 1 };           ///< docs/model.md §5.6
constexpr schema::EnumName<AccelSource> kAccelSourceNames[] = {{"oracle", AccelSource::oracle},
                                                               {"filter", AccelSource::filter}};

/// The model the controller believes in ("supposed known" quantities). Defaults equal the plant's.
template <typename T>
struct NominalModel {
  T Jm = T(paper::Jm), fm = T(paper::fm), Js = T(paper::Js), K = T(paper::simulation::K), N0 = T(paper::N0);
  T a0 = T(paper::a0);  ///< Coulomb torque used for mu_c [N m]
  T a2 = T(paper::a2);  ///< viscous coefficient in F_hat [N m s/rad]
  T G = T(paper::G);  ///< torque per unit mu, pi P0 a^2 / 2 [N m]
  T v_s = T(paper::v_s); ///< Stribeck velocity, sets j = lambda / v_s [rad/s]
  T j0 = T(paper::simulation::j0);  ///< true dead-zone magnitude, used only by c_mode = true (oracle) [rad]
  LoadTorqueScaling load_torque_scaling = LoadTorqueScaling::paper;

  ParamError validate() const noexcept { return schema::check_fields(*this); }
  /// The nominal model of a plant: what a controller "supposed to know" the plant would use.
  static NominalModel from_plant(const PlantParams<T>& p) noexcept {
    NominalModel m;
    m.Jm = p.Jm; m.fm = p.fm; m.Js = p.Js; m.K = p.K; m.N0 = p.N0;
    m.a0 = p.friction.a0; m.a2 = p.friction.a2; m.G = p.friction.G; m.v_s = p.friction.v_s;
    m.j0 = p.backlash.j0; m.load_torque_scaling = p.load_torque_scaling;
    return m;
  }
};

/// PD gains of the inner (C1, motor) and outer (C2, load) blocks and k1 (docs/model.md §5.3, §7.1).
template <typename T>
struct Gains {
  T KP1 = T(paper::simulation::KP1), KD1 = T(paper::simulation::KD1), KP2 = T(paper::simulation::KP2),
    KD2 = T(paper::simulation::KD2), k1 = T(paper::simulation::k1);
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

/// Friction observer, eq. (11): mu_hat' = -j mu_hat + j mu_c sgn_eps(theta_s') - k0 e_s.
template <typename T>
struct FrictionObserverParams {
  T k0 = T(paper::k0);  ///< observer gain [1/(rad s)] (docs/model.md §7.4: G k0 = 1)
  T lambda = T(paper::lambda);  ///< filter constant [rad/s^2]; j = lambda / v_s
  MuNominal mu_nominal = MuNominal::consistent;
  T mu_hat0 = T(0);    ///< initial estimate
  T eps = T(paper::eps);  ///< sign smoothing of the observer [rad/s]; 0 = exact sign
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

/// Backlash-magnitude observer, eq. (38): j0_hat' = -k2 e_s - k3 e_s' (A) or -k2 e_s' - k3 e_s (B), with the
/// bounded options of docs/model.md §4.4:
///   sigma-modification   rate - sigma_s (j0_hat - j0_nominal),  sigma_s = sigma, or with sigma_band = M0 > 0
///                        the switching sigma_s = sigma clamp(|j0_hat - j0_nominal| / M0 - 1, 0, 1)
///   projection           j0_hat kept in [j0_lower, j0_upper]
///   form = integral      j0_hat = clamp(I - k_p e_s), I' = -k_i e_s - sigma_s (j0_hat - j0_nominal), I clamped
///                        too; (k_p, k_i) = (k3, k2) for A, (k2, k3) for B; I(0) = j0_hat0.
template <typename T>
struct BacklashObserverParams {
  J0ObserverVariant variant = J0ObserverVariant::A;
  T k2 = T(paper::simulation::k2);
  T k3 = T(paper::simulation::k3);
  T j0_hat0 = T(paper::simulation::j0_hat0);  ///< initial estimate [rad] (docs/model.md §7.4: 0.5 j0)
  CMode c_mode = CMode::fixed_initial;
  T j0_min = T(1e-3);        ///< c_mode = online: c_hat = 1/(2 max(j0_hat, j0_min)) [rad]
  bool projection = false;   ///< keep j0_hat in [j0_lower, j0_upper] (docs/model.md §4.4)
  T j0_lower = T(0);         ///< [rad]
  T j0_upper = T(1);         ///< [rad]
  T sigma = T(0);            ///< sigma-modification leak rate [1/s]; 0 = off
  T j0_nominal = T(paper::simulation::j0_hat0);  ///< what the leak pulls j0_hat toward [rad] (files: j0_hat0)
  T sigma_band = T(0);       ///< M0 of the switching sigma [rad]; 0 = the leak acts everywhere
  J0Form form = J0Form::rate;
  bool regressor = false;    ///< multiply (38) by tanh(c_hat dtheta / 2) (docs/model.md §4.4)

  /// The gains of the integral form: k_p multiplies e_s in j0_hat, k_i in I'.
  T k_p() const noexcept { return variant == J0ObserverVariant::A ? k3 : k2; }
  T k_i() const noexcept { return variant == J0ObserverVariant::A ? k2 : k3; }

  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(schema::check_fields(*this));
    if (projection && j0_lower > j0_upper)
      return schema::error(*this, j0_lower, "must be <= j0_upper when projection is on", static_cast<double>(j0_lower));
    if (projection && j0_hat0 > j0_upper)
      return schema::error(*this, j0_hat0, "must be <= j0_upper when projection is on", static_cast<double>(j0_hat0));
    if (projection && j0_hat0 < j0_lower)
      return schema::error(*this, j0_hat0, "must be >= j0_lower when projection is on", static_cast<double>(j0_hat0));
    if (form == J0Form::integral && regressor)
      return schema::error(*this, regressor, "must be false with form = integral (the regressor multiplies a rate)",
                           1.0, "true");
    if (form == J0Form::integral && c_mode == CMode::online)
      return schema::error(*this, c_mode, "online is not available with form = integral (c_hat would follow e_s)",
                           0.0, "online");
    return {};
  }
};

/// Derivative filters (docs/model.md §5.6): state-variable filter on z_d and the dirty derivative of theta_s'.
template <typename T>
struct FilterParams {
  T omega_f = T(paper::omega_f);  ///< z_d filter natural frequency [rad/s]
  T zeta = T(paper::zeta_f);  ///< z_d filter damping [-]
  T omega_a = T(paper::omega_a);  ///< acceleration dirty-derivative bandwidth [rad/s]
  ParamError validate() const noexcept { return schema::check_fields(*this); }
};

template <typename T>
struct ControllerParams {
  ControllerMode mode = ControllerMode::compensated;
  T outer_loop_sign = T(-1);   ///< s_out of eq. (32): +1 printed, -1 corrected (docs/model.md §5.5)
  AccelSource accel_source = AccelSource::oracle;
  NominalModel<T> model{};
  Gains<T> gains{};
  FrictionObserverParams<T> friction_observer{};
  BacklashObserverParams<T> backlash_observer{};
  FilterParams<T> filters{};

  /// Field ranges, then every nested table (describe() below).
  ParamError validate() const noexcept { return schema::check_fields(*this); }

  /// Friction-filter pole j = lambda / |v_s| [1/s] (docs/model.md §3.2).
  T friction_pole() const noexcept { return friction_observer.lambda / model.v_s; }
  /// Nominal friction coefficient mu_c (docs/model.md §3.3): a0/G (consistent) or pi^2 a0 / (4 G) (printed,
  /// i.e. pi a0 / (2 a^2 P0) with a^2 P0 = 2 G / pi).
  T mu_c() const noexcept {
    return friction_observer.mu_nominal == MuNominal::printed ? pi_v<T> * pi_v<T> * model.a0 / (T(4) * model.G)
                                                              : model.a0 / model.G;
  }
};

// ------------------------------------------------------------------ schema (lash/core/schema.hpp)
template <class V, class T>
void describe(V& v, NominalModel<T>& m) {
  // The plant's quantities as the controller believes them (same names, units and ranges).
  describe_mechanics(v, m);
  v.number(fields::a0, m.a0);
  v.number(fields::a2, m.a2);
  v.number(fields::G, m.G);
  v.number(fields::v_s, m.v_s);
  v.number(fields::j0, m.j0);  // used only by c_mode = true (the oracle)
  v.enumeration(fields::load_torque_scaling, m.load_torque_scaling, kLoadTorqueScalingNames);
}

template <class V, class T>
void describe(V& v, Gains<T>& g) {
  v.number({"KP1", "N m/rad", "inner (motor) PD, proportional", schema::nonnegative()}, g.KP1);
  v.number({"KD1", "N m s/rad", "inner PD, derivative", schema::nonnegative()}, g.KD1);
  v.number({"KP2", "rad/rad", "outer (load) PD, proportional", schema::nonnegative()}, g.KP2);
  v.number({"KD2", "s", "outer PD, derivative", schema::nonnegative()}, g.KD2);
  v.number({"k1", "", "link-torque error gain (multiplies e_z)", schema::finite()}, g.k1);
}

template <class V, class T>
void describe(V& v, FrictionObserverParams<T>& o) {
  v.number({"k0", "1/(rad s)", "observer gain (G k0 = 1)", schema::nonnegative()}, o.k0);
  v.number(fields::lambda, o.lambda);
  v.enumeration({"mu_nominal", "", "mu_c: printed (pi a0 / (2 a^2 P0)) or consistent (a0 / G)"}, o.mu_nominal,
                kMuNominalNames);
  v.number({"mu_hat0", "", "initial estimate mu_hat(0)", schema::finite()}, o.mu_hat0);
  v.number(fields::eps, o.eps);
}

template <class V, class T>
void describe(V& v, BacklashObserverParams<T>& o) {
  v.enumeration({"variant", "", "A: j0_hat' = -k2 e_s - k3 e_s'; B: -k2 e_s' - k3 e_s"}, o.variant,
                kJ0ObserverVariantNames);
  v.number({"k2", "", "observer gain", schema::nonnegative()}, o.k2);
  v.number({"k3", "", "observer gain", schema::nonnegative()}, o.k3);
  v.number({"j0_hat0", "rad", "initial estimate j0_hat(0)", schema::positive()}, o.j0_hat0);
  v.enumeration({"c_mode", "", "c_hat: fixed_initial, online (1/(2 max(j0_hat, j0_min))) or true (oracle)"},
                o.c_mode, kCModeNames);
  v.number({"j0_min", "rad", "floor of j0_hat for c_mode = online", schema::positive()}, o.j0_min);
  v.boolean({"projection", "", "keep j0_hat in [j0_lower, j0_upper]"}, o.projection);
  v.number({"j0_lower", "rad", "lower bound of the projection", schema::finite()}, o.j0_lower);
  v.number({"j0_upper", "rad", "upper bound of the projection", schema::finite()}, o.j0_upper);
  v.number({"sigma", "1/s", "sigma-modification: rate - sigma (j0_hat - j0_nominal)", schema::nonnegative(), "0 = off"},
           o.sigma);
  v.derive([&o] { o.j0_nominal = o.j0_hat0; });  // a file that sets j0_hat0 moves the default with it
  v.number({"j0_nominal", "rad", "what the sigma-modification pulls j0_hat toward", schema::finite(),
            "default: j0_hat0"},
           o.j0_nominal);
  v.number({"sigma_band", "rad", "switching sigma: no leak while |j0_hat - j0_nominal| <= sigma_band",
            schema::nonnegative(), "0 = leak everywhere"},
           o.sigma_band);
  v.enumeration({"form", "", "rate: integrate (38); integral: j0_hat = I - k_p e_s, I' = -k_i e_s (no e_s')"},
                o.form, kJ0FormNames);
  v.boolean({"regressor", "", "multiply (38) by tanh(c_hat dtheta / 2)"}, o.regressor);
}

template <class V, class T>
void describe(V& v, FilterParams<T>& f) {
  v.number({"omega_f", "rad/s", "z_d state-variable filter natural frequency", schema::positive()}, f.omega_f);
  v.number({"zeta", "", "z_d filter damping", schema::positive()}, f.zeta);
  v.number({"omega_a", "rad/s", "dirty-derivative bandwidth of the load acceleration", schema::positive()}, f.omega_a);
}

template <class V, class T>
void describe(V& v, ControllerParams<T>& c) {
  v.enumeration({"mode", "", "compensated, observers_off (F_hat = w_hat = 0) or pure_pd"}, c.mode,
                kControllerModeNames);
  v.number({"outer_loop_sign", "", "s_out of eq. (32): +1 printed, -1 corrected", schema::unit_sign()},
           c.outer_loop_sign);
  v.enumeration({"accel_source", "", "load acceleration for the law: oracle (the plant's) or filter"},
                c.accel_source, kAccelSourceNames);
  v.table({"model", "what the controller believes about the plant"}, c.model);
  v.table({"gains", "PD gains and k1 (docs/model.md §5.3)"}, c.gains);
  v.table({"friction_observer", "friction observer, eq. (11)"}, c.friction_observer);
  v.table({"backlash_observer", "backlash-magnitude observer, eq. (38)"}, c.backlash_observer);
  v.table({"filters", "derivative filters (docs/model.md §5.6)"}, c.filters);
}

}  // namespace lash
