// End-to-end: the torsion-fit command-line contract (docs/guide/programs.md, "torsion-fit"):
// measured order responses in, fit.json, fit.csv and a fitted.yaml that loads out; study.fit in the
// model file; every bad flag, parameter or data file refused with exit status 2 before the fit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"
#include "temp_dir.hpp"
#include "test_models.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using torsion::testing::CommandResult;
using torsion::testing::RunCommand;

std::string Model(const std::string& name) {
  return std::string(TORSION_MODELS_DIR) + "/" + name + ".yaml";
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

const char* kTruth = "--set k_ps=8000 --set c_ps=40 --set k_pt=5000 --set c_pt=20 --set k_ts=3000";

// torsion-sim's orders.csv of the true design (amplitudes and phases), two of its signals kept:
// noise-free data.
fs::path Measured(const fs::path& dir) {
  const CommandResult sim =
      RunCommand(std::string(TORSION_SIM) + " " + Model("psptsTMF") + " --sweep --orders 3 " +
                 kTruth + " --out " + (dir / "truth").string());
  EXPECT_EQ(sim.status, 0) << sim.err;
  std::istringstream in(Read(dir / "truth" / "orders.csv"));
  std::ofstream out(dir / "measured.csv");
  std::string line;
  std::getline(in, line);
  out << line << "\n";
  while (std::getline(in, line))
    if (line.find(",g.torque,") != std::string::npos ||
        line.find(",ps.torque,") != std::string::npos)
      out << line << "\n";
  return dir / "measured.csv";
}

CommandResult Fit(const std::string& args) {
  return RunCommand(std::string(TORSION_FIT) + " " + args);
}

TEST(TorsionFit, RecoversTheTrueDesignAndWritesAFittedModelThatLoads) {
  torsion::testing::TempDir dir("torsion_fit");
  fs::create_directories(dir.path);
  const fs::path data = Measured(dir.path);
  const CommandResult run =
      Fit(Model("psptsTMF") + " --data " + data.string() +
          " --fit k_ps,c_ps,k_pt,c_pt,k_ts --starts 3 --out " + (dir.path / "fit").string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("282 points (564 residuals), 5 parameters, 3 starts"));
  const auto json = nlohmann::json::parse(Read(dir.path / "fit" / "fit.json"));
  const std::map<std::string, double> truth = {
      {"k_ps", 8000}, {"c_ps", 40}, {"k_pt", 5000}, {"c_pt", 20}, {"k_ts", 3000}};
  for (const auto& [name, value] : truth) {
    EXPECT_NEAR(json["estimates"][name].get<double>(), value, 1e-8 * value) << name;
    EXPECT_GE(json["standard_errors"][name].get<double>(), 0) << name;
    EXPECT_LE(json["intervals"][name][0].get<double>(), json["estimates"][name].get<double>());
  }
  EXPECT_EQ(json["correlation"].size(), 5u);
  EXPECT_EQ(json["starts"].size(), 3u);
  EXPECT_EQ(json["sigma_given"], false);
  EXPECT_TRUE(json["unidentified"].is_null());
  // fit.csv: a row per measured point; fitted.yaml: the model, the estimates as nominal.
  std::istringstream csv(Read(dir.path / "fit" / "fit.csv"));
  int rows = -1;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 282);
  const auto fitted = torsion::LoadModel((dir.path / "fit" / "fitted.yaml").string());
  EXPECT_EQ(fitted->name(), "psptsTMF_fitted");
  const auto& design = fitted->design_space();
  for (int i = 0; i < design.size(); ++i)
    if (truth.count(design.names[i])) {
      EXPECT_EQ(design.nominal[i], json["estimates"][design.names[i]].get<double>());
    }
  EXPECT_THAT(Read(dir.path / "fit" / "fitted.yaml"),
              HasSubstr("# primary wheel"));  // comments kept
  EXPECT_TRUE(fs::exists(dir.path / "fit" / "fit_g.torque_order3.gp"));
  EXPECT_TRUE(fs::exists(dir.path / "fit" / "fit_residuals.gp"));
}

