// N evaluations of one design, for instruction counts that do not depend on the machine's load:
//   valgrind --tool=callgrind build/bench/evaluate_loop models/psptsTMF.yaml 1100
// minus the same with 100 gives the instructions of 1000 evaluations. The design: the
// published psptsTMF optimum (Table 1) for psptsTMF, else the model's nominal design; scenario
// low.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "published_designs.hpp"
#include "torsion/evaluator.hpp"
#include "torsion/model_io.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: evaluate_loop MODEL.yaml COUNT\n");
    return 2;
  }
  const auto model = torsion::LoadModel(argv[1]);
  const int count = std::atoi(argv[2]);
  const torsion::Evaluator evaluator(model, model->ScenarioParameters("low"), model->protocol(),
                                     model->speeds());
  const std::string models_dir = std::filesystem::path(argv[1]).parent_path().string();
  const auto published =
      torsion::testing::ReadPublishedDesigns(models_dir.empty() ? "." : models_dir);
  const auto* entry = torsion::testing::FindPublished(published, model->name(), "low");
  const std::vector<double> design =
      model->name() == "psptsTMF" && entry ? entry->design : model->design_space().nominal;
  std::vector<double> objectives(evaluator.objective_count());
  auto workspace = evaluator.MakeWorkspace();
  double sum = 0;
  for (int i = 0; i < count; ++i) {
    evaluator.Evaluate(design.data(), objectives.data(), *workspace);
    sum += objectives[0];
  }
  std::printf("mean F1 %.17g over %d evaluations\n", count > 0 ? sum / count : 0.0, count);
  return 0;
}
