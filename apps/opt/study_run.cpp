#include "study_run.hpp"

#include <iomanip>
#include <iostream>
#include <optional>

#include "app_support.hpp"
#include "mpi_session.hpp"
#include "register_plugins.hpp"
#include "torsion/evaluator_problem.hpp"
#include "torsion/pareto.hpp"
#include "torsion/study.hpp"

namespace torsion::opt {

double StudyResult::Seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

StudyResult RunStudy(const OptOptions& o, const std::shared_ptr<const Model>& model,
                     const PlannedStudy& plan, const std::atomic<bool>& stop) {
  StudyResult r;
  r.start = std::chrono::steady_clock::now();
  r.processes_at_start = app::DistributionSnapshot(o.ranks);
  r.model = model;
  r.model_path = o.models[plan.model];
  r.plan = &plan;
  r.scenario = app::ScenarioLabel(plan.scenario);
  r.parameters = model->ScenarioParameters(plan.scenario);
  r.design_names = model->design_space().names;
  for (const auto& obj : model->objectives()) r.objective_names.push_back(obj.name);
  r.search_objectives = SearchObjectives(*model);

  const Evaluator evaluator(model, r.parameters, model->protocol(), model->speeds());
  const EvaluatorProblem problem(evaluator, r.search_objectives);
  const ParetoOptions& options = plan.options;

  const std::string label = model->name() + " " + app::ScenarioLabel(r.scenario);
  ParetoHooks hooks;
  hooks.progress = [&](const GenerationReport& g) {
    if (o.quiet) return;
    // The initial population (generation 0) costs as much as a generation.
    const double per_gen = g.seconds / (g.generation + 1);
    std::cerr << "\r" << label << ": generation " << g.generation << "/" << options.generations
              << ", " << g.evaluations << " evaluations, hypervolume " << std::setprecision(5)
              << g.hypervolume << ", best " << r.objective_names[r.search_objectives[0]] << " "
              << std::setprecision(5) << g.best_first << ", " << std::setprecision(2) << std::fixed
              << g.seconds << " s, ~" << per_gen * (options.generations - g.generation)
              << " s left   " << std::defaultfloat << std::setprecision(6) << std::flush;
  };
  // Across MPI ranks the stop is collective: every rank stops after the same generation.
  const auto stopped = [&stop, ranks = o.ranks] {
    return ranks ? ranks->Any(stop.load()) : stop.load();
  };
  hooks.stop = stopped;
  hooks.resume = plan.resume ? &*plan.resume : nullptr;
  // A checkpoint costs a JSON document and an fsync: write one at most every
  // --checkpoint-every seconds, and always for the last generation and when stopped. A resumed
  // run repeats the generations after the checkpoint and ends bit-identical all the same.
  using Clock = std::chrono::steady_clock;
  std::optional<Clock::time_point> last_write;
  int last_generation = -1;
  hooks.checkpoint = [&](const ParetoState& state) {
    const auto now = Clock::now();
    const bool due = !last_write ||
                     now - *last_write >= std::chrono::duration<double>(o.checkpoint_every_s) ||
                     state.generation == options.generations || stop.load();
    if (!due || state.generation == last_generation) return;
    app::WriteFileAtomic(
        plan.dir + "/checkpoint.json",
        Json{{"fingerprint", plan.fingerprint}, {"state", StateToJson(state)}}.dump() + "\n");
    last_write = now;
    last_generation = state.generation;
  };
  if (plan.resume && !o.quiet)
    std::cerr << label << ": resuming after generation " << plan.resume->generation << "\n";
  // The refinement's hooks: the points not begun stay as searched when stopped, and the
  // search's progress line goes on for the points (a costly model refines for minutes).
  RefineOptions ro = ResolveRefineOptions(*model, o.threads);
  ro.ranks = o.ranks;
  ro.stop = [&stop] { return stop.load(); };
  bool shown = false;
  ro.progress = [&](int done, int total) {
    if (o.quiet) return;
    shown = true;
    const double seconds = r.Seconds() - r.search_s;
    std::cerr << "\r" << label << ": refining, " << done << "/" << total << " points, "
              << std::setprecision(2) << std::fixed << seconds << " s, ~"
              << seconds / done * (total - done) << " s left   " << std::defaultfloat
              << std::setprecision(6) << std::flush;
  };
  const auto searched = [&](const ParetoResult& search) {
    if (!o.quiet) std::cerr << "\n";
    r.search_s = r.Seconds();
    r.hypervolume_search = FrontHypervolume(search.front, options.reference);
  };
  ParetoStudyResult study =
      RunParetoStudy(Plugins(), *model, problem, options, hooks, ro, plan.refine, searched);
  if (shown) std::cerr << "\n";
  r.search = std::move(study.search);
  r.refined = study.refined;
  r.refinement = std::move(study.refinement);
  std::vector<ParetoPoint> front = std::move(study.front);
  r.interrupted = r.search.interrupted || stopped();
  r.refine_s = r.Seconds() - r.search_s;
  r.hypervolume_refined = FrontHypervolume(front, options.reference);
  if (!o.quiet && r.refined)
    std::cerr << label << ": refinement improved " << r.refinement.improved << " of "
              << r.search.front.size() << " points and added " << r.refinement.added
              << ", hypervolume " << std::setprecision(7) << r.hypervolume_search << " → "
              << r.hypervolume_refined << " (+" << std::setprecision(3)
              << 100 * (r.hypervolume_refined / r.hypervolume_search - 1) << "%), " << r.refine_s
              << " s\n"
              << std::setprecision(6);

  // Every objective of the model at each front point, for the table and for re-evaluation.
  std::vector<double> designs;
  for (const auto& p : front) designs.insert(designs.end(), p.x.begin(), p.x.end());
  std::vector<double> all;
  evaluator.EvaluateBatch(designs, all, o.threads);
  const int m = evaluator.objective_count();
  for (std::size_t i = 0; i < front.size(); ++i)
    front[i].f.assign(all.begin() + i * m, all.begin() + (i + 1) * m);
  r.front = front;
  const int first = r.search_objectives[0];
  for (std::size_t i = 0; i < front.size(); ++i)
    if (front[i].f[first] < front[r.best_f1].f[first]) r.best_f1 = static_cast<int>(i);
  return r;
}

}  // namespace torsion::opt
