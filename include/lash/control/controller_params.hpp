#pragma once
// Parameters of the compensating controller (docs/model.md §3-§5, §9). Plain aggregates with a default on every
// field (the paper_corrected preset with the paper's simulation gains) and validate() naming the field.
// C++17, no allocation, usable on embedded targets.
#include "lash/core/math.hpp"
#include "lash/core/param_error.hpp"
#include "lash/model/plant.hpp"

namespace lash {

/// Which controller runs (docs/model.md §5.7).
enum class ControllerMode {
  compensated = 0,    ///< law (31) with both observers
  observers_off = 1,  ///< "before compensation": same law with F_hat = w_hat = 0
  pure_pd = 2         ///< U = -KP1 (theta_e - theta_eref) - KD1 (theta_e' - theta_eref'), z_d = 0
};
enum class MuNominal { printed = 0, consistent = 1 };        ///< docs/model.md §3.3
enum class J0ObserverVariant { A = 0, B = 1 };               ///< docs/model.md §4.3
enum class CMode { fixed_initial = 0, online = 1, oracle = 2 };  ///< docs/model.md §4.2 (`true` in TOML = oracle)
enum class AccelSource { oracle = 0, filter = 1 };           ///< docs/model.md §5.6

/// The model the controller believes in ("supposed known" quantities). Defaults equal the plant's.
template <typename T>
struct NominalModel {
  T Jm = T(0.000972), fm = T(0.00043), Js = T(7.5), K = T(1), N0 = T(59);
  T a0 = T(8);    ///< Coulomb torque used for mu_c [N m]
  T a2 = T(16);   ///< viscous coefficient in F_hat [N m s/rad]
  T G = T(16);    ///< torque per unit mu, pi P0 a^2 / 2 [N m]
  T v_s = T(0.1); ///< Stribeck velocity, sets j = lambda / v_s [rad/s]
  T j0 = T(0.1);  ///< true dead-zone magnitude, used only by c_mode = true (oracle) [rad]
  LoadTorqueScaling load_torque_scaling = LoadTorqueScaling::paper;

  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(detail::require_positive("model.Jm", Jm));
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("model.fm", fm));
    LASH_RETURN_IF_INVALID(detail::require_positive("model.Js", Js));
    LASH_RETURN_IF_INVALID(detail::require_positive("model.K", K));
    LASH_RETURN_IF_INVALID(detail::require_positive("model.N0", N0));
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("model.a0", a0));
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("model.a2", a2));
    LASH_RETURN_IF_INVALID(detail::require_positive("model.G", G));
    LASH_RETURN_IF_INVALID(detail::require_positive("model.v_s", v_s));
    LASH_RETURN_IF_INVALID(detail::require_positive("model.j0", j0));
    return {};
  }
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
  T KP1 = T(15), KD1 = T(0.5), KP2 = T(15), KD2 = T(0.3), k1 = T(1);
  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("gains.KP1", KP1));
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("gains.KD1", KD1));
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("gains.KP2", KP2));
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("gains.KD2", KD2));
    LASH_RETURN_IF_INVALID(detail::require_finite("gains.k1", k1));
    return {};
  }
};

/// Friction observer, eq. (11): mu_hat' = -j mu_hat + j mu_c sgn_eps(theta_s') - k0 e_s.
template <typename T>
struct FrictionObserverParams {
  T k0 = T(0.0625);    ///< observer gain [1/(rad s)] (docs/model.md §7.4: G k0 = 1)
  T lambda = T(1);     ///< filter constant [rad/s^2]; j = lambda / v_s
  MuNominal mu_nominal = MuNominal::consistent;
  T mu_hat0 = T(0);    ///< initial estimate
  T eps = T(1e-3);     ///< sign smoothing of the observer [rad/s]; 0 = exact sign
  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("friction_observer.k0", k0));
    LASH_RETURN_IF_INVALID(detail::require_positive("friction_observer.lambda", lambda));
    LASH_RETURN_IF_INVALID(detail::require_finite("friction_observer.mu_hat0", mu_hat0));
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("friction_observer.eps", eps));
    return {};
  }
};

