// End-to-end: torsion-opt writes a front whose points torsion-sim reproduces, and the same seed
// gives the same pareto.csv with 1 and 2 threads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

int Shell(const std::string& command, std::string* out = nullptr) {
  const auto result = torsion::testing::RunCommand(command);
  if (out) *out = result.out;
  return result.status;
}

using torsion::testing::ReadFile;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

class TorsionOpt : public ::testing::Test {
 protected:
  torsion::testing::TempDir tmp_{"torsion_opt"};
  const fs::path dir_ = tmp_.path;
  std::string Opt(const std::string& model, const std::string& out, const std::string& extra) {
    return std::string(TORSION_OPT) + " " + TORSION_MODELS_DIR + "/" + model +
           ".yaml --scenario high" + " --population 20 --generations 6 --quiet --out " + out + " " +
           extra;
  }
};

TEST_F(TorsionOpt, ParetoPointsAreReproducedByTorsionSim) {
  ASSERT_EQ(Shell(Opt("pstsTMF", (dir_ / "a").string(), "--threads 2")), 0);
  const std::string csv = ReadFile(dir_ / "a/high/pareto.csv");
  std::stringstream lines(csv);
  std::string header, row;
  std::getline(lines, header);
  const auto names = Split(header);
  ASSERT_EQ(names.back(), "refined");
  int checked = 0;
  while (std::getline(lines, row) && checked < 3) {
    const auto cells = Split(row);
    std::string command = std::string(TORSION_SIM) + " " + TORSION_MODELS_DIR +
                          "/pstsTMF.yaml --scenario high --json";
    const int design = 7;  // J_p J_s J_t k_ps c_ps k_ts c_ts
    for (int i = 0; i < design; ++i) command += " --set " + names[i] + "=" + cells[i];
    std::string out;
    ASSERT_EQ(Shell(command, &out), 0);
    const auto json = nlohmann::json::parse(out);
    for (std::size_t i = design; i + 1 < names.size(); ++i)
      EXPECT_EQ(json["objectives"][names[i]].get<double>(), std::stod(cells[i])) << names[i];
    ++checked;
  }
  EXPECT_EQ(checked, 3);
  const auto summary = nlohmann::json::parse(ReadFile(dir_ / "a/high/summary.json"));
  EXPECT_EQ(summary["settings"]["population"], 20);
  EXPECT_GE(summary["hypervolume"]["refined"].get<double>(),
            summary["hypervolume"]["search"].get<double>());
  EXPECT_EQ(summary["hypervolume_per_generation"].size(), 7u);
  EXPECT_TRUE(summary["best"].contains("F1"));
  EXPECT_TRUE(fs::exists(dir_ / "a/high/front.gp"));
}

// The time figure of a model with coupling laws: the best-F1 design's g.torque from rest at
// 1200 rpm, as torsion-sim --time gives it for the same design (CVODES with the laws' events,
// at the time histories' tolerance), sample by sample.
TEST_F(TorsionOpt, TheTimeFigureOfCouplingLawsIsTorsionSimsTimeHistory) {
  const std::string out = (dir_ / "arc").string();
  ASSERT_EQ(Shell(std::string(TORSION_OPT) + " " + TORSION_MODELS_DIR +
                  "/DMF_arc.yaml --scenario low --population 8 --generations 1 --no-refine "
                  "--quiet --out " +
                  out),
            0);
  const auto summary = nlohmann::json::parse(ReadFile(dir_ / "arc/low/summary.json"));
  std::string sim = std::string(TORSION_SIM) + " " + TORSION_MODELS_DIR +
                    "/DMF_arc.yaml --scenario low --time 1200 --end 2 --step 5e-4 --out " + out +
                    "/sim";
  for (const auto& [name, value] : summary["best"]["F1"]["design"].items()) {
    std::ostringstream set;
    set.precision(17);
    set << " --set " << name << "=" << value.get<double>();
    sim += set.str();
  }
  ASSERT_EQ(Shell(sim), 0);
  std::stringstream opt(ReadFile(dir_ / "arc/low/time.csv"));
  std::stringstream reference(ReadFile(dir_ / "arc/sim/time_1200rpm_low.csv"));
  std::string a, b;
  std::getline(opt, a);
  std::getline(reference, b);
  ASSERT_EQ(Split(a)[1], "best");
  const auto names = Split(b);
  const auto g = std::find(names.begin(), names.end(), "g.torque") - names.begin();
  int rows = 0;
  double largest = 0.0, worst = 0.0;
  while (std::getline(opt, a) && std::getline(reference, b)) {
    const double mine = std::stod(Split(a)[1]), theirs = std::stod(Split(b)[g]);
    largest = std::max(largest, std::abs(theirs));
    worst = std::max(worst, std::abs(mine - theirs));
    ++rows;
  }
  EXPECT_EQ(rows, 4001);
  EXPECT_GT(largest, 100.0) << "a torque, not the zeros of a network without its laws";
  EXPECT_EQ(worst, 0.0) << "the same integration of the same outputs";
}

