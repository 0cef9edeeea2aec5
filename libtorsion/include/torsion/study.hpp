/// @file
/// The study layer: what a study (a Pareto search and its refinement, a sensitivity analysis)
/// takes from a model file and from its caller's flags or keywords, resolved and checked once
/// for torsion-opt, torsion-gsa and the Python module: the methods against the plugins the
/// program has (a misspelt method fails at its key, not after the whole search), the options
/// (the model's study block, the given values over it), the hypervolume reference point, and
/// the search followed by its refinement.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "torsion/evaluator.hpp"
#include "torsion/model.hpp"
#include "torsion/plugin.hpp"

namespace torsion {

/// The steps a program will run of a model's study.
struct StudySteps {
  bool pareto = false;  ///< a Pareto search: its objectives must exist
  bool refine = false;  ///< the refinement of its front: the constraint must be linear
};

/// Throws ModelError at the key's file:line:col: a study.*.method that `plugins` does not
/// register (every method of the file, whichever steps run; with the known names and a
/// did-you-mean), a Pareto objective the model lacks, a refinement constraint objective that is
/// not affine in the design (Model::WhyNotAffine).
void CheckStudy(const Model& model, const PluginRegistry& plugins, StudySteps steps);

/// Throws UsageError(key) when a method given by flag or keyword is not among `known`, with a
/// did-you-mean and the list, as CheckStudy says it of the file's methods.
void CheckMethodName(const std::string& key, const std::string& name,
                     const std::vector<std::string>& known);

/// Option values a caller gives by key, as text ("population", "60"): flags as typed, Python
/// keywords as Python prints them. Read by the model file's number rule.
using GivenOptions = std::vector<std::pair<std::string, std::string>>;

/// How the caller spells a key in its errors: a flag ("--pareto-fraction") or a keyword.
enum class Spelling { kFlag, kKeyword };
/// `key` as the caller spells it: "--pareto-fraction" or "pareto_fraction".
std::string Spell(const std::string& key, Spelling spelling);

/// What is wrong with `text` as the value of the declared field `key` of Options: it does not
/// read as the field's type, or lies outside the field's own domain ("" if neither). For a
/// program's flags, checked as they are parsed; the rules joining fields wait for Resolve.
std::string GivenProblem(const ParetoOptions& defaults, const std::string& key,
                         const std::string& text);
/// As GivenProblem for the sensitivity options.
std::string GivenProblem(const SensitivityOptions& defaults, const std::string& key,
                         const std::string& text);
/// As GivenProblem for the fit options.
std::string GivenProblem(const FitOptions& defaults, const std::string& key,
                         const std::string& text);

/// The options of a study's steps: the model's study block, then `given` over it, checked.
/// Threads not given are `threads`. Throws UsageError naming the flag or keyword (an unknown
/// key, a value that does not read, a value outside its domain).
ParetoOptions ResolveParetoOptions(const Model& model, const GivenOptions& given, Spelling spelling,
                                   int threads);
/// As ResolveParetoOptions, for a sensitivity analysis.
SensitivityOptions ResolveSensitivityOptions(const Model& model, const GivenOptions& given,
                                             Spelling spelling, int threads);
/// As ResolveParetoOptions, for a fit.
FitOptions ResolveFitOptions(const Model& model, const GivenOptions& given, Spelling spelling,
                             int threads);
/// The refinement runs on the search's threads.
RefineOptions ResolveRefineOptions(const Model& model, int threads);

/// The search's hypervolume reference point: the model's study.pareto.reference, else 1.5 × the
/// objectives of the nominal design.
std::vector<double> ReferencePoint(const Model& model, const Evaluator& evaluator);

/// The model's study.pareto.objectives as the Evaluator's indices.
std::vector<int> SearchObjectives(const Model& model);

/// A Pareto study as every front end runs it: the search, then (when `refine` and the search
/// was not stopped) the refinement of its front by the model's study.refine.method. `searched`,
/// if given, is called between the two (a program's timing and progress line).
struct ParetoStudyResult {
  ParetoResult search;             ///< the search's result
  bool refined = false;            ///< the front was refined
  RefineResult refinement;         ///< when refined
  std::vector<ParetoPoint> front;  ///< the refined front, else the searched one
};
/// Runs a Pareto study (see ParetoStudyResult).
ParetoStudyResult RunParetoStudy(const PluginRegistry& plugins, const Model& model,
                                 const Problem& problem, const ParetoOptions& options,
                                 const ParetoHooks& hooks, const RefineOptions& refine_options,
                                 bool refine,
                                 const std::function<void(const ParetoResult&)>& searched = {});

}  // namespace torsion
