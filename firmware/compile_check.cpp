// Compile-only check of the firmware-facing headers (tests/firmware.cmake, test firmware.compile_*):
// a C++17 translation unit, -fno-exceptions -fno-rtti, warnings as errors for float and double.
#include "lash/control/realtime_compensator.hpp"

template class lash::RealtimeCompensator<float>;
template class lash::RealtimeCompensator<double>;
template class lash::CompensatingController<float>;
template class lash::CompensatingController<double>;

static_assert(noexcept(std::declval<lash::RealtimeCompensator<float>&>().step(
                  std::declval<const lash::Measurement<float>&>(), std::declval<const lash::ReferenceSample<float>&>())),
              "step() must be noexcept");

float lash_compile_check_float(float th_e, float th_s) {
  lash::RealtimeCompensator<float> c;
  lash::RealtimeParams<float> p;
  if (!c.configure(p).ok()) return -1.0f;
  lash::Measurement<float> m;
  m.theta_e = th_e;
  m.theta_s = th_s;
  const lash::ReferenceSample<float> r{};
  return c.step(m, r).U;
}

double lash_compile_check_double(double th_e, double th_s) {
  lash::RealtimeCompensator<double> c;
  lash::RealtimeParams<double> p;
  if (!c.configure(p).ok()) return -1.0;
  lash::Measurement<double> m;
  m.theta_e = th_e;
  m.theta_s = th_s;
  return c.step(m, lash::ReferenceSample<double>{}).U;
}
