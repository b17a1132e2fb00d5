// Compile-only check of the firmware-facing headers, the compensator and the friction RLS (tests/firmware.cmake,
// test firmware.compile_*): a C++17 translation unit, -fno-exceptions -fno-rtti, warnings as errors for float and double.
#include "lash/realtime/compensator.hpp"
#include "lash/realtime/friction_rls.hpp"

template class lash::RealtimeCompensator<float>;
template class lash::RealtimeCompensator<double>;
template class lash::CompensatingController<float>;
template class lash::CompensatingController<double>;
template class lash::FrictionRls<float>;
template class lash::FrictionRls<double>;

static_assert(noexcept(std::declval<lash::RealtimeCompensator<float>&>().step(
                  std::declval<const lash::Measurement<float>&>(), std::declval<const lash::ReferenceSample<float>&>())),
              "step() must be noexcept");
static_assert(noexcept(std::declval<lash::FrictionRls<float>&>().update(0.0f, 0.0f)), "update() must be noexcept");

float lash_compile_check_float(float theta_e, float theta_s) {
  lash::RealtimeCompensator<float> c;
  lash::RealtimeParams<float> p;
  if (!c.configure(p).ok()) return -1.0f;
  lash::Measurement<float> m;
  m.theta_e = theta_e;
  m.theta_s = theta_s;
  const lash::ReferenceSample<float> r{};
  return c.step(m, r).U;
}

double lash_compile_check_double(double theta_e, double theta_s) {
  lash::RealtimeCompensator<double> c;
  lash::RealtimeParams<double> p;
  if (!c.configure(p).ok()) return -1.0;
  lash::Measurement<double> m;
  m.theta_e = theta_e;
  m.theta_s = theta_s;
  return c.step(m, lash::ReferenceSample<double>{}).U;
}

float lash_compile_check_rls_float(float y, float v) {
  lash::FrictionRls<float> r;
  if (!r.configure(lash::FrictionRlsParams<float>{}).ok()) return -1.0f;
  (void)r.update(y, v);
  (void)r.update_from_torque(y, 0.5f, v);
  return r.estimates().a0_pos + r.covariance()[0];
}

double lash_compile_check_rls_double(double y, double v) {
  lash::FrictionRlsParams<double> p;
  p.regressor = lash::RlsRegressor::per_direction;
  lash::FrictionRls<double> r;
  if (!r.configure(p).ok()) return -1.0;
  (void)r.update(y, v);
  return r.estimates().friction(v);
}

// The identification excitation (lash/control/excitation.hpp) as a firmware reference generator.
float lash_compile_check_excitation_float(float t) {
  lash::ReferenceParams<float> r;
  r.kind = lash::ReferenceKind::excitation;
  if (!r.validate().ok()) return -1.0f;
  const lash::ReferenceSample<float> s = lash::sample_reference(r, t);
  return s.theta_sd + s.dtheta_sd + s.ddtheta_sd + lash::excitation_duration(r.excitation);
}

double lash_compile_check_excitation_double(double t) {
  lash::ExcitationParams<double> p;
  if (!p.validate().ok()) return -1.0;
  return lash::sample_excitation(p, t).theta_sd + lash::excitation_plateau(p, 1).hold;
}
