#include "interrupt_cleanup.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace torsion::app {
namespace {

// Fixed slots, so the handler touches no allocator: only atomics, unlink, kill and raise, which
// are async-signal-safe. A slot is free (0), being filled (1) or holds a path (2).
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
char paths[kSlots][kPathBytes];
std::atomic<int> state[kSlots];
std::atomic<pid_t> child{0};

extern "C" void OnTerminatingSignal(int signal_number) {
  const pid_t pid = child.load();
  if (pid > 0) ::kill(-pid, SIGTERM);  // its process group: the shell and gnuplot
  for (int i = 0; i < kSlots; ++i)
    if (state[i].load() == 2) ::unlink(paths[i]);
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

}  // namespace

void RemoveTemporariesOnSignal() {
  ::signal(SIGINT, OnTerminatingSignal);
  ::signal(SIGTERM, OnTerminatingSignal);
}

TemporaryFile::TemporaryFile(const std::string& path) : slot_(-1) {
  if (path.size() >= kPathBytes) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!state[i].compare_exchange_strong(expected, 1)) continue;
    std::memcpy(paths[i], path.c_str(), path.size() + 1);
    state[i].store(2);
    slot_ = i;
    return;
  }
}

TemporaryFile::~TemporaryFile() {
  if (slot_ >= 0) state[slot_].store(0);
}

void SetChildProcess(pid_t pid) { child.store(pid); }

}  // namespace torsion::app
