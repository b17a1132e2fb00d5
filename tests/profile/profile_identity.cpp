// The two compiled forms of RealtimeCompensator::step give bit-identical commands (test
// realtime.profile_identity, tests/profile.cmake). step() runs a copy of the step compiled for the
// default configuration (every configuration branch folded at compile time) when configure() finds
// that configuration, and step_generic() (the same code reading the switches at run time) otherwise.
// This program is built twice: as is, and with -DLASH_RT_GENERIC_ONLY, where step() always runs
// step_generic(). Both builds replay the same measurements (a moving load, encoder quantisation,
// injected faults of every kind) through default-configuration compensators in float and double and
// print an FNV-1a hash of every field of every Command; the test requires the two outputs to be equal
// and checks that the default copy was selected (default_profile=1).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "lash/control/presets.hpp"
#include "lash/realtime/compensator.hpp"

namespace {

struct Fnv {
  std::uint64_t h = 14695981039346656037ull;
  template <typename V>
  void add(const V& v) {
    unsigned char b[sizeof(V)];
    std::memcpy(b, &v, sizeof(V));
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  }
};

template <typename T>
void hash_command(Fnv& f, const lash::Command<T>& c) {
  f.add(c.U);
  f.add(static_cast<int>(c.status));
  f.add(c.saturated);
  const lash::ControllerOutput<T>& o = c.diag.law;
  for (T v : {o.U, o.F_hat, o.w_hat, o.mu_hat, o.j0_hat, o.c_hat, o.z, o.z_d, o.z_f, o.dz_f, o.ddz_f, o.e_z, o.e_s,
              o.de_s, o.dde_s, o.ddtheta_s, o.theta_ed, o.dtheta_ed, o.theta_eref, o.dtheta_eref})
    f.add(v);
  const lash::Diagnostics<T>& d = c.diag;
  for (T v : {d.theta_s, d.dtheta_e, d.dtheta_s, d.ddtheta_s, d.dtheta_e_est, d.dtheta_s_est}) f.add(v);
  f.add(d.faults);
  f.add(d.mu_frozen);
  f.add(d.j0_frozen);
  f.add(d.sample);
}

template <typename T>
void run(const char* name, const lash::RealtimeParams<T>& p) {
  lash::RealtimeCompensator<T> comp;
  if (!comp.configure(p).ok()) {
    std::printf("%s configure failed\n", name);
    return;
  }
  Fnv f;
  int by_status[7] = {0, 0, 0, 0, 0, 0, 0};
  const double q = 2.0 * 3.14159265358979 / 4096.0;  // 4096-count encoders
  lash::Command<T> out;
  for (int k = 0; k < 20000; ++k) {
    const double t = 1e-3 * k;
    // A load that moves, reverses and rests (sticking phases), the motor 59x with a link deflection.
    const double theta_s = (t < 12.0 ? 0.8 * std::sin(0.9 * t) * std::exp(-0.15 * t) : 0.8 * std::sin(10.8) * std::exp(-1.8));
    const double theta_e = 59.0 * theta_s + 0.05 * std::sin(3.0 * t);
    lash::Measurement<T> m;
    m.theta_s = static_cast<T>(q * std::floor(theta_s / q));
    m.theta_e = static_cast<T>(q * std::floor(theta_e / q));
    lash::ReferenceSample<T> ref;
    ref.theta_sd = static_cast<T>(0.5 * std::sin(0.628 * t));
    ref.dtheta_sd = static_cast<T>(0.314 * std::cos(0.628 * t));
    ref.ddtheta_sd = static_cast<T>(-0.197 * std::sin(0.628 * t));
    // Faults of every kind, at co-prime periods (so that they also coincide).
    if (k % 97 == 13) m.theta_e_valid = false;
    if (k % 131 == 7) m.theta_s_valid = false;
    if (k % 173 == 50) m.theta_e = std::numeric_limits<T>::quiet_NaN();
    if (k % 211 == 3) m.theta_s = m.theta_s + T(0.5);                     // implausible jump
    if (k % 307 == 100) ref.dtheta_sd = std::numeric_limits<T>::infinity();  // invalid reference
    if (k >= 15000 && k < 15020) m.theta_s_valid = false;                // a gap: resync afterwards
    if (k % 2 == 0) {
      comp.step(m, ref, out);
    } else {
      out = comp.step(m, ref);
    }
    hash_command(f, out);
    ++by_status[static_cast<int>(out.status)];
  }
  std::printf("%s default_profile=%d hash=%016llx statuses", name, comp.default_profile() ? 1 : 0,
              static_cast<unsigned long long>(f.h));
  for (int s = 0; s < 7; ++s) std::printf(" %d", by_status[s]);
  std::printf("\n");
}

template <typename T>
lash::RealtimeParams<T> paper_params() {
  lash::RealtimeParams<T> p;
  lash::PlantParams<T> plant;  // only the controller's side is used
  lash::apply_paper_experiment(plant, p.law);
  p.sample_period = T(1e-3);
  p.max_jump_e = T(0.3);
  p.max_jump_s = T(0.05);
  return p;
}

template <typename T>
void all(const char* type) {
  char name[64];
  lash::RealtimeParams<T> p = paper_params<T>();
  std::snprintf(name, sizeof name, "%s/paper", type);
  run<T>(name, p);
  p.U_max = T(20);  // saturation and anti-wind-up
  std::snprintf(name, sizeof name, "%s/saturated", type);
  run<T>(name, p);
  p.on_load_lost = lash::LoadLossPolicy::hold;
  p.on_invalid = lash::SafeCommand::zero;
  std::snprintf(name, sizeof name, "%s/hold-zero", type);
  run<T>(name, p);
}

}  // namespace

int main() {
  all<float>("float");
  all<double>("double");
  return 0;
}
