// torsion-gsa: global sensitivity indices of every objective for every design parameter
// (paper section 3, Figure 2) by M-DRM (eq. 11) or Sobol/Saltelli sampling.
// Command-line contract: docs/guide/programs.md ("torsion-gsa"), every flag in
// docs/reference/cli.md. Its results are written by gsa/.
#include <iostream>
#include <optional>

#include "app_support.hpp"
#include "gsa_outputs.hpp"
#include "interrupt_cleanup.hpp"
#include "mpi_session.hpp"
#include "register_plugins.hpp"
#include "torsion/evaluator_problem.hpp"
#include "torsion/study.hpp"

using namespace torsion;

int main(int argc, char** argv) {
  const app::MpiSession mpi(&argc, &argv);  // `mpirun -n N`: every rank evaluates a share
  app::RemoveTemporariesOnSignal();
  CLI::App cli{"torsion-gsa: global sensitivity indices of a model's objectives"};
  app::ModelOptions model_options;
  model_options.AddTo(cli);
  std::string method, out;
  std::optional<int> threads;
  GivenOptions given;  // over the model's study.sensitivity
  bool json = false;
  cli.add_option("--method", method, "mdrm | sobol (default: the model's study.sensitivity.method)")
      ->check(CLI::Validator(
          [](const std::string& name) {
            try {
              CheckMethodName("--method", name, Plugins().SensitivityNames());
              return std::string();
            } catch (const UsageError& e) {
              return e.message();  // CLI11 puts the flag in front
            }
          },
          "METHOD"));
  app::AddStudyFlags<SensitivityOptions>(cli, given, "sensitivity");
  cli.add_option("--threads", threads, "Evaluation threads (default: all cores)");
  cli.add_option("--out", out, "Results folder (default: results/<model>/<scenario>)");
  cli.add_flag("--json", json, "Print JSON on stdout and nothing else");
  return app::Main(cli, argc, argv, [&]() {
    const Analysis setup = app::LoadAnalysis(model_options);
    setup.Require(AnalysisNeeds::Evaluation(), "torsion-gsa");
    CheckStudy(*setup.model, Plugins(), {});
    if (!json) app::PrintWarnings(*setup.model);
    SensitivityOptions o = ResolveSensitivityOptions(*setup.model, given, Spelling::kFlag,
                                                     threads.value_or(app::DefaultThreads()));
    o.ranks = mpi.distributor();
    const std::string name = method.empty() ? setup.model->spec().study.sensitivity.method : method;

    gsa::GsaRun run{&setup, model_options.sets, name, o, {}};
    const Evaluator evaluator = setup.MakeEvaluator();
    std::vector<int> all;
    for (int m = 0; m < evaluator.objective_count(); ++m) all.push_back(m);
    // Sensitivity is around the design given (nominal + --set), not the model's nominal.
    const EvaluatorProblem centred(evaluator, all, setup.Design());
    run.result = Plugins().MakeSensitivity(name)->Analyze(centred, o);
    const SensitivityResult& r = run.result;
    for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";

    const gsa::Json record = gsa::RunRecord(run);
    const std::string dir =
        out.empty() ? app::ResultsDir(*setup.model) + "/" + app::ScenarioLabel(setup.scenario)
                    : out;
    gsa::WriteGsaFiles(run, record, dir);
    gsa::PrintGsa(run, record, json);
    if (!json) std::cerr << "wrote " << dir << "/gsa_" << name << ".json, .csv, .png\n";
    return r.failed_evaluations > 0 ? 1 : 0;
  });
}
