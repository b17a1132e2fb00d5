// Cleaning up the temporaries of an interrupted run (lash/io/interrupt.hpp).
#include "lash/io/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

namespace lash::io {

namespace {

// state: 0 free, 1 being filled or emptied, 2 recorded.
struct Slot {
  std::atomic<int> state{0};
  std::atomic<unsigned> order{0};
  TrackedKind kind = TrackedKind::temporary_file;
  char path[kMaxTrackedPath] = {};
};

Slot g_slots[kMaxTrackedOutputs];
std::atomic<unsigned> g_order{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<unsigned>::is_always_lock_free,
              "the signal handler reads these atomics");

extern "C" void lash_remove_outputs_handler(int sig) {
  const int saved = errno;
  for (auto& s : g_slots)
    if (s.state.load() == 2 && s.kind == TrackedKind::temporary_file) ::unlink(s.path);
  // Folders deepest first: the one created last is removed first.
  unsigned below = ~0u;
  for (;;) {
    Slot* next = nullptr;
    unsigned best = 0;
    for (auto& s : g_slots) {
      if (s.state.load() != 2 || s.kind != TrackedKind::created_directory) continue;
      const unsigned o = s.order.load();
      if (o < below && (next == nullptr || o > best)) {
        next = &s;
        best = o;
      }
    }
    if (next == nullptr) break;
    ::rmdir(next->path);  // fails, harmlessly, when the folder holds files
    below = best;
  }
  errno = saved;
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void remove_outputs_on_signal() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = lash_remove_outputs_handler;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, sig);  // one cleanup at a time
  sa.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old;
    // A signal the caller chose to ignore (nohup, a background job) stays ignored.
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &sa, nullptr);
  }
  std::signal(SIGXFSZ, SIG_IGN);
}

int track_output(const std::filesystem::path& path, TrackedKind kind) {
  const std::string& p = path.native();
  if (p.size() + 1 > kMaxTrackedPath) return -1;
  for (std::size_t i = 0; i < kMaxTrackedOutputs; ++i) {
    int expected = 0;
    if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_slots[i].path, p.c_str(), p.size() + 1);
    g_slots[i].kind = kind;
    g_slots[i].order.store(g_order.fetch_add(1) + 1);
    g_slots[i].state.store(2);
    return static_cast<int>(i);
  }
  return -1;
}

void untrack_output(int handle) noexcept {
  if (handle < 0 || static_cast<std::size_t>(handle) >= kMaxTrackedOutputs) return;
  g_slots[handle].state.store(1);
  g_slots[handle].path[0] = '\0';
  g_slots[handle].state.store(0);
}

std::size_t tracked_output_count() noexcept {
  std::size_t n = 0;
  for (const auto& s : g_slots) n += s.state.load() == 2 ? 1 : 0;
  return n;
}

}  // namespace lash::io
