// The fixed-step simulator: convergence order of each integrator on a linear two-mass closed loop with
// an analytic solution (matrix exponential), divergence reporting, the sampled controller (the
// RealtimeCompensator with ideal sensors, command held over the sample), the measured-position columns.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "lash/realtime/compensator.hpp"
#include "lash/sim/closed_loop.hpp"
#include "lash/sim/simulator.hpp"
#include "paper_cases.hpp"

namespace {

using lash::sim::Column;
using lash::sim::Integrator;

/// A linear case: no play (C = K dtheta), viscous friction only, pure PD with oracle acceleration.
/// The plant part of the closed loop is then x' = A x exactly (the controller states do not feed back).
lash::sim::Scenario linear_case() {
  auto sc = lash::test::paper_simulation(1.0);
  sc.plant.backlash.model = lash::BacklashModel::none;
  sc.plant.Jm = 0.05;  // a slower motor pole than the paper's (-478 1/s) keeps the errors above rounding
  sc.simulation.duration = 2.0;
  sc.plant.friction.a0 = 0.0;
  sc.plant.friction.a1 = 0.0;
  sc.controller.mode = lash::ControllerMode::pure_pd;
  sc.controller.model = lash::NominalModel<double>::from_plant(sc.plant);
  sc.reference.kind = lash::ReferenceKind::step;
  sc.reference.amplitude = 0.0;
  sc.initial.theta_s = 0.2;
  sc.initial.theta_e = 59 * 0.2 + 0.5;  // deflected link
  sc.initial.dtheta_e = 3.0;
  sc.simulation.decimation = 1000000;    // only the first and last rows
  return sc;
}

/// Plant-state Jacobian of the closed loop by central differences (exact for a linear system up to
/// rounding); the analytic solution is then expm(A t) x0.
Eigen::Matrix4d plant_matrix(const lash::sim::Scenario& sc) {
  const lash::Plant<double> plant(sc.plant);
  const lash::CompensatingController<double> ctrl(sc.controller);
  const lash::sim::ClosedLoopSystem sys(plant, ctrl, sc.reference);
  Eigen::Matrix4d A;
  const double h = 1e-3;
  lash::sim::ClosedLoopState x0{};
  for (int j = 0; j < 4; ++j) {
    auto xp = x0, xm = x0;
    xp[j] += h;
    xm[j] -= h;
    lash::sim::ClosedLoopState fp{}, fm{};
    sys(xp, fp, 0.0);
    sys(xm, fm, 0.0);
    for (int i = 0; i < 4; ++i) A(i, j) = (fp[i] - fm[i]) / (2 * h);
  }
  return A;
}

double final_error(const lash::sim::Scenario& sc, const Eigen::Vector4d& exact) {
  const auto res = lash::sim::simulate(sc);
  EXPECT_TRUE(res.ok());
  const auto& last = res.trajectory.row(res.trajectory.size() - 1);
  EXPECT_NEAR(last[static_cast<std::size_t>(Column::t)], sc.simulation.duration, 1e-12);
  const Eigen::Vector4d x(last[static_cast<std::size_t>(Column::theta_e)], last[static_cast<std::size_t>(Column::dtheta_e)],
                          last[static_cast<std::size_t>(Column::theta_s)], last[static_cast<std::size_t>(Column::dtheta_s)]);
  return (x - exact).cwiseAbs().maxCoeff();
}

struct OrderCase {
  Integrator integrator;
  double order;
  double dt0;
};

class ConvergenceOrder : public ::testing::TestWithParam<OrderCase> {};

TEST_P(ConvergenceOrder, ErrorFallsAsDtToTheOrder) {
  const auto c = GetParam();
  auto sc = linear_case();
  sc.simulation.integrator = c.integrator;
  const Eigen::Matrix4d A = plant_matrix(sc);
  const Eigen::Vector4d x0(*sc.initial.theta_e, sc.initial.dtheta_e, sc.initial.theta_s, sc.initial.dtheta_s);
  const Eigen::Vector4d exact = (A * sc.simulation.duration).exp() * x0;
  double prev = 0;
  for (int k = 0; k < 3; ++k) {
    sc.simulation.dt = c.dt0 / std::pow(2.0, k);
    const double err = final_error(sc, exact);
    if (k > 0) {
      const double observed = std::log2(prev / err);
      EXPECT_NEAR(observed, c.order, 0.25) << "dt " << sc.simulation.dt << " err " << err << " prev " << prev;
    }
    prev = err;
  }
  EXPECT_GT(prev, 1e-13);  // still above rounding, so the orders are meaningful
}

INSTANTIATE_TEST_SUITE_P(Steppers, ConvergenceOrder,
                         ::testing::Values(OrderCase{Integrator::euler, 1.0, 1e-3}, OrderCase{Integrator::rk4, 4.0, 1e-2},
                                           OrderCase{Integrator::dopri5, 5.0, 1e-2}));

TEST(Simulator, LinearCaseMatchesAnalyticSolutionAtDefaultStep) {
  auto sc = linear_case();
  const Eigen::Matrix4d A = plant_matrix(sc);
  const Eigen::Vector4d x0(*sc.initial.theta_e, sc.initial.dtheta_e, sc.initial.theta_s, sc.initial.dtheta_s);
  EXPECT_LT(final_error(sc, (A * sc.simulation.duration).exp() * x0), 1e-9);
}

TEST(Simulator, DivergenceIsReportedWithTimeAndState) {
  auto sc = lash::test::paper_simulation(50.0);
  sc.controller.outer_loop_sign = +1.0;
  sc.controller.gains.KP2 = 100.0;  // A0 = KP1 (N0 - KP2) < 0: exponentially unstable
  sc.simulation.max_position = 100.0;
  const auto res = lash::sim::simulate(sc);
  EXPECT_EQ(res.status, lash::sim::RunStatus::diverged);
  EXPECT_LT(res.t_end, 50.0);
  EXPECT_FALSE(res.diverged_state.empty());
  EXPECT_TRUE(res.diverged_state == "theta_e" || res.diverged_state == "theta_s") << res.diverged_state;
  ASSERT_FALSE(res.trajectory.empty());
  for (const auto& r : res.trajectory.rows())
    for (double v : r) ASSERT_TRUE(std::isfinite(v));
  EXPECT_LE(res.trajectory.at(res.trajectory.size() - 1, Column::t), res.t_end);
}

TEST(Simulator, NonFiniteStateIsCaughtAsDivergence) {
  auto sc = lash::test::paper_simulation(5.0);
  sc.simulation.max_position = 1e300;
  sc.simulation.max_velocity = 1e300;
  sc.simulation.max_state = 1e300;
  sc.simulation.dt = 1e-2;  // lambda dt = 4.8, beyond RK4's stability limit 2.78 for the -478 1/s pole
  const auto res = lash::sim::simulate(sc);
  EXPECT_EQ(res.status, lash::sim::RunStatus::diverged);
  for (const auto& r : res.trajectory.rows())
    for (double v : r) ASSERT_TRUE(std::isfinite(v));
}

TEST(Simulator, SampledControllerApproachesContinuous) {
  auto cont = lash::test::paper_simulation(20.0);
  const auto rc = lash::sim::simulate(cont);
  ASSERT_TRUE(rc.ok());
  double peak = 0;
  for (std::size_t i = 0; i < rc.trajectory.size(); ++i)
    peak = std::max(peak, std::fabs(rc.trajectory.at(i, Column::e_s)));
  auto worst_at = [&](double fs) {
    auto samp = cont;
    samp.simulation.sample_rate = fs;
    const auto rs = lash::sim::simulate(samp);
    EXPECT_TRUE(rs.ok());
    EXPECT_EQ(rc.trajectory.size(), rs.trajectory.size());
    double worst = 0;
    for (std::size_t i = 0; i < std::min(rc.trajectory.size(), rs.trajectory.size()); ++i)
      worst = std::max(worst, std::fabs(rc.trajectory.at(i, Column::e_s) - rs.trajectory.at(i, Column::e_s)));
    return worst;
  };
  const double w5 = worst_at(5000.0);   // 2 integration steps per sample
  const double w25 = worst_at(2500.0);  // 4
  // The sampled controller (ideal sensors) differs from the continuous one by its discretisation
  // alone, which is first order in Ts: measured 0.79 % of the peak at 5 kHz, 1.57 % at 2.5 kHz.
  EXPECT_LT(w5, 0.02 * peak);
  EXPECT_NEAR(w25 / w5, 2.0, 0.2);
  // The held command is piecewise constant: within one sample period U does not change.
  auto slow = cont;
  slow.simulation.duration = 0.05;
  slow.simulation.sample_rate = 100.0;  // Ts = 10 ms = 100 steps
  slow.simulation.decimation = 10;
  const auto rh = lash::sim::simulate(slow);
  ASSERT_TRUE(rh.ok());
  EXPECT_EQ(rh.trajectory.at(1, Column::U), rh.trajectory.at(9, Column::U));
  EXPECT_NE(rh.trajectory.at(9, Column::U), rh.trajectory.at(10, Column::U));
}

/// The sampled simulator with ideal sensors against the RealtimeCompensator driven by hand on the same
/// plant: configured from the scenario alone (velocities measured, the acceleration measured for the
/// oracle and filtered for accel_source = filter, U_max = the torque limit), fed the exact plant state
/// and load acceleration at every sample, its command held over the 10 RK4 steps of the sample. Every
/// recorded command, observer state and plant position must be the same bit for bit.
void expect_simulator_is_the_compensator(lash::sim::Scenario sc) {
  sc.simulation.sample_rate = 1000.0;  // 10 steps of 1e-4 s per sample
  sc.simulation.decimation = 10;       // one row per sample
  const auto res = lash::sim::simulate(sc);
  ASSERT_TRUE(res.ok()) << res.diverged_state;
  const int per_sample = 10;
  const double dt = sc.simulation.dt;

  lash::RealtimeParams<double> p;
  p.law = sc.controller;
  p.sample_period = dt * per_sample;
  p.velocity = lash::SignalSource::measured;
  p.acceleration = sc.controller.accel_source == lash::AccelSource::oracle ? lash::SignalSource::measured
                                                                         : lash::SignalSource::estimated;
  p.U_max = sc.sensors.torque_limit;
  lash::RealtimeCompensator<double> comp;
  ASSERT_TRUE(comp.configure(p).ok());

  const lash::Plant<double> plant(sc.plant);
  lash::Plant<double>::State x = sc.initial_plant_state();
  boost::numeric::odeint::runge_kutta4<lash::Plant<double>::State> rk4;
  std::size_t saturated = 0;
  for (std::size_t j = 0; j < res.trajectory.size(); ++j) {
    const std::size_t step = j * per_sample;
    const double t = static_cast<double>(step) * dt;
    ASSERT_EQ(res.trajectory.at(j, Column::t), t);
    ASSERT_EQ(res.trajectory.at(j, Column::theta_e), x[lash::PlantIndex::theta_e]) << "t = " << t;
    ASSERT_EQ(res.trajectory.at(j, Column::theta_s), x[lash::PlantIndex::theta_s]) << "t = " << t;
    lash::Measurement<double> m;
    m.theta_e = x[lash::PlantIndex::theta_e];
    m.theta_s = x[lash::PlantIndex::theta_s];
    m.dtheta_e = x[lash::PlantIndex::dtheta_e];
    m.dtheta_s = x[lash::PlantIndex::dtheta_s];
    m.has_dtheta_e = m.has_dtheta_s = true;
    m.ddtheta_s = plant.forces(x).ddtheta_s;
    m.has_ddtheta_s = true;
    const lash::Command<double> c = comp.step(m, lash::sample_reference(sc.reference, t));
    ASSERT_TRUE(c.status == lash::CompensatorStatus::ok || c.status == lash::CompensatorStatus::saturated)
        << lash::to_string(c.status);
    saturated += c.saturated ? 1u : 0u;
    ASSERT_EQ(res.trajectory.at(j, Column::U), c.U) << "t = " << t;
    ASSERT_EQ(res.trajectory.at(j, Column::F_hat), c.diag.law.F_hat) << "t = " << t;
    ASSERT_EQ(res.trajectory.at(j, Column::w_hat), c.diag.law.w_hat) << "t = " << t;
    ASSERT_EQ(res.trajectory.at(j, Column::mu_hat), c.diag.law.mu_hat) << "t = " << t;
    ASSERT_EQ(res.trajectory.at(j, Column::j0_hat), c.diag.law.j0_hat) << "t = " << t;
    ASSERT_EQ(res.trajectory.at(j, Column::z_f), c.diag.law.z_f) << "t = " << t;
    if (j + 1 == res.trajectory.size()) break;
    const double U = c.U;
    auto held = [&plant, U](const lash::Plant<double>::State& s, lash::Plant<double>::State& ds, double) {
      plant.derivatives(s, U, ds);
    };
    for (int i = 0; i < per_sample; ++i) rk4.do_step(held, x, static_cast<double>(step + i) * dt, dt);
  }
  EXPECT_EQ(res.trajectory.size(), static_cast<std::size_t>(std::llround(sc.simulation.duration / 1e-3)) + 1);
  if (std::isfinite(sc.sensors.torque_limit)) {
    EXPECT_GT(saturated, 10u);  // the anti-wind-up path is exercised
  }
}

TEST(Simulator, SampledWithIdealSensorsIsTheRealtimeCompensator) {
  expect_simulator_is_the_compensator(lash::test::paper_simulation(3.0));  // oracle acceleration
  auto filtered = lash::test::paper_simulation(3.0);
  filtered.controller.accel_source = lash::AccelSource::filter;
  expect_simulator_is_the_compensator(filtered);
  auto limited = lash::test::paper_experiment(2.0);
  limited.sensors.torque_limit = 60.0;  // the regulation asks ~120 N m at the start: saturated
  expect_simulator_is_the_compensator(limited);
}

TEST(Simulator, RejectsBadSimulationSettings) {
  auto sc = lash::test::paper_simulation(1.0);
  sc.simulation.sample_rate = 3000.0;  // 1/(3000 * 1e-4) = 3.33 steps
  try {
    (void)lash::sim::simulate(sc);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.sample_rate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3000"), std::string::npos) << e.what();
  }
  sc.simulation.sample_rate = 20000.0;  // faster than the step
  EXPECT_THROW((void)lash::sim::simulate(sc), std::invalid_argument);
  sc.simulation.sample_rate = 0.0;
  sc.simulation.dt = -1e-4;
  EXPECT_THROW((void)lash::sim::simulate(sc), std::invalid_argument);
}

TEST(Simulator, DeterministicAndCountsWork) {
  auto sc = lash::test::paper_experiment(1.0);
  const auto a = lash::sim::simulate(sc);
  const auto b = lash::sim::simulate(sc);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) EXPECT_EQ(a.trajectory.row(i), b.trajectory.row(i));
  EXPECT_EQ(a.steps, 10000u);
  EXPECT_EQ(a.rhs_evaluations, 40000u);
  EXPECT_EQ(a.trajectory.size(), 1001u);  // every 10th step plus t = 0
}

