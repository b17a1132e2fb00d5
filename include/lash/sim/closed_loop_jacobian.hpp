#pragma once
// Analytic Jacobian d(dx/dt)/dx of the stacked closed loop of lash/sim/closed_loop.hpp (10 states:
// plant theta_e, theta_e', theta_s, theta_s', mu | controller mu_hat, j0_hat, z_f, z_f', accel filter y), for the
// stiff integrator (lash/integrators/rodas4.hpp). It differentiates, term by term, exactly what
// Plant<double>::derivatives and CompensatingController<double>::evaluate compute:
//   plant   C(dtheta, dtheta') of every transmission model (transmitted_torque_partials()),
//           F(v, mu) of every friction model (d/dv of [level(v)] sgn_eps(v) + a2 v; lugre / dahl: the bristle
//           law's partials in v and z, and the rows of dz/dt), S C - F over Js
//   law     e_s, e_s', the oracle or filtered load acceleration, F_hat, w_hat (with d c_hat/d j0_hat for
//           c_mode = online, and the integral form's j0_hat = clamp(I - k_p e_s)), z_d, the z_d filter, theta_ed,
//           theta_eref and U of (31) (docs/model.md §5.4 form)
//   rates   observers (11), (38) in either form, with the sigma-modification and the projection, the filters.
// Not covered (supported() returns false; the integrator then uses finite differences): the Karnopp
// stick band (friction.stick_band > 0) and the regressor variant of (38).
// Checked against central differences on random states for every option (tests/unit/test_integrators.cpp).
#include <array>
#include <cmath>

#include "lash/sim/closed_loop.hpp"

namespace lash::sim {

using ClosedLoopMatrix = std::array<std::array<double, kClosedLoopStates>, kClosedLoopStates>;

class ClosedLoopJacobian {
 public:
  explicit ClosedLoopJacobian(const ClosedLoopSystem& sys) noexcept : sys_(sys) {}

  /// Whether the configuration is covered (else use finite differences).
  static bool supported(const ClosedLoopSystem& sys) noexcept {
    return !(sys.plant().params().friction.stick_band > 0.0) && !sys.controller().params().backlash_observer.regressor;
  }

