#pragma once
// The real-time step of a RealtimeCompensator<T> configured with an alternative compensator, over a
// slow sinusoidal regulation read back from encoder-like positions (the load lagging the reference,
// the motor at N0 times the load plus a small link oscillation): configure(), reset() and `samples`
// steps, as the zero-allocation tests of the compensators run them inside a CountingScope.
// Returns the sum of the commanded torques (finite when every step was) and whether configure() was ok.
#include <cmath>

#include "lash/realtime/compensator.hpp"

namespace lash::test_support {

template <typename T>
struct StepRun {
  bool configured = false;
  T sum_U = T(0);
};

template <typename T>
StepRun<T> run_compensation_steps(RealtimeCompensator<T>& c, const RealtimeParams<T>& p, int samples = 20000) {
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
    Measurement<T> m;
    m.theta_s = T(0.38) * std::sin(T(0.6) * t);
    m.theta_e = T(59) * m.theta_s + T(0.01) * std::cos(T(3) * t);
    c.step(m, ref, out);
    r.sum_U += out.U;
  }
  return r;
}

}  // namespace lash::test_support
