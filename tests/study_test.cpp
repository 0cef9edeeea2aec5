// The study check: every study setting a program will use is checked before any work, at its
// key's line and column — method names against the plugin registry, the Pareto objectives,
// the refinement's linear constraint.
#include "torsion/study.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "register_plugins.hpp"
#include "run_command.hpp"
#include "temp_dir.hpp"
#include "test_models.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/model_io.hpp"

namespace torsion {
namespace {

using ::testing::HasSubstr;

// A model with a design (J_p, k_ps), a fixed parameter T_m, three objectives and `study`.
std::string ModelWithStudy(const std::string& study) {
  return R"(format: 1
name: tiny
parameters: {T_m: 300, m_f: 2.5}
nodes:
  p: {inertia: J_p}
  s: {inertia: 0.5}
  v: {shaft: engine}
couplings:
  ps: {between: [p, s], stiffness: k_ps, damping: 10}
  g: {between: [s, v], stiffness: 1.0e5, damping: 0.1}
torques:
  engine: {on: p, mean: T_m, harmonics: [{order: 3, amplitude: 500}]}
design:
  J_p: {nominal: 1.0, bounds: [0.2, 2.0]}
  k_ps: {nominal: 5000, bounds: [2000, 12000]}
speeds: {from: 600, to: 2000, points: 15}
protocol: {kind: steady}
objectives:
  F1: {std_of: g.torque, over: speeds, divide_by: T_m}
  F2: {sum_of: [J_p], divide_by: 4.05}
  F3: {std_of: ps.torque, over: speeds}
  F4: {sum_of: [J_p, m_f]}
  F5: {sum_of: [J_p], divide_by: k_ps}
  F6: {sum_of: [m_f]}
study:
)" + study;
}
constexpr int kStudyLine = 25;  // the line of `study:`; its first entry is on the next line

// The message of the ModelError CheckStudy throws, "" if none.
std::string CheckError(const Model& model, StudySteps steps) {
  try {
    CheckStudy(model, Plugins(), steps);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}
std::string StudyError(const std::string& study, StudySteps steps = {true, true}) {
  return CheckError(*testing::ModelFromText(ModelWithStudy(study)), steps);
}

// The message of the ModelError loading `study` throws, "loaded" if none.
std::string LoadError(const std::string& study) {
  try {
    testing::ModelFromText(ModelWithStudy(study));
  } catch (const ModelError& e) {
    return e.what();
  }
  return "loaded";
}

std::string At(int line, int column) {
  return "test.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

TEST(StudyCheck, MisspeltMethodsFailAtTheirKey) {
  const int line = kStudyLine + 1;
  EXPECT_EQ(StudyError("  refine: {method: slsqpp}\n"),
            At(line, 20) +
                "study.refine.method: unknown method 'slsqpp' (did you mean 'slsqp'?); known: "
                "ceres, cobyla, slsqp");
  EXPECT_THAT(StudyError("  refine: {method: SLSQP}\n"),
              HasSubstr(At(line, 20) + "study.refine.method: unknown method 'SLSQP'"));
  EXPECT_EQ(StudyError("  pareto: {method: nsga3}\n"),
            At(line, 20) +
                "study.pareto.method: unknown method 'nsga3' (did you mean 'nsga2'?); known: "
                "nsga2");
  EXPECT_EQ(StudyError("  sensitivity: {method: sobol2}\n"),
            At(line, 25) +
                "study.sensitivity.method: unknown method 'sobol2' (did you mean 'sobol'?); "
                "known: mdrm, sobol");
}

TEST(StudyCheck, EveryMethodIsCheckedWhicheverStepsRun) {
  // torsion-gsa runs no search, but a misspelt refine method is still the file's error.
  EXPECT_THAT(StudyError("  refine: {method: cobila}\n", StudySteps{}),
              HasSubstr("study.refine.method: unknown method 'cobila' (did you mean 'cobyla'?)"));
}

TEST(StudyCheck, RegisteredMethodsPass) {
  for (const char* method : {"slsqp", "cobyla", "ceres"})
    EXPECT_EQ(StudyError("  pareto: {objectives: [F1, F2]}\n  refine: {method: " +
                         std::string(method) + "}\n"),
              "")
        << method;
  EXPECT_EQ(StudyError("  sensitivity: {method: mdrm}\n  pareto: {method: nsga2}\n"), "");
}

TEST(StudyCheck, ParetoObjectivesMustExist) {
  // Named in the file: at load, at the entry.
  EXPECT_EQ(LoadError("  pareto: {objectives: [F1, F9]}\n"),
            At(kStudyLine + 1, 29) +
                "study.pareto.objectives: unknown objective 'F9' (did you mean 'F1'?)");
  // The default pair (F1, F2) on a model without F2: before a search, not before a sweep.
  const auto model = testing::ModelFromText(testing::OneDofYaml(1.0, 1e4, 5.0, 100.0, 50.0) +
                                            "study: {refine: {method: ceres}}\n");
  EXPECT_EQ(CheckError(*model, StudySteps{}), "");
  EXPECT_EQ(CheckError(*model, StudySteps{true, false}),
            "test.yaml: study.pareto.objectives: the model has no objective 'F1' to optimize; "
            "name the objectives in study.pareto");
}

TEST(StudyCheck, DuplicateObjectivesFailAtLoad) {
  EXPECT_EQ(LoadError("  pareto: {objectives: [F1, F1]}\n"),
            At(kStudyLine + 1, 29) +
                "study.pareto.objectives: objective 'F1' is named twice: a front of an "
                "objective against itself is one point");
}

TEST(StudyCheck, RefinementNeedsALinearConstraintNamedAtItsObjective) {
  // F3 is a signal's std: the refinement cannot keep it on a level; named at its definition.
  EXPECT_EQ(StudyError("  pareto: {objectives: [F1, F3]}\n"),
            At(21, 3) +
                "objectives.F3: the refinement keeps the study's objective 2 on levels a·x + b "
                "= S, so it must be affine in the design, but 'F3' is the std of a signal, not a "
                "sum of design parameters; refine without it (study.refine.enabled: false, or "
                "torsion-opt --no-refine)");
  // F4 = J_p + m_f with m_f fixed is affine (a·x + b): accepted; F6 = m_f alone is constant.
  EXPECT_EQ(StudyError("  pareto: {objectives: [F1, F4]}\n"), "");
  EXPECT_THAT(StudyError("  pareto: {objectives: [F1, F6]}\n"),
              HasSubstr("objectives.F6: the refinement keeps the study's objective 2 on levels "
                        "a·x + b = S, so it must be affine in the design, but 'F6' sums no "
                        "design parameter (it is the same for every design)"));
  EXPECT_THAT(StudyError("  pareto: {objectives: [F1, F5]}\n"),
              HasSubstr("'F5' is divided by the design parameter 'k_ps'"));
  // Without the refinement, or with the linear objective as constraint, they are fine.
  EXPECT_EQ(StudyError("  pareto: {objectives: [F1, F3]}\n", StudySteps{true, false}), "");
  EXPECT_EQ(StudyError("  pareto: {objectives: [F3, F2]}\n"), "");
}

TEST(StudyCheck, TheEvaluatorsAffineFormsFollowTheSameRule) {
  const auto model = testing::ModelFromText(ModelWithStudy("  refine: {enabled: false}\n"));
  const Evaluator evaluator(model, model->NominalParameters(), model->protocol(), model->speeds());
  for (int m = 0; m < evaluator.objective_count(); ++m)
    EXPECT_EQ(evaluator.Affine(m).has_value(), model->WhyNotAffine(m).empty()) << m;
  const auto f2 = evaluator.Affine(model->FindObjective("F2"));
  ASSERT_TRUE(f2.has_value());
  EXPECT_EQ(f2->coefficients, (std::vector<double>{1 / 4.05, 0.0}));
  EXPECT_EQ(f2->offset, 0.0);
  // F4 = J_p + m_f: the fixed m_f = 2.5 is the offset, and a·x + b is what Evaluate gives.
  const int m4 = model->FindObjective("F4");
  const auto f4 = evaluator.Affine(m4);
  ASSERT_TRUE(f4.has_value());
  EXPECT_EQ(f4->coefficients, (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(f4->offset, 2.5);
  auto ws = evaluator.MakeWorkspace();
  std::vector<double> f(evaluator.objective_count());
  const std::vector<double> x = {0.7, 5000};
  ASSERT_EQ(evaluator.Evaluate(x.data(), f.data(), *ws), EvalStatus::kOk);
  EXPECT_EQ(f[m4], 0.7 + 2.5);
}

TEST(StudyCheck, EveryShippedModelPasses) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(TORSION_MODELS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const auto model = LoadModel(entry.path().string());
    EXPECT_NO_THROW(CheckStudy(*model, Plugins(), StudySteps{})) << entry.path();
    // The drivelines are for sweeps and modes: they have no weight objective to optimize.
    if (model->FindObjective("F2") < 0) continue;
    EXPECT_NO_THROW(CheckStudy(*model, Plugins(), {true, model->spec().study.refine.enabled}))
        << entry.path();
    ++count;
  }
  EXPECT_GE(count, 6);
}

// End to end: torsion-opt stops at the key with exit 2 before any search or any file.
TEST(StudyCheck, TorsionOptRefusesAMisspeltRefinerBeforeAnyWork) {
  testing::TempDir tmp("study_check");
  std::filesystem::create_directories(tmp.path);
  const auto model = tmp.path / "typo.yaml";
  std::ofstream(model) << ModelWithStudy("  refine: {method: slsqpp}\n");
  const auto out = tmp.path / "results";
  const auto run = testing::RunCommand(std::string(TORSION_OPT) + " " + model.string() +
                                       " --quiet --out " + out.string());
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr(model.string() + ":" + std::to_string(kStudyLine + 1) +
                                 ":20: study.refine.method: unknown method 'slsqpp' (did you mean "
                                 "'slsqp'?)"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

// ---- The options: the model's study block, the given values over it -------------------------

// The message of the UsageError resolving `given` throws, "" if none.
std::string GivenError(const GivenOptions& given, Spelling spelling) {
  const auto model = testing::ModelFromText(ModelWithStudy("  pareto: {population: 20}\n"));
  try {
    ResolveParetoOptions(*model, given, spelling, 1);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(StudyOptions, GivenValuesOverTheModelsStudyBlock) {
  const auto model = testing::ModelFromText(
      ModelWithStudy("  pareto: {population: 20, generations: 7, crossover_eta: 15}\n"));
  const ParetoOptions options =
      ResolveParetoOptions(*model, {{"generations", "3"}, {"seed", "9"}}, Spelling::kFlag, 2);
  EXPECT_EQ(options.population, 20);  // the file's
  EXPECT_EQ(options.generations, 3);  // given over the file's 7
  EXPECT_EQ(options.seed, 9u);
  EXPECT_EQ(options.crossover_eta, 15.0);
  EXPECT_EQ(options.threads, 2);
  EXPECT_EQ(ResolveRefineOptions(*model, 2).threads, 2);
}

TEST(StudyOptions, ErrorsNameTheFlagOrTheKeyword) {
  EXPECT_EQ(GivenError({{"population", "5"}}, Spelling::kFlag),
            "--population: must satisfy population even and 4 <= population <= 100000, found 5");
  EXPECT_EQ(GivenError({{"pareto_fraction", "0"}}, Spelling::kKeyword),
            "pareto_fraction: must satisfy 0 < pareto_fraction <= 1, found 0");
  EXPECT_EQ(GivenError({{"elite_count", "30"}}, Spelling::kKeyword),
            "elite_count: must satisfy 0 <= elite_count <= population, found 30");
  EXPECT_EQ(GivenError({{"populaton", "12"}}, Spelling::kKeyword),
            "populaton: no such option (did you mean 'population'?)");
  EXPECT_EQ(GivenError({{"seed", "2.5"}}, Spelling::kFlag),
            "--seed: expected a whole number below 2^31, found '2.5'");
  EXPECT_EQ(GivenError({{"seed", "-1"}}, Spelling::kFlag),
            "--seed: expected a whole number >= 0, found '-1'");
  EXPECT_EQ(GivenError({{"generations", "nan"}}, Spelling::kFlag),
            "--generations: expected a finite number, found 'nan'");
  // Only the fields declared as flags are flags; a keyword may give any but the run settings.
  EXPECT_THAT(GivenError({{"crossover_eta", "10"}}, Spelling::kFlag), HasSubstr("no such option"));
  EXPECT_EQ(GivenError({{"crossover_eta", "10"}}, Spelling::kKeyword), "");
  EXPECT_THAT(GivenError({{"threads", "2"}}, Spelling::kKeyword), HasSubstr("no such option"));
}

TEST(StudyOptions, AFlagsTextIsCheckedAsItIsParsed) {
  EXPECT_EQ(GivenProblem(ParetoOptions{}, "population", "60"), "");
  EXPECT_EQ(GivenProblem(ParetoOptions{}, "population", "61"),
            "must satisfy population even and 4 <= population <= 100000, found 61");
  EXPECT_EQ(GivenProblem(SensitivityOptions{}, "cov", "1"), "must satisfy 0 < cov < 1, found 1");
  EXPECT_EQ(GivenProblem(SensitivityOptions{}, "distribution", "gauss"),
            "expected 'normal' or 'uniform', found 'gauss'");
}

// Every declared field but the run settings is a key of the model file, checked at its place.
TEST(StudyOptions, EveryDeclaredFieldIsAModelFileKey) {
  int keys = 0;
  for (const OptionInfo& info : DeclaredOptions<ParetoOptions>()) {
    if (info.run_setting) continue;
    ++keys;
    EXPECT_THAT(LoadError("  pareto: {" + std::string(info.key) + ": nan}\n"),
                HasSubstr(At(kStudyLine + 1, 14 + static_cast<int>(std::string(info.key).size())) +
                          "study.pareto." + info.key + ": expected"))
        << info.key;
  }
  EXPECT_EQ(keys, 9);
  // A run setting is the program's (--threads), not the model's.
  EXPECT_THAT(LoadError("  pareto: {threads: 2}\n"),
              HasSubstr(At(kStudyLine + 1, 12) + "study.pareto.threads: unknown key"));
  EXPECT_EQ(LoadError("  sensitivity: {intervals: 65}\n"),
            At(kStudyLine + 1, 28) +
                "study.sensitivity.intervals: must satisfy 1 <= intervals <= 64, found 65");
  EXPECT_EQ(LoadError("  refine: {function_tolerance: 0}\n"),
            At(kStudyLine + 1, 32) +
                "study.refine.function_tolerance: must satisfy function_tolerance > 0, found 0");
}

TEST(StudyOptions, TheReferencePointIsTheFilesElseOneAndAHalfTimesTheNominal) {
  const auto given = testing::ModelFromText(ModelWithStudy("  pareto: {reference: [3, 4]}\n"));
  const Evaluator at_given(given, given->ScenarioParameters(""), given->protocol(),
                           given->speeds());
  EXPECT_EQ(ReferencePoint(*given, at_given), (std::vector<double>{3, 4}));
  const auto model = testing::ModelFromText(ModelWithStudy("  pareto: {population: 20}\n"));
  const Evaluator evaluator(model, model->ScenarioParameters(""), model->protocol(),
                            model->speeds());
  std::vector<double> f(evaluator.objective_count());
  evaluator.Evaluate(model->design_space().nominal.data(), f.data());
  EXPECT_EQ(ReferencePoint(*model, evaluator), (std::vector<double>{1.5 * f[0], 1.5 * f[1]}));
}

}  // namespace
}  // namespace torsion
