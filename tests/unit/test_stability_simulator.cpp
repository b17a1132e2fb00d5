// The analytic error system (40) against a numerical linearisation of the full
// non-linear simulated closed loop (lash::sim::ClosedLoopSystem, the simulator's own right-hand side).
//
// What is compared, and why:
//  * Plant: paper_dynamic friction (F = G mu + a2 theta_s', the model the friction observer copies, so
//    F~ = G mu~ holds exactly), sigmoid dead zone, the same nominal values as the controller.
//  * Operating point: theta_s' = 0.3 rad/s (>> eps = 1e-3, so sgn_eps is saturated) and
//    dtheta = theta_e - N0 theta_s = 8.6 rad (>> 4 j0 = 0.4 rad, so tanh(c dtheta / 2) = 1 to 1e-18): the side
//    dtheta >> 0 of docs/model.md §4.4, i.e. steady sliding where the link carries the friction torque
//    a0 + a2 v. In this region every non-linearity of the closed loop is saturated, so the
//    10-state system [plant 5 | controller 5] is affine and its Jacobian is the same at every such
//    point (it need not be an equilibrium); we take it by central finite differences of
//    ClosedLoopSystem::operator().
//  * The 10 simulator states are not mapped one-to-one onto the 6 error states; instead the
//    eigenvalues are compared. The full loop has 4 modes the error system does not model:
//    the acceleration dirty-derivative filter state (eigenvalue -omega_a exactly; unused with the
//    oracle acceleration), the plant's own friction state mu (eigenvalue -j exactly: mu and mu_hat
//    appear in the loop only through mu~ = mu - mu_hat), and the two poles of the z_d derivative
//    filter (near -omega_f). The other 6 eigenvalues must be those of the error system, up to the
//    O(1/omega_f) perturbation of that filter: the test checks agreement to 1e-3 (relative) at
//    omega_f = 2e4 and that the error falls roughly like 1/omega_f (omega_f = 2e3 -> 2e4).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "lash/analysis/error_system.hpp"
#include "lash/analysis/paper_gain_sets.hpp"
#include "lash/sim/closed_loop.hpp"

using namespace lash;
using cd = std::complex<double>;

namespace {

struct Linearisation {
  std::vector<cd> full;      // the 10 eigenvalues of the simulator's Jacobian
  std::vector<cd> analytic;  // the 6 eigenvalues of the error system
  double dtheta = 0;
};

std::vector<cd> eig(const Eigen::MatrixXd& A) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<cd> v;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) v.push_back(es.eigenvalues()[i]);
  return v;
}

Linearisation linearise(double s_out, J0ObserverVariant variant, double omega_f) {
  ControllerParams<double> cp = analysis::paper_params(analysis::PaperGainSet::simulation, s_out, variant);
  cp.mode = ControllerMode::compensated;
  cp.accel_source = AccelSource::oracle;
  cp.filters.omega_f = omega_f;
  PlantParams<double> pp{};
  pp.friction.model = FrictionModel::paper_dynamic;
  pp.backlash.model = BacklashModel::sigmoid;
  cp.model = NominalModel<double>::from_plant(pp);
  ReferenceParams<double> ref{};
  ref.kind = ReferenceKind::step;
  ref.amplitude = 0.0;
  ref.offset = 0.0;
  const sim::ClosedLoopSystem sys(Plant<double>(pp), CompensatingController<double>(cp), ref);

  const double v = 0.3;
  const double C = pp.friction.a0 + pp.friction.a2 * v;  // transmitted torque of steady sliding
  Plant<double>::State xp{};
  xp[PlantIndex::theta_s] = 0.01;
  xp[PlantIndex::dtheta_s] = v;
  xp[PlantIndex::theta_e] = pp.N0 * 0.01 + C / pp.K + 4 * pp.backlash.j0;  // dtheta >> 4 j0
  xp[PlantIndex::dtheta_e] = pp.N0 * v;
  xp[PlantIndex::mu] = pp.friction.mu_c();
  sim::ClosedLoopState x0 = sys.initial_state(xp, 0.0);

  constexpr int n = sim::kClosedLoopStates;
  Eigen::MatrixXd J(n, n);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-6 * std::max(1.0, std::fabs(x0[k]));
    sim::ClosedLoopState xa = x0, xb = x0, fa{}, fb{};
    xa[k] += h;
    xb[k] -= h;
    sys(xa, fa, 0.0);
    sys(xb, fb, 0.0);
    for (int i = 0; i < n; ++i) J(i, k) = (fa[i] - fb[i]) / (2 * h);
  }
  Linearisation L;
  L.full = eig(J);
  L.dtheta = xp[PlantIndex::theta_e] - pp.N0 * xp[PlantIndex::theta_s];
  const analysis::ErrorSystem es(cp, analysis::Side::positive);
  L.analytic = eig(es.state_matrix());
  return L;
}

