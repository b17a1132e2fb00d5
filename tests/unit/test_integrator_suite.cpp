// One typed test suite over every integrator the library offers, on problems with closed-form
// solutions and on the paper's closed loop:
//   - fixed-step euler, rk4 and dopri5 (Boost.Odeint steppers, driven as src/sim/simulator.cpp drives
//     them: do_step at a constant dt);
//   - adaptive RODAS4 (lash::integrators::Rosenbrock4) and the explicit/implicit switching integrator
//     (lash::integrators::AutoSwitchIntegrator), driven as src/sim/adaptive_run.cpp drives them: step()
//     to t_end with a finite-difference Jacobian, then current_state().
// Each integrator is described by a small driver (its accuracy knob is dt or rtol = atol) and traits:
// the convergence rate of the error when the knob is refined, the stability limit h |lambda| on the
// negative real axis, and its bounds on the paper's closed loop (run through lash::sim::simulate).
// What is specific to one integrator (the stiffness switch, dense output, the closed loop's Jacobian,
// the small LU) stays in test_auto_integrator.cpp, test_integrators.cpp and test_small_lu.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>

#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "lash/integrators/auto_switch.hpp"
#include "lash/integrators/rodas4.hpp"
#include "lash/sim/simulator.hpp"
#include "paper_cases.hpp"
#include "rk4_comparison.hpp"

