#include "fit_setup.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "torsion/calibration.hpp"
#include "torsion/enum_names.hpp"

namespace torsion::fit {
namespace {

// "a,b" → {a, b}; an empty item (a comma too many: "a,", "a,,b") is refused, not dropped.
std::vector<std::string> SplitList(const std::string& text, const std::string& key) {
  std::vector<std::string> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    out.push_back(text.substr(start, comma - start));
    if (out.back().empty())
      throw UsageError(key, "an empty name in '" + text + "': a comma too many?");
    if (comma == text.size()) return out;
    start = comma + 1;
  }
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
  const std::vector<std::string> names = list.empty() ? spec.parameters : SplitList(list, key);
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

void CheckStarts(const Model& model, const std::vector<double>& params,
                 const std::vector<int>& fitted, const std::vector<std::string>& set,
                 const std::string& key) {
  const DesignSpace& design = model.design_space();
  for (int i : fitted)
    if (std::find(set.begin(), set.end(), design.names[i]) != set.end() &&
        !(params[i] >= design.lower[i] && params[i] <= design.upper[i]))
      throw UsageError(key + " " + design.names[i],
                       ShortestText(params[i]) + " lies outside the bounds [" +
                           ShortestText(design.lower[i]) + ", " + ShortestText(design.upper[i]) +
                           "] of a fitted parameter: its fit would start clipped onto a bound");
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

namespace {

// Data a fit cannot learn from, refused at the file: fewer measured values than unknowns, or a
// signal measured as exactly 0 (order data) or constant (a time history) everywhere — a dead
// sensor, whose fit would "converge" onto whatever makes the response vanish.
void CheckOrderData(const Model& model, const std::vector<OrderPoint>& points, int fitted) {
  int values = 0;
  for (const OrderPoint& p : points) values += p.has_phase ? 2 : 1;
  if (values <= fitted)
    throw ModelError(points.back().mark, "",
                     std::to_string(values) + " measured value(s) (amplitudes and phases) for " +
                         std::to_string(fitted) +
                         " fitted parameter(s): a fit needs more measured values than unknowns");
  std::map<int, const OrderPoint*> live, first;
  for (const OrderPoint& p : points) {
    first.emplace(p.signal, &p);
    if (p.amplitude != 0) live.emplace(p.signal, &p);
  }
  for (const auto& [signal, p] : first)
    if (!live.count(signal))
      throw ModelError(p->mark, "amplitude",
                       "every amplitude of " + model.signal_names()[signal] +
                           " is 0: a dead sensor? (a measured response is never exactly 0)");
}

void CheckTimeData(const Model& model, const TimeData& data, int fitted) {
  const std::size_t values = data.signals.size() * data.time_s.size();
  if (values <= static_cast<std::size_t>(fitted))
    throw ModelError({data.file, 0, 0}, "",
                     std::to_string(values) + " measured values for " + std::to_string(fitted) +
                         " fitted parameter(s): a fit needs more measured values than unknowns");
  for (std::size_t s = 0; s < data.signals.size(); ++s) {
    const auto [low, high] = std::minmax_element(data.values[s].begin(), data.values[s].end());
    if (*low == *high)
      throw ModelError({data.file, 0, 0}, model.signal_names()[data.signals[s]],
                       "the column is " + ShortestText(*low) +
                           " at every time: a dead sensor? (it holds nothing to fit)");
  }
}

}  // namespace

void ReadFitData(const Model& model, const std::vector<double>& params,
                 const std::vector<std::string>& files, std::optional<double> time_rpm,
                 const std::string& key, FitRun& run) {
  run.data_files = files;
  run.time_rpm = time_rpm;
  const int fitted = static_cast<int>(run.fitted.size());
  if (!time_rpm) {
    run.points = ReadData(model, params, files);
    CheckOrderData(model, run.points, fitted);
    return;
  }
  if (files.size() != 1)
    throw UsageError(
        key, "a time history fit takes one data file (" + std::to_string(files.size()) + " given)");
  run.time_data = ReadTimeData(files[0], model);
  CheckTimeData(model, run.time_data, fitted);
}

void RunFit(FitRun& run, const FitProgress& progress) {
  const Analysis& setup = *run.setup;
  run.result = run.time_rpm ? FitTimeHistory(*setup.model, setup.parameters, run.fitted,
                                             run.time_data, *run.time_rpm, run.options, progress)
                            : FitOrderResponses(*setup.model, setup.parameters, run.fitted,
                                                run.points, run.options, progress);
}

}  // namespace torsion::fit
