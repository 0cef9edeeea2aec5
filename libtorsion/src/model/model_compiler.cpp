#include "model/model_compiler.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

namespace torsion {

std::shared_ptr<const Model> Model::Compile(ModelSpec spec) {
  return internal::ModelCompiler(std::move(spec)).Run();
}

namespace internal {

ModelCompiler::ModelCompiler(ModelSpec spec) { spec_ = std::move(spec); }

std::shared_ptr<const Model> ModelCompiler::Run() {
  CompileParameters();
  CompileNodes();
  CompileCouplings();
  CompilePendulums();
  CompileGears();
  CompileTorques();
  CompileEngines();
  CompileModalDamping();
  CheckMassless();
  CheckScenarios();
  CompileSignals();
  CompileObjectives();
  CheckStudy();
  CheckValues();
  CheckGrounded();
  CheckModalDamping();
  // The compiled part alone: the passes' scratch (node_dof_) stays here.
  return std::make_shared<const Model>(std::move(static_cast<Model&>(*this)));
}

ValueRef ModelCompiler::ResolveValue(const ValueSpec& value, bool positive, bool non_negative,
                                     const std::string& used_as) {
  ValueRef ref;
  if (value.parameter.empty()) {
    ref.constant = value.number;
    if (positive && !(value.number > 0))
      throw ModelError(value.mark, value.key_path, "the " + used_as + " must be positive");
    if (non_negative && value.number < 0)
      throw ModelError(value.mark, value.key_path, "the " + used_as + " must not be negative");
    return ref;
  }
  ref.parameter = FindParameter(value.parameter);
  if (ref.parameter < 0)
    throw ModelError(value.mark, value.key_path,
                     "unknown parameter '" + value.parameter + "'" +
                         DidYouMean(value.parameter, parameter_names_) +
                         " (define it under 'parameters' or 'design')");
  Constraint& c = constraints_[ref.parameter];
  if ((positive && !c.positive) || (non_negative && !c.positive && !c.non_negative)) {
    c.positive = c.positive || positive;
    c.non_negative = c.non_negative || non_negative;
    c.used_as = used_as;
  }
  return ref;
}

void ModelCompiler::WarnOutside(const ValueSpec& spec, const ValueRef& value, double low,
                                double high, const std::string& what) {
  const double v = value.Get(nominal_.data());
  if (v < low || v > high)
    warnings_.push_back(LocatedText(spec.mark, spec.key_path, ShortestText(v) + ": " + what));
}

// Design parameters first, then fixed ones; one namespace.
void ModelCompiler::CompileParameters() {
  auto add = [&](const std::string& name, double value, const SourceMark& mark) {
    if (FindParameter(name) >= 0)
      throw ModelError(mark, name, "parameter '" + name + "' is defined twice");
    parameter_names_.push_back(name);
    parameter_marks_.push_back(mark);
    nominal_.push_back(value);
    constraints_.emplace_back();
  };
  for (const auto& d : spec_.design) {
    add(d.name, d.nominal, d.mark);
    design_.names.push_back(d.name);
    design_.lower.push_back(d.lower);
    design_.upper.push_back(d.upper);
    design_.nominal.push_back(d.nominal);
  }
  for (const auto& p : spec_.parameters) add(p.name, p.value, p.mark);
}

void ModelCompiler::CompileNodes() {
  for (const auto& n : spec_.nodes) {
    if (n.is_shaft) {
      node_dof_[n.name] = -1;
      continue;
    }
    node_dof_[n.name] = static_cast<int>(dof_names_.size());
    dof_names_.push_back(n.name);
    // A literal 0 is a massless node; a parameter inertia must stay positive.
    const bool massless = n.inertia.parameter.empty() && n.inertia.number == 0.0;
    massless_.push_back(massless);
    reduced_ = reduced_ || massless;
    inertia_.push_back(
        massless ? ValueRef{}
                 : ResolveValue(n.inertia, true, false, "inertia of node '" + n.name + "'"));
    if (!massless)
      WarnOutside(n.inertia, inertia_.back(), 1e-9, 1e7,
                  "an inertia [kg·m²] no driveline part has (a gear 1e-3, a flywheel 1, a truck "
                  "1e4); a node without inertia is written 0 (massless, condensed out)");
  }
  if (dof_names_.empty())
    throw ModelError(SourceMark{spec_.file, 0, 0}, "nodes", "the model has no inertia node");
}

int ModelCompiler::NodeDof(const std::string& name, const SourceMark& mark,
                           const std::string& path) const {
  const auto it = node_dof_.find(name);
  if (it == node_dof_.end()) {
    std::vector<std::string> names;
    for (const auto& n : spec_.nodes) names.push_back(n.name);
    throw ModelError(mark, path, "unknown node '" + name + "'" + DidYouMean(name, names));
  }
  return it->second;
}

template <typename Spec>
std::pair<int, int> ModelCompiler::Ends(const Spec& spec, const std::string& kind) const {
  const std::string path = kind + "s." + spec.name;
  if (node_dof_.count(spec.name))
    throw ModelError(spec.mark, path,
                     "a " + kind + " cannot share the name of node '" + spec.name + "'");
  const int from = NodeDof(spec.from, spec.from_mark, path + ".between");
  const int to = NodeDof(spec.to, spec.to_mark, path + ".between");
  if (spec.from == spec.to)
    throw ModelError(spec.from_mark, path + ".between", "a " + kind + " needs two different nodes");
  return {from, to};
}
template std::pair<int, int> ModelCompiler::Ends(const CouplingSpec&, const std::string&) const;
template std::pair<int, int> ModelCompiler::Ends(const GearSpec&, const std::string&) const;

void ModelCompiler::CompileCouplings() {
  for (const auto& c : spec_.couplings) {
    const std::string path = "couplings." + c.name;
    Coupling k;
    std::tie(k.from, k.to) = Ends(c, "coupling");
    k.chain = {k.from, k.to};
    if (k.from < 0 && k.to < 0)
      throw ModelError(c.from_mark, path + ".between",
                       "a coupling between two shafts has no effect");
    if (c.has_shaft)
      CompileShaft(c, k);
    else if (!c.staged)
      k.stiffness =
          ResolveValue(c.stiffness, false, true, "stiffness of coupling '" + c.name + "'");
    k.damping = ResolveValue(c.damping, false, true, "damping of coupling '" + c.name + "'");
    if (c.HasLaw()) CompileLaw(c, k);
    couplings_.push_back(k);
  }
}

void ModelCompiler::CompileLaw(const CouplingSpec& c, Coupling& k) {
  const std::string of = " of coupling '" + c.name + "'";
  auto resolve = [&](const std::vector<ValueSpec>& values, bool positive, const std::string& what) {
    std::vector<ValueRef> refs;
    for (const auto& v : values) refs.push_back(ResolveValue(v, positive, !positive, what + of));
    return refs;
  };
  k.has_law = true;
  if (c.staged) {
    k.breaks = resolve(c.spring.breaks, true, "spring break");
    k.stages = resolve(c.spring.stiffness, false, "stage stiffness");
  }
  if (c.has_coast) {
    k.coast_breaks = resolve(c.coast.breaks, true, "coast spring break");
    k.coast_stages = resolve(c.coast.stiffness, false, "coast stage stiffness");
  }
  k.backlash = ResolveValue(c.backlash, false, true, "backlash" + of);
  // Legal, but hardly meant: a gear's gap is a fraction of a degree, not half a turn.
  if (const double gap = k.backlash.Get(nominal_.data()); gap > 3.14159265358979323846)
    warnings_.push_back(
        LocatedText(c.backlash.mark, c.backlash.key_path,
                    "a backlash of " + ShortestText(gap) +
                        " rad is more than half a turn (the total gap, in radians)"));
  physics_ = std::max(physics_, NetworkPhysics::kPiecewiseLinear);
  const FrictionSpec& f = c.friction;
  k.friction = f.law;
  if (!f.law) return;
  const FrictionLaw& law = *f.law;
  // The sliding torque first, then the holding one, then the rest in the law's order (the
  // order in which a shared parameter's constraints are recorded).
  std::vector<int> order = {law.sliding};
  if (law.holding >= 0) order.push_back(law.holding);
  for (int i = 0; i < static_cast<int>(law.values.size()); ++i)
    if (i != law.sliding && i != law.holding) order.push_back(i);
  k.friction_values.resize(law.values.size());
  for (int i : order) {
    const FrictionValue& value = law.values[i];
    k.friction_values[i] =
        f.given[i] || value.absent_as < 0
            ? ResolveValue(f.values[i], value.positive, !value.positive, value.meaning + of)
            : k.friction_values[value.absent_as];
  }
  if (law.rates) physics_ = NetworkPhysics::kSmooth;
}

void ModelCompiler::CompileTorques() {
  for (const auto& t : spec_.torques) {
    const std::string path = "torques." + t.name;
    const int dof = NodeDof(t.node, t.node_mark, path + ".on");
    if (dof < 0)
      throw ModelError(
          t.node_mark, path + ".on",
          "a torque on shaft '" + t.node + "' has no effect: the shaft's motion is prescribed");
    mean_torques_.push_back(
        {dof, t.balance ? ValueRef{} : ResolveTabled(t.mean), t.mean.table, t.balance});
    if (!t.profile.empty()) {
      if (const std::string problem = t.profile.Problem(); !problem.empty())
        throw ModelError(t.profile_mark, path + ".profile", problem);
      profiles_.emplace_back(dof, t.profile);
      double largest = 0.0;
      for (double v : t.profile.value) largest = std::max(largest, std::abs(v));
      if (largest > 1e7)
        warnings_.push_back(LocatedText(t.profile_mark, path + ".profile",
                                        "a torque of " + ShortestText(largest) +
                                            " N·m: ten times a ship engine's (the values are "
                                            "in N·m)"));
      warnings_.push_back(LocatedText(t.profile_mark, path + ".profile",
                                      "acts in time histories and run-ups (--time, --runup); "
                                      "evaluations, sweeps and studies leave it out"));
    }
    for (const auto& h : t.harmonics)
      harmonics_.push_back(Harmonic{dof, h.order, ResolveTabled(h.amplitude),
                                    ResolveTabled(h.phase), h.amplitude.table, h.phase.table});
  }
}

ValueRef ModelCompiler::ResolveTabled(const ValueSpec& value) {
  if (value.table.empty()) return ResolveValue(value, false, false, "");
  if (const std::string problem = value.table.Problem(); !problem.empty())
    throw ModelError(value.mark, value.key_path, problem);
  tabled_torques_ = true;
  const double low = spec_.speeds.from_rpm, high = spec_.speeds.to_rpm;
  if (low < value.table.rpm.front() || high > value.table.rpm.back())
    warnings_.push_back(LocatedText(
        value.mark, value.key_path,
        "the table covers " + ShortestText(value.table.rpm.front()) + "–" +
            ShortestText(value.table.rpm.back()) + " rpm, the speeds " + ShortestText(low) + "–" +
            ShortestText(high) + " rpm: beyond its rows it holds the end values"));
  return ValueRef{};
}

// Scenarios override fixed parameters only.
void ModelCompiler::CheckScenarios() const {
  for (const auto& sc : spec_.scenarios) {
    for (const auto& v : sc.values) {
      const std::string path = "scenarios." + sc.name + "." + v.name;
      const int index = FindParameter(v.name);
      if (index < 0)
        throw ModelError(
            v.mark, path,
            "unknown parameter '" + v.name + "'" + DidYouMean(v.name, parameter_names_));
      if (index < design_.size())
        throw ModelError(v.mark, path,
                         "'" + v.name + "' is a design parameter; scenarios set fixed parameters");
    }
  }
}

void ModelCompiler::CompileSignals() {
  for (std::size_t i = 0; i < spec_.couplings.size(); ++i) {
    signal_names_.push_back(spec_.couplings[i].name + ".torque");
    signals_.push_back(Signal{Signal::Kind::kCouplingTorque, static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < dof_names_.size(); ++i) {
    signal_names_.push_back(dof_names_[i] + ".angle");
    signals_.push_back(Signal{Signal::Kind::kAngle, static_cast<int>(i)});
    signal_names_.push_back(dof_names_[i] + ".speed");
    signals_.push_back(Signal{Signal::Kind::kSpeed, static_cast<int>(i)});
  }
}

void ModelCompiler::CompileObjectives() {
  for (const auto& o : spec_.objectives) {
    const std::string path = "objectives." + o.name;
    Objective obj;
    obj.name = o.name;
    obj.kind = o.kind;
    if (o.kind->on_signal()) {
      obj.signal = FindSignal(o.signal);
      if (obj.signal < 0) {
        std::string list;
        for (const auto& n : signal_names_) list += (list.empty() ? "" : ", ") + n;
        throw ModelError(o.signal_mark, path + "." + o.kind->key(),
                         "unknown signal '" + o.signal + "'" + DidYouMean(o.signal, signal_names_) +
                             "; signals: " + list);
      }
    } else {
      for (std::size_t i = 0; i < o.parameters.size(); ++i) {
        const int index = FindParameter(o.parameters[i]);
        if (index < 0)
          throw ModelError(o.parameter_marks[i], path + "." + o.kind->key(),
                           "unknown parameter '" + o.parameters[i] + "'" +
                               DidYouMean(o.parameters[i], parameter_names_));
        obj.parameters.push_back(index);
      }
    }
    obj.divide_by = ResolveValue(o.divide_by, true, false, "divisor of objective '" + o.name + "'");
    objectives_.push_back(obj);
  }
}

// study.pareto names objectives of this model, and its reference point has one value each.
void ModelCompiler::CheckStudy() const {
  const auto& pareto = spec_.study.pareto;
  std::vector<std::string> names;
  for (const auto& o : objectives_) names.push_back(o.name);
  for (std::size_t i = 0; i < pareto.objective_marks.size(); ++i)
    if (FindObjective(pareto.objectives[i]) < 0)
      throw ModelError(pareto.objective_marks[i], "study.pareto.objectives",
                       "unknown objective '" + pareto.objectives[i] + "'" +
                           DidYouMean(pareto.objectives[i], names));
  if (!pareto.options.reference.empty() &&
      pareto.options.reference.size() != pareto.objectives.size())
    throw ModelError(spec_.study.mark, "study.pareto.reference",
                     "needs one value per objective of study.pareto.objectives");
}

// Nominal, fixed, scenario values and bounds must be physically possible; a nominal outside
// its bounds and a design parameter no element uses (almost always a typo) are warnings.
void ModelCompiler::CheckValues() {
  const std::string& file = spec_.file;
  CheckPhysical(nominal_);
  for (const auto& sc : spec_.scenarios) {
    for (const auto& v : sc.values)
      CheckValue(FindParameter(v.name), v.value, v.mark, "scenarios." + sc.name + "." + v.name);
    CheckPhysical(ScenarioParameters(sc.name));
  }
  auto where = [&](const DesignParameterSpec& d) {
    return file + ":" + std::to_string(d.mark.line) + ":" + std::to_string(d.mark.column) +
           ": design." + d.name;
  };
  for (int i = 0; i < design_.size(); ++i) {
    const auto& d = spec_.design[i];
    CheckValue(i, d.lower, d.mark, "design." + d.name + ".bounds");
    CheckValue(i, d.upper, d.mark, "design." + d.name + ".bounds");
    if (d.nominal < d.lower || d.nominal > d.upper)
      warnings_.push_back(where(d) + ": nominal " + ShortestText(d.nominal) +
                          " lies outside the bounds [" + ShortestText(d.lower) + ", " +
                          ShortestText(d.upper) + "]");
  }
  for (int i = 0; i < design_.size(); ++i) {
    bool used = false;
    for (const auto& o : objectives_)
      for (int p : o.parameters) used = used || p == i;
    if (!used && constraints_[i].used_as.empty())
      warnings_.push_back(where(spec_.design[i]) + ": not used by any element");
  }
}

}  // namespace internal
}  // namespace torsion
