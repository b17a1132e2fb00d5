// The thread pool and the single database writer of a sweep (lash/sweep/runner.hpp).
#include "lash/sweep/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

namespace lash::sweep {

std::vector<std::uint64_t> WorkQueue::take(std::size_t n) {
  std::lock_guard<std::mutex> lock(m_);
  const std::size_t k = std::min(n, pending_.size() - next_);
  std::vector<std::uint64_t> out(pending_.begin() + static_cast<std::ptrdiff_t>(next_),
                                 pending_.begin() + static_cast<std::ptrdiff_t>(next_ + k));
  next_ += k;
  return out;
}

void WorkQueue::deliver(std::vector<SampleResult>&& results) {
  {
    std::lock_guard<std::mutex> lock(m_);
    for (auto& r : results) done_.push_back(std::move(r));
  }
  cv_.notify_one();
}

std::vector<SampleResult> WorkQueue::drain(double timeout_s) {
  std::unique_lock<std::mutex> lock(m_);
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [this] { return !done_.empty(); });
  std::vector<SampleResult> out;
  out.swap(done_);
  return out;
}

Progress run_sweep(const SweepDefinition& def, SweepDatabase& db, const RunOptions& options) {
  const std::uint64_t stored = db.count();
  WorkQueue queue(db.missing(def.samples));
  return run_sweep(def, db, queue, stored, options);
}

Progress run_sweep(const SweepDefinition& def, SweepDatabase& db, WorkQueue& queue, std::uint64_t already_stored,
                   const RunOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  Progress pr;
  pr.total = def.samples;
  pr.stored = already_stored;
  pr.to_do = queue.size();

  unsigned n_threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  std::atomic<unsigned> running{n_threads};
  std::exception_ptr failure;
  std::mutex failure_m;
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < n_threads; ++t) {
    pool.emplace_back([&] {
      try {
        for (;;) {
          const std::vector<std::uint64_t> chunk = queue.take(std::max<std::size_t>(1, options.chunk));
          if (chunk.empty()) break;
          std::vector<SampleResult> results;
          results.reserve(chunk.size());
          for (std::uint64_t i : chunk) results.push_back(run_sample(def, i));
          queue.deliver(std::move(results));
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_m);
        if (!failure) failure = std::current_exception();
      }
      --running;
      queue.deliver({});
    });
  }

  // The writer: the only thread that touches the database.
  std::vector<SampleResult> batch;
  auto last_commit = clock::now();
  auto commit = [&](bool report) {
    std::sort(batch.begin(), batch.end(), [](const SampleResult& a, const SampleResult& b) { return a.index < b.index; });
    db.insert(batch);
    for (const auto& r : batch)
      if (r.status != SampleStatus::ok) ++pr.failed;
    pr.this_run += batch.size();
    pr.stored += batch.size();
    batch.clear();
    last_commit = clock::now();
    pr.elapsed_s = std::chrono::duration<double>(last_commit - t0).count();
    if (report && options.progress) options.progress(pr);
  };
  bool stopped = false;
  try {
    for (;;) {
      if (!stopped && options.stop && options.stop()) {
        stopped = true;
        while (!queue.take(1 << 20).empty()) {  // hand out nothing more
        }
      }
      const bool outside = options.poll ? options.poll() : false;
      for (auto& r : queue.drain(options.poll ? 0.001 : 0.05)) batch.push_back(std::move(r));
      const bool done = running.load() == 0 && !outside;
      if (done) {
        for (auto& r : queue.drain(0.0)) batch.push_back(std::move(r));
        break;
      }
      if (std::chrono::duration<double>(clock::now() - last_commit).count() >= options.commit_interval) commit(true);
    }
    commit(false);
  } catch (...) {
    // Stop the workers (nothing more is handed out) before the error leaves.
    while (!queue.take(1 << 20).empty()) {
    }
    for (auto& th : pool) th.join();
    throw;
  }
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  pr.finished = !stopped;
  pr.elapsed_s = std::chrono::duration<double>(clock::now() - t0).count();
  if (options.progress) options.progress(pr);
  return pr;
}

}  // namespace lash::sweep
