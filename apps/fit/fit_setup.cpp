#include "fit_setup.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "torsion/calibration.hpp"
#include "torsion/enum_names.hpp"

namespace torsion::fit {
namespace {

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

void ApplyLoss(const std::string& text, const std::string& key, FitOptions& options) {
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
    throw UsageError(key, expected);
  options.loss = *loss;
  options.loss_scale = *scale;
}

std::vector<int> FittedParameters(const Model& model, const std::string& list,
                                  const std::string& key) {
  const auto& spec = model.spec().study.fit;
  const std::vector<std::string> names = list.empty() ? spec.parameters : SplitList(list);
  if (names.empty())
    throw UsageError(key, "name the parameters to fit (" + key +
                              " k_ps,c_ps or the model's study.fit.parameters)");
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
      if (list.empty()) throw ModelError(spec.parameter_marks[i], "study.fit.parameters", problem);
      throw UsageError(key, problem);
    }
    out.push_back(index);
  }
  // A scenario's value for a fitted parameter would override the fitted nominal again.
  for (const auto& scenario : model.spec().scenarios)
    for (const auto& value : scenario.values)
      for (int index : out)
        if (value.name == model.parameter_names()[index])
          throw UsageError(key, "scenario '" + scenario.name + "' sets '" + value.name +
                                    "': a fitted parameter must be one no scenario sets");
  return out;
}

std::vector<std::string> DataFiles(const Model& model, const std::vector<std::string>& files,
                                   const std::string& key) {
  if (!files.empty()) return files;
  std::vector<std::string> out;
  const std::filesystem::path folder = std::filesystem::path(model.spec().file).parent_path();
  for (const std::string& file : model.spec().study.fit.data)
    out.push_back(std::filesystem::path(file).is_absolute() ? file : (folder / file).string());
  if (out.empty())
    throw UsageError(key, "give the measured order responses (" + key +
                              " FILE.csv or the model's study.fit.data)");
  return out;
}

std::vector<OrderPoint> ReadData(const Model& model, const std::vector<double>& params,
                                 const std::vector<std::string>& files) {
  std::vector<OrderPoint> points;
  for (const std::string& file : files) {
    const auto more = ReadOrderData(file, model, params, points);
    points.insert(points.end(), more.begin(), more.end());
  }
  return points;
}

void ReadFitData(const Model& model, const std::vector<double>& params,
                 const std::vector<std::string>& files, std::optional<double> time_rpm,
                 const std::string& key, FitRun& run) {
  run.data_files = files;
  run.time_rpm = time_rpm;
  if (!time_rpm) {
    run.points = ReadData(model, params, files);
    return;
  }
  if (files.size() != 1)
    throw UsageError(
        key, "a time history fit takes one data file (" + std::to_string(files.size()) + " given)");
  run.time_data = ReadTimeData(files[0], model);
}

void RunFit(FitRun& run) {
  const Analysis& setup = *run.setup;
  run.result = run.time_rpm ? FitTimeHistory(*setup.model, setup.parameters, run.fitted,
                                             run.time_data, *run.time_rpm, run.options)
                            : FitOrderResponses(*setup.model, setup.parameters, run.fitted,
                                                run.points, run.options);
}

}  // namespace torsion::fit