TEST(TorsionFit, TheModelsStudyFitBlockIsReadAndFlagsOverrideIt) {
  torsion::testing::TempDir dir("torsion_fit_study");
  fs::create_directories(dir.path);
  Measured(dir.path);
  std::string text = Read(Model("psptsTMF"));
  text.replace(text.find("study:\n"), 7,
               "study:\n  fit: {parameters: [k_ps, c_ps], data: [measured.csv], "
               "loss: {huber: 3}, starts: 2}\n");
  text.replace(text.find("baseline: DMF.yaml"), 18, "baseline: psptsTMF.yaml");
  std::ofstream(dir.path / "psptsTMF.yaml") << text;
  const std::string model = (dir.path / "psptsTMF.yaml").string();
  const std::string truth = " --set k_pt=5000 --set c_pt=20 --set k_ts=3000";
  const CommandResult run = Fit(model + truth + " --out " + (dir.path / "a").string());
  ASSERT_EQ(run.status, 0) << run.err;
  auto json = nlohmann::json::parse(Read(dir.path / "a" / "fit.json"));
  EXPECT_EQ(json["parameters"], nlohmann::json({"k_ps", "c_ps"}));
  EXPECT_EQ(json["loss"]["huber"], 3.0);
  EXPECT_EQ(json["starts"].size(), 2u);
  EXPECT_NEAR(json["estimates"]["k_ps"].get<double>(), 8000, 1e-6);
  // fitted.yaml in another folder: its data and baseline references still resolve there.
  EXPECT_NO_THROW(torsion::LoadModel((dir.path / "a" / "fitted.yaml").string()));
  const CommandResult again =
      Fit(model + truth + " --loss none --starts 1 --fit k_ps --out " + (dir.path / "b").string());
  ASSERT_EQ(again.status, 0) << again.err;
  json = nlohmann::json::parse(Read(dir.path / "b" / "fit.json"));
  EXPECT_EQ(json["parameters"], nlohmann::json({"k_ps"}));
  EXPECT_EQ(json["loss"], "none");
  EXPECT_EQ(json["starts"].size(), 1u);
}

