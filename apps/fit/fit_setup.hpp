// What a fit takes from its caller (torsion-fit's flags, Model.fit's keywords) and from the
// model's study.fit, checked before any work; `key` is the flag or keyword errors name.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fit_record.hpp"
#include "torsion/model.hpp"
#include "torsion/order_data.hpp"
#include "torsion/study_options.hpp"
#include "torsion/time_data.hpp"

namespace torsion::fit {

// The fitted parameters: `list` (comma-separated), else study.fit.parameters; each a design
// parameter, named once, that no scenario sets.
std::vector<int> FittedParameters(const Model& model, const std::string& list,
                                  const std::string& key);
// A fitted parameter given a start outside its bounds (`set`: the names --set gave) is refused
// with a UsageError naming `key` and it, not clipped onto the bound.
void CheckStarts(const Model& model, const std::vector<double>& params,
                 const std::vector<int>& fitted, const std::vector<std::string>& set,
                 const std::string& key);
// `files`, else study.fit.data (relative to the model file).
std::vector<std::string> DataFiles(const Model& model, const std::vector<std::string>& files,
                                   const std::string& key);
// none | huber:δ | cauchy:δ over the model's study.fit.loss.
void ApplyLoss(const std::string& text, const std::string& key, FitOptions& options);
// The fit of run's data (FitOrderResponses or FitTimeHistory) into run.result; `progress` as
// each start ends.
void RunFit(FitRun& run, const FitProgress& progress = {});
// The data of a fit: order responses from every file (a row repeating another file's is
// refused), or with `time_rpm` the time history of one file. `key` names the data.
void ReadFitData(const Model& model, const std::vector<double>& params,
                 const std::vector<std::string>& files, std::optional<double> time_rpm,
                 const std::string& key, FitRun& run);
// Every file's rows; a row repeating another file's is refused.
std::vector<OrderPoint> ReadData(const Model& model, const std::vector<double>& params,
                                 const std::vector<std::string>& files);

}  // namespace torsion::fit
