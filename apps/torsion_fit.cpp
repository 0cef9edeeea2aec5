// torsion-fit: the values of some design parameters fitted to measured order responses, with
// their standard errors, correlations and 95% intervals, and the fitted model.
// Command-line contract: README.md ("torsion-fit"). Its results are written by fit/.
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app_support.hpp"
#include "fit_outputs.hpp"
#include "interrupt_cleanup.hpp"
#include "torsion/calibration.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/study.hpp"

using namespace torsion;

namespace {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

// --loss none | huber:δ | cauchy:δ over the model's study.fit.loss.
void ApplyLoss(const std::string& text, FitOptions& options) {
  const std::string expected =
      "expected none, huber:δ or cauchy:δ (δ > 0, in standard "
      "deviations), found '" +
      text + "'";
  if (text == "none") {
    options.loss = FitOptions::Loss::kNone;
    return;
  }
  const auto colon = text.find(':');
  const auto loss = Parse<FitOptions::Loss>(text.substr(0, colon));
  const auto scale =
      colon == std::string::npos ? std::nullopt : ParseNumberText(text.substr(colon + 1));
  if (!loss || *loss == FitOptions::Loss::kNone || !scale || !(*scale > 0))
    throw UsageError("--loss", expected);
  options.loss = *loss;
  options.loss_scale = *scale;
}

// The fitted parameters: --fit, else study.fit.parameters; each a design parameter, once.
std::vector<int> FittedParameters(const Model& model, const std::string& flag) {
  const auto& spec = model.spec().study.fit;
  const std::vector<std::string> names = flag.empty() ? spec.parameters : SplitList(flag);
  if (names.empty())
    throw UsageError("--fit",
                     "name the parameters to fit (--fit k_ps,c_ps or the model's "
                     "study.fit.parameters)");
  std::vector<int> out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int index = model.FindParameter(names[i]);
    std::string problem;
    if (index < 0)
      problem =
          "unknown parameter '" + names[i] + "'" + DidYouMean(names[i], model.design_space().names);
    else if (index >= model.design_space().size())
      problem = "'" + names[i] +
                "' is a fixed parameter: a fitted one needs bounds (move it "
                "under `design:`)";
    else if (std::find(out.begin(), out.end(), index) != out.end())
      problem = "'" + names[i] + "' is named twice";
    if (!problem.empty()) {
      if (flag.empty()) throw ModelError(spec.parameter_marks[i], "study.fit.parameters", problem);
      throw UsageError("--fit", problem);
    }
    out.push_back(index);
  }
  // A scenario's value for a fitted parameter would override the fitted nominal again.
  for (const auto& scenario : model.spec().scenarios)
    for (const auto& value : scenario.values)
      for (int index : out)
        if (value.name == model.parameter_names()[index])
          throw UsageError("--fit", "scenario '" + scenario.name + "' sets '" + value.name +
                                        "': a fitted parameter must be one no scenario sets");
  return out;
}

// --data files, else study.fit.data (relative to the model file).
std::vector<std::string> DataFiles(const Model& model, const std::vector<std::string>& flag) {
  if (!flag.empty()) return flag;
  std::vector<std::string> out;
  const std::filesystem::path folder = std::filesystem::path(model.spec().file).parent_path();
  for (const std::string& file : model.spec().study.fit.data)
    out.push_back(std::filesystem::path(file).is_absolute() ? file : (folder / file).string());
  if (out.empty())
    throw UsageError("--data",
                     "give the measured order responses (--data FILE.csv or the "
                     "model's study.fit.data)");
  return out;
}

}  // namespace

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
  GivenOptions given;  // over the model's study.fit
  cli.add_option("--data", data,
                 "Measured order responses, CSV: speed_rpm,signal,order,amplitude[,phase][,sigma] "
                 "(repeatable; default: the model's study.fit.data)");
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
    run.fitted = FittedParameters(model, fit);
    run.options =
        ResolveFitOptions(model, given, Spelling::kFlag, threads.value_or(app::DefaultThreads()));
    if (!loss.empty()) ApplyLoss(loss, run.options);
    if (model.physics() != NetworkPhysics::kLinear)
      throw UsageError("MODEL", "'" + model.name() +
                                    "' has coupling laws: fits of their order responses (the "
                                    "Fourier coefficients of periodic orbits) are not computed "
                                    "yet; linear models only");
    run.data_files = DataFiles(model, data);
    for (const std::string& file : run.data_files) {
      const auto points = ReadOrderData(file, model, setup.parameters, run.points);
      run.points.insert(run.points.end(), points.begin(), points.end());
    }
    const std::string dir =
        out.empty() ? app::ResultsDir(model) + "/" + app::ScenarioLabel(setup.scenario) : out;
    app::ClaimResultsFolder(dir, model);
    run.result = FitOrderResponses(model, setup.parameters, run.fitted, run.points, run.options);
    fit::WriteFitFiles(run, dir);
    fit::PrintFit(run);
    std::cerr << "wrote " << dir << "/fit.json, fit.csv, fitted.yaml and the plots\n";
    return run.result.converged ? 0 : 1;
  });
}
