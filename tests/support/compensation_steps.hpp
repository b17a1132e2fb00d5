#pragma once
// The real-time step of a RealtimeCompensator<T> configured with an alternative compensator, over a
// slow sinusoidal regulation read back from encoder-like positions (the load lagging the reference,
// the motor at N0 times the load plus a small link oscillation): configure(), reset() and `samples`
// steps, as the zero-allocation tests of the compensators run them inside a CountingScope.
// Returns the sum of the commanded torques (finite when every step was) and whether configure() was ok;
// on_step(out), if given, sees the Command of every step (it must not allocate either).
#include <cmath>

#include "lash/realtime/compensator.hpp"

namespace lash::test_support {

/// A measurement of the two encoder positions [rad], both valid, no velocities.
template <typename T>
Measurement<T> reading(T theta_e, T theta_s) {
  Measurement<T> m;
  m.theta_e = theta_e;
  m.theta_s = theta_s;
  return m;
}

template <typename T>
struct StepRun {
  bool configured = false;
  T sum_U = T(0);
};

template <typename T, typename OnStep>
StepRun<T> run_compensation_steps(RealtimeCompensator<T>& c, const RealtimeParams<T>& p, int samples,
                                  OnStep&& on_step) {
  StepRun<T> r;
  r.configured = c.configure(p).ok();
  Measurement<T> m0;
  (void)c.reset(m0, {});
  Command<T> out;
  for (int k = 0; k < samples; ++k) {
    const T t = T(k) * p.sample_period;
    ReferenceSample<T> ref{};
    ref.theta_sd = T(0.4) * std::sin(T(0.6) * t);
    ref.dtheta_sd = T(0.24) * std::cos(T(0.6) * t);
    const T theta_s = T(0.38) * std::sin(T(0.6) * t);
    c.step(reading(T(59) * theta_s + T(0.01) * std::cos(T(3) * t), theta_s), ref, out);
    r.sum_U += out.U;
    on_step(static_cast<const Command<T>&>(out));
  }
  return r;
}

template <typename T>
StepRun<T> run_compensation_steps(RealtimeCompensator<T>& c, const RealtimeParams<T>& p, int samples = 20000) {
  return run_compensation_steps(c, p, samples, [](const Command<T>&) {});
}

}  // namespace lash::test_support
