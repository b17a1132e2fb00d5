// Firmware harness: the RealtimeCompensator<float> closing the loop around a tiny built-in plant, as it
// would run on a Cortex-M4F motor controller (docs/realtime.md, "Porting to firmware"), and the
// FrictionRls<float> identifying a known friction law from a deterministic sample sequence.
//
// C++17, float only, no heap, no exceptions, no RTTI, no printf: builds with -ffreestanding. The same
// source runs
//   * on the host (tests/firmware.cmake: lash_fw_harness_host), output via fputs;
//   * on Cortex-M4F (arm-none-eabi-g++, -DLASH_FW_SEMIHOSTING, startup_cortex_m.cpp, mps2_an386.ld),
//     output and exit through ARM semihosting, run under qemu-system-arm -M mps2-an386.
// Both print the same lines; tests/firmware.cmake compares the checksums. Built with -DLASH_FW_STEP_COST
// (run_firmware_test.sh cost) it runs only the step-cost measurement of every configuration instead.
//
// Bench: the paper's experiment (docs/model.md §7.2, lash::paper::experiment: K = 2 N m/rad, j0 = 0.48 rad,
// gains KP1 = 1, KD1 = 0.01, KP2 = 10, KD2 = 5, k2 = 0.02), regulation from theta_s = -pi/2 to 0, controller at 2 kHz from encoder
// positions only (tracking loops 1000 / 300 rad/s), |U| <= 100 N m; the plant is integrated by explicit
// Euler at 10 kHz (5 sub-steps per sample) in float. 4000 samples = 2 s. Then the same regulation,
// 2000 samples each, with the standstill modes dead_band, reference and hysteresis (2 counts) on
// 16384-count encoders (positions rounded to whole counts); their checksums are summed. Then the
// friction slot's alternatives lugre and friedland_park (lash/compensators/), 2000 samples each, and the
// drive-firmware friction methods (friction = feedforward from the measured velocity, karnopp, dob;
// 2000 samples each, lash-fw-drive line), and the backlash inverses (backlash = inverse and smooth_inverse),
// 2000 samples each, checksums summed.
//
// RLS: 3000 samples of y = a0 sign(v) + a2 v + offset + noise (a0 = 8, a2 = 16, offset = 0.7; per
// direction a0_neg = 5, a2_neg = 12, no offset) at velocities and noise drawn from a 32-bit LCG (no libm
// in the sequence, so host and target see the same numbers), with constant-velocity stretches (the
// covariance bound acts), dead-band samples and NaN readings, for both regressors. Printed: the
// estimates, the status counts and the sum of the estimates over every sample (theta_sum, theta_hex);
// the run fails unless both regressors end within 0.1 (N m, N m s/rad) of the truth.
//
// The step symbol `lash_fw_step` and the update symbol `lash_fw_rls_update` are kept out of line so
// that their code size can be read from the ELF (arm-none-eabi-nm --size-sort); everything step()
// calls except libm is inlined into it.
#include <cstdint>

#include "lash/core/paper_constants.hpp"
#include "lash/control/presets.hpp"
#include "lash/realtime/compensator.hpp"
#include "lash/realtime/friction_rls.hpp"
#include "lash/model/plant.hpp"