/// Backlash-magnitude observer, eq. (38): j0_hat' = -k2 e_s - k3 e_s' (A) or -k2 e_s' - k3 e_s (B).
template <typename T>
struct BacklashObserverParams {
  J0ObserverVariant variant = J0ObserverVariant::A;
  T k2 = T(0.01);
  T k3 = T(1);
  T j0_hat0 = T(0.05);       ///< initial estimate [rad] (docs/model.md §7.4: 0.5 j0)
  CMode c_mode = CMode::fixed_initial;
  T j0_min = T(1e-3);        ///< c_mode = online: c_hat = 1/(2 max(j0_hat, j0_min)) [rad]
  bool projection = false;   ///< keep j0_hat in [0, j0_max] (docs/model.md §4.4)
  T j0_max = T(1);           ///< [rad]
  bool regressor = false;    ///< multiply (38) by tanh(c_hat dtheta / 2) (docs/model.md §4.4)
  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("backlash_observer.k2", k2));
    LASH_RETURN_IF_INVALID(detail::require_nonnegative("backlash_observer.k3", k3));
    LASH_RETURN_IF_INVALID(detail::require_positive("backlash_observer.j0_hat0", j0_hat0));
    LASH_RETURN_IF_INVALID(detail::require_positive("backlash_observer.j0_min", j0_min));
    LASH_RETURN_IF_INVALID(detail::require_positive("backlash_observer.j0_max", j0_max));
    if (projection && j0_hat0 > j0_max)
      return {"backlash_observer.j0_hat0", "must be <= j0_max when projection is on", static_cast<double>(j0_hat0)};
    return {};
  }
};

/// Derivative filters (docs/model.md §5.6): state-variable filter on z_d and the dirty derivative of theta_s'.
template <typename T>
struct FilterParams {
  T omega_f = T(200);  ///< z_d filter natural frequency [rad/s]
  T zeta = T(1);       ///< z_d filter damping [-]
  T omega_a = T(200);  ///< acceleration dirty-derivative bandwidth [rad/s]
  ParamError validate() const noexcept {
    LASH_RETURN_IF_INVALID(detail::require_positive("filters.omega_f", omega_f));
    LASH_RETURN_IF_INVALID(detail::require_positive("filters.zeta", zeta));
    LASH_RETURN_IF_INVALID(detail::require_positive("filters.omega_a", omega_a));
    return {};
  }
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

  ParamError validate() const noexcept {
    if (static_cast<int>(mode) < 0 || static_cast<int>(mode) > 2)
      return {"mode", "unknown controller mode", static_cast<double>(static_cast<int>(mode))};
    LASH_RETURN_IF_INVALID(detail::require_sign("outer_loop_sign", outer_loop_sign));
    LASH_RETURN_IF_INVALID(model.validate());
    LASH_RETURN_IF_INVALID(gains.validate());
    LASH_RETURN_IF_INVALID(friction_observer.validate());
    LASH_RETURN_IF_INVALID(backlash_observer.validate());
    LASH_RETURN_IF_INVALID(filters.validate());
    return {};
  }

  /// Friction-filter pole j = lambda / |v_s| [1/s] (docs/model.md §3.2).
  T friction_pole() const noexcept { return friction_observer.lambda / model.v_s; }
  /// Nominal friction coefficient mu_c (docs/model.md §3.3): a0/G (consistent) or pi^2 a0 / (4 G) (printed,
  /// i.e. pi a0 / (2 a^2 P0) with a^2 P0 = 2 G / pi).
  T mu_c() const noexcept {
    return friction_observer.mu_nominal == MuNominal::printed ? pi_v<T> * pi_v<T> * model.a0 / (T(4) * model.G)
                                                              : model.a0 / model.G;
  }
};

}  // namespace lash
