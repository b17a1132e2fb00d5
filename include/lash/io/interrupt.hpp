#pragma once
// What happens to the outputs of a run that is interrupted (SIGINT, SIGTERM, SIGHUP).
//
// Every temporary file the atomic writers of lash/io/output.hpp create (`<name>.tmp.<pid>`, the
// writability probe) and every folder prepare_output_dir() creates is recorded, while it exists, in a
// fixed table (no allocation). remove_outputs_on_signal() installs a handler for SIGINT, SIGTERM and
// SIGHUP that unlinks the recorded temporaries, removes the recorded folders that are still empty
// (deepest first; rmdir never removes a folder with files), then restores the default action and
// raises the signal again, so the process ends *by* that signal (a shell reports status 128 + signal:
// 130 for SIGINT, 143 for SIGTERM). Only unlink, rmdir, signal and raise are called in the handler
// (async-signal-safe). Files already renamed into place are complete; no file is ever left half-written.
//
// It also ignores SIGXFSZ, so a write beyond a file-size limit (ulimit -f, a quota) fails with EFBIG
// and is reported as an output failure (OutputError, exit status 3) instead of killing the process.
//
// The table holds kMaxTrackedOutputs entries; a path longer than kMaxTrackedPath bytes or beyond the
// table is written as usual but not cleaned on a signal. The library itself never installs handlers:
// the CLI (apps/lash/main.cpp) calls remove_outputs_on_signal() once at start.
#include <cstddef>
#include <filesystem>

namespace lash::io {

inline constexpr std::size_t kMaxTrackedOutputs = 64;
inline constexpr std::size_t kMaxTrackedPath = 1024;

/// Install the handlers described above (idempotent).
void remove_outputs_on_signal();

/// The kind of a tracked path.
enum class TrackedKind { temporary_file, created_directory };

/// Record `path` until untrack_output(); returns a handle (-1 when not recorded: table full or path
/// too long). Used by the writers of lash/io/output.hpp; thread-safe and lock-free.
int track_output(const std::filesystem::path& path, TrackedKind kind);
/// Forget a handle of track_output() (a negative handle is ignored).
void untrack_output(int handle) noexcept;

/// Number of paths currently recorded (for tests).
std::size_t tracked_output_count() noexcept;

}  // namespace lash::io