#if defined(LASH_FW_SEMIHOSTING)
namespace {
int semihost(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
void out(const char* s) { semihost(0x04, s); }  // SYS_WRITE0
}  // namespace
extern "C" [[noreturn]] void lash_fw_exit(int code) {
  // SYS_EXIT with ADP_Stopped_ApplicationExit (qemu exits 0) or ADP_Stopped_RunTimeErrorUnknown (1).
  semihost(0x18, reinterpret_cast<const void*>(code == 0 ? 0x20026u : 0x20023u));
  for (;;) {
  }
}
#else
#include <cstdio>
namespace {
void out(const char* s) { std::fputs(s, stdout); }
}  // namespace
#endif

#if defined(LASH_FW_STEP_COST)
#include "step_cost.hpp"  // instructions and stack of every step (run_firmware_test.sh cost)
#endif

extern "C" __attribute__((noinline)) void lash_fw_step(lash::RealtimeCompensator<float>& c,
                                                     const lash::Measurement<float>& m,
                                                     const lash::ReferenceSample<float>& r,
                                                     lash::Command<float>& cmd) noexcept {
#if defined(LASH_FW_STEP_COST)
  const std::uint32_t sp = lash_fw_cost::stack_pointer();
  lash_fw_cost::begin();
  c.step(m, r, cmd);  // the hot-path form, into the caller's Command
  lash_fw_cost::end(sp);
#else
  cmd = c.step(m, r);
#endif
}

extern "C" __attribute__((noinline)) lash::RlsStatus lash_fw_rls_update(lash::FrictionRls<float>& r, float y,
                                                                      float v) noexcept {
  return r.update(y, v);
}

namespace {

// Tiny formatting without printf (no float printf on a nano libc, no double promotion).
struct Line {
  static constexpr int kSize = 320;
  char buf[kSize];
  int n = 0;
  void put(const char* s) {
    while (*s && n < kSize - 1) buf[n++] = *s++;
    buf[n] = 0;
  }
  void put_uint(std::uint32_t v, int min_digits = 1) {
    char tmp[24];
    int k = 0;
    do {
      tmp[k++] = static_cast<char>('0' + static_cast<int>(v % 10u));
      v /= 10u;
    } while (v != 0u || k < min_digits);
    while (k > 0 && n < kSize - 1) buf[n++] = tmp[--k];
    buf[n] = 0;
  }
  void put_int(std::int32_t v) {
    if (v < 0) {
      put("-");
      put_uint(static_cast<std::uint32_t>(-v));
    } else {
      put_uint(static_cast<std::uint32_t>(v));
    }
  }
  /// Fixed point with 6 decimals (|v| < 4e9; 32-bit conversions only: a float -> uint64 conversion
  /// would pull libgcc's soft-double code into the image).
  void put_fixed(float v) {
    if (!(v == v)) {
      put("nan");
      return;
    }
    if (v < 0.0f) {
      put("-");
      v = -v;
    }
    if (v >= 4e9f) {
      put("inf");
      return;
    }
    const auto ip = static_cast<std::uint32_t>(v);
    const float frac = v - static_cast<float>(ip);
    put_uint(ip);
    put(".");
    put_uint(static_cast<std::uint32_t>(frac * 1e6f + 0.5f), 6);
  }
  void put_hex(std::uint32_t v) {
    const char* d = "0123456789abcdef";
    put("0x");
    for (int i = 7; i >= 0; --i) {
      const char c[2] = {d[(v >> (4 * i)) & 0xFu], 0};
      put(c);
    }
  }
};

std::uint32_t bits(float f) {
  std::uint32_t u;
  __builtin_memcpy(&u, &f, sizeof u);
  return u;
}

/// Uniform numbers in [0, 1) from a 32-bit linear congruential generator (Numerical Recipes constants).
struct Lcg {
  std::uint32_t state;
  float next() {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) * (1.0f / 16777216.0f);
  }
};

struct RlsRun {
  lash::FrictionEstimate<float> est;
  float theta_sum = 0.0f;
  int counts[6] = {};
  bool converged = false;
};

/// The RLS check (see the header comment): 3000 samples, one regressor.
[[maybe_unused]] RlsRun run_rls(lash::RlsRegressor regressor) {  // unused in the cost build
  lash::FrictionRlsParams<float> p;
  p.regressor = regressor;
  p.forgetting = 0.99f;
  p.p0 = 0.1f;
  p.p_max = 0.1f;
  p.v_min = 0.05f;
  p.y_max = 1000.0f;
  static lash::FrictionRls<float> rls;
  RlsRun run;
  if (!rls.configure(p).ok()) return run;
  const bool per_direction = regressor == lash::RlsRegressor::per_direction;
  const float a0_neg = per_direction ? 5.0f : 8.0f, a2_neg = per_direction ? 12.0f : 16.0f;
  const float offset = per_direction ? 0.0f : 0.7f;
  Lcg lcg{12345u};
  for (int k = 0; k < 3000; ++k) {
    float v = 4.0f * lcg.next() - 2.0f;
    const float noise = 0.6f * lcg.next() - 0.3f;
    if (k % 500 < 200) v = 0.5f;   // constant velocity: the covariance bound acts
    if (k % 89 == 0) v = 0.01f;    // dead band
    float y = (v > 0.0f ? 8.0f + 16.0f * v : -a0_neg + a2_neg * v) + offset + noise;
    if (k % 97 == 0) y = __builtin_nanf("");  // a NaN reading: rejected
    ++run.counts[static_cast<int>(lash_fw_rls_update(rls, y, v))];
    for (std::size_t i = 0; i < rls.size(); ++i) run.theta_sum += rls.theta()[i];
  }
  run.est = rls.estimates();
  const auto near = [](float a, float b) { return a - b < 0.1f && b - a < 0.1f; };
  run.converged = near(run.est.a0_pos, 8.0f) && near(run.est.a0_neg, a0_neg) && near(run.est.a2_pos, 16.0f) &&
                  near(run.est.a2_neg, a2_neg) && near(run.est.offset, offset);
  return run;
}

/// One regulation run of the bench (see the header comment): `samples` controller periods with the
/// standstill parameters `st`; with `quantum` > 0 both encoders read whole counts of `quantum` [rad].
/// The default run steps through lash_fw_step (its size is read from it); the standstill and group
/// runs call step() directly. The cost build steps every configuration it measures through
/// lash_fw_step (run_cost_cases).
struct RegulationRun {
  float checksum = 0.0f;
  float theta_s = 0.0f;
  float j0_hat = 0.0f;
  int n_ok = 0, n_sat = 0, n_other = 0;
  bool configured = false;
};

float quantize(float x, float q) {
  if (!(q > 0.0f)) return x;
  const float c = x / q;
  return q * static_cast<float>(static_cast<std::int32_t>(c + (c >= 0.0f ? 0.5f : -0.5f)));
}

RegulationRun run_regulation(const lash::StandstillParams<float>& st, float quantum, int samples, bool via_fw_step,
                             const lash::CompensationParams<float>& compensation = {}) {
  using T = float;
  constexpr int kSub = 5;
  constexpr T kTs = T(5e-4);
  constexpr T kDt = kTs / T(kSub);

  lash::PlantParams<T> pp;
  lash::RealtimeParams<T> p;
  lash::apply_paper_experiment(pp, p.law);
  const lash::Plant<T> plant(pp);
  p.sample_period = kTs;
  p.motor_filter.bandwidth = T(1000);
  p.load_filter.bandwidth = T(300);
  p.U_max = T(100);
  p.standstill = st;
  p.compensation = compensation;

  static lash::RealtimeCompensator<T> comp;  // static: no large stack frame on small targets
  RegulationRun run;
  const lash::ConfigureResult cr = comp.configure(p);
  if (!cr.ok()) {
    out("lash-fw: configure failed: ");
    out(cr.error.field);
    out("\n");
    return run;
  }
  run.configured = true;

  lash::Plant<T>::State x{};
  x[lash::PlantIndex::theta_s] = T(lash::paper::experiment::theta_s0);
  x[lash::PlantIndex::theta_e] = pp.N0 * x[lash::PlantIndex::theta_s];
  const lash::ReferenceSample<T> ref{};  // theta_s^d = 0 (regulation)
  lash::Command<T> cmd;
  for (int k = 0; k < samples; ++k) {
    lash::Measurement<T> m;
    m.theta_e = quantize(x[lash::PlantIndex::theta_e], quantum);
    m.theta_s = quantize(x[lash::PlantIndex::theta_s], quantum);
    if (via_fw_step) lash_fw_step(comp, m, ref, cmd);
    else comp.step(m, ref, cmd);
    if (cmd.status == lash::CompensatorStatus::ok) ++run.n_ok;
    else if (cmd.status == lash::CompensatorStatus::saturated) ++run.n_sat;
    else ++run.n_other;
    run.checksum += cmd.U;
    for (int s = 0; s < kSub; ++s) {
      lash::Plant<T>::State dx{};
      plant.derivatives(x, cmd.U, dx);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += kDt * dx[i];
    }
  }
  run.theta_s = x[lash::PlantIndex::theta_s];
  run.j0_hat = comp.state()[lash::ControllerIndex::j0_hat];
  return run;
}

/// A group of alternative-compensator runs of the regulation (2000 samples each, default standstill
/// rule, encoders rounded to `quantum`): their checksums summed.
struct GroupRun {
  float sum = 0.0f;
  int other = 0;
  bool finite = true;
  bool configured = true;
  bool ok() const { return finite && other == 0; }
};

[[maybe_unused]] GroupRun run_group(const lash::CompensationParams<float>* configs, int n, float quantum) {
  GroupRun g;
  for (int i = 0; i < n; ++i) {
    const RegulationRun r = run_regulation(lash::StandstillParams<float>{}, quantum, 2000, false, configs[i]);
    if (!r.configured) {
      g.configured = false;
      return g;
    }
    g.sum += r.checksum;
    g.other += r.n_other;
    g.finite = g.finite && r.checksum == r.checksum && r.theta_s == r.theta_s;
  }
  return g;
}

/// "lash-fw-<name> kinds=<n> <key>_sum=... <key>_hex=... other=..." (checked against the host by
/// run_firmware_test.sh, match_sum <key>).
[[maybe_unused]] void put_group(const char* name, int n, const char* key, const GroupRun& g) {
  Line l;
  l.put("lash-fw-");
  l.put(name);
  l.put(" kinds=");
  l.put_int(n);
  l.put(" ");
  l.put(key);
  l.put("_sum=");
  l.put_fixed(g.sum);
  l.put(" ");
  l.put(key);
  l.put("_hex=");
  l.put_hex(bits(g.sum));
  l.put(" other=");
  l.put_int(g.other);
  l.put("\n");
  out(l.buf);
}

#if defined(LASH_FW_STEP_COST)
/// The cost build (run_firmware_test.sh cost): the regulation of `samples` periods through lash_fw_step
/// for each configuration in turn, one "lash-fw-cost config=<name> ..." line each: the default law
/// ("default"), every other friction kind with the paper's backlash observer (named by its scenario
/// value; feedforward from the measured velocity, as drive firmware runs it, since the regulation's
/// reference velocity is zero), and the backlash inverses with the paper's friction observer. The
/// friction kinds come from the scenario's list of names, so a new kind is measured (and needs a
/// budget in tests/firmware.cmake) without an edit here.
int run_cost_cases(int samples) {
  bool ok = true;
  const auto measure = [&](const char* name, const lash::CompensationParams<float>& c) {
    lash_fw_cost::clear();
    const RegulationRun r = run_regulation(lash::StandstillParams<float>{}, 0.0f, samples, true, c);
    ok = ok && r.configured && r.n_other == 0 && r.checksum == r.checksum;
    lash_fw_cost::report(out, name);
  };
  measure("default", lash::CompensationParams<float>{});
  for (const auto& kind : lash::kFrictionCompensationNames) {
    if (kind.value == lash::FrictionCompensation::observer) continue;
    lash::CompensationParams<float> c;
    c.friction = kind.value;
    c.feedforward.source = lash::FeedforwardSource::measured;
    measure(kind.name, c);
  }
  for (const auto& kind : lash::kBacklashCompensationNames) {
    if (kind.value == lash::BacklashCompensation::observer || kind.value == lash::BacklashCompensation::none) continue;
    lash::CompensationParams<float> c;
    c.backlash = kind.value;
    measure(kind.name, c);
  }
  return ok ? 0 : 1;
}
#endif

}  // namespace