/// theta_e_meas / theta_s_meas: the exact positions unless a sampled controller reads positions only;
/// then the SensorModel's reading of the latest sample (floor to whole counts, delayed, held between
/// samples), recomputed here from the recorded exact positions.
TEST(Simulator, MeasuredPositionColumnsAreTheControllersEncoderReadings) {
  auto expect_exact = [](const lash::sim::SimulationResult& r, const char* what) {
    ASSERT_TRUE(r.ok()) << what;
    for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
      ASSERT_EQ(r.trajectory.at(i, Column::theta_e_meas), r.trajectory.at(i, Column::theta_e)) << what << " " << i;
      ASSERT_EQ(r.trajectory.at(i, Column::theta_s_meas), r.trajectory.at(i, Column::theta_s)) << what << " " << i;
    }
  };
  auto sc = lash::test::paper_simulation(0.5);
  expect_exact(lash::sim::simulate(sc), "continuous");
  sc.simulation.sample_rate = 1000.0;
  expect_exact(lash::sim::simulate(sc), "sampled, ideal sensors");

  // Quantised encoders, 10 integration steps per sample, one row per sample: the reading is
  // q floor(theta / q) of the row's own positions (the row is taken at the sample, before the step).
  sc.sensors.motor.counts_per_rev = 4096;
  sc.sensors.load.counts_per_rev = 1000;
  const double qe = sc.sensors.motor.quantum(), qs = sc.sensors.load.quantum();
  const auto q = lash::sim::simulate(sc);
  ASSERT_TRUE(q.ok());
  ASSERT_EQ(q.trajectory.size(), 501u);
  std::size_t differs = 0;
  for (std::size_t i = 0; i < q.trajectory.size(); ++i) {
    const double te = q.trajectory.at(i, Column::theta_e), ts = q.trajectory.at(i, Column::theta_s);
    ASSERT_EQ(q.trajectory.at(i, Column::theta_e_meas), qe * std::floor(te / qe)) << i;
    ASSERT_EQ(q.trajectory.at(i, Column::theta_s_meas), qs * std::floor(ts / qs)) << i;
    differs += q.trajectory.at(i, Column::theta_e_meas) != te ? 1u : 0u;
  }
  EXPECT_GT(differs, 400u);  // the quantisation shows

  // A delay of 2 samples (at 5 kHz, one row per sample; the loop diverges with this delay at 1 kHz):
  // row i holds the reading of row i - 2 (the first reading before that).
  auto delayed = sc;
  delayed.simulation.sample_rate = 5000.0;
  delayed.simulation.decimation = 2;
  delayed.sensors.delay_samples = 2;
  const auto d = lash::sim::simulate(delayed);
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d.trajectory.size(), 2501u);
  for (std::size_t i = 0; i < d.trajectory.size(); ++i) {
    const std::size_t src = i >= 2 ? i - 2 : 0;
    ASSERT_EQ(d.trajectory.at(i, Column::theta_e_meas), qe * std::floor(d.trajectory.at(src, Column::theta_e) / qe)) << i;
    ASSERT_EQ(d.trajectory.at(i, Column::theta_s_meas), qs * std::floor(d.trajectory.at(src, Column::theta_s) / qs)) << i;
  }

  // Two rows per sample: the row between samples holds the reading of the sample before it.
  sc.simulation.decimation = 5;
  const auto h = lash::sim::simulate(sc);
  ASSERT_TRUE(h.ok());
  ASSERT_EQ(h.trajectory.size(), 1001u);
  for (std::size_t i = 1; i < h.trajectory.size(); i += 2) {
    ASSERT_EQ(h.trajectory.at(i, Column::theta_e_meas), h.trajectory.at(i - 1, Column::theta_e_meas)) << i;
    ASSERT_EQ(h.trajectory.at(i, Column::theta_e_meas), qe * std::floor(h.trajectory.at(i - 1, Column::theta_e) / qe)) << i;
  }
}

}  // namespace
