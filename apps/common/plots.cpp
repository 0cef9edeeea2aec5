#include "plots.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "interrupt_cleanup.hpp"

extern char** environ;  // for posix_spawn

#include "app_support.hpp"

namespace torsion::app {
namespace {

namespace fs = std::filesystem;

struct Plot {
  std::string dir, name;
};

std::string Quoted(const std::string& text) { return "'" + text + "'"; }

// Runs `command` by the shell in a process group of its own, which a SIGINT or SIGTERM of ours
// stops (interrupt_cleanup.hpp), with the plots' PNG temporaries registered meanwhile; true if
// it succeeded. (Not std::system: it ignores SIGINT in the whole program while the child runs.)
bool RunInItsOwnGroup(const std::string& command, const std::vector<Plot>& plots) {
  std::vector<std::unique_ptr<TemporaryFile>> parts;
  for (const Plot& plot : plots)
    parts.push_back(std::make_unique<TemporaryFile>(
        (fs::absolute(plot.dir) / (plot.name + ".png.part")).string()));
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  const char* argv[] = {"sh", "-c", command.c_str(), nullptr};
  pid_t pid = 0;
  const int spawned =
      posix_spawn(&pid, "/bin/sh", nullptr, &attributes, const_cast<char* const*>(argv), environ);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) return false;
  SetChildProcess(pid);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  SetChildProcess(0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Renders the plots with one gnuplot process (its start costs as much as a plot), each script
// from its own folder and with gnuplot's settings reset in between. Returns false if gnuplot
// failed; then no PNG of the batch is renamed into place.
bool DrawTogether(const std::vector<Plot>& plots) {
  std::string command = "gnuplot";
  for (const Plot& plot : plots) {
    const std::string dir = fs::absolute(plot.dir).string();
    command += " -e \"reset; cd " + Quoted(dir) + "; outfile=" + Quoted(plot.name + ".png.part") +
               "\" " + Quoted(dir + "/" + plot.name + ".gp");
  }
  command += " > /dev/null 2>&1";
  const bool drawn = RunInItsOwnGroup(command, plots);
  for (const Plot& plot : plots) {
    const fs::path part = fs::path(plot.dir) / (plot.name + ".png.part");
    std::error_code ignored;
    if (drawn)
      fs::rename(part, fs::path(plot.dir) / (plot.name + ".png"), ignored);
    else
      fs::remove(part, ignored);
  }
  return drawn;
}

// A batch at once; if it fails, each plot alone, so the warning names the one that failed.
void Draw(const std::vector<Plot>& plots) {
  if (plots.size() > 1 && DrawTogether(plots)) return;
  for (const Plot& plot : plots)
    if (!DrawTogether({plot}))
      std::cerr << "warning: could not render " << plot.name << ".png in " << plot.dir
                << " (is gnuplot installed?); the data files are written\n";
}

// One worker thread, started with the first plot; it draws what is queued in batches and drains
// the queue before the program ends.
class PlotWorker {
 public:
  static PlotWorker& Get() {
    static PlotWorker worker;
    return worker;
  }

  void Push(Plot plot) {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(plot));
    if (!thread_.joinable()) thread_ = std::thread([this] { Loop(); });
    wake_.notify_one();
  }

  void Wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] { return queue_.empty() && !busy_; });
  }

  ~PlotWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_one();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void Loop() {
    for (;;) {
      std::vector<Plot> batch;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
        if (queue_.empty()) return;  // stopped, and nothing left to draw
        batch.assign(queue_.begin(), queue_.end());
        queue_.clear();
        busy_ = true;
      }
      Draw(batch);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        busy_ = false;
      }
      idle_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<Plot> queue_;
  bool busy_ = false, stop_ = false;
  std::thread thread_;
};

}  // namespace

void RenderPlot(const std::string& dir, const std::string& name, const std::string& body) {
  if (!WritesResults()) return;
  std::ostringstream script;
  script << "# Rendered by libtorsion; edit and run `gnuplot " << name << ".gp` to restyle.\n"
         << "set terminal pngcairo size 1100,680 enhanced font 'Sans,12'\n"
         << "if (!exists('outfile')) outfile = '" << name << ".png'\n"
         << "set output outfile\n"
         << "set datafile separator ','\n"
         << "set grid\n"
         << "set key outside right top\n"
         << body;
  WriteFileAtomic((fs::path(dir) / (name + ".gp")).string(), script.str());
  PlotWorker::Get().Push(Plot{dir, name});
}

void WaitForPlots() { PlotWorker::Get().Wait(); }

std::string CurveColour(int k) {
  static const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                        "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                        "#bcbd22", "#7f7f7f", "#1f3f8f", "#006d2c"};
  return std::string("lc rgb '") + colours[k % 12] + "'";
}

}  // namespace torsion::app
