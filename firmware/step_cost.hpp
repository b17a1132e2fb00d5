#pragma once
// Cost of one RealtimeCompensator<float>::step on the Cortex-M4F, measured exactly under qemu:
// executed instructions and stack bytes of every sample, their worst case and where it happened.
// Included by firmware/harness.cpp when built with -DLASH_FW_STEP_COST (run_firmware_test.sh cost).
//
// Instructions: qemu-system-arm -icount shift=S makes every executed instruction advance the virtual
// clock by exactly 2^S ns, and an I/O access (the SysTick read) sees that clock exactly. SysTick counts
// the processor clock (CLKSOURCE = 1), which qemu's mps2-an386 model runs at 25 MHz: one tick = 40 ns.
// Instructions between two reads = ticks * 40 / 2^S; with S = 10 one instruction is 25.6 ticks, so the
// +-1 tick of the counter is +-0.04 instruction and the rounded count is exact (checked at start:
// a block of exactly 1000 `nop`s must count 1000). Each read is one `ldr`; the one instruction between
// two back-to-back reads is subtracted. The count covers step(m, ref, out) as called: argument set-up,
// call, the step and everything it calls, return.
//
// Stack: before each step the 4 KiB below the stack pointer are painted with a pattern; after it the
// lowest word no longer holding the pattern gives the bytes the step used (its frame and everything
// it calls). A step that used all 4 KiB would be reported as 4096 (the test fails long before).
//
// One build measures several configurations in turn: clear() starts a new set of statistics (the
// calibration is kept), report(out, name) prints the current set under its name.
#include <cstdint>

#ifndef LASH_FW_ICOUNT_SHIFT
#define LASH_FW_ICOUNT_SHIFT 10
#endif

