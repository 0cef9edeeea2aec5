// ModelCompiler (internal): turns a ModelSpec into a Model — the passes, in order, and their
// scratch — as MuJoCo's compiler turns an mjSpec into an mjModel. Each pass fills parts of the
// Model it derives from (so the parts need no setter each); Run() hands out the Model part
// alone, immutable from then on. Model::Compile is the way in.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "torsion/model.hpp"

namespace torsion::internal {

class ModelCompiler : private Model {
 public:
  explicit ModelCompiler(ModelSpec spec);
  // Throws ModelError naming the file, line, column and key of the first problem found.
  std::shared_ptr<const Model> Run();

 private:
  // The passes of Run, in order (model_compiler.cpp, and beside their elements:
  // model_pendulums.cpp, model_engines.cpp, model_shafts.cpp, model_modal_damping.cpp,
  // model_structure.cpp).
  void CompileParameters();
  void CompileNodes();
  void CompileCouplings();
  void CompileLaw(const CouplingSpec& spec, Coupling& coupling);
  void CompileShaft(const CouplingSpec& spec, Coupling& coupling);
  void CompilePendulums();
  void CompileGears();
  void CompileTorques();
  void CompileEngines();
  void CompileModalDamping();
  void CheckMassless() const;
  void CheckScenarios() const;
  void CompileSignals();
  void CompileObjectives();
  void CheckStudy() const;
  void CheckValues();
  void CheckGrounded();
  void CheckBalancingTorques(const Network& net) const;
  void CheckModalDamping() const;

  // A value as a constant or a parameter index; records what the parameter must satisfy.
  ValueRef ResolveValue(const ValueSpec& value, bool positive, bool non_negative,
                        const std::string& used_as);
  // Warns, at the value's key, when its nominal value lies outside [low, high] (`what` says why
  // that is implausible and in which unit it is meant): legal, but hardly what was meant.
  void WarnOutside(const ValueSpec& spec, const ValueRef& value, double low, double high,
                   const std::string& what);
  // A torque value: its ValueRef, or (a table) a constant 0 with the table checked.
  ValueRef ResolveTabled(const ValueSpec& value);
  int NodeDof(const std::string& name, const SourceMark& mark, const std::string& path) const;
  // The node indices of a coupling's or gear's `between` (kind "coupling" or "gear"), checked:
  // a name of its own, two different nodes. Instantiated for CouplingSpec and GearSpec.
  template <typename Spec>
  std::pair<int, int> Ends(const Spec& spec, const std::string& kind) const;

  std::map<std::string, int> node_dof_;  // node name → dof, −1 for a shaft
};

}  // namespace torsion::internal