namespace {

namespace odeint = boost::numeric::odeint;
using lash::integrators::AutoSwitchIntegrator;
using lash::integrators::AutoSwitchSettings;
using lash::integrators::FiniteDifferenceJacobian;
using lash::integrators::Rosenbrock4;
using lash::integrators::StiffSettings;

/// Bounds of a closed-loop run (lash::sim::simulate on a paper scenario) against RK4 at dt = 2e-5 s:
/// |theta_s|, |theta_e| differences at the end, the largest |theta_s| difference over the 1 ms rows
/// [rad], and the step count below rk4's / step_divisor (fixed step: exactly 1/5, dt = 1e-4 s).
struct ClosedLoopBounds {
  double final_s, final_e, max_row_s;
  std::size_t step_divisor;
};

template <std::size_t N>
struct Outcome {
  std::array<double, N> x{};
  bool ok = false;
  std::size_t steps = 0;  ///< accepted steps
};

// ---- drivers ----------------------------------------------------------------------------------------

/// do_step at a constant dt from t = 0 to t_end (t_end a whole number of steps), as the simulator does.
template <template <class...> class Stepper>
struct FixedStep {
  static constexpr bool adaptive = false;
  template <std::size_t N, class Sys>
  static Outcome<N> run(const Sys& sys, std::array<double, N> x, double t_end, double dt) {
    Stepper<std::array<double, N>> stepper;
    const auto n = static_cast<std::size_t>(std::llround(t_end / dt));
    for (std::size_t k = 0; k < n; ++k) stepper.do_step(sys, x, static_cast<double>(k) * dt, dt);
    Outcome<N> o;
    o.x = x;
    o.ok = true;
    o.steps = n;
    return o;
  }
};

struct Euler : FixedStep<odeint::euler> {
  static constexpr auto id = lash::sim::Integrator::euler;
  // Closed loop at the paper's dt: first order, measured 3.8e-4 / 2.1e-2 / 3.9e-4 rad (experiment),
  // 6.4e-4 / 7.8e-2 / 7.0e-4 (simulation).
  static constexpr ClosedLoopBounds experiment_bounds{1e-3, 5e-2, 1e-3, 5};
  static constexpr ClosedLoopBounds simulation_bounds{2e-3, 2e-1, 2e-3, 5};
  static constexpr double rate = 1;               // global error ~ dt^1
  static constexpr double stability_limit = 2.0;  // |1 + z| <= 1 on z = h lambda < 0
  static constexpr double accurate = 1e-5;        // dt [s] of the accuracy tests
  static constexpr double bound = 1e-4;           // their error bound (measured 1.0e-5, 5.2e-5)
};
struct Rk4 : FixedStep<odeint::runge_kutta4> {
  static constexpr auto id = lash::sim::Integrator::rk4;
  // Measured 3.9e-13 / 2.2e-11 / 2.4e-12 rad (experiment), 4.7e-12 / 5.1e-10 / 5.0e-12 (simulation).
  static constexpr ClosedLoopBounds experiment_bounds{1e-11, 1e-10, 1e-11, 5};
  static constexpr ClosedLoopBounds simulation_bounds{5e-11, 5e-9, 5e-11, 5};
  static constexpr double rate = 4;
  static constexpr double stability_limit = 2.785293563405;  // root of 1 + z + z^2/2 + z^3/6 + z^4/24 = 1 (z < 0)
  static constexpr double accurate = 1e-2;
  static constexpr double bound = 1e-8;  // measured 1.7e-10, 3.6e-9
};
struct Dopri5 : FixedStep<odeint::runge_kutta_dopri5> {
  static constexpr auto id = lash::sim::Integrator::dopri5;
  // Measured 7.4e-14 / 4.7e-12 / 3.7e-13 rad (experiment), 4.0e-14 / 6.0e-12 / 5.2e-14 (simulation).
  static constexpr ClosedLoopBounds experiment_bounds{1e-12, 5e-11, 5e-12, 5};
  static constexpr ClosedLoopBounds simulation_bounds{1e-12, 5e-11, 1e-12, 5};
  static constexpr double rate = 5;  // do_step at fixed dt advances the 5th-order solution
  static constexpr double stability_limit = 3.306567892635;  // root of |R(z)| = 1, R = sum_k<=5 z^k/k! + z^6/600
  static constexpr double accurate = 2e-2;
  static constexpr double bound = 1e-9;  // measured 1.8e-12, 1.6e-10
};

/// step() to t_end with rtol = atol = tol, as run_adaptive does (finite-difference Jacobian here).
template <class Integrator>
struct Adaptive {
  static constexpr bool adaptive = true;
  static constexpr double stability_limit = std::numeric_limits<double>::infinity();  // RODAS4 is L-stable
  static constexpr double accurate = 1e-10;  // rtol = atol
  static constexpr double bound = 1e-9;      // measured 0.8e-10 / 1.1e-10 (RODAS4), 1.2e-10 / 2.5e-10 (switching)
  template <std::size_t N, class Sys>
  static Outcome<N> run(const Sys& sys, const std::array<double, N>& x0, double t_end, double tol) {
    typename Integrator::template With<static_cast<int>(N)> integrator(Integrator::settings(tol));
    integrator.initialize(x0, 0.0);
    FiniteDifferenceJacobian fd;
    Sys f = sys;
    Outcome<N> o;
    o.ok = true;
    while (o.ok && integrator.time() < t_end) o.ok = integrator.step(f, fd, t_end);
    integrator.current_state(o.x);
    o.steps = Integrator::accepted(integrator);
    return o;
  }
};

struct Rodas4Family {
  template <int N>
  using With = Rosenbrock4<N>;
  static StiffSettings settings(double tol) {
    StiffSettings s;
    s.rtol = s.atol = tol;
    s.h_initial = 1e-5;  // run_adaptive: min(dt, 1e-5)
    return s;
  }
  template <class I>
  static std::size_t accepted(const I& i) { return i.stats().accepted; }
};
struct AutoSwitchFamily {
  template <int N>
  using With = AutoSwitchIntegrator<N>;
  static AutoSwitchSettings settings(double tol) {
    AutoSwitchSettings s;
    s.tolerances = Rodas4Family::settings(tol);
    return s;
  }
  template <class I>
  static std::size_t accepted(const I& i) { return i.stats().accepted(); }
};

struct Rodas4 : Adaptive<Rodas4Family> {
  static constexpr auto id = lash::sim::Integrator::rosenbrock4;
  // At the simulator's default rtol = atol = 1e-6 (the target: final state within 1e-6 rad). Measured
  // (GCC 12, x86-64): 2.3e-9 / 1.3e-7 / 7.6e-9 rad in 2 056 steps (experiment), 2.0e-8 / 2.1e-6 /
  // 2.5e-8 rad in 2 567 steps (simulation, 10 s, two velocity reversals with sticking).
  static constexpr ClosedLoopBounds experiment_bounds{1e-7, 1e-6, 1e-7, 50};
  static constexpr ClosedLoopBounds simulation_bounds{1e-6, 1e-5, 1e-6, 20};
  // Error per step controlled on the embedded 3rd-order estimate of a 4th-order method: the global
  // error is about proportional to the tolerance (tolerance proportionality).
  static constexpr double rate = 1;
};
struct AutoSwitch : Adaptive<AutoSwitchFamily> {
  static constexpr auto id = lash::sim::Integrator::auto_switch;
  // Measured 8.0e-10 / 4.4e-8 / 2.8e-9 rad in 1 875 steps (experiment), 1.2e-10 / 3.2e-8 / 3.7e-10 rad
  // in 4 095 steps (simulation); the rows come from both methods' dense output.
  static constexpr ClosedLoopBounds experiment_bounds{1e-7, 1e-6, 1e-6, 200};
  static constexpr ClosedLoopBounds simulation_bounds{1e-6, 1e-5, 1e-6, 20};
  static constexpr double rate = 1;  // DOPRI5 (explicit mode) under the same error-per-step control
};

// ---- problems with closed-form solutions --------------------------------------------------------------

/// Dahlquist's test equation y' = lambda y: y = exp(lambda t).
struct TestEquation {
  double lambda;
  void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double) const { dy[0] = lambda * y[0]; }
  double exact(double t) const { return std::exp(lambda * t); }
};