namespace lash_fw_cost {

constexpr std::uint32_t kTickNs = 40;  // SysTick at the 25 MHz processor clock of qemu's mps2-an386
constexpr std::uint32_t kPaintWords = 1024;
constexpr std::uint32_t kPattern = 0xC0FFEE5Au;

inline volatile std::uint32_t& reg(std::uint32_t a) { return *reinterpret_cast<volatile std::uint32_t*>(a); }
inline volatile std::uint32_t& syst_csr() { return reg(0xE000E010u); }
inline volatile std::uint32_t& syst_rvr() { return reg(0xE000E014u); }
inline volatile std::uint32_t& syst_cvr() { return reg(0xE000E018u); }

struct Stats {
  std::uint32_t samples = 0, min = 0xFFFFFFFFu, max = 0, sum = 0, worst_sample = 0;
  std::uint32_t max_running = 0;  ///< worst over the samples after the first (the first initialises)
  std::uint32_t stack_max = 0, overhead_ticks = 0, calibration = 0, calibration_ticks = 0;
  std::uint32_t t0 = 0;
  std::uint32_t* paint_low = nullptr;
  bool started = false;
};
inline Stats g_stats;

/// Start the statistics of a new configuration; the timer and its calibration stay.
inline void clear() {
  Stats fresh;
  fresh.overhead_ticks = g_stats.overhead_ticks;
  fresh.calibration = g_stats.calibration;
  fresh.calibration_ticks = g_stats.calibration_ticks;
  fresh.started = g_stats.started;
  g_stats = fresh;
}

__attribute__((always_inline)) inline std::uint32_t stack_pointer() {
  std::uint32_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

/// Instructions in `ticks` SysTick ticks (see the header comment), rounded to nearest.
inline std::uint32_t instructions(std::uint32_t ticks) {
  return (ticks * kTickNs + (1u << (LASH_FW_ICOUNT_SHIFT - 1))) >> LASH_FW_ICOUNT_SHIFT;
}
inline std::uint32_t elapsed(std::uint32_t from, std::uint32_t to) { return (from - to) & 0x00FFFFFFu; }  // down-counter

/// SysTick's current value, read by one `ldr` (the instruction whose I/O access samples the clock).
__attribute__((always_inline)) inline std::uint32_t now() {
  std::uint32_t v;
  asm volatile("ldr %0, [%1]" : "=r"(v) : "r"(0xE000E018u) : "memory");
  return v;
}

inline void start_timer() {
  syst_rvr() = 0x00FFFFFFu;
  syst_cvr() = 0u;
  syst_csr() = 0x5u;  // ENABLE | CLKSOURCE = processor clock, no interrupt
  // Two back-to-back reads (one instruction apart: the cost of a read, subtracted from every count),
  // then two reads around exactly 1000 nops, which must count 1000.
  std::uint32_t a, b;
  // Let the counter leave its start value first (it reloads from 0 to RVR on the first tick).
  asm volatile(".rept 100\n\tnop\n\t.endr" ::: "memory");
  asm volatile("ldr %0, [%2]\n\tldr %1, [%2]" : "=&r"(a), "=&r"(b) : "r"(0xE000E018u) : "memory");
  g_stats.overhead_ticks = elapsed(a, b);
  asm volatile("ldr %0, [%2]\n\t.rept 1000\n\tnop\n\t.endr\n\tldr %1, [%2]" : "=&r"(a), "=&r"(b) : "r"(0xE000E018u)
               : "memory");
  g_stats.calibration_ticks = elapsed(a, b);
  g_stats.calibration = instructions(g_stats.calibration_ticks - g_stats.overhead_ticks);
  g_stats.started = true;
}

__attribute__((always_inline)) inline void begin() {
  if (!g_stats.started) start_timer();
  // Paint the 4 KiB below the stack pointer (this loop runs in the caller's frame, in registers).
  std::uint32_t* top = reinterpret_cast<std::uint32_t*>(stack_pointer() & ~3u);
  g_stats.paint_low = top - kPaintWords;
  for (std::uint32_t* p = g_stats.paint_low; p < top; ++p) *p = kPattern;
  g_stats.t0 = now();
}

__attribute__((always_inline)) inline void end(std::uint32_t sp_at_call) {
  const std::uint32_t t1 = now();
  const std::uint32_t n = instructions(elapsed(g_stats.t0, t1) - g_stats.overhead_ticks);
  std::uint32_t* p = g_stats.paint_low;
  while (p < reinterpret_cast<std::uint32_t*>(sp_at_call) && *p == kPattern) ++p;
  const std::uint32_t used = sp_at_call - reinterpret_cast<std::uint32_t>(p);
  if (used > g_stats.stack_max) g_stats.stack_max = used;
  if (n < g_stats.min) g_stats.min = n;
  if (n > g_stats.max) g_stats.max = n;
  if (g_stats.samples > 0 && n > g_stats.max_running) {
    g_stats.max_running = n;
    g_stats.worst_sample = g_stats.samples;
  }
  g_stats.sum += n;
  ++g_stats.samples;
}

/// "lash-fw-cost config=<name> samples=N insn_min=.. insn_max=.. insn_max_running=.. insn_mean=..
/// worst_sample=.. stack_max=.. calibration=1000": insn_max over every step since clear(),
/// insn_max_running over the steps after the first (worst_sample is where that one happened).
template <class Out>
void report(Out out, const char* name) {
  char buf[256];
  int n = 0;
  auto put = [&](const char* s) {
    while (*s && n < 255) buf[n++] = *s++;
  };
  auto num = [&](std::uint32_t v) {
    char t[12];
    int k = 0;
    do {
      t[k++] = static_cast<char>('0' + static_cast<int>(v % 10u));
      v /= 10u;
    } while (v != 0u);
    while (k > 0 && n < 255) buf[n++] = t[--k];
  };
  const Stats& s = g_stats;
  put("lash-fw-cost config=");
  put(name);
  put(" samples=");
  num(s.samples);
  put(" insn_min=");
  num(s.min);
  put(" insn_max=");
  num(s.max);
  put(" insn_max_running=");
  num(s.max_running);
  put(" insn_mean=");
  num(s.samples ? (s.sum + s.samples / 2u) / s.samples : 0u);
  put(" worst_sample=");
  num(s.worst_sample);
  put(" stack_max=");
  num(s.stack_max);
  put(" calibration=");
  num(s.calibration);
  put(" ticks=");
  num(s.overhead_ticks);
  put("/");
  num(s.calibration_ticks);
  put(" icount_shift=");
  num(LASH_FW_ICOUNT_SHIFT);
  put("\n");
  buf[n] = 0;
  out(buf);
}

}  // namespace lash_fw_cost
