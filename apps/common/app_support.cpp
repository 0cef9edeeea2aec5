#include "app_support.hpp"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <utility>

#include "interrupt_cleanup.hpp"
#include "plots.hpp"
#include "torsion/enum_names.hpp"
#include "torsion/error.hpp"
#include "torsion/model_io.hpp"

namespace torsion::app {
namespace fs = std::filesystem;

namespace {

double ParseDouble(const std::string& text, const std::string& what) {
  const auto value = ParseNumberText(text);
  if (!value) throw UsageError(what, "expected a finite number, found '" + text + "'");
  return *value;
}

}  // namespace

const CLI::Validator& FiniteNumber() {
  static const CLI::Validator validator(
      [](std::string& text) {
        return ParseNumberText(text) ? std::string()
                                     : "expected a finite number, found '" + text + "'";
      },
      "NUMBER");
  return validator;
}

CLI::Validator Within(double low, double high) {
  return CLI::Validator(
      [low, high](std::string& text) {
        const auto value = ParseNumberText(text);
        if (!value) return "expected a finite number, found '" + text + "'";
        if (*value >= low && *value <= high) return std::string();
        return "must satisfy " + ShortestText(low) + " <= VALUE <= " + ShortestText(high) +
               ", found " + text;
      },
      "NUMBER in [" + ShortestText(low) + ", " + ShortestText(high) + "]");
}

std::string Capitalized(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}

void ModelOptions::AddTo(CLI::App& app, bool model_required) {
  app.add_option("MODEL", model_path, "Model file (YAML)")->required(model_required);
  app.add_option("--scenario", scenario, "Scenario of the model (default: its first)");
  app.add_option("--set", sets, "Override a parameter: NAME=VALUE (repeatable)");
  app.add_option("--protocol", protocol, "transient | steady (default: the model's)")
      ->check(CLI::IsMember(Names<Protocol::Kind>()));
  app.add_option("--duration", duration_s,
                 Capitalized(DeclaredDoc<Protocol>("duration")) + " (default: the model's)")
      ->check(FiniteNumber());
  app.add_option("--speeds", speeds,
                 "Speed grid FROM:TO:POINTS [rpm] (default: the model's); with --sweep, FROM > TO "
                 "sweeps down from FROM");
  app.add_option("--solver", solver, Capitalized(DeclaredDoc<SolverOptions>("solver")))
      ->check(CLI::IsMember(Names<TransientMethod>()));
  app.add_option("--tolerance", tolerance, Capitalized(DeclaredDoc<SolverOptions>("tolerance")))
      ->check(FiniteNumber());
}

std::vector<std::pair<std::string, double>> ParseSets(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, double>> parsed;
  for (const auto& set : sets) {
    const auto eq = set.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set", "expected NAME=VALUE, found '" + set + "'");
    const std::string name = set.substr(0, eq);
    parsed.emplace_back(name, ParseDouble(set.substr(eq + 1), "--set " + name));
  }
  return parsed;
}

SpeedGrid ParseSpeeds(const std::string& text) {
  const auto a = text.find(':'), b = text.rfind(':');
  if (a == std::string::npos || a == b)
    throw UsageError("--speeds", "expected FROM:TO:POINTS, found '" + text + "'");
  SpeedGrid grid;
  grid.from_rpm = ParseDouble(text.substr(0, a), "--speeds");
  grid.to_rpm = ParseDouble(text.substr(a + 1, b - a - 1), "--speeds");
  const double points = ParseDouble(text.substr(b + 1), "--speeds");
  if (points != std::floor(points) || std::abs(points) > 1e9)
    throw UsageError("--speeds",
                     "POINTS must be a whole number, found '" + text.substr(b + 1) + "'");
  grid.points = static_cast<int>(points);
  return grid;
}

Analysis LoadAnalysis(const ModelOptions& options) {
  AnalysisRequest request;
  if (!options.scenario.empty()) request.scenario = options.scenario;
  request.set = ParseSets(options.sets);
  if (!options.protocol.empty()) request.protocol = *Parse<Protocol::Kind>(options.protocol);
  request.duration_s = options.duration_s;
  if (!options.speeds.empty()) request.speeds = ParseSpeeds(options.speeds);
  request.method = *Parse<TransientMethod>(options.solver);
  request.tolerance = options.tolerance;
  return ResolveAnalysis(LoadModel(options.model_path), request,
                         {"--set", "--duration", "--speeds", "--solver", "--tolerance"});
}

void FailIf(const std::optional<Violation>& violation,
            const std::map<std::string, std::string>& flags) {
  if (!violation) return;
  const auto it = flags.find(violation->field);
  throw ViolationUsageError(*violation, it == flags.end() ? violation->field : it->second);
}

int DefaultThreads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

std::string ResultsDir(const Model& model) { return "results/" + model.name(); }

std::vector<int> CouplingSignals(const Model& model) {
  std::vector<int> signals;
  for (const auto& c : model.spec().couplings)
    signals.push_back(model.FindSignal(c.name + ".torque"));
  return signals;
}

std::vector<int> TimeHistorySignals(const Model& model) {
  std::vector<int> signals = CouplingSignals(model);
  if (model.physics() != NetworkPhysics::kLinear)
    for (const auto& node : model.dof_names()) signals.push_back(model.FindSignal(node + ".angle"));
  return signals;
}

void RequireForcedAnalysis(const Analysis& setup) {
  const Model& model = *setup.model;
  if (const std::string problem = model.ForcedAnalysisProblem(setup.parameters.data());
      !problem.empty())
    throw ModelError(SourceMark{model.spec().file, 0, 0}, "couplings", problem);
}

std::string ScenarioLabel(const std::string& scenario) {
  return scenario.empty() ? "nominal" : scenario;
}

void PrintWarnings(const Model& model) {
  for (const auto& w : model.warnings()) std::cerr << "warning: " << w << "\n";
}

namespace {

std::string MarkdownCell(std::string text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// The options of `app` in the order declared, as docs/reference/cli.md shows them: a section
// per program, made by scripts/reference_docs.py from each program's own option table.
std::string OptionsMarkdown(const CLI::App& app, const std::string& program) {
  std::ostringstream out;
  out << "## " << program << "\n\n" << app.get_description() << "\n\n";
  out << "| option | value | meaning |\n|---|---|---|\n";
  for (const CLI::Option* option : app.get_options()) {
    const bool positional = option->get_positional();
    std::string name = positional ? option->get_name(true) : option->get_name(false, true);
    const std::string type = option->get_type_name();
    std::string value = option->get_expected_min() == 0 ? "" : type;
    if (option->get_items_expected_max() > 1) value += " …";
    out << "| `" << MarkdownCell(name) << "` | "
        << (value.empty() ? "" : "`" + MarkdownCell(value) + "`") << " | "
        << MarkdownCell(option->get_description()) << (option->get_required() ? " (required)" : "")
        << " |\n";
  }
  return out.str();
}

}  // namespace

int Main(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  app.add_flag("--options-markdown",
               "Print this program's options as a Markdown table (docs/reference/cli.md) and exit");
  if (argc == 2 && std::string(argv[1]) == "--options-markdown") {
    std::cout << OptionsMarkdown(app, std::filesystem::path(argv[0]).filename().string());
    return 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  int status = 1;
  try {
    status = body();
  } catch (const ModelError& e) {
    std::cerr << "error: " << e.what() << "\n";
    status = 2;
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    status = 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    status = 1;
  }
  WaitForPlots();  // the plots queued so far are drawn before the program ends
  return status;
}

namespace {
bool writes_results = true;
// The folder marker ClaimResultsFolder has yet to write: path and text.
std::pair<std::string, std::string> unclaimed_marker;
}  // namespace

bool WritesResults() { return writes_results; }
void SetWritesResults(bool writes) { writes_results = writes; }

void WriteFileAtomic(const std::string& path, const std::string& content) {
  if (!writes_results) return;
  if (!unclaimed_marker.first.empty()) {
    const auto [marker, text] = std::exchange(unclaimed_marker, {});
    WriteFileAtomic(marker, text);
  }
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  const TemporaryFile registered(temp);
  // fsync before the rename: after a power loss the file is the old one or the new one whole.
  FILE* file = std::fopen(temp.c_str(), "wb");
  bool ok = file != nullptr;
  if (ok) {
    ok = std::fwrite(content.data(), 1, content.size(), file) == content.size();
    ok = std::fflush(file) == 0 && ok;
    ok = ::fsync(::fileno(file)) == 0 && ok;
    ok = std::fclose(file) == 0 && ok;
  }
  if (!ok) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  }
  fs::rename(temp, target);
}

void ClaimResultsFolder(const std::string& dir, const Model& model) {
  if (!writes_results) return;
  const fs::path marker = fs::path(dir) / ".model";
  std::ifstream in(marker);
  std::string owner;
  if (in && std::getline(in, owner) && owner != model.name())
    throw UsageError("--out", dir + " holds the results of the model '" + owner +
                                  "'; give the model '" + model.name() +
                                  "' a folder of its own (its files would take the same names)");
  // Written with the first result file, so a run that stops before any leaves nothing.
  if (owner.empty()) unclaimed_marker = {marker.string(), model.name() + "\n"};
}

std::function<void(double)> ProgressLine(const std::string& label) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = std::make_shared<Clock::time_point>(start);
  auto ended = std::make_shared<bool>(false);
  return [label, start, last, ended](double fraction) {
    if (*ended) return;
    const auto now = Clock::now();
    const bool done = fraction >= 1.0;
    if (!done && now - *last < std::chrono::milliseconds(500)) return;
    *last = now;
    const double seconds = std::chrono::duration<double>(now - start).count();
    std::ostringstream line;
    line << "\r" << label << ": " << static_cast<int>(std::floor(100 * fraction)) << "%, "
         << std::fixed << std::setprecision(1) << seconds << " s";
    if (!done && fraction > 0) line << ", ~" << seconds * (1 - fraction) / fraction << " s left";
    line << "   ";
    if (done) line << "\n", *ended = true;
    std::cerr << line.str() << std::flush;
  };
}

std::string FormatNumber(double value) {
  // One spelling of NaN, whatever its sign bit; finite values and ±inf as ShortestText.
  if (std::isnan(value)) return "nan";
  return ShortestText(value);
}

}  // namespace torsion::app
