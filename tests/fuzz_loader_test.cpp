// Fuzz-style robustness: truncated and mutated versions of every shipped model go through the
// loader and compiler; each must load or raise ModelError — never crash, hang or throw
// anything else. (The libFuzzer target of the CI hardening issue goes further.)
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "run_command.hpp"
#include "test_models.hpp"

namespace torsion {
namespace {

using testing::ReadFile;

// Ok if it loads, or fails as a ModelError with a location; anything else fails the test.
void Exercise(const std::string& text) {
  try {
    const auto model = Model::Compile(ParseModelSpec(text, "fuzz.yaml"));
    // A model that loads must also evaluate without crashing.
    const Evaluator evaluator(model, model->NominalParameters(), model->protocol(),
                              SpeedGrid{600, 2000, 3});
    std::vector<double> objectives(evaluator.objective_count());
    evaluator.Evaluate(model->design_space().nominal.data(), objectives.data());
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("fuzz.yaml", 0), 0u) << e.what();
  }
}

class ShippedModelFuzz : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedModelFuzz, TruncationsNeverCrash) {
  const std::string text = ReadFile(std::string(TORSION_MODELS_DIR) + "/" + GetParam() + ".yaml");
  ASSERT_FALSE(text.empty());
  for (std::size_t cut = 0; cut < text.size(); cut += 7) Exercise(text.substr(0, cut));
}

TEST_P(ShippedModelFuzz, MutationsNeverCrash) {
  const std::string text = ReadFile(std::string(TORSION_MODELS_DIR) + "/" + GetParam() + ".yaml");
  std::mt19937 rng(12345);
  const std::string alphabet = " :{}[],-.0123456789eE_#\n\tabcxyzJkpv'\"&*!|>%@`";
  for (int trial = 0; trial < 1500; ++trial) {
    std::string mutated = text;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % mutated.size();
      switch (rng() % 4) {
        case 0: mutated[pos] = alphabet[rng() % alphabet.size()]; break;  // replace
        case 1: mutated.erase(pos, 1 + rng() % 8); break;                 // delete
        case 2: mutated.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
        default: {  // duplicate a line
          const std::size_t begin = mutated.rfind('\n', pos);
          const std::size_t end = mutated.find('\n', pos);
          if (begin != std::string::npos && end != std::string::npos)
            mutated.insert(end, mutated.substr(begin, end - begin));
        }
      }
      if (mutated.empty()) break;
    }
    Exercise(mutated);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedModelFuzz,
                         ::testing::Values("psptsTMF", "psptTMF", "pstsTMF", "ptsTMF", "DMF",
                                           "DMF_CPVA"));

}  // namespace
}  // namespace torsion