/// x'' + 2 zeta w x' + w^2 x = 0, x(0) = 1, x'(0) = 0 (underdamped, zeta < 1).
struct DampedOscillator {
  double w = 2.0, zeta = 0.1;
  void operator()(const std::array<double, 2>& x, std::array<double, 2>& dx, double) const {
    dx[0] = x[1];
    dx[1] = -w * w * x[0] - 2.0 * zeta * w * x[1];
  }
  std::array<double, 2> exact(double t) const {
    const double wd = w * std::sqrt(1.0 - zeta * zeta), s = zeta * w, e = std::exp(-s * t);
    const double c = std::cos(wd * t), sn = std::sin(wd * t);
    return {e * (c + s / wd * sn), -e * (w * w / wd) * sn};
  }
  double error(const std::array<double, 2>& x, double t) const {
    const auto r = exact(t);
    return std::max(std::fabs(x[0] - r[0]), std::fabs(x[1] - r[1]));
  }
};

/// Prothero-Robinson y' = lambda (y - cos t) - sin t, y(0) = 1: y = cos t for every lambda; stiff for
/// lambda << -1 (the smooth solution, a fast transient toward it).
struct ProtheroRobinson {
  double lambda;
  void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double t) const {
    dy[0] = lambda * (y[0] - std::cos(t)) - std::sin(t);
  }
};

template <class T>
class IntegratorSuite : public ::testing::Test {};

using AllIntegrators = ::testing::Types<Euler, Rk4, Dopri5, Rodas4, AutoSwitch>;
class IntegratorNames {
 public:
  template <class T>
  static std::string GetName(int) {
    if (std::is_same_v<T, Euler>) return "euler";
    if (std::is_same_v<T, Rk4>) return "rk4";
    if (std::is_same_v<T, Dopri5>) return "dopri5";
    if (std::is_same_v<T, Rodas4>) return "rosenbrock4";
    return "auto_switch";
  }
};
TYPED_TEST_SUITE(IntegratorSuite, AllIntegrators, IntegratorNames);

// y' = -y to t = 2 at each integrator's accuracy setting: relative error within the bound of e^-2.
TYPED_TEST(IntegratorSuite, LinearTestEquationMatchesTheExponential) {
  const TestEquation eq{-1.0};
  const auto o = TypeParam::run(eq, std::array<double, 1>{1.0}, 2.0, TypeParam::accurate);
  ASSERT_TRUE(o.ok);
  EXPECT_NEAR(o.x[0] / eq.exact(2.0), 1.0, TypeParam::bound);
  // Growth too: y' = +0.5 y to t = 2 (e^1).
  const TestEquation grow{0.5};
  const auto g = TypeParam::run(grow, std::array<double, 1>{1.0}, 2.0, TypeParam::accurate);
  ASSERT_TRUE(g.ok);
  EXPECT_NEAR(g.x[0] / std::exp(1.0), 1.0, TypeParam::bound);
}

// The damped oscillator over 10 s (three periods, amplitude down to e^-2): position and velocity
// within the bound of the exact solution.
TYPED_TEST(IntegratorSuite, DampedOscillatorMatchesTheExactSolution) {
  const DampedOscillator osc;
  const auto o = TypeParam::run(osc, std::array<double, 2>{1.0, 0.0}, 10.0, TypeParam::accurate);
  ASSERT_TRUE(o.ok);
  EXPECT_LT(osc.error(o.x, 10.0), TypeParam::bound);
}

