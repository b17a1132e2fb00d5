#pragma once
// Running the missing samples of a sweep on a thread pool and storing them (lash/sweep/database.hpp).
//
// Worker threads take chunks of pending indices from a shared WorkQueue and hand back results; the
// calling thread is the only one that writes to the database: it commits what has arrived every
// `commit_interval` seconds (one transaction per batch) and reports progress. Results do not depend
// on the number of threads (sample i depends on (seed, i) only, lash/sweep/sampling.hpp).
//
// The same WorkQueue serves the MPI driver (other ranks take chunks from it and deliver their
// results into it, with rank 0 the only writer): run_sweep()'s `poll` hook is called from the writer
// loop and returns true while work handed outside the local pool is still out.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

#include "lash/sweep/database.hpp"
#include "lash/sweep/definition.hpp"
#include "lash/sweep/sample.hpp"

namespace lash::sweep {

/// Pending indices handed out in chunks, and the results that came back (thread-safe).
class WorkQueue {
 public:
  explicit WorkQueue(std::vector<std::uint64_t> pending) : pending_(std::move(pending)) {}
  /// Up to n indices not handed out yet (empty when none is left).
  std::vector<std::uint64_t> take(std::size_t n);
  /// Store computed results (wakes the writer).
  void deliver(std::vector<SampleResult>&& results);
  /// The results delivered since the last call; waits up to `timeout_s` for one to arrive.
  std::vector<SampleResult> drain(double timeout_s);
  std::size_t size() const noexcept { return pending_.size(); }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<std::uint64_t> pending_;
  std::size_t next_ = 0;
  std::vector<SampleResult> done_;
};

struct Progress {
  std::uint64_t total = 0;       ///< samples of the sweep
  std::uint64_t stored = 0;      ///< rows in the database now
  std::uint64_t this_run = 0;    ///< rows stored by this run
  std::uint64_t to_do = 0;       ///< rows that were missing when this run started
  std::uint64_t failed = 0;      ///< of this run: diverged or error
  double elapsed_s = 0.0;        ///< since this run started
  bool finished = false;         ///< every sample of the sweep is stored (false after a stop)
};

struct RunOptions {
  unsigned threads = 0;          ///< worker threads; 0 = std::thread::hardware_concurrency()
  std::size_t chunk = 4;         ///< indices per take()
  double commit_interval = 0.5;  ///< [s] between transactions
  std::function<void(const Progress&)> progress;  ///< called after every commit (from the writer)
  std::function<bool()> poll;    ///< see above; empty: no outside work
  /// Called from the writer loop (about every 50 ms); once it returns true no more samples are handed
  /// out, the workers finish the chunks they hold, those results are stored, and run_sweep() returns
  /// with finished = false (run it again to continue). Empty: run to the end. Not for the MPI driver.
  std::function<bool()> stop;
};

/// Compute and store every sample of `def` missing from `db`; returns the final progress.
Progress run_sweep(const SweepDefinition& def, SweepDatabase& db, const RunOptions& options);

/// The same with the queue given (the MPI driver shares it with other ranks).
Progress run_sweep(const SweepDefinition& def, SweepDatabase& db, WorkQueue& queue, std::uint64_t already_stored,
                   const RunOptions& options);

}  // namespace lash::sweep
