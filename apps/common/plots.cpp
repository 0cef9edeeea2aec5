#include "plots.hpp"

#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "app_support.hpp"

namespace torsion::app {
namespace {

namespace fs = std::filesystem;

struct Plot {
  std::string dir, name;
};

void Draw(const Plot& plot) {
  const std::string part = plot.name + ".png.part";
  const std::string command = "cd '" + plot.dir + "' && gnuplot -e \"outfile='" + part + "'\" '" +
                              plot.name + ".gp' > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::cerr << "warning: could not render " << plot.name << ".png in " << plot.dir
              << " (is gnuplot installed?); the data files are written\n";
    std::error_code ignored;
    fs::remove(fs::path(plot.dir) / part, ignored);
    return;
  }
  fs::rename(fs::path(plot.dir) / part, fs::path(plot.dir) / (plot.name + ".png"));
}

// One worker thread, started with the first plot; it drains the queue before the program ends.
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
      Plot plot;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
        if (queue_.empty()) return;  // stopped, and nothing left to draw
        plot = std::move(queue_.front());
        queue_.pop_front();
        busy_ = true;
      }
      Draw(plot);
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

}  // namespace torsion::app