// Removes from `full` the eigenvalue nearest to z and returns its distance.
double take_nearest(std::vector<cd>& full, cd z) {
  auto it = std::min_element(full.begin(), full.end(), [&](cd a, cd b) { return std::abs(a - z) < std::abs(b - z); });
  const double d = std::abs(*it - z);
  full.erase(it);
  return d;
}

// Largest relative mismatch of the 6 analytic eigenvalues after removing the 4 unmodelled modes.
double mismatch(Linearisation L, double omega_a, double j, double omega_f) {
  EXPECT_EQ(L.full.size(), 10u);
  EXPECT_LT(take_nearest(L.full, cd(-omega_a, 0)), 1e-6 * omega_a);  // acceleration filter
  EXPECT_LT(take_nearest(L.full, cd(-j, 0)), 1e-6 * j);              // plant friction state mu
  std::sort(L.full.begin(), L.full.end(), [](cd a, cd b) { return std::abs(a) > std::abs(b); });
  for (int k = 0; k < 2; ++k) EXPECT_GT(std::abs(L.full[static_cast<std::size_t>(k)]), 0.3 * omega_f);  // z_d filter
  L.full.erase(L.full.begin(), L.full.begin() + 2);
  double worst = 0;
  for (const cd& z : L.analytic) worst = std::max(worst, take_nearest(L.full, z) / std::max(1.0, std::abs(z)));
  return worst;
}

}  // namespace

TEST(StabilitySimulator, LinearisedSimulatorMatchesErrorSystem) {
  for (double s_out : {-1.0, +1.0})
    for (auto v : {J0ObserverVariant::A, J0ObserverVariant::B}) {
      SCOPED_TRACE(std::string("s_out ") + std::to_string(s_out) + (v == J0ObserverVariant::A ? " A" : " B"));
      const Linearisation L4 = linearise(s_out, v, 2e4);
      EXPECT_GT(L4.dtheta, 20 * 4 * 0.1);  // the dtheta >> 0 side
      const double e4 = mismatch(L4, 200.0, 10.0, 2e4);
      EXPECT_LT(e4, 1e-3);
      const double e3 = mismatch(linearise(s_out, v, 2e3), 200.0, 10.0, 2e3);
      EXPECT_GT(e3, 3.0 * e4);  // the mismatch is the z_d filter's, shrinking with omega_f
      RecordProperty(std::string("mismatch_") + (s_out < 0 ? "neg" : "pos") + (v == J0ObserverVariant::A ? "A" : "B"),
                     std::to_string(e4));
    }
}

TEST(StabilitySimulator, SlowAndOscillatoryModesAgreeClosely) {
  // The modes that decide the verdict: -0.00054 (j0~), -0.0342 +- 3.038j (sim A, s_out = -1), and the
  // unstable pair at Re +0.0081 with s_out = +1 (docs/model.md §6.5); the z_d filter at omega_f = 2e4 moves it by ~3e-5.
  for (double s_out : {-1.0, +1.0}) {
    const Linearisation L = linearise(s_out, J0ObserverVariant::A, 2e4);
    double an = -1e300, fu = -1e300;
    for (const cd& z : L.analytic) an = std::max(an, z.real());
    for (const cd& z : L.full) fu = std::max(fu, z.real());
    EXPECT_NEAR(fu, an, 5e-5 + 1e-3 * std::fabs(an)) << "s_out " << s_out;
    EXPECT_EQ(fu < 0, s_out < 0);
  }
}