extern "C" int lash_fw_main() {
#ifndef LASH_FW_SAMPLES
#define LASH_FW_SAMPLES 4000
#endif
  constexpr int kSamples = LASH_FW_SAMPLES;
#if defined(LASH_FW_STEP_COST)
  return run_cost_cases(kSamples);
#else
  const RegulationRun reg = run_regulation(lash::StandstillParams<float>{}, 0.0f, kSamples, true);
  if (!reg.configured) return 1;
  const float checksum = reg.checksum;
  const int n_ok = reg.n_ok, n_sat = reg.n_sat, n_other = reg.n_other;

  Line l;
  l.put("lash-fw steps=");
  l.put_int(kSamples);
  l.put(" checksum=");
  l.put_fixed(checksum);
  l.put(" bits=");
  l.put_hex(bits(checksum));
  l.put(" theta_s=");
  l.put_fixed(reg.theta_s);
  l.put(" j0_hat=");
  l.put_fixed(reg.j0_hat);
  l.put(" ok=");
  l.put_int(n_ok);
  l.put(" saturated=");
  l.put_int(n_sat);
  l.put(" other=");
  l.put_int(n_other);
  l.put("\n");
  out(l.buf);
  const bool finite = checksum == checksum && reg.theta_s == reg.theta_s;

  // The standstill modes (lash/realtime/standstill.hpp) on 16384-count encoders, 2000 samples each.
  const float q = 6.2831853f / 16384.0f;
  const lash::StandstillMode modes[] = {lash::StandstillMode::dead_band, lash::StandstillMode::reference,
                                        lash::StandstillMode::hysteresis};
  float standstill_sum = 0.0f;
  int standstill_other = 0;
  bool standstill_finite = true;
  for (const lash::StandstillMode mode : modes) {
    lash::StandstillParams<float> st;
    st.mode = mode;
    st.load_quantum = q;
    st.position_hysteresis = 2.0f;
    const RegulationRun r = run_regulation(st, q, 2000, false);
    if (!r.configured) return 1;
    standstill_sum += r.checksum;
    standstill_other += r.n_other;
    standstill_finite = standstill_finite && r.checksum == r.checksum && r.theta_s == r.theta_s;
  }
  Line st;
  st.put("lash-fw-standstill modes=3 standstill_sum=");
  st.put_fixed(standstill_sum);
  st.put(" standstill_hex=");
  st.put_hex(bits(standstill_sum));
  st.put(" other=");
  st.put_int(standstill_other);
  st.put("\n");
  out(st.buf);

  // drive-firmware methods (friction slot: feed-forward from the measured velocity, Karnopp, the DOB)
  // on the same 16384-count encoders.
  lash::CompensationParams<float> drive_cfg[3];
  drive_cfg[0].friction = lash::FrictionCompensation::feedforward;
  drive_cfg[0].feedforward.source = lash::FeedforwardSource::measured;
  drive_cfg[1].friction = lash::FrictionCompensation::karnopp;
  drive_cfg[2].friction = lash::FrictionCompensation::dob;
  const GroupRun drive = run_group(drive_cfg, 3, q);
  if (!drive.configured) return 1;

  const RlsRun sym = run_rls(lash::RlsRegressor::symmetric);
  const RlsRun dir = run_rls(lash::RlsRegressor::per_direction);
  const float theta_sum = sym.theta_sum + dir.theta_sum;
  Line r;
  r.put("lash-fw-rls samples=6000 updated=");
  r.put_int(sym.counts[0] + dir.counts[0]);
  r.put(" bounded=");
  r.put_int(sym.counts[1] + dir.counts[1]);
  r.put(" skipped=");
  r.put_int(sym.counts[2] + dir.counts[2]);
  r.put(" rejected=");
  r.put_int(sym.counts[3] + dir.counts[3] + sym.counts[4] + dir.counts[4]);
  r.put(" a0=");
  r.put_fixed(sym.est.a0_pos);
  r.put(" a2=");
  r.put_fixed(sym.est.a2_pos);
  r.put(" offset=");
  r.put_fixed(sym.est.offset);
  r.put(" a0_pos=");
  r.put_fixed(dir.est.a0_pos);
  r.put(" a0_neg=");
  r.put_fixed(dir.est.a0_neg);
  r.put(" a2_pos=");
  r.put_fixed(dir.est.a2_pos);
  r.put(" a2_neg=");
  r.put_fixed(dir.est.a2_neg);
  r.put(" theta_sum=");
  r.put_fixed(theta_sum);
  r.put(" theta_hex=");
  r.put_hex(bits(theta_sum));
  r.put(" converged=");
  r.put_int(sym.converged && dir.converged ? 1 : 0);
  r.put("\n");
  out(r.buf);

  // The friction slot's alternatives (lash/compensators/): the LuGre observer and the Friedland-Park
  // observer with their default parameters, ideal encoders.
  lash::CompensationParams<float> friction_cfg[2];
  friction_cfg[0].friction = lash::FrictionCompensation::lugre;
  friction_cfg[1].friction = lash::FrictionCompensation::friedland_park;
  const GroupRun friction = run_group(friction_cfg, 2, 0.0f);
  if (!friction.configured) return 1;
  put_group("friction", 2, "friction", friction);
  put_group("drive", 3, "drive", drive);

  // The backlash inverses (backlash = inverse, smooth_inverse), friction observer, ideal encoders.
  lash::CompensationParams<float> inverse_cfg[2];
  inverse_cfg[0].backlash = lash::BacklashCompensation::inverse;
  inverse_cfg[1].backlash = lash::BacklashCompensation::smooth_inverse;
  const GroupRun inverse = run_group(inverse_cfg, 2, 0.0f);
  if (!inverse.configured) return 1;
  put_group("backlash-inverse", 2, "inverse", inverse);
  return (finite && n_other == 0 && standstill_finite && standstill_other == 0 && sym.converged && dir.converged &&
          friction.ok() && drive.ok() && inverse.ok())
             ? 0
             : 1;
#endif
}

// The start-up code of the target calls lash_fw_main(); on the host main() does. Under -ffreestanding
// main is an ordinary function for clang (it would be name-mangled), hence extern "C" there.
#if __STDC_HOSTED__
int main() { return lash_fw_main(); }
#else
extern "C" int main() { return lash_fw_main(); }
#endif
