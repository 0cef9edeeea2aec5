#include "analysis_keywords.hpp"

#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"

namespace torsion::python {

Analysis Resolve(std::shared_ptr<const Model> model, const AnalysisKeywords& keywords) {
  AnalysisRequest request;
  request.scenario = keywords.scenario;
  request.set.assign(keywords.set.begin(), keywords.set.end());
  if (keywords.protocol) {
    request.protocol = Parse<Protocol::Kind>(*keywords.protocol);
    if (!request.protocol)
      throw UsageError("protocol", "expected " + NameList<Protocol::Kind>() + ", found '" +
                                       *keywords.protocol + "'");
  }
  request.duration_s = keywords.duration;
  if (keywords.speeds) {
    SpeedGrid grid;
    std::tie(grid.from_rpm, grid.to_rpm, grid.points) = *keywords.speeds;
    request.speeds = grid;
  }
  const auto method = Parse<TransientMethod>(keywords.solver);
  if (!method)
    throw UsageError(
        "solver", "expected " + NameList<TransientMethod>() + ", found '" + keywords.solver + "'");
  request.method = *method;
  request.tolerance = keywords.tolerance;
  return ResolveAnalysis(std::move(model), request,
                         {"set", "duration", "speeds", "solver", "tolerance"});
}

}  // namespace torsion::python
