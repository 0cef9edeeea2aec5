// torsion-opt: the model's weight–vibration Pareto study (paper Problem WV-PO, eq. 16) for each
// scenario — NSGA-II search, gradient refinement of the front — with results, plots and, for
// several models at once, a comparison like the paper's Figure 3 and Tables 1–2.
// Command-line contract: docs/guide/programs.md ("torsion-opt"), every flag in
// docs/reference/cli.md. The jobs live in opt/: planning and the folder guard (study_plan), one
// study (study_run), its results (study_outputs), the comparison.
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>

#include "app_support.hpp"
#include "comparison.hpp"
#include "mpi_session.hpp"
#include "study_outputs.hpp"
#include "study_plan.hpp"
#include "study_run.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/model_io.hpp"

namespace {

using namespace torsion;
using namespace torsion::opt;

// Set by SIGINT/SIGTERM; the search stops after the current generation.
std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  const app::MpiSession mpi(&argc, &argv);  // `mpirun -n N`: every rank evaluates a share
  CLI::App cli{"torsion-opt: weight–vibration Pareto optimization of torsional network models"};
  OptOptions o;
  std::optional<int> threads;
  cli.add_option("MODEL", o.models, "Model file(s) (YAML)")->required();
  cli.add_option("--scenario", o.scenario, "A scenario of the model(s), or all (default)");
  cli.add_option("--out", o.out, "Results folder (default: results/<model>, results/comparison)");
  app::AddStudyFlags<ParetoOptions>(cli, o.search, "pareto");
  cli.add_option("--protocol", o.overrides.protocol, "transient | steady (default: the model's)")
      ->check(CLI::IsMember(Names<Protocol::Kind>()));
  cli.add_option("--set", o.overrides.sets,
                 "Override a fixed parameter: NAME=VALUE (repeatable; scenarios' values too)");
  cli.add_option("--speeds", o.overrides.speeds,
                 "Speed grid FROM:TO:POINTS [rpm] (default: the model's)");
  cli.add_option("--threads", threads, "Evaluation threads (default: all cores)");
  cli.add_flag("--no-refine", o.no_refine, "Skip the refinement of the front (study.refine)");
  cli.add_flag("--quiet", o.quiet, "No progress on stderr");
  cli.add_flag("--resume", o.resume, "Continue from the checkpoints in the results folders");
  cli.add_flag("--force", o.force, "Overwrite results of another model or other settings");
  cli.add_option("--checkpoint-every", o.checkpoint_every_s,
                 "At most one checkpoint per this many seconds; 0: after every generation "
                 "(default 1)")
      ->check(app::Within(0.0, 86400.0));
  cli.add_option("--time-rpm", o.time_rpm, "Engine speed of the time-history plot (time.png)")
      ->check(app::Within(1.0, 1e5));
  return app::Main(cli, argc, argv, [&]() {
    o.threads = threads.value_or(app::DefaultThreads());
    o.ranks = mpi.distributor();
    // Load, plan and check everything before any result is written.
    std::vector<std::shared_ptr<const Model>> models;
    for (const auto& path : o.models) {
      models.push_back(LoadStudyModel(path, o.overrides));
      app::PrintWarnings(*models.back());
    }
    const Plan plan = PlanStudies(o, models);
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<StudyResult> results;
    for (const auto& study : plan.studies) {
      results.push_back(RunStudy(o, models[study.model], study, g_stop));
      WriteStudyOutputs(results.back(), o);
      if (results.back().interrupted) {
        std::cerr << "interrupted: the partial front and the checkpoint are in " << study.dir
                  << "; continue with --resume\n";
        return 130;
      }
      const bool last_of_scenario =
          &study == &plan.studies.back() || (&study + 1)->scenario != study.scenario;
      if (models.size() > 1 && last_of_scenario) {
        const std::vector<StudyResult> same(
            results.end() - static_cast<std::ptrdiff_t>(models.size()), results.end());
        WriteComparison(same, ComparisonDir(o, study.scenario), study.scenario);
      }
    }
    std::cerr << "done in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
              << " s\n";
    return 0;
  });
}