// Refining the knob shrinks the error at the method's rate: fixed step, halving dt divides the error
// by 2^p (p = 1, 4, 5); adaptive, dividing rtol = atol by 10 divides it by about 10 (tolerance
// proportionality), and the error stays below 10 tol. Checked on the oscillator over three
// refinements: the measured exponent within 0.1 of p (measured within 0.02), or in [0.75, 1.25] for
// the adaptive ones (measured 1.00 for RODAS4; 0.84, 0.96, 0.99 for the switching integrator, whose
// error is 2.2-2.5 tol).
TYPED_TEST(IntegratorSuite, ErrorShrinksAtTheMethodsRate) {
  const DampedOscillator osc;
  const double refine = TypeParam::adaptive ? 10.0 : 2.0;
  double knob = TypeParam::adaptive ? 1e-4 : (TypeParam::rate >= 4 ? 0.1 : 1e-3);
  double prev = 0.0;
  for (int i = 0; i < 4; ++i, knob /= refine) {
    const auto o = TypeParam::run(osc, std::array<double, 2>{1.0, 0.0}, 10.0, knob);
    ASSERT_TRUE(o.ok);
    const double err = osc.error(o.x, 10.0);
    ASSERT_GT(err, 1e-13) << "error at round-off: the rate cannot be measured";
    if (TypeParam::adaptive) {
      EXPECT_LT(err, 10.0 * knob) << "tol " << knob;
    }
    if (i > 0) {
      const double measured = std::log(prev / err) / std::log(refine);
      if (TypeParam::adaptive) {
        EXPECT_GT(measured, 0.75) << "tol " << knob;
        EXPECT_LT(measured, 1.25) << "tol " << knob;
      } else {
        EXPECT_NEAR(measured, TypeParam::rate, 0.1) << "dt " << knob;
      }
    }
    prev = err;
  }
}

// Stiffness. Explicit fixed-step methods: y' = -1000 y is stable at 0.98 of the stability limit
// h |lambda| (decays over 2000 steps) and blows up at 1.02 of it (the limits are the real roots of
// |R(z)| = 1 of each method's stability polynomial R). Implicit (RODAS4, and the switching
// integrator once it has switched): Prothero-Robinson with lambda = -1e6 (an explicit method would
// need h < 3.3e-6 s, 3e6 steps) follows y = cos t over 10 s, at rtol = atol = 1e-8, to 1e-7 in fewer
// than 300 steps (measured 5.9e-10 in 73 steps, RODAS4; 5.0e-10 in 96, switching).
TYPED_TEST(IntegratorSuite, StiffProblem) {
  if constexpr (!TypeParam::adaptive) {
    const TestEquation eq{-1000.0};
    const double h_limit = TypeParam::stability_limit / 1000.0;
    const auto inside = TypeParam::run(eq, std::array<double, 1>{1.0}, 2000 * 0.98 * h_limit, 0.98 * h_limit);
    const auto outside = TypeParam::run(eq, std::array<double, 1>{1.0}, 2000 * 1.02 * h_limit, 1.02 * h_limit);
    EXPECT_LT(std::fabs(inside.x[0]), 1.0);
    EXPECT_GT(std::fabs(outside.x[0]), 1e3);
  } else {
    const ProtheroRobinson pr{-1e6};
    const auto o = TypeParam::run(pr, std::array<double, 1>{1.0}, 10.0, 1e-8);
    ASSERT_TRUE(o.ok);
    EXPECT_NEAR(o.x[0], std::cos(10.0), 1e-7);
    EXPECT_LT(o.steps, 300u);
  }
}

// The closed loop of the paper, through lash::sim::simulate (as `lash simulate` runs it): the
// experiment (20 s) and one period of the tracking simulation (10 s) against fixed-step RK4 at
// dt = 2e-5 s (tests/unit/rk4_comparison.hpp), within each integrator's bounds (see the traits).
TYPED_TEST(IntegratorSuite, PaperScenariosAgreeWithFineRk4) {
  for (const bool experiment : {true, false}) {
    SCOPED_TRACE(experiment ? "paper experiment" : "paper simulation");
    const auto sc = experiment ? lash::test::paper_experiment(20.0) : lash::test::paper_simulation(10.0);
    const ClosedLoopBounds& b = experiment ? TypeParam::experiment_bounds : TypeParam::simulation_bounds;
    const auto c = lash::test::compare_with_rk4(sc, TypeParam::id, TypeParam::adaptive ? 2e-5 : lash::paper::dt);
    EXPECT_LT(c.final_s, b.final_s);
    EXPECT_LT(c.final_e, b.final_e);
    EXPECT_LT(c.max_row_s, b.max_row_s);
    if (TypeParam::adaptive) {
      EXPECT_LT(c.steps, c.rk4_steps / b.step_divisor);
    } else {
      EXPECT_EQ(c.steps * b.step_divisor, c.rk4_steps);
    }
  }
}

}  // namespace