TEST_F(TorsionOpt, SameSeedSameFrontWithOneAndTwoThreads) {
  ASSERT_EQ(Shell(Opt("DMF", (dir_ / "one").string(), "--threads 1 --seed 5")), 0);
  ASSERT_EQ(Shell(Opt("DMF", (dir_ / "two").string(), "--threads 2 --seed 5")), 0);
  const std::string one = ReadFile(dir_ / "one/high/pareto.csv");
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, ReadFile(dir_ / "two/high/pareto.csv"));
}

TEST_F(TorsionOpt, SeveralModelsAddAComparison) {
  ASSERT_EQ(
      Shell(
          std::string(TORSION_OPT) + " " + TORSION_MODELS_DIR + "/DMF.yaml " + TORSION_MODELS_DIR +
          "/ptsTMF.yaml --scenario low --population 12 --generations 3 --no-refine --quiet --out " +
          dir_.string()),
      0);
  const std::string table = ReadFile(dir_ / "comparison/low/table.csv");
  EXPECT_THAT(table, ::testing::HasSubstr("DMF,"));
  EXPECT_THAT(table, ::testing::HasSubstr("ptsTMF,"));
  EXPECT_TRUE(fs::exists(dir_ / "DMF/low/pareto.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "comparison/low/table.md"));
}

TEST_F(TorsionOpt, BadInputIsExitTwoBeforeAnyResult) {
  EXPECT_EQ(Shell(Opt("DMF", dir_.string(), "--scenario nope")), 2);
  EXPECT_FALSE(fs::exists(dir_));
  EXPECT_EQ(Shell(Opt("DMF", dir_.string(), "--population 3")), 2);
}

// the limits of study.pareto are those of ParetoOptions, named by their flag.
// --protocol, --set and --speeds as torsion-sim takes them: they shape the study's model (its
// points are torsion-sim's with the same flags), its summary and its fingerprint; a wrong one
// stops the run before any result.
TEST_F(TorsionOpt, ProtocolSetAndSpeedsShapeTheStudysModel) {
  const std::string flags = " --protocol steady --set a_e=2000 --speeds 600:2000:15";
  const fs::path out = dir_ / "steady";
  ASSERT_EQ(Shell(Opt("DMF", out.string(), "--no-refine" + flags)), 0);
  const auto summary = nlohmann::json::parse(ReadFile(out / "high/summary.json"));
  EXPECT_EQ(summary["protocol"], "steady");
  EXPECT_EQ(summary["speeds"], nlohmann::json::parse("[600.0, 2000.0, 15]"));
  EXPECT_EQ(summary["overrides"]["set"], nlohmann::json::parse(R"(["a_e=2000"])"));
  std::stringstream lines(ReadFile(out / "high/pareto.csv"));
  std::string header, row;
  std::getline(lines, header);
  const auto names = Split(header);
  const auto f1 = std::find(names.begin(), names.end(), "F1") - names.begin();
  for (int checked = 0; checked < 2 && std::getline(lines, row); ++checked) {
    const auto cells = Split(row);
    std::string command = std::string(TORSION_SIM) + " " + TORSION_MODELS_DIR +
                          "/DMF.yaml --scenario high --json" + flags;
    for (long i = 0; i < f1; ++i) command += " --set " + names[i] + "=" + cells[i];
    std::string json;
    ASSERT_EQ(Shell(command, &json), 0);
    EXPECT_EQ(nlohmann::json::parse(json)["objectives"]["F1"].get<double>(), std::stod(cells[f1]));
  }
  // Without the flags the folder holds another study.
  EXPECT_EQ(Shell(Opt("DMF", out.string(), "--no-refine --resume")), 2);
  for (const char* bad : {" --set J_s=0.5", " --set a_f=1", " --set k_v=-1", " --speeds 600:2000",
                          " --speeds 2000:600:5", " --protocol periodic"}) {
    const auto run = torsion::testing::RunCommand(Opt("DMF", (dir_ / "bad").string(), bad));
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_THAT(run.err, ::testing::HasSubstr(std::string(bad).substr(1, 5))) << bad;
    EXPECT_FALSE(fs::exists(dir_ / "bad/high/pareto.csv")) << bad;
  }
}

TEST_F(TorsionOpt, InvalidSearchOptionsNameTheirFlag) {
  const auto run = torsion::testing::RunCommand(
      std::string(TORSION_OPT) + " " + TORSION_MODELS_DIR +
      "/DMF.yaml --population 5 --generations 2 --quiet --out " + dir_.string());
  EXPECT_EQ(run.status, 2);
  EXPECT_THAT(run.err, ::testing::HasSubstr("--population: must satisfy population even"));
  EXPECT_FALSE(fs::exists(dir_ / "high/pareto.csv"));
}

}  // namespace
