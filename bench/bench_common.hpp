#pragma once
// Shared helpers of the lash benchmarks: the two paper scenarios and a per-call latency recorder.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "lash/io/scenario.hpp"
#include "lash/sim/scenario.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#define LASH_BENCH_TSC 1
#endif

namespace lash::bench {

/// The shipped scenario file (scenarios/<name>.toml), compensated controller.
inline sim::Scenario paper_scenario(const std::string& name) {
  sim::Scenario sc = io::load_scenario(std::filesystem::path(LASH_SCENARIO_DIR) / (name + ".toml"));
  sc.controller.mode = ControllerMode::compensated;
  return sc;
}
inline sim::Scenario paper_experiment() { return paper_scenario("paper-experiment"); }
inline sim::Scenario paper_simulation() { return paper_scenario("paper-simulation"); }

/// Reads every cache line of `x` (outside a timed region): a control loop steps on a measurement its
/// driver has just written, so the input is in L1, not wherever the replay array put it.
template <typename X>
inline void touch(const X& x) noexcept {
  const volatile unsigned char* p = reinterpret_cast<const volatile unsigned char*>(&x);
  unsigned char sink = 0;
  for (std::size_t o = 0; o < sizeof(X); o += 64) sink = static_cast<unsigned char>(sink ^ p[o]);
  sink = static_cast<unsigned char>(sink ^ p[sizeof(X) - 1]);
  benchmark::DoNotOptimize(sink);
}

/// Cycle counter (invariant TSC on x86, steady_clock elsewhere) and its calibration to ns.
inline std::uint64_t ticks() noexcept {
#ifdef LASH_BENCH_TSC
  _mm_lfence();
  const std::uint64_t t = __rdtsc();
  _mm_lfence();
  return t;
#else
  return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

inline double ns_per_tick() {
  static const double v = [] {
#ifdef LASH_BENCH_TSC
    const auto c0 = std::chrono::steady_clock::now();
    const std::uint64_t t0 = ticks();
    while (std::chrono::steady_clock::now() - c0 < std::chrono::milliseconds(50)) {
    }
    const auto c1 = std::chrono::steady_clock::now();
    const std::uint64_t t1 = ticks();
    return std::chrono::duration<double, std::nano>(c1 - c0).count() / static_cast<double>(t1 - t0);
#else
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::duration(1)).count();
#endif
  }();
  return v;
}

/// Median cost of an empty timed region [ticks] (subtracted from every sample).
inline double timer_overhead_ticks() {
  static const double v = [] {
    std::vector<std::uint64_t> d(20001);
    for (auto& x : d) {
      const std::uint64_t a = ticks();
      const std::uint64_t b = ticks();
      x = b - a;
    }
    std::nth_element(d.begin(), d.begin() + 10000, d.end());
    return static_cast<double>(d[10000]);
  }();
  return v;
}

/// Sub-quantum median of a call's cost. The TSC of this kind of VM advances in steps of ~10 ns, so a
/// single-call reading is quantised to 10 ns and its median jumps a whole step when the true cost
/// crosses a step boundary. Here each timed block is kBlock consecutive calls, each one separated from
/// the next by an lfence (so every call starts on an idle pipeline, as a single timed call does), and
/// the per-call cost is (block - empty block) / kBlock: resolution ~1.25 ns. The median over blocks
/// estimates the median call (the blocks average out the quantisation, not the tail: p99 and max stay
/// single-call figures).
class BlockMedian {
 public:
  static constexpr int kBlock = 8;
  explicit BlockMedian(std::size_t blocks) : d_(blocks) {}
  std::size_t capacity() const noexcept { return d_.size(); }
  /// Median cost of an empty block (kBlock fenced no-ops) [ticks].
  static double empty_block_ticks() {
    static const double v = [] {
      std::vector<std::uint64_t> d(20001);
      for (auto& x : d) {
        const std::uint64_t a = ticks();
        for (int j = 0; j < kBlock; ++j) {
          benchmark::ClobberMemory();
#ifdef LASH_BENCH_TSC
          _mm_lfence();
#endif
        }
        x = ticks() - a;
      }
      std::nth_element(d.begin(), d.begin() + 10000, d.end());
      return static_cast<double>(d[10000]);
    }();
    return v;
  }
  /// Counter `median_ns` (per call) over the first n blocks, and `block_calls`.
  void report(benchmark::State& st, std::size_t n) {
    n = std::min(n, d_.size());
    if (n == 0) return;
    std::vector<std::uint64_t> v(d_.begin(), d_.begin() + static_cast<std::ptrdiff_t>(n));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2), v.end());
    const double per_call = (static_cast<double>(v[n / 2]) - empty_block_ticks()) / kBlock;
    st.counters["median_ns"] = std::max(0.0, per_call * ns_per_tick());
    st.counters["block_calls"] = static_cast<double>(n * kBlock);
  }
  /// One lfence between the calls of a block.
  static void fence() noexcept {
#ifdef LASH_BENCH_TSC
    _mm_lfence();
#endif
  }
  /// Fills every block: prepare(j) before the block for its j-th call (e.g. touch its input, outside
  /// the timed region), then kBlock fenced calls call().
  template <typename Prepare, typename Call>
  void measure(Prepare&& prepare, Call&& call) {
    for (std::size_t b = 0; b < d_.size(); ++b) {
      for (int j = 0; j < kBlock; ++j) prepare(j);
      const std::uint64_t t0 = ticks();
      for (int j = 0; j < kBlock; ++j) {
        call();
        fence();
      }
      d_[b] = ticks() - t0;
    }
  }

 private:
  std::vector<std::uint64_t> d_;
};

/// Per-call durations of one benchmark repetition, preallocated before the timed loop.
class LatencyRecorder {
 public:
  explicit LatencyRecorder(std::size_t capacity) : d_(capacity) {}
  std::size_t capacity() const noexcept { return d_.size(); }
  void put(std::size_t i, std::uint64_t dt) noexcept { d_[i] = dt; }

  /// median_1call_ns, p99_ns, p999_ns, max_ns over the first n samples, timer overhead removed (the
  /// median of single calls is quantised to the TSC step; BlockMedian gives the resolved median_ns).
  void report(benchmark::State& st, std::size_t n) {
    n = std::min(n, d_.size());
    if (n == 0) return;
    const double k = ns_per_tick(), over = timer_overhead_ticks();
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = std::max(0.0, (static_cast<double>(d_[i]) - over) * k);
    std::sort(v.begin(), v.end());
    auto q = [&](double p) { return v[std::min(n - 1, static_cast<std::size_t>(p * static_cast<double>(n - 1) + 0.5))]; };
    st.counters["median_1call_ns"] = q(0.5);
    st.counters["p99_ns"] = q(0.99);
    st.counters["p999_ns"] = q(0.999);
    st.counters["max_ns"] = v.back();
    st.counters["timer_overhead_ns"] = over * k;
  }

 private:
  std::vector<std::uint64_t> d_;
};

}  // namespace lash::bench
