#include "torsion/study.hpp"

#include "torsion/error.hpp"

namespace torsion {
namespace {

void CheckMethod(const std::string& key, const std::string& name, const SourceMark& mark,
                 const std::vector<std::string>& known, const std::string& file) {
  for (const auto& k : known)
    if (k == name) return;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  // A default method (no key in the file) missing from the program is not the file's fault,
  // but it still stops the study before any work.
  throw ModelError(mark.line > 0 ? mark : SourceMark{file, 0, 0}, key,
                   "unknown method '" + name + "'" + DidYouMean(name, known) + "; known: " + list);
}

}  // namespace

void CheckStudy(const Model& model, const PluginRegistry& plugins, StudySteps steps) {
  const StudySpec& study = model.spec().study;
  const std::string& file = model.spec().file;
  CheckMethod("study.pareto.method", study.pareto.method, study.pareto.method_mark,
              plugins.ParetoNames(), file);
  CheckMethod("study.refine.method", study.refine.method, study.refine.method_mark,
              plugins.RefinerNames(), file);
  CheckMethod("study.sensitivity.method", study.sensitivity.method, study.sensitivity.method_mark,
              plugins.SensitivityNames(), file);
  if (!steps.pareto) return;
  const auto& names = study.pareto.objectives;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int m = model.FindObjective(names[i]);
    // Names the file gives are checked when the model compiles, at their entry; only the
    // default pair (F1, F2) can be missing here, and it has no place in the file.
    if (m < 0)
      throw ModelError(SourceMark{file, 0, 0}, "study.pareto.objectives",
                       "the model has no objective '" + names[i] +
                           "' to optimize; name the objectives in study.pareto");
    const int constraint = study.refine.options.constraint;
    if (!steps.refine || static_cast<int>(i) != constraint) continue;
    const std::string why = model.WhyNotLinear(m);
    if (why.empty()) continue;
    const ObjectiveSpec& spec = model.spec().objectives[m];
    throw ModelError(spec.mark, "objectives." + names[i],
                     "the refinement keeps the study's objective " + std::to_string(i + 1) +
                         " on levels a·x = S, so it must be linear in the design, but " + why +
                         "; refine without it (study.refine.enabled: false, or torsion-opt "
                         "--no-refine)");
  }
}

}  // namespace torsion
