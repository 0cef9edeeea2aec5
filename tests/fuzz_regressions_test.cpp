// Every input that ever crashed the libFuzzer target (tests/data/fuzz_regressions/) goes
// through the loader again: it must load or fail with a ModelError, nothing else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_models.hpp"

namespace torsion {
namespace {

TEST(FuzzRegressions, EveryKeptInputLoadsOrFailsCleanly) {
  const std::filesystem::path dir =
      std::filesystem::path(TORSION_SOURCE_DIR) / "tests/data/fuzz_regressions";
  ASSERT_TRUE(std::filesystem::is_directory(dir));
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename() == "README.md") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    try {
      const auto model = Model::Compile(ParseModelSpec(text.str(), "fuzz.yaml"));
      const Evaluator evaluator(model, model->NominalParameters(), model->protocol(),
                                SpeedGrid{600, 2000, 3});
      std::vector<double> objectives(evaluator.objective_count());
      evaluator.Evaluate(model->design_space().nominal.data(), objectives.data());
    } catch (const ModelError&) {
    }
    ++count;
  }
  std::cout << count << " kept fuzzer inputs replayed\n";
}

}  // namespace
}  // namespace torsion
