#pragma once
// Running independent simulations on a few threads: body(i) for every i in [0, n).
//
// The calling thread is one of the workers; indices are handed out one at a time from an atomic
// counter. Each index must write only its own slot of the caller's output, so the results do not
// depend on the number of threads or on the order in which the indices run. An exception thrown by
// body(i) is kept and, once every index has run, the one of the lowest failing index is rethrown.
// Not for the real-time path (it starts threads).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace lash::sim {

/// The thread count to use for `requested` (0 = one per hardware thread, at least 1).
inline unsigned worker_count(unsigned requested) noexcept {
  if (requested > 0) return requested;
  const unsigned h = std::thread::hardware_concurrency();
  return h == 0 ? 1u : h;
}

template <class Body>
void parallel_for(std::size_t n, unsigned threads, const Body& body) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
      try {
        body(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t workers = std::min<std::size_t>(std::max(1u, threads), std::max<std::size_t>(n, 1));
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < workers; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace lash::sim
