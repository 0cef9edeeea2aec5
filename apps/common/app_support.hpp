// What the command-line programs share: the common model options (--scenario, --set, --protocol,
// --duration, --speeds, --solver, --tolerance), the policies every program follows (results
// folder, scenario label, thread count, warnings, the study flags), atomic result files and
// gnuplot plots.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plots.hpp"
#include "torsion/analysis.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/model.hpp"
#include "torsion/study.hpp"

namespace torsion::app {

// Every numeric flag checks its text with this before CLI11 converts it: a finite decimal,
// the rule of the model file's numbers (so `nan`, `inf` and `0x10` are refused, exit 2).
const CLI::Validator& FiniteNumber();
// A finite number in [low, high], said as the study options say it: "must satisfy
// 1e-07 <= VALUE <= 10, found 0" (CLI11's Range printed 1e-7 as 0.000000).
CLI::Validator Within(double low, double high);

// Options every program takes after MODEL.
struct ModelOptions {
  std::string model_path;
  std::string scenario;              // "" = the model's first scenario (or none)
  std::vector<std::string> sets;     // NAME=VALUE
  std::string protocol;              // "" = the model's protocol
  std::optional<double> duration_s;  // none = the model's duration
  std::string speeds;                // FROM:TO:POINTS, "" = the model's grid
  std::string solver = "auto";       // auto | exact | vanloan | integrator
  double tolerance = SolverOptions().integrator_tolerance;  // integrator relative tolerance

  // MODEL is required unless `model_required` is false (a program with an action that needs no
  // model then checks it itself).
  void AddTo(CLI::App& app, bool model_required = true);
};

// The integrator's relative tolerance of a time history or run-up when none is given: they are
// sampled finely, so tighter than the evaluations' default (torsion-sim --time, torsion-opt's
// time figure).
inline constexpr double kTimeHistoryTolerance = 1e-9;

// Loads the model and applies the options (torsion::ResolveAnalysis). Throws ModelError on bad
// input (exit status 2).
Analysis LoadAnalysis(const ModelOptions& options);

// --set NAME=VALUE entries, and a --speeds FROM:TO:POINTS grid (its limits not yet checked), as
// the flags say them.
std::vector<std::pair<std::string, double>> ParseSets(const std::vector<std::string>& sets);
SpeedGrid ParseSpeeds(const std::string& text);

// "Integrator relative tolerance" from a declaration's "integrator relative tolerance".
std::string Capitalized(std::string text);

// A flag for every field of Options declared as one (study_options.hpp), --key-with-dashes,
// its text checked as it is parsed (its type and its own domain) and collected into `given`
// for the study layer, which checks the rules joining fields. `block` names the
// model file's block whose value a flag not given leaves ("pareto": study.pareto.<key>).
template <typename Options>
void AddStudyFlags(CLI::App& app, GivenOptions& given, const std::string& block) {
  const Options defaults{};
  Options::Fields(defaults, [&](const auto& value, const OptionInfo& info) {
    if (!info.flag || info.run_setting) return;
    using V = std::decay_t<decltype(value)>;
    const std::string key = info.key;
    const std::string doc = Capitalized(info.doc);
    std::string type = std::is_integral_v<V> ? "INT" : "NUMBER";
    if constexpr (std::is_enum_v<V>) {
      type.clear();
      for (const auto& name : Names<V>()) type += (type.empty() ? "" : "|") + name;
    }
    app.add_option_function<std::string>(
           Spell(key, Spelling::kFlag),
           [&given, key](const std::string& text) { given.emplace_back(key, text); },
           doc + " (default: the model's study." + block + "." + key + ")")
        ->check(CLI::Validator(
            [key](std::string& text) { return GivenProblem(Options{}, key, text); }, ""))
        ->type_name(type);
  });
}

// A violated option constraint as a UsageError naming the flag (`flags`: field → flag).
void FailIf(const std::optional<Violation>& violation,
            const std::map<std::string, std::string>& flags);

// Evaluation threads when --threads is not given: all cores.
int DefaultThreads();

// The results folder of a model when --out is not given: results/<model>.
std::string ResultsDir(const Model& model);

// The torque signal of every coupling, in the model's order.
std::vector<int> CouplingSignals(const Model& model);
// The signals of a time history: the coupling torques, then with coupling laws each node's
// angle (the twists of the hysteresis loops). torsion-sim --time and torsion-opt's time figure
// integrate the same outputs, so they give the same numbers.
std::vector<int> TimeHistorySignals(const Model& model);

// Throws ModelError (at the model's couplings) when the setup's values leave nothing to force
// a response (a network no spring holds, say): the check an analysis without an Evaluator makes.
void RequireForcedAnalysis(const Analysis& setup);

// A scenario as folder and file names and titles show it: its name, or "nominal" for a model
// without scenarios (its own parameter values).
std::string ScenarioLabel(const std::string& scenario);

// The model's warnings on stderr, one line each ("warning: ...").
void PrintWarnings(const Model& model);

// Runs `body` and maps errors to exit statuses: ModelError and bad options → 2 (message on
// stderr), anything else → 1; then waits for the plots queued by RenderPlot. `PROGRAM
// --options-markdown` alone prints the program's options as Markdown instead (OptionsMarkdown).
int Main(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// Whether this process writes results (files, plots, folder locks): all but the MPI workers.
bool WritesResults();
void SetWritesResults(bool writes);

// The results folder of one model: DIR/.model names it (written with the first result); one that
// names another model is refused (UsageError at --out), so two models never overwrite each
// other's files, whose names carry the scenario but not the model.
void ClaimResultsFolder(const std::string& dir, const Model& model);

// A progress report on stderr for long work: "\rLABEL: 43%, 12.3 s, ~16 s left", at most twice
// a second, ended by a newline when the work is done (fraction 1).
std::function<void(double fraction)> ProgressLine(const std::string& label);

// Writes `content` to `path` through a temporary file and a rename, so that a reader (or a
// crash) never sees a half-written file. Creates parent folders.
void WriteFileAtomic(const std::string& path, const std::string& content);

// A number for CSV/JSON/plots: shortest text that reads back to the same double.
std::string FormatNumber(double value);

}  // namespace torsion::app
