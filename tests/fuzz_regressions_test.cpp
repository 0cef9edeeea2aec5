// The fuzzer's inputs replayed through the loader and one evaluation: every input that ever
// crashed the libFuzzer target (tests/data/fuzz_regressions/) must load or fail with a
// ModelError, nothing else; the corpus it starts from (the shipped models and
// tests/data/fuzz_seeds/) must load, and evaluate to finite objectives where it can be evaluated.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_models.hpp"

namespace torsion {
namespace {

namespace fs = std::filesystem;

// The inputs in `dir`: its files but the README (fuzzer artifacts have no extension).
std::vector<fs::path> InputsIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() != "README.md")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::shared_ptr<const Model> Load(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return Model::Compile(ParseModelSpec(text.str(), path.string()));
}

// The nominal design's objectives at three speeds; throws what the evaluator throws (a
// ModelError for an analysis the model does not support, such as an unbalanced free network).
std::vector<double> Evaluate(const Model& model, const std::shared_ptr<const Model>& shared) {
  const Evaluator evaluator(shared, model.NominalParameters(), model.protocol(),
                            SpeedGrid{600, 2000, 3});
  std::vector<double> objectives(evaluator.objective_count());
  evaluator.Evaluate(model.design_space().nominal.data(), objectives.data());
  return objectives;
}

TEST(FuzzRegressions, EveryKeptCrashLoadsOrFailsCleanly) {
  const fs::path dir = fs::path(TORSION_SOURCE_DIR) / "tests/data/fuzz_regressions";
  ASSERT_TRUE(fs::is_directory(dir));
  // A stall here (the folder's README) shows as this test running into ctest's timeout.
  const auto inputs = InputsIn(dir);
  EXPECT_FALSE(inputs.empty());
  for (const auto& file : inputs) {
    try {
      const auto model = Load(file);
      Evaluate(*model, model);
    } catch (const ModelError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(file.string(), 0), 0u) << e.what();
    }
  }
}

TEST(FuzzRegressions, TheFuzzersStartingCorpusLoads) {
  int count = 0;
  for (const fs::path& dir :
       {fs::path(TORSION_MODELS_DIR), fs::path(TORSION_SOURCE_DIR) / "tests/data/fuzz_seeds"}) {
    int in_dir = 0;
    for (const auto& file : InputsIn(dir)) {
      std::shared_ptr<const Model> model;
      ASSERT_NO_THROW(model = Load(file)) << file;
      try {
        for (double f : Evaluate(*model, model)) EXPECT_TRUE(std::isfinite(f)) << file;
      } catch (const ModelError& e) {  // a seed for modes alone, say
        std::cout << file.filename() << ": " << e.message() << "\n";
      }
      ++in_dir;
    }
    EXPECT_GE(in_dir, 3) << dir;
    count += in_dir;
  }
  std::cout << count << " corpus inputs loaded and evaluated\n";
}

}  // namespace
}  // namespace torsion
