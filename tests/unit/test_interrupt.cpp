// The cleanup of an interrupted run (lash/io/interrupt.hpp): the table of tracked paths, and the signal
// handler run for real in a child process (fork): it removes the tracked temporaries and the empty
// folders the run created, keeps a folder that holds a file, and ends the process by the signal.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lash/io/interrupt.hpp"
#include "lash/io/output.hpp"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "_" + std::to_string(static_cast<long>(::getpid())));
  fs::remove_all(d);
  return d;
}

TEST(Interrupt, TableTracksAndForgetsAndIsBounded) {
  const std::size_t before = lash::io::tracked_output_count();
  const int h = lash::io::track_output("/tmp/x.tmp.1", lash::io::TrackedKind::temporary_file);
  ASSERT_GE(h, 0);
  EXPECT_EQ(lash::io::tracked_output_count(), before + 1);
  lash::io::untrack_output(h);
  EXPECT_EQ(lash::io::tracked_output_count(), before);
  lash::io::untrack_output(-1);  // ignored
  // Too long a path is not recorded.
  EXPECT_EQ(lash::io::track_output(std::string(lash::io::kMaxTrackedPath, 'a'), lash::io::TrackedKind::temporary_file), -1);
  // A full table refuses more, and works again once emptied.
  std::vector<int> hs;
  for (;;) {
    const int k = lash::io::track_output("/tmp/y", lash::io::TrackedKind::temporary_file);
    if (k < 0) break;
    hs.push_back(k);
  }
  EXPECT_EQ(lash::io::tracked_output_count(), lash::io::kMaxTrackedOutputs);
  for (int k : hs) lash::io::untrack_output(k);
  EXPECT_EQ(lash::io::tracked_output_count(), before);
}

TEST(Interrupt, WritersLeaveNothingTrackedAfterSuccess) {
  const fs::path d = fresh_dir("lash_interrupt_writers");
  const std::size_t before = lash::io::tracked_output_count();
  lash::io::prepare_output_dir(d / "a" / "b");
  const std::size_t dirs = lash::io::tracked_output_count() - before;
  EXPECT_EQ(dirs, 3u);  // d, d/a, d/a/b: created by this call
  lash::io::write_file_atomic(d / "a" / "b" / "f.txt", "hello\n");
  lash::io::write_files_atomic({{d / "g.txt", "1"}, {d / "h.txt", "2"}});
  EXPECT_EQ(lash::io::tracked_output_count() - before, dirs);  // the temporaries are forgotten
  fs::remove_all(d);
}

// In a child: create folders and a temporary through the writers' tracking, then raise `sig`.
void child_interrupted(const fs::path& d, int sig) {
  lash::io::remove_outputs_on_signal();
  lash::io::prepare_output_dir(d / "empty" / "deeper");
  lash::io::prepare_output_dir(d / "kept");
  { std::ofstream(d / "kept" / "done.csv") << "t\n0\n"; }
  const fs::path tmp = d / "kept" / "part.csv.tmp.1";
  lash::io::track_output(tmp, lash::io::TrackedKind::temporary_file);
  { std::ofstream(tmp) << "t\n0\n1"; }  // half-written
  std::raise(sig);
  std::_Exit(99);  // not reached: the handler ends the process by the signal
}

TEST(Interrupt, HandlerRemovesTemporariesAndEmptyNewFoldersThenDiesBySignal) {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    const fs::path d = fresh_dir("lash_interrupt_child");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) child_interrupted(d, sig);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "signal " << sig << " status " << status;
    EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_FALSE(fs::exists(d / "kept" / "part.csv.tmp.1")) << sig;
    EXPECT_FALSE(fs::exists(d / "empty")) << sig;   // created by the run, left empty: removed
    EXPECT_TRUE(fs::exists(d / "kept" / "done.csv")) << sig;  // a complete file stays, and its folder
    fs::remove_all(d);
  }
}

}  // namespace
