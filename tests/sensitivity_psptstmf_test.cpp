// Sensitivity of the nominal psptsTMF (paper section 3, Figure 2): M-DRM and Sobol agree, and
// J_p and k_ps are the two most influential parameters of F1 and F3, as the paper finds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "mdrm/mdrm.hpp"
#include "run_command.hpp"
#include "sobol/sobol.hpp"
#include "test_models.hpp"
#include "torsion/evaluator_problem.hpp"

namespace torsion {
namespace {

class NominalPsptsTmf : public ::testing::TestWithParam<const char*> {};

TEST_P(NominalPsptsTmf, MdrmAndSobolAgreeWithinOneHundredth) {
  const auto model = testing::ShippedModel("psptsTMF");
  const Evaluator evaluator(model, model->ScenarioParameters(GetParam()), model->protocol(),
                            model->speeds());
  const EvaluatorProblem problem(evaluator, {0, 1, 2, 3, 4});
  SensitivityOptions options;  // normal, cov 0.1, 5 points: the paper's settings
  options.threads = 2;
  const auto mdrm = Mdrm().Analyze(problem, options);
  options.samples = 16384;
  options.bootstrap = 0;
  const auto sobol = SobolIndices().Analyze(problem, options);
  EXPECT_EQ(mdrm.evaluations, 9 * 5 + 1);
  double worst = 0;
  for (int o = 0; o < 5; ++o)
    for (int i = 0; i < 9; ++i) {
      worst = std::max(worst, std::abs(mdrm.total[o][i] - sobol.total[o][i]));
      EXPECT_NEAR(mdrm.total[o][i], sobol.total[o][i], 0.01)
          << mdrm.objectives[o] << " " << mdrm.parameters[i];
    }
  std::cout << GetParam() << ": largest |M-DRM − Sobol| over all total indices " << worst << "\n";
  // J_p and k_ps lead for F1 (o = 0) and F3 (o = 2).
  for (int o : {0, 2}) {
    std::vector<int> order(9);
    for (int i = 0; i < 9; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return mdrm.total[o][a] > mdrm.total[o][b]; });
    const std::vector<std::string> top = {mdrm.parameters[order[0]], mdrm.parameters[order[1]]};
    EXPECT_TRUE(std::find(top.begin(), top.end(), "J_p") != top.end()) << mdrm.objectives[o];
    EXPECT_TRUE(std::find(top.begin(), top.end(), "k_ps") != top.end()) << mdrm.objectives[o];
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, NominalPsptsTmf, ::testing::Values("low", "high"));

TEST(TorsionGsa, JsonContract) {
  const auto run =
      testing::RunCommand(std::string(TORSION_GSA) + " " + TORSION_MODELS_DIR +
                          "/DMF.yaml --scenario high --json --out /tmp/torsion_gsa_test");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["method"], "mdrm");
  EXPECT_EQ(json["evaluations"], 4 * 5 + 1);
  const double total =
      json["indices"]["F2"]["J_p"].get<double>() + json["indices"]["F2"]["J_s"].get<double>();
  EXPECT_GT(total, 0.99);  // F2 is additive in J_p, J_s: the indices sum to one
  EXPECT_EQ(json["indices"]["F2"]["k_ps"].get<double>(), 0.0);
  EXPECT_EQ(testing::RunCommand(std::string(TORSION_GSA) + " " + TORSION_MODELS_DIR +
                                "/DMF.yaml --method nope")
                .status,
            2);
}

// --protocol, --set and --speeds act on the model and are recorded in gsa_<method>.json.
TEST(TorsionGsa, RecordsTheFlagsThatChangeTheModel) {
  const std::string dir = "/tmp/torsion_gsa_flags_" + std::to_string(::getpid());
  const auto run = testing::RunCommand(std::string(TORSION_GSA) + " " + TORSION_MODELS_DIR +
                                       "/DMF.yaml --protocol steady --set a_e=1000 --speeds "
                                       "600:2000:15 --out " +
                                       dir);
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream file(dir + "/gsa_mdrm.json");
  const auto json = nlohmann::json::parse(file);
  EXPECT_EQ(json["protocol"], "steady");
  EXPECT_EQ(json["speeds"], nlohmann::json({600.0, 2000.0, 15}));
  EXPECT_EQ(json["set"], nlohmann::json({"a_e=1000"}));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace torsion