TEST(TorsionFit, BadFlagsParametersAndDataStopBeforeTheFit) {
  torsion::testing::TempDir dir("torsion_fit_bad");
  fs::create_directories(dir.path);
  const std::string data = Measured(dir.path).string();
  std::ofstream(dir.path / "bad.csv") << "speed_rpm,signal,order,amplitude\n1000,g.torque,3,x\n";
  std::ofstream(dir.path / "one.csv") << "speed_rpm,signal,order,amplitude\n1000,g.torque,3,12\n";
  std::ofstream(dir.path / "dead.csv")
      << "speed_rpm,signal,order,amplitude\n1000,g.torque,3,0\n1200,g.torque,3,0\n"
      << "1400,g.torque,3,0\n";
  const std::string one = (dir.path / "one.csv").string(), dead = (dir.path / "dead.csv").string();
  const std::string base = Model("psptsTMF") + " --out " + (dir.path / "out").string();
  const std::pair<std::string, std::string> cases[] = {
      {" --data " + data + " --fit k_pss",
       "--fit: unknown parameter 'k_pss' (did you mean 'k_ps'?)"},
      {" --data " + data + " --fit k_v", "'k_v' is a fixed parameter"},
      {" --data " + data + " --fit k_ps,k_ps", "'k_ps' is named twice"},
      {" --data " + data, "--fit: name the parameters to fit"},
      {" --fit k_ps", "--data: give the measured order responses"},
      {" --data " + data + " --fit k_ps --loss huber:0", "--loss: expected none, huber:δ"},
      {" --data " + data + " --fit k_ps --loss tukey:1", "--loss: expected none, huber:δ"},
      {" --data " + data + " --fit k_ps --starts 0", "--starts"},
      {" --data " + (dir.path / "bad.csv").string() + " --fit k_ps",
       (dir.path / "bad.csv").string() + ":2:17: amplitude: 'x' is not a finite number"},
      {" --data " + (dir.path / "none.csv").string() + " --fit k_ps", "cannot read the data file"},
      {" --data " + data + " --fit T_m --scenario high", "'T_m' is a fixed parameter"},
      {" --data " + data + " --fit k_ps,", "--fit: an empty name in 'k_ps,': a comma too many?"},
      {" --data " + data + " --fit k_ps --set k_ps=1", "--set k_ps: 1 lies outside the bounds"},
      {" --data " + one + " --fit k_ps,c_ps",
       one + ":2:1: 1 measured value(s) (amplitudes and phases) for 2 fitted parameter(s)"},
      {" --data " + dead + " --fit k_ps",
       dead + ":2:1: amplitude: every amplitude of g.torque is 0: a dead sensor?"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult run = Fit(base + args);
    EXPECT_EQ(run.status, 2) << args << "\n" << run.err;
    EXPECT_THAT(run.err, HasSubstr(message)) << args;
  }
  EXPECT_FALSE(fs::exists(dir.path / "out" / "fit.json"));
}

// DMF_arc's order responses (its periodic orbits' coefficients, with their `orbit` column) as
// torsion-sim --sweep --orders writes them, as the data of torsion-fit.
TEST(TorsionFit, OrderDataOfCouplingLawsRecoverTheirValues) {
  torsion::testing::TempDir dir("torsion_fit_orbits");
  fs::create_directories(dir.path);
  const CommandResult sim =
      RunCommand(std::string(TORSION_SIM) + " " + Model("DMF_arc") +
                 " --scenario high --sweep --orders 3 --set x_1=0.1 --set T_f=45 --out " +
                 (dir.path / "truth").string());
  ASSERT_EQ(sim.status, 0) << sim.err;
  const CommandResult run = Fit(Model("DMF_arc") + " --scenario high --data " +
                                (dir.path / "truth" / "orders.csv").string() +
                                " --fit x_1,T_f --starts 1 --out " + (dir.path / "fit").string());
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(Read(dir.path / "fit" / "fit.json"));
  EXPECT_EQ(json["jacobian"], "differences");
  EXPECT_NEAR(json["estimates"]["x_1"].get<double>(), 0.1, 1e-7);
  EXPECT_NEAR(json["estimates"]["T_f"].get<double>(), 45, 1e-5);
  EXPECT_TRUE(fs::exists(dir.path / "fit" / "fit_ps.torque_order3.gp"));
}

// DMF_arc (an arc spring's break, friction, backlash) from its own time history at one speed:
// torsion-sim --time writes the CSV torsion-fit --time reads.
TEST(TorsionFit, ATimeHistoryFitRecoversACouplingLawsValues) {
  torsion::testing::TempDir dir("torsion_fit_time");
  fs::create_directories(dir.path);
  const CommandResult sim =
      RunCommand(std::string(TORSION_SIM) + " " + Model("DMF_arc") +
                 " --scenario high --time 1000 --end 0.2 --set x_1=0.1 --set T_f=45 --out " +
                 (dir.path / "truth").string());
  ASSERT_EQ(sim.status, 0) << sim.err;
  const std::string data = (dir.path / "truth" / "time_1000rpm_high.csv").string();
  const std::string base = Model("DMF_arc") + " --scenario high --data " + data;
  const CommandResult run =
      Fit(base + " --time 1000 --fit x_1,T_f --starts 1 --out " + (dir.path / "fit").string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("a time history at 1000 rpm, 201 samples (402 residuals)"));
  const auto json = nlohmann::json::parse(Read(dir.path / "fit" / "fit.json"));
  EXPECT_EQ(json["kind"], "time_history");
  EXPECT_NEAR(json["estimates"]["x_1"].get<double>(), 0.1, 1e-6);
  EXPECT_NEAR(json["estimates"]["T_f"].get<double>(), 45, 1e-3);
  EXPECT_TRUE(fs::exists(dir.path / "fit" / "fit_ps.torque_time.gp"));
  EXPECT_NO_THROW(torsion::LoadModel((dir.path / "fit" / "fitted.yaml").string()));
  // Bad time data, at their place; order data are not a time history.
  std::ofstream(dir.path / "uneven.csv") << "time_s,ps.torque\n0,1\n0.001,2\n0.0025,3\n";
  std::ofstream(dir.path / "unknown.csv") << "time_s,ps.torq\n0,1\n0.001,2\n";
  std::ofstream(dir.path / "orders.csv") << "speed_rpm,signal,order,amplitude\n1000,g.torque,3,1\n";
  const std::pair<std::string, std::string> cases[] = {
      {"uneven.csv", "uneven.csv:4:1: time_s: times step evenly from a multiple of the step"},
      {"unknown.csv", "unknown.csv:1:8: unknown signal column 'ps.torq' (did you mean"},
      {"orders.csv", "orders.csv:1:1: missing column 'time_s'"},
  };
  for (const auto& [file, message] : cases) {
    const CommandResult bad =
        Fit(Model("DMF_arc") + " --time 1000 --fit T_f --data " + (dir.path / file).string() +
            " --out " + (dir.path / "bad").string());
    EXPECT_EQ(bad.status, 2) << file;
    EXPECT_THAT(bad.err, HasSubstr(message)) << file;
  }
  const CommandResult two = Fit(base + " --data " + data + " --time 1000 --fit T_f");
  EXPECT_EQ(two.status, 2);
  EXPECT_THAT(two.err, HasSubstr("a time history fit takes one data file (2 given)"));
}

}  // namespace
