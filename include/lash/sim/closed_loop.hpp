#pragma once
// The plant and the continuous-time controller as one ODE system, in Boost.Odeint's concept:
//   sys(x, dxdt, t)  with  x = [plant state (5) | controller state (5)].
// Used by the simulator in continuous-controller mode and by the analysis layer to linearise the
// closed loop numerically. The reference is sampled at t; the controller sees the true plant state
// and the oracle load acceleration (PlantForces::ddtheta_s).
#include <array>

#include "lash/control/compensating_controller.hpp"
#include "lash/control/reference.hpp"
#include "lash/model/plant.hpp"

#if defined(__GNUC__) || defined(__clang__)
#define LASH_CLOSED_LOOP_INLINE __attribute__((always_inline)) inline
#else
#define LASH_CLOSED_LOOP_INLINE inline
#endif

namespace lash::sim {

constexpr int kPlantStates = PlantIndex::size;
constexpr int kControllerStates = ControllerIndex::size;
constexpr int kClosedLoopStates = kPlantStates + kControllerStates;
using ClosedLoopState = std::array<double, kClosedLoopStates>;

/// Everything computed at one (x, t): useful for recording and for residual checks.
struct ClosedLoopEval {
  ReferenceSample<double> ref;
  PlantForces<double> forces;
  ControllerInput<double> input;
  ControllerOutput<double> out;
};

class ClosedLoopSystem {
 public:
  ClosedLoopSystem(const Plant<double>& plant, const CompensatingController<double>& ctrl,
                   const ReferenceParams<double>& ref) noexcept
      : plant_(plant), ctrl_(ctrl), ref_(ref) {}

  /// Split views of the stacked state.
  static Plant<double>::State plant_part(const ClosedLoopState& x) noexcept {
    Plant<double>::State p{};
    for (int i = 0; i < kPlantStates; ++i) p[i] = x[i];
    return p;
  }
  static CompensatingController<double>::State controller_part(const ClosedLoopState& x) noexcept {
    CompensatingController<double>::State c{};
    for (int i = 0; i < kControllerStates; ++i) c[i] = x[kPlantStates + i];
    return c;
  }
  static ControllerInput<double> input_from(const Plant<double>::State& xp, double ddtheta_s) noexcept {
    ControllerInput<double> in;
    in.theta_e = xp[PlantIndex::theta_e];
    in.dtheta_e = xp[PlantIndex::dtheta_e];
    in.theta_s = xp[PlantIndex::theta_s];
    in.dtheta_s = xp[PlantIndex::dtheta_s];
    in.ddtheta_s = ddtheta_s;
    return in;
  }

  /// Full evaluation at (x, t): fills `e` and the stacked derivative. Always inlined (GCC/Clang): the
  /// integrators call it through operator(), and inlined the stores to the signals they never read
  /// are dropped (about 5 % of an adaptive run of the paper experiment).
  LASH_CLOSED_LOOP_INLINE void evaluate(const ClosedLoopState& x, ClosedLoopState& dxdt, double t, ClosedLoopEval& e) const noexcept {
    const auto xp = plant_part(x);
    const auto xc = controller_part(x);
    e.ref = sample_reference(ref_, t);
    e.forces = plant_.forces(xp);
    e.input = input_from(xp, e.forces.ddtheta_s);
    CompensatingController<double>::State dxc{};
    ctrl_.evaluate(xc, e.input, e.ref, e.out, dxc);
    Plant<double>::State dxp{};
    plant_.derivatives(xp, e.out.U, e.forces, dxp);
    for (int i = 0; i < kPlantStates; ++i) dxdt[i] = dxp[i];
    for (int i = 0; i < kControllerStates; ++i) dxdt[kPlantStates + i] = dxc[i];
  }

  /// Boost.Odeint system concept.
  void operator()(const ClosedLoopState& x, ClosedLoopState& dxdt, double t) const noexcept {
    ClosedLoopEval e;
    evaluate(x, dxdt, t, e);
  }

  /// Initial stacked state from a plant state at time t.
  ClosedLoopState initial_state(const Plant<double>::State& xp, double t) const noexcept {
    ClosedLoopState x{};
    for (int i = 0; i < kPlantStates; ++i) x[i] = xp[i];
    const auto f = plant_.forces(xp);
    const auto xc = ctrl_.initial_state(input_from(xp, f.ddtheta_s), sample_reference(ref_, t));
    for (int i = 0; i < kControllerStates; ++i) x[kPlantStates + i] = xc[i];
    return x;
  }

  const Plant<double>& plant() const noexcept { return plant_; }
  const CompensatingController<double>& controller() const noexcept { return ctrl_; }
  const ReferenceParams<double>& reference() const noexcept { return ref_; }

 private:
  Plant<double> plant_;
  CompensatingController<double> ctrl_;
  ReferenceParams<double> ref_;
};

}  // namespace lash::sim

#undef LASH_CLOSED_LOOP_INLINE
