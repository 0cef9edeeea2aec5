// libFuzzer target: any bytes through the model loader and compiler, and a model that loads
// through one evaluation. A ModelError is the expected answer to bad input; anything else —
// another exception, a sanitizer report, a hang, memory without bound — is a bug. Inputs that
// ever crashed or stalled this target are kept in tests/data/fuzz_regressions/ and replayed by
// fuzz_regressions_test.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "torsion/evaluator.hpp"
#include "torsion/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto model = torsion::Model::Compile(torsion::ParseModelSpec(text, "fuzz.yaml"));
    if (model->dof_names().size() > 64) return 0;  // keep each input fast
    // A valid window may be up to 1e5 s long; the fuzzer looks for crashes, not for long runs.
    torsion::Protocol protocol = model->protocol();
    protocol.start_s = std::min(protocol.start_s, 0.5);
    protocol.duration_s = std::min(protocol.duration_s, 0.5);
    const torsion::Evaluator evaluator(model, model->NominalParameters(), protocol,
                                       torsion::SpeedGrid{600, 2000, 3});
    std::vector<double> objectives(evaluator.objective_count());
    evaluator.Evaluate(model->design_space().nominal.data(), objectives.data());
  } catch (const torsion::ModelError&) {
  }
  return 0;
}
