// The study layer: what a study (a Pareto search and its refinement, a sensitivity analysis)
// takes from a model file, checked before any work against the plugins the program has and the
// model's objectives, so a misspelt method fails at its key instead of after the whole search.
#pragma once

#include "torsion/model.hpp"
#include "torsion/plugin.hpp"

namespace torsion {

// The steps a program will run of a model's study.
struct StudySteps {
  bool pareto = false;  // a Pareto search: its objectives must exist
  bool refine = false;  // the refinement of its front: the constraint must be linear
};

// Throws ModelError at the key's file:line:col: a study.*.method that `plugins` does not
// register (every method of the file, whichever steps run; with the known names and a
// did-you-mean), a Pareto objective the model lacks, a refinement constraint objective that is
// not linear in the design.
void CheckStudy(const Model& model, const PluginRegistry& plugins, StudySteps steps);

}  // namespace torsion
