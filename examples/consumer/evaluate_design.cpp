// Loads a model file and prints the objectives of its nominal design in its first scenario.
//   evaluate_design MODEL.yaml
#include <iostream>

#include "torsion/evaluator.hpp"
#include "torsion/model_io.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: evaluate_design MODEL.yaml\n";
    return 2;
  }
  try {
    const auto model = torsion::LoadModel(argv[1]);
    const auto scenarios = model->ScenarioNames();
    const torsion::Evaluator evaluator(
        model, model->ScenarioParameters(scenarios.empty() ? "" : scenarios.front()),
        model->protocol(), model->speeds());
    std::vector<double> objectives(evaluator.objective_count());
    evaluator.Evaluate(model->design_space().nominal.data(), objectives.data());
    const auto names = evaluator.objective_names();
    std::cout.precision(17);
    for (std::size_t i = 0; i < names.size(); ++i)
      std::cout << names[i] << " " << objectives[i] << "\n";
  } catch (const torsion::ModelError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
