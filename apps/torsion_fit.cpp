// torsion-fit: the values of some design parameters fitted to measured order responses, with
// their standard errors, correlations and 95% intervals, and the fitted model.
// Command-line contract: docs/guide/programs.md ("torsion-fit"), every flag in
// docs/reference/cli.md. Its results are written by fit/.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <optional>

#include "app_support.hpp"
#include "fit_outputs.hpp"
#include "fit_setup.hpp"
#include "interrupt_cleanup.hpp"
#include "torsion/calibration.hpp"
#include "torsion/study.hpp"

using namespace torsion;

int main(int argc, char** argv) {
  app::RemoveTemporariesOnSignal();
  CLI::App cli{"torsion-fit: fit design parameters of a model to measured order responses"};
  app::ModelOptions model_options;
  cli.add_option("MODEL", model_options.model_path, "Model file (YAML)")->required();
  cli.add_option("--scenario", model_options.scenario,
                 "Scenario of the model (default: its first)");
  cli.add_option("--set", model_options.sets,
                 "Override a parameter: NAME=VALUE (repeatable); a fitted one starts there");
  std::vector<std::string> data;
  std::string fit, loss, out;
  std::optional<int> threads;
  std::optional<double> time_rpm;
  GivenOptions given;  // over the model's study.fit
  cli.add_option("--data", data,
                 "Measured order responses, CSV: speed_rpm,signal,order,amplitude[,phase][,sigma] "
                 "(repeatable; default: the model's study.fit.data)");
  cli.add_option("--time", time_rpm,
                 "The data are a time history at this engine speed [rpm]: CSV time_s,SIGNAL,… "
                 "against the model's from zero relative state (coupling laws included)")
      ->check(app::FiniteNumber())
      ->check(app::Within(1e-3, 1e6));
  cli.add_option("--fit", fit,
                 "Design parameters to fit, comma-separated (default: the model's "
                 "study.fit.parameters)");
  cli.add_option("--loss", loss,
                 "Robust loss: none | huber:δ | cauchy:δ, δ in standard deviations (default: "
                 "the model's study.fit.loss, else none)");
  app::AddStudyFlags<FitOptions>(cli, given, "fit");
  cli.add_option("--threads", threads, "Starts run in parallel (default: all cores)");
  cli.add_option("--out", out, "Results folder (default: results/<model>/<scenario>)");
  return app::Main(cli, argc, argv, [&]() {
    const Analysis setup = app::LoadAnalysis(model_options);
    setup.Require({true, true, false, false}, "torsion-fit");
    app::PrintWarnings(*setup.model);
    const Model& model = *setup.model;
    fit::FitRun run;
    run.setup = &setup;
    run.fitted = fit::FittedParameters(model, fit, "--fit");
    std::vector<std::string> set;
    for (const auto& [name, value] : app::ParseSets(model_options.sets)) set.push_back(name);
    fit::CheckStarts(model, setup.parameters, run.fitted, set, "--set");
    run.options =
        ResolveFitOptions(model, given, Spelling::kFlag, threads.value_or(app::DefaultThreads()));
    if (!loss.empty()) fit::ApplyLoss(loss, "--loss", run.options);
    fit::ReadFitData(model, setup.parameters, fit::DataFiles(model, data, "--data"), time_rpm,
                     "--data", run);
    const std::string dir =
        out.empty() ? app::ResultsDir(model) + "/" + app::ScenarioLabel(setup.scenario) : out;
    app::ClaimResultsFolder(dir, model);
    // A fit of coupling-law orbits runs for minutes: a line per start that ends.
    const auto began = std::chrono::steady_clock::now();
    fit::RunFit(run, [&](int ended, int starts, double best_cost) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      std::cerr << "\rtorsion-fit: " << ended << "/" << starts << " starts, " << std::fixed
                << std::setprecision(1) << s << " s, ~" << s / ended * (starts - ended)
                << " s left, best cost " << std::defaultfloat << std::setprecision(6) << best_cost
                << "   " << std::flush;
    });
    std::cerr << "\n";
    fit::WriteFitFiles(run, dir);
    fit::PrintFit(run);
    std::cerr << "wrote " << dir << "/fit.json, fit.csv, fitted.yaml and the plots\n";
    return run.result.converged ? 0 : 1;
  });
}