  /// J[i][j] = d f_i / d x_j at (x, t). Precondition: supported(sys).
  void operator()(const ClosedLoopState& x, double t, ClosedLoopMatrix& J) const noexcept {
    using Grad = std::array<double, kClosedLoopStates>;
    auto unit = [](int i) {
      Grad g{};
      g[static_cast<std::size_t>(i)] = 1.0;
      return g;
    };
    auto axpy = [](Grad& y, double a, const Grad& v) {
      for (std::size_t i = 0; i < y.size(); ++i) y[i] += a * v[i];
    };
    for (auto& row : J) row.fill(0.0);
    constexpr int theta_e = 0, dtheta_e = 1, theta_s = 2, dtheta_s = 3, mu = 4;
    constexpr int mu_hat = kPlantStates + ControllerIndex::mu_hat, j0_hat = kPlantStates + ControllerIndex::j0_hat,
                  z_f = kPlantStates + ControllerIndex::z_f, dz_f = kPlantStates + ControllerIndex::dz_f,
                  accel = kPlantStates + ControllerIndex::accel;

    // ---- plant ----
    const PlantParams<double>& pp = sys_.plant().params();
    const double S = pp.load_scale();
    const double v = x[dtheta_s];
    const double dtheta = x[theta_e] - pp.N0 * x[theta_s];
    const TransmissionPartials<double> dC =
        transmitted_torque_partials(pp.backlash, pp.K, dtheta, x[dtheta_e] - pp.N0 * v);
    Grad gC{};
    gC[theta_e] = dC.d_dtheta;
    gC[theta_s] = -pp.N0 * dC.d_dtheta;
    gC[dtheta_e] = dC.d_ddtheta;
    gC[dtheta_s] = -pp.N0 * dC.d_ddtheta;
    const FrictionParams<double>& fp = pp.friction;
    double dF_dv = fp.a2, dF_dmu = 0.0;
    BristlePartials<double> bristle{};
    if (fp.bristle()) {
      bristle = fp.bristle_law().partials(v, x[mu]);
      dF_dv = bristle.dF_dv;
      dF_dmu = bristle.dF_dz;
    } else {
      const double s = sgn_eps(v, fp.eps), ds = sgn_eps_derivative(v, fp.eps), as = std::fabs(s);
      const double av = std::fabs(v) / fp.v_s;
      switch (fp.model) {
        case FrictionModel::tustin_excess: {
          const double e = std::exp(-av);
          dF_dv += -fp.a1 / fp.v_s * e * as + (fp.a0 + fp.a1 * e) * ds;
          break;
        }
        case FrictionModel::tustin_gauss: {
          const double e = std::exp(-av * av);
          dF_dv += (fp.a1 - fp.a0) * (-2.0 * v / (fp.v_s * fp.v_s)) * e * s + (fp.a0 + (fp.a1 - fp.a0) * e) * ds;
          break;
        }
        case FrictionModel::paper_dynamic:
          dF_dmu = fp.G;
          break;
        case FrictionModel::tustin_level:
        default: {
          const double e = std::exp(-av);
          dF_dv += -(fp.a1 - fp.a0) / fp.v_s * e * as + (fp.a0 + (fp.a1 - fp.a0) * e) * ds;
          break;
        }
      }
    }
    Grad gA{};  // load acceleration (S C - F) / Js, the oracle input of the law
    for (std::size_t i = 0; i < gA.size(); ++i) gA[i] = S * gC[i] / pp.Js;
    gA[dtheta_s] -= dF_dv / pp.Js;
    gA[mu] -= dF_dmu / pp.Js;

    // ---- controller ----
    const CompensatingController<double>& ctrl = sys_.controller();
    const ControllerParams<double>& cp = ctrl.params();
    const NominalModel<double>& m = cp.model;
    const Gains<double>& g = cp.gains;
    const bool pure_pd = cp.mode == ControllerMode::pure_pd;
    const bool observers = cp.mode == ControllerMode::compensated;
    const double inv_scale = 1.0 / load_torque_scale(m.load_torque_scaling, m.N0);
    const ReferenceSample<double> ref = sample_reference(sys_.reference(), t);

    const Grad ges = unit(theta_s), gdes = unit(dtheta_s);
    Grad gafilt{};
    gafilt[dtheta_s] = cp.filters.omega_a;
    gafilt[accel] = -cp.filters.omega_a;
    const Grad& gdd = cp.accel_source == AccelSource::filter ? gafilt : gA;  // d(dde_s) = d(ddtheta_s used)

    // The estimate the law uses, j0e = j0_estimate(state, e_s), and its partials in the state and theta_s:
    // 1 and -k_p (integral form) or 1 and 0 (rate form) inside the interval, 0 and 0 where it is clipped.
    const BacklashObserverParams<double>& b = cp.backlash_observer;
    const bool integral = b.form == J0Form::integral;
    const double es = x[theta_s] - ref.theta_sd;
    const double j0e = ctrl.j0_estimate(ctrl.switches(), x[j0_hat], es);
    const double raw = integral ? x[j0_hat] - b.k_p() * es : x[j0_hat];
    const bool clipped = b.projection && (raw < b.j0_lower || raw > b.j0_upper);
    const double dj0e_dstate = clipped ? 0.0 : 1.0;
    const double dj0e_dtheta_s = clipped || !integral ? 0.0 : -b.k_p();
    Grad gFhat{}, gwhat{};
    if (observers) {
      gFhat[mu_hat] = m.G;
      gFhat[dtheta_s] = m.a2;
      const double j0h = x[j0_hat];
      const double c = ctrl.c_hat(j0h);
      double dc = 0.0;
      if (cp.backlash_observer.c_mode == CMode::online && j0h > cp.backlash_observer.j0_min) dc = -1.0 / (2.0 * j0h * j0h);
      const double dthc = x[theta_e] - m.N0 * x[theta_s];
      const double q = std::tanh(c * dthc / 2.0), sech2 = 1.0 - q * q;
      const double dw_ddth = -4.0 * m.K * j0e * sech2 * c / 2.0;
      gwhat[theta_e] = dw_ddth;
      gwhat[theta_s] = -m.N0 * dw_ddth - 4.0 * m.K * q * dj0e_dtheta_s;
      gwhat[j0_hat] = -4.0 * m.K * q * dj0e_dstate - 4.0 * m.K * j0e * sech2 * (dthc / 2.0) * dc;
    }
    Grad gzd{};
    if (!pure_pd) {
      axpy(gzd, inv_scale, gFhat);
      axpy(gzd, -1.0, gwhat);
    }
    const double wf = cp.filters.omega_f;
    Grad gddzf{};
    if (!pure_pd) {
      axpy(gddzf, wf * wf, gzd);
      gddzf[z_f] -= wf * wf;
      gddzf[dz_f] -= 2.0 * cp.filters.zeta * wf;
    }
    const double s_out = cp.outer_loop_sign;
    Grad gthed{}, gdthed{};
    axpy(gthed, s_out * g.KD2, gdes);
    axpy(gthed, s_out * g.KP2, ges);
    axpy(gdthed, s_out * g.KD2, gdd);
    axpy(gdthed, s_out * g.KP2, gdes);
    Grad gtheref = gthed, gdtheref = gdthed;
    if (!pure_pd) {
      gtheref[z_f] += 1.0 / m.K;
      gdtheref[dz_f] += 1.0 / m.K;
    }
    Grad gez{};
    gez[theta_e] = m.K;
    gez[theta_s] = -m.K * m.N0;
    if (!pure_pd) gez[z_f] -= 1.0;
    Grad gU{};
    gU[theta_e] -= g.KP1;
    axpy(gU, g.KP1, gtheref);
    gU[dtheta_e] -= g.KD1;
    axpy(gU, g.KD1, gdtheref);
    if (!pure_pd) {
      axpy(gU, m.Jm / m.K, gddzf);
      gU[dz_f] += m.fm / m.K;
      axpy(gU, -g.k1, gez);
      axpy(gU, inv_scale, gFhat);
    }

    // ---- rows ----
    J[theta_e][dtheta_e] = 1.0;
    for (int j = 0; j < kClosedLoopStates; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      J[dtheta_e][jj] = (gU[jj] - gC[jj]) / pp.Jm;
      J[dtheta_s][jj] = gA[jj];
    }
    J[dtheta_e][dtheta_e] -= pp.fm / pp.Jm;
    J[theta_s][dtheta_s] = 1.0;
    if (fp.bristle() && fp.z_update == BristleUpdate::ode) {
      J[mu][mu] = bristle.dzdot_dz;
      J[mu][dtheta_s] = bristle.dzdot_dv;
    }
    if (fp.model == FrictionModel::paper_dynamic) {
      const double jp = fp.pole();
      J[mu][mu] = -jp;
      J[mu][dtheta_s] = jp * fp.mu_c() * sgn_eps_derivative(v, fp.eps);
    }
    if (observers) {
      const double jo = ctrl.friction_pole();
      J[mu_hat][mu_hat] = -jo;
      J[mu_hat][dtheta_s] = jo * ctrl.mu_c() * sgn_eps_derivative(v, cp.friction_observer.eps);
      J[mu_hat][theta_s] = -cp.friction_observer.k0;
      // Rate r = base(e_s, e_s') - leak(j0e - j0_nominal), zero where the projection freezes it.
      const double des = v - ref.dtheta_sd;
      const bool a = b.variant == J0ObserverVariant::A;
      double r = integral ? -b.k_i() * es : (a ? -b.k2 * es - b.k3 * des : -b.k2 * des - b.k3 * es);
      double dr_dtheta_s = integral ? -b.k_i() : (a ? -b.k2 : -b.k3);
      const double dr_ddtheta_s = integral ? 0.0 : (a ? -b.k3 : -b.k2);
      double dr_dstate = 0.0;
      if (b.sigma > 0.0) {
        const double d = j0e - b.j0_nominal, slope = ctrl.j0_leak_slope(d);
        r -= ctrl.j0_leak(d);
        dr_dtheta_s -= slope * dj0e_dtheta_s;
        dr_dstate -= slope * dj0e_dstate;
      }
      const bool frozen =
          b.projection && ((x[j0_hat] <= b.j0_lower && r < 0.0) || (x[j0_hat] >= b.j0_upper && r > 0.0));
      if (!frozen) {
        J[j0_hat][theta_s] = dr_dtheta_s;
        J[j0_hat][dtheta_s] = dr_ddtheta_s;
        J[j0_hat][j0_hat] = dr_dstate;
      }
    }
    if (!pure_pd) {
      J[z_f][dz_f] = 1.0;
      for (int j = 0; j < kClosedLoopStates; ++j) J[dz_f][static_cast<std::size_t>(j)] = gddzf[static_cast<std::size_t>(j)];
    }
    J[accel][dtheta_s] = cp.filters.omega_a;
    J[accel][accel] = -cp.filters.omega_a;
  }

 private:
  const ClosedLoopSystem& sys_;
};

}  // namespace lash::sim
