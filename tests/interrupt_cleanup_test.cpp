// SIGINT or SIGTERM leaves no half-written file: the temporaries a program has registered are
// removed and it ends as the signal would (each case in a child process of its own).
#include "interrupt_cleanup.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

// In a child: installs the handler, creates `temporary` (registered) and `finished` (not), then
// raises `signal_number`. Returns how the child ended.
int SignalWhileWriting(const fs::path& temporary, const fs::path& finished, int signal_number) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    torsion::app::RemoveTemporariesOnSignal();
    std::ofstream(finished) << "whole\n";
    const torsion::app::TemporaryFile registered(temporary.string());
    std::ofstream(temporary) << "half";
    if (!fs::exists(temporary) || !fs::exists(finished)) ::_exit(3);  // nothing to test
    ::raise(signal_number);
    ::_exit(0);  // not reached: the signal ends the child
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(InterruptCleanup, ASignalRemovesTheTemporariesAndKeepsWhatFinished) {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    const torsion::testing::TempDir tmp{"torsion_interrupt"};
    fs::create_directories(tmp.path);
    const fs::path temporary = tmp.path / "plot.png.part", finished = tmp.path / "sweep.csv";
    const int status = SignalWhileWriting(temporary, finished, signal_number);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << signal_number;
    EXPECT_FALSE(fs::exists(temporary)) << signal_number;
    EXPECT_TRUE(fs::exists(finished)) << signal_number;
  }
}

// A temporary no longer registered (renamed into place, say) is not the handler's to remove.
TEST(InterruptCleanup, AReleasedTemporaryIsLeftAlone) {
  const torsion::testing::TempDir tmp{"torsion_interrupt"};
  fs::create_directories(tmp.path);
  const fs::path kept = tmp.path / "result.csv";
  const pid_t pid = ::fork();
  if (pid == 0) {
    torsion::app::RemoveTemporariesOnSignal();
    { const torsion::app::TemporaryFile registered(kept.string()); }
    std::ofstream(kept) << "whole\n";
    ::raise(SIGTERM);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_TRUE(fs::exists(kept));
}

}  // namespace
