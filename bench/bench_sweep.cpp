// Sweep throughput (docs/sweep.md, "Throughput"): paper-experiment samples per hour.
//   sweep/sample/<setting>       one sample (baseline + compensated run, metrics, status) by
//                                lash::sweep::run_sample(), on one thread; CPU time per sample
//   sweep/pool/<setting>/threads:N  run_sweep() of 400 samples into a fresh database with N threads
//                                (what `lash sweep` does: pool, single writer, transactions); wall time
// Settings: the shipped scenarios/sweeps/paper-experiment-robustness.toml (auto integrator, rows
// every 10 ms for the metrics, +-30 % on six plant parameters) as `robust`, and the same with rows only
// at t = 0 and at the end (simulation.decimation = duration / dt) as `rows:end`.
// Counters: samples_per_hour (sample/: 3600 / CPU time per sample x 2, the two cores of the target
// machine; pool/: measured, all threads together), and the fraction of samples that were ok.
// Target: >= 4 million samples per hour on 2 cores.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "bench_common.hpp"
#include "lash/sweep/database.hpp"
#include "lash/sweep/definition.hpp"
#include "lash/sweep/runner.hpp"
#include "lash/sweep/sample.hpp"

namespace {

namespace fs = std::filesystem;

lash::sweep::SweepDefinition robustness(bool rows_end) {
  lash::sweep::SweepDefinition def =
      lash::sweep::load_sweep(fs::path(LASH_SCENARIO_DIR) / "sweeps" / "paper-experiment-robustness.toml");
  if (rows_end)
    for (auto& o : def.fixed)
      if (o.key == "simulation.decimation") o.value = "200000";  // 20 s / 1e-4 s: rows at 0 and at the end
  return def;
}

void sample(benchmark::State& st, bool rows_end) {
  const lash::sweep::SweepDefinition def = robustness(rows_end);
  std::uint64_t i = 0, ok = 0;
  for (auto _ : st) {
    const lash::sweep::SampleResult r = lash::sweep::run_sample(def, i++ % def.samples);
    ok += r.status == lash::sweep::SampleStatus::ok;
    benchmark::DoNotOptimize(r);
  }
  st.counters["samples_per_hour_2_cores"] =
      benchmark::Counter(2.0 * 3600.0 * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["ok_fraction"] = static_cast<double>(ok) / static_cast<double>(i);
}

void pool(benchmark::State& st, bool rows_end) {
  lash::sweep::SweepDefinition def = robustness(rows_end);
  def.samples = 400;
  const fs::path db = fs::temp_directory_path() / ("lash_bench_sweep_" + std::to_string(::getpid()) + ".db");
  std::uint64_t done = 0;
  for (auto _ : st) {
    st.PauseTiming();
    for (const char* ext : {"", "-wal", "-shm"}) fs::remove(db.string() + ext);
    lash::sweep::SweepDatabase d = lash::sweep::SweepDatabase::open(db, def);
    st.ResumeTiming();
    lash::sweep::RunOptions o;
    o.threads = static_cast<unsigned>(st.range(0));
    done += lash::sweep::run_sweep(def, d, o).this_run;
  }
  for (const char* ext : {"", "-wal", "-shm"}) fs::remove(db.string() + ext);
  st.counters["samples_per_hour"] = benchmark::Counter(3600.0 * static_cast<double>(done), benchmark::Counter::kIsRate);
}

const int registered = [] {
  for (bool rows_end : {false, true}) {
    const std::string setting = rows_end ? "rows:end" : "robust";
    benchmark::RegisterBenchmark(("sweep/sample/" + setting).c_str(), [rows_end](benchmark::State& st) { sample(st, rows_end); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(1.0);
    benchmark::RegisterBenchmark(("sweep/pool/" + setting).c_str(), [rows_end](benchmark::State& st) { pool(st, rows_end); })
        ->Arg(1)
        ->Arg(2)
        ->ArgName("threads")
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1)
        ->Repetitions(2);
  }
  return 0;
}();

}  // namespace
