// Long runs that survive: SIGKILL or SIGINT in the middle of torsion-opt, then --resume, ends
// with the same pareto.csv, byte for byte, as a run that was never interrupted.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "run_command.hpp"
#include "temp_dir.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

using torsion::testing::ReadFile;

// A checkpoint after every generation unless `checkpoint_every` [s] says otherwise.
std::vector<std::string> OptArgs(const fs::path& out, const std::vector<std::string>& extra,
                                 const std::string& generations = "250",
                                 const std::string& checkpoint_every = "0") {
  std::vector<std::string> args = {
      TORSION_OPT,      std::string(TORSION_MODELS_DIR) + "/psptsTMF.yaml",
      "--scenario",     "high",
      "--population",   "60",
      "--generations",  generations,
      "--seed",         "3",
      "--quiet",        "--checkpoint-every",
      checkpoint_every, "--out",
      out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

pid_t Spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

int RunToEnd(const std::vector<std::string>& args) { return Wait(Spawn(args)); }

// Waits until the run's checkpoint reaches `generation`; false if the run ended first.
bool WaitForGeneration(const fs::path& checkpoint, int generation, pid_t pid) {
  for (int i = 0; i < 20000; ++i) {
    if (fs::exists(checkpoint)) {
      try {
        const auto json = nlohmann::json::parse(ReadFile(checkpoint));
        if (json["state"]["generation"].get<int>() >= generation) return true;
      } catch (const std::exception&) {
        ADD_FAILURE() << "a checkpoint was half-written";
      }
    }
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

class Resume : public ::testing::Test {
 protected:
  torsion::testing::TempDir tmp_{"torsion_resume"};
  const fs::path dir_ = tmp_.path;
};

TEST_F(Resume, SigkillThenResumeGivesTheSameFront) {
  ASSERT_EQ(RunToEnd(OptArgs(dir_ / "whole", {"--no-refine"})), 0);
  const pid_t pid = Spawn(OptArgs(dir_ / "killed", {"--no-refine"}));
  ASSERT_TRUE(WaitForGeneration(dir_ / "killed/high/checkpoint.json", 40, pid));
  kill(pid, SIGKILL);
  EXPECT_EQ(Wait(pid), -SIGKILL);
  // Whatever is there is whole: the checkpoint parses, no temporary file is mistaken for it.
  EXPECT_NO_THROW(nlohmann::json::parse(ReadFile(dir_ / "killed/high/checkpoint.json")));
  EXPECT_FALSE(fs::exists(dir_ / "killed/high/pareto.csv"));
  ASSERT_EQ(RunToEnd(OptArgs(dir_ / "killed", {"--no-refine", "--resume"})), 0);
  const std::string whole = ReadFile(dir_ / "whole/high/pareto.csv");
  EXPECT_FALSE(whole.empty());
  EXPECT_EQ(ReadFile(dir_ / "killed/high/pareto.csv"), whole);
}

TEST_F(Resume, SigintWritesAPartialFrontAndResumesWithRefinement) {
  ASSERT_EQ(RunToEnd(OptArgs(dir_ / "whole", {"--threads", "1"})), 0);
  const pid_t pid = Spawn(OptArgs(dir_ / "stopped", {"--threads", "2"}));
  ASSERT_TRUE(WaitForGeneration(dir_ / "stopped/high/checkpoint.json", 30, pid));
  kill(pid, SIGINT);
  EXPECT_EQ(Wait(pid), 130);
  const auto summary = nlohmann::json::parse(ReadFile(dir_ / "stopped/high/summary.json"));
  EXPECT_TRUE(summary["partial"].get<bool>());
  EXPECT_LT(summary["generations_done"].get<int>(), 250);
  EXPECT_THAT(ReadFile(dir_ / "stopped/high/pareto.csv"), ::testing::HasSubstr("J_p,"));
  ASSERT_EQ(RunToEnd(OptArgs(dir_ / "stopped", {"--resume", "--threads", "2"})), 0);
  EXPECT_EQ(ReadFile(dir_ / "stopped/high/pareto.csv"), ReadFile(dir_ / "whole/high/pareto.csv"));
  EXPECT_FALSE(
      nlohmann::json::parse(ReadFile(dir_ / "stopped/high/summary.json"))["partial"].get<bool>());
}

TEST_F(Resume, ChangedSettingsAreRefusedAndForeignFoldersKept) {
  ASSERT_EQ(RunToEnd(OptArgs(dir_, {"--no-refine"}, "3")), 0);
  const std::string before = ReadFile(dir_ / "high/pareto.csv");
  EXPECT_EQ(RunToEnd(OptArgs(dir_, {"--no-refine", "--resume"}, "4")), 2);
  EXPECT_EQ(RunToEnd(OptArgs(dir_, {"--no-refine"}, "4")), 2);  // another study's folder
  EXPECT_EQ(ReadFile(dir_ / "high/pareto.csv"), before);
  EXPECT_EQ(RunToEnd(OptArgs(dir_, {"--no-refine", "--force"}, "4")), 0);
  EXPECT_NE(ReadFile(dir_ / "high/pareto.csv"), before);
}

// The fingerprint is of what changes results: a comment, a number spelt otherwise (1.0e5 as
// 100000) or the sensitivity block (which torsion-opt never runs) leave the folder the study's
// own, so it resumes; a physical value does not.
TEST_F(Resume, EditsThatChangeNoResultKeepTheFolder) {
  const fs::path models = dir_ / "models";
  fs::create_directories(models);
  for (const char* name : {"psptsTMF.yaml", "DMF.yaml"})
    fs::copy_file(fs::path(TORSION_MODELS_DIR) / name, models / name);
  const fs::path model = models / "psptsTMF.yaml";
  const auto run = [&](const std::string& extra) {
    return torsion::testing::RunCommand(std::string(TORSION_OPT) + " " + model.string() +
                                        " --scenario high --population 20 --generations 3 "
                                        "--no-refine --quiet --out " +
                                        (dir_ / "out").string() + " " + extra);
  };
  ASSERT_EQ(run("").status, 0);
  const std::string before = ReadFile(dir_ / "out/high/pareto.csv");
  std::string text = ReadFile(model);
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(model) << text;
  };
  replace("k_v: 1.0e5", "k_v: 100000");
  replace("\ndesign:", "\n# the design space, commented anew\ndesign:");
  replace("cov: 0.1", "cov: 0.2");
  const auto same = run("--resume");
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(ReadFile(dir_ / "out/high/pareto.csv"), before);
  replace("k_v: 100000", "k_v: 200000");
  const auto changed = run("--resume");
  EXPECT_EQ(changed.status, 2);
  EXPECT_THAT(changed.err, ::testing::HasSubstr("first difference: 'model_content'"));
}

// With checkpoints at most every 1000 s only the first, the last and the one at the stop are
// written; a stopped run still resumes to the same front.
TEST_F(Resume, ThrottledCheckpointsStillResumeExactly) {
#ifdef TORSION_SANITIZED
  const std::string generations =
      "200";  // sanitized code is ~30× slower: still running at the stop
#else
  const std::string generations = "1500";
#endif
  ASSERT_EQ(RunToEnd(OptArgs(dir_ / "whole", {"--no-refine"}, generations)), 0);
  const auto whole = nlohmann::json::parse(ReadFile(dir_ / "whole/high/checkpoint.json"));
  EXPECT_EQ(whole["state"]["generation"].get<int>(), std::stoi(generations));  // always the last
  const pid_t pid = Spawn(OptArgs(dir_ / "stopped", {"--no-refine"}, generations, "1000"));
  ASSERT_TRUE(WaitForGeneration(dir_ / "stopped/high/checkpoint.json", 0, pid));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(pid, SIGINT);
  ASSERT_EQ(Wait(pid), 130);
  const auto summary = nlohmann::json::parse(ReadFile(dir_ / "stopped/high/summary.json"));
  const auto stopped = nlohmann::json::parse(ReadFile(dir_ / "stopped/high/checkpoint.json"));
  EXPECT_GT(stopped["state"]["generation"].get<int>(), 0);  // written at the stop
  EXPECT_EQ(stopped["state"]["generation"], summary["generations_done"]);
  ASSERT_EQ(RunToEnd(OptArgs(dir_ / "stopped", {"--no-refine", "--resume"}, generations, "1000")),
            0);
  EXPECT_EQ(ReadFile(dir_ / "stopped/high/pareto.csv"), ReadFile(dir_ / "whole/high/pareto.csv"));
}

// a second run into a folder that a running one holds is refused before it
// touches anything; a killed run leaves no stale lock.
TEST_F(Resume, ConcurrentRunIntoTheSameFolderIsRefused) {
  const pid_t first = Spawn(OptArgs(dir_, {"--no-refine"}));
  ASSERT_TRUE(WaitForGeneration(dir_ / "high/checkpoint.json", 5, first));
  const auto second =
      torsion::testing::RunCommand(std::string(TORSION_OPT) + " " + TORSION_MODELS_DIR +
                                   "/psptsTMF.yaml --scenario high --population 20 --generations 2 "
                                   "--seed 9 --force --quiet --out " +
                                   dir_.string());
  EXPECT_EQ(second.status, 2);
  EXPECT_THAT(second.err, ::testing::HasSubstr("another run is writing into this folder"));
  kill(first, SIGKILL);
  EXPECT_EQ(Wait(first), -SIGKILL);
  // The first run's checkpoint is its own: the refused run wrote nothing.
  const auto checkpoint = nlohmann::json::parse(ReadFile(dir_ / "high/checkpoint.json"));
  EXPECT_EQ(checkpoint["fingerprint"]["seed"].get<int>(), 3);
  EXPECT_EQ(RunToEnd(OptArgs(dir_, {"--no-refine", "--resume"}, "250")), 0);
}

// SIGINT during the refinement of a costly model (DMF_arc on 3 speeds over 1.5 s: a point takes
// seconds) stops it within an iteration, writes the partly refined front as partial and exits
// 130; --resume then repeats the refinement and ends as a run that never stopped.
TEST_F(Resume, SigintDuringTheRefinementStopsIt) {
#ifdef TORSION_SANITIZED
  GTEST_SKIP() << "three refinements of a nonlinear model: too slow under the sanitizers";
#endif
  std::ifstream in(std::string(TORSION_MODELS_DIR) + "/DMF_arc.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("points: 141"), 11, "points: 3");
  yaml.replace(yaml.find("duration: 9.3"), 13, "duration: 1.5");
  yaml.replace(yaml.find("baseline: DMF.yaml"), 18,
               "baseline: " + std::string(TORSION_MODELS_DIR) + "/DMF.yaml");
  fs::create_directories(dir_);
  const fs::path model = dir_ / "arc6.yaml";
  std::ofstream(model) << yaml;
  const auto args = [&](const fs::path& out, const std::vector<std::string>& extra) {
    std::vector<std::string> a = {
        TORSION_OPT, model.string(),  "--scenario", "low",     "--population",
        "4",         "--generations", "1",          "--quiet", "--checkpoint-every",
        "0",         "--out",         out.string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const pid_t pid = Spawn(args(dir_ / "stopped", {}));
  ASSERT_TRUE(WaitForGeneration(dir_ / "stopped/low/checkpoint.json", 1, pid));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // into the refinement
  const auto asked = std::chrono::steady_clock::now();
  kill(pid, SIGINT);
  EXPECT_EQ(Wait(pid), 130);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  const auto summary = nlohmann::json::parse(ReadFile(dir_ / "stopped/low/summary.json"));
  EXPECT_TRUE(summary["partial"].get<bool>());
  EXPECT_TRUE(fs::exists(dir_ / "stopped/low/pareto.csv"));
  ASSERT_EQ(RunToEnd(args(dir_ / "stopped", {"--resume"})), 0);
  ASSERT_EQ(RunToEnd(args(dir_ / "whole", {})), 0);
  EXPECT_EQ(ReadFile(dir_ / "stopped/low/pareto.csv"), ReadFile(dir_ / "whole/low/pareto.csv"));
  std::cout << "[ refinement stop ] exit 130 " << seconds << " s after SIGINT\n";
}

}  // namespace
