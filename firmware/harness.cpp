// Firmware harness: the RealtimeCompensator<float> closing the loop around a tiny built-in plant, as it
// would run on a Cortex-M4F motor controller (docs/realtime.md, "Porting to firmware").
//
// C++17, float only, no heap, no exceptions, no RTTI, no printf: builds with -ffreestanding. The same
// source runs
//   * on the host (tests/firmware.cmake: lash_fw_harness_host), output via fputs;
//   * on Cortex-M4F (arm-none-eabi-g++, -DLASH_FW_SEMIHOSTING, startup_cortex_m.cpp, mps2_an386.ld),
//     output and exit through ARM semihosting, run under qemu-system-arm -M mps2-an386.
// Both print the same line; tests/firmware.cmake compares the checksums.
//
// Bench: the paper's experiment (docs/model.md §7.2, lash::paper::experiment: K = 2 N m/rad, j0 = 0.48 rad,
// gains KP1 = 1, KD1 = 0.01, KP2 = 10, KD2 = 5, k2 = 0.02), regulation from theta_s = -pi/2 to 0, controller at 2 kHz from encoder
// positions only (tracking loops 1000 / 300 rad/s), |U| <= 100 N m; the plant is integrated by explicit
// Euler at 10 kHz (5 sub-steps per sample) in float. 4000 samples = 2 s.
//
// The step symbol `lash_fw_step` is kept out of line so that its code size can be read from the ELF
// (arm-none-eabi-nm --size-sort); everything step() calls except libm is inlined into it.
#include <cstdint>

#include "lash/core/paper_constants.hpp"
#include "lash/control/presets.hpp"
#include "lash/realtime/compensator.hpp"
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

extern "C" __attribute__((noinline)) void lash_fw_step(lash::RealtimeCompensator<float>& c,
                                                     const lash::Measurement<float>& m,
                                                     const lash::ReferenceSample<float>& r,
                                                     lash::Command<float>& cmd) noexcept {
  cmd = c.step(m, r);
}

namespace {

// Tiny formatting without printf (no float printf on a nano libc, no double promotion).
struct Line {
  char buf[256];
  int n = 0;
  void put(const char* s) {
    while (*s && n < 255) buf[n++] = *s++;
    buf[n] = 0;
  }
  void put_uint(std::uint32_t v, int min_digits = 1) {
    char tmp[24];
    int k = 0;
    do {
      tmp[k++] = static_cast<char>('0' + static_cast<int>(v % 10u));
      v /= 10u;
    } while (v != 0u || k < min_digits);
    while (k > 0 && n < 255) buf[n++] = tmp[--k];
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

}  // namespace

extern "C" int lash_fw_main() {
  using T = float;
#ifndef LASH_FW_SAMPLES
#define LASH_FW_SAMPLES 4000
#endif
  constexpr int kSamples = LASH_FW_SAMPLES;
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

  static lash::RealtimeCompensator<T> comp;  // static: no large stack frame on small targets
  const lash::ConfigureResult cr = comp.configure(p);
  if (!cr.ok()) {
    out("lash-fw: configure failed: ");
    out(cr.error.field);
    out("\n");
    return 1;
  }

  lash::Plant<T>::State x{};
  x[lash::PlantIndex::theta_s] = T(lash::paper::experiment::theta_s0);
  x[lash::PlantIndex::theta_e] = pp.N0 * x[lash::PlantIndex::theta_s];
  const lash::ReferenceSample<T> ref{};  // theta_s^d = 0 (regulation)
  lash::Command<T> cmd;
  T checksum = T(0);
  int n_ok = 0, n_sat = 0, n_other = 0;
  for (int k = 0; k < kSamples; ++k) {
    lash::Measurement<T> m;
    m.theta_e = x[lash::PlantIndex::theta_e];
    m.theta_s = x[lash::PlantIndex::theta_s];
    lash_fw_step(comp, m, ref, cmd);
    if (cmd.status == lash::CompensatorStatus::ok) ++n_ok;
    else if (cmd.status == lash::CompensatorStatus::saturated) ++n_sat;
    else ++n_other;
    checksum += cmd.U;
    for (int s = 0; s < kSub; ++s) {
      lash::Plant<T>::State dx{};
      plant.derivatives(x, cmd.U, dx);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += kDt * dx[i];
    }
  }

  Line l;
  l.put("lash-fw steps=");
  l.put_int(kSamples);
  l.put(" checksum=");
  l.put_fixed(checksum);
  l.put(" bits=");
  l.put_hex(bits(checksum));
  l.put(" theta_s=");
  l.put_fixed(x[lash::PlantIndex::theta_s]);
  l.put(" j0_hat=");
  l.put_fixed(comp.state()[lash::ControllerIndex::j0_hat]);
  l.put(" ok=");
  l.put_int(n_ok);
  l.put(" saturated=");
  l.put_int(n_sat);
  l.put(" other=");
  l.put_int(n_other);
  l.put("\n");
  out(l.buf);
  const bool finite = checksum == checksum && x[lash::PlantIndex::theta_s] == x[lash::PlantIndex::theta_s];
  return (finite && n_other == 0) ? 0 : 1;
}

// The start-up code of the target calls lash_fw_main(); on the host main() does. Under -ffreestanding
// main is an ordinary function for clang (it would be name-mangled), hence extern "C" there.
#if __STDC_HOSTED__
int main() { return lash_fw_main(); }
#else
extern "C" int main() { return lash_fw_main(); }
#endif
