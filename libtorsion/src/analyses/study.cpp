#include "torsion/study.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"

namespace torsion {
namespace {

// "" if `name` is among `known`, else what is wrong.
std::string MethodProblem(const std::string& name, const std::vector<std::string>& known) {
  for (const auto& k : known)
    if (k == name) return "";
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return "unknown method '" + name + "'" + DidYouMean(name, known) + "; known: " + list;
}

void CheckMethod(const std::string& key, const std::string& name, const SourceMark& mark,
                 const std::vector<std::string>& known, const std::string& file) {
  // A default method (no key in the file) missing from the program is not the file's fault,
  // but it still stops the study before any work.
  if (const std::string problem = MethodProblem(name, known); !problem.empty())
    throw ModelError(mark.line > 0 ? mark : SourceMark{file, 0, 0}, key, problem);
}

// The value `text` gives a field of type V, read by the model file's rules.
template <typename V>
V ReadGiven(const std::string& text, const std::string& name) {
  if constexpr (std::is_enum_v<V>) {
    const auto value = Parse<V>(text);
    if (!value) throw UsageError(name, "expected " + NameList<V>() + ", found '" + text + "'");
    return *value;
  } else if constexpr (std::is_same_v<V, bool>) {
    if (text == "true" || text == "True") return true;
    if (text == "false" || text == "False") return false;
    throw UsageError(name, "expected true or false, found '" + text + "'");
  } else {
    const auto number = ParseNumberText(text);
    if (!number) throw UsageError(name, "expected a finite number, found '" + text + "'");
    if constexpr (std::is_integral_v<V>) {
      if (*number != std::floor(*number) || std::abs(*number) > 2147483647.0)
        throw UsageError(name, "expected a whole number below 2^31, found '" + text + "'");
      if (std::is_unsigned_v<V> && *number < 0)
        throw UsageError(name, "expected a whole number >= 0, found '" + text + "'");
    }
    return static_cast<V>(*number);
  }
}

template <typename Options>
std::string ProblemOf(Options options, const std::string& key, const std::string& text) {
  std::string problem;
  Options::Fields(options, [&](auto& value, const OptionInfo& info) {
    if (key != info.key) return;
    try {
      value = ReadGiven<std::decay_t<decltype(value)>>(text, key);
    } catch (const UsageError& e) {
      problem = e.message();
      return;
    }
    using V = std::decay_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<V> && !std::is_same_v<V, bool>)
      if (!info.domain.Contains(static_cast<double>(value)))
        problem = Violation{key, info.domain.Constraint(key), text}.Requirement();
  });
  return problem;
}

// `options` with `given` over it, checked; errors name the key as the caller spells it.
template <typename Options>
Options WithGiven(Options options, const GivenOptions& given, Spelling spelling, int threads) {
  options.threads = threads;
  std::vector<std::string> keys;
  Options::Fields(options, [&](const auto&, const OptionInfo& info) {
    if (!info.run_setting && (info.flag || spelling == Spelling::kKeyword))
      keys.push_back(info.key);
  });
  for (const auto& entry : given) {
    // Named copies: C++17 lambdas cannot capture structured bindings (clang refuses).
    const std::string &key = entry.first, &text = entry.second;
    const std::string name = Spell(key, spelling);
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      throw UsageError(name, "no such option" + DidYouMean(key, keys));
    Options::Fields(options, [&](auto& value, const OptionInfo& info) {
      if (key == info.key) value = ReadGiven<std::decay_t<decltype(value)>>(text, name);
    });
  }
  if (const auto violation = options.Check())
    throw ViolationUsageError(*violation, Spell(violation->field, spelling));
  return options;
}

}  // namespace

void CheckMethodName(const std::string& key, const std::string& name,
                     const std::vector<std::string>& known) {
  if (const std::string problem = MethodProblem(name, known); !problem.empty())
    throw UsageError(key, problem);
}

std::string Spell(const std::string& key, Spelling spelling) {
  if (spelling == Spelling::kKeyword) return key;
  std::string flag = "--" + key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

std::string GivenProblem(const ParetoOptions& defaults, const std::string& key,
                         const std::string& text) {
  return ProblemOf(defaults, key, text);
}
std::string GivenProblem(const SensitivityOptions& defaults, const std::string& key,
                         const std::string& text) {
  return ProblemOf(defaults, key, text);
}

std::string GivenProblem(const FitOptions& defaults, const std::string& key,
                         const std::string& text) {
  return ProblemOf(defaults, key, text);
}

ParetoOptions ResolveParetoOptions(const Model& model, const GivenOptions& given, Spelling spelling,
                                   int threads) {
  return WithGiven(model.spec().study.pareto.options, given, spelling, threads);
}

SensitivityOptions ResolveSensitivityOptions(const Model& model, const GivenOptions& given,
                                             Spelling spelling, int threads) {
  return WithGiven(model.spec().study.sensitivity.options, given, spelling, threads);
}

FitOptions ResolveFitOptions(const Model& model, const GivenOptions& given, Spelling spelling,
                             int threads) {
  return WithGiven(model.spec().study.fit.options, given, spelling, threads);
}

RefineOptions ResolveRefineOptions(const Model& model, int threads) {
  RefineOptions options = model.spec().study.refine.options;
  options.threads = threads;
  return options;
}

std::vector<int> SearchObjectives(const Model& model) {
  std::vector<int> out;
  for (const auto& name : model.spec().study.pareto.objectives)
    out.push_back(model.FindObjective(name));
  return out;
}

std::vector<double> ReferencePoint(const Model& model, const Evaluator& evaluator) {
  const auto& given = model.spec().study.pareto.options.reference;
  if (!given.empty()) return given;
  std::vector<double> f(evaluator.objective_count());
  evaluator.Evaluate(model.design_space().nominal.data(), f.data());
  std::vector<double> reference;
  for (int m : SearchObjectives(model)) reference.push_back(1.5 * f[m]);
  return reference;
}

ParetoStudyResult RunParetoStudy(const PluginRegistry& plugins, const Model& model,
                                 const Problem& problem, const ParetoOptions& options,
                                 const ParetoHooks& hooks, const RefineOptions& refine_options,
                                 bool refine,
                                 const std::function<void(const ParetoResult&)>& searched) {
  const StudySpec& study = model.spec().study;
  ParetoStudyResult r;
  r.search = plugins.MakeParetoSearch(study.pareto.method)->Optimize(problem, options, hooks);
  r.front = r.search.front;
  if (searched) searched(r.search);
  r.refined = refine && !r.search.interrupted;
  if (!r.refined) return r;
  r.refinement = plugins.MakeRefiner(study.refine.method)->Refine(problem, r.front, refine_options);
  r.front = r.refinement.front;
  return r;
}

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
    const std::string why = model.WhyNotAffine(m);
    if (why.empty()) continue;
    const ObjectiveSpec& spec = model.spec().objectives[m];
    throw ModelError(spec.mark, "objectives." + names[i],
                     "the refinement keeps the study's objective " + std::to_string(i + 1) +
                         " on levels a·x + b = S, so it must be affine in the design, but " + why +
                         "; refine without it (study.refine.enabled: false, or torsion-opt "
                         "--no-refine)");
  }
}

}  // namespace torsion
