#include "torsion/model.hpp"

#include <cmath>
#include <sstream>
#include <tuple>

namespace torsion {
namespace {

std::string Number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::vector<double> Values(const std::vector<ValueRef>& refs, const double* params) {
  std::vector<double> values;
  for (const auto& r : refs) values.push_back(r.Get(params));
  return values;
}

}  // namespace

CouplingLaw Model::MakeLaw(const Coupling& c, const double* params) {
  CouplingLaw law;
  SpringStages drive{Values(c.breaks, params), Values(c.stages, params)};
  if (c.stages.empty()) drive.stiffness = {c.stiffness.Get(params)};
  SpringStages coast = drive;
  if (!c.coast_stages.empty())
    coast = {Values(c.coast_breaks, params), Values(c.coast_stages, params)};
  law.elastic = ElasticLaw::Make(drive, coast, c.damping.Get(params), c.backlash.Get(params));
  Friction& f = law.friction;
  f.law = c.friction;
  f.coulomb = c.coulomb.Get(params);
  f.static_torque = c.static_torque.Get(params);
  f.speed = c.speed.Get(params);
  f.sigma0 = c.sigma0.Get(params);
  f.sigma1 = c.sigma1.Get(params);
  f.sigma2 = c.sigma2.Get(params);
  f.stribeck_speed = c.stribeck_speed.Get(params);
  return law;
}

int Model::FindParameter(const std::string& name) const {
  for (int i = 0; i < parameter_count(); ++i)
    if (parameter_names_[i] == name) return i;
  return -1;
}

int Model::FindSignal(const std::string& name) const {
  for (std::size_t i = 0; i < signal_names_.size(); ++i)
    if (signal_names_[i] == name) return static_cast<int>(i);
  return -1;
}

int Model::FindObjective(const std::string& name) const {
  for (std::size_t i = 0; i < objectives_.size(); ++i)
    if (objectives_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string Model::WhyNotLinear(int m) const {
  const Objective& objective = objectives_[m];
  if (objective.kind != ObjectiveSpec::Kind::kSum)
    return "'" + objective.name + "' is the std of a signal, not a sum of design parameters";
  const int d = design_.size();
  if (objective.divide_by.parameter >= 0 && objective.divide_by.parameter < d)
    return "'" + objective.name + "' is divided by the design parameter '" +
           parameter_names_[objective.divide_by.parameter] + "'";
  for (int p : objective.sum_params)
    if (p >= d)
      return "'" + objective.name + "' sums the fixed parameter '" + parameter_names_[p] +
             "' (a constant offset, which the refinement cannot yet carry)";
  return "";
}

std::vector<double> Model::NominalParameters() const { return nominal_; }

std::vector<std::string> Model::ScenarioNames() const {
  std::vector<std::string> names;
  for (const auto& s : spec_.scenarios) names.push_back(s.name);
  return names;
}

std::vector<double> Model::ScenarioParameters(const std::string& scenario) const {
  std::vector<double> params = nominal_;
  if (scenario.empty()) return params;
  for (const auto& s : spec_.scenarios) {
    if (s.name != scenario) continue;
    for (const auto& v : s.values) params[FindParameter(v.name)] = v.value;
    return params;
  }
  std::string list;
  for (const auto& s : spec_.scenarios) list += (list.empty() ? "" : ", ") + s.name;
  throw ModelError(SourceMark{spec_.file, 0, 0}, "scenarios",
                   "no scenario '" + scenario + "'" + DidYouMean(scenario, ScenarioNames()) +
                       "; the model has: " + (list.empty() ? "none" : list));
}

void Model::CheckValue(int parameter, double value, const SourceMark& mark,
                       const std::string& key_path) const {
  const Constraint& c = constraints_[parameter];
  const std::string& name = parameter_names_[parameter];
  if (!std::isfinite(value))
    throw ModelError(mark, key_path, name + " = " + Number(value) + " is not a finite number");
  if (c.positive && !(value > 0))
    throw ModelError(mark, key_path,
                     name + " = " + Number(value) + " is impossible: it is the " + c.used_as +
                         ", which must be positive");
  if (c.non_negative && value < 0)
    throw ModelError(mark, key_path,
                     name + " = " + Number(value) + " is impossible: it is the " + c.used_as +
                         ", which must not be negative");
}

void Model::Override(std::vector<double>& params, const std::string& name, double value) const {
  const int index = FindParameter(name);
  if (index < 0) {
    std::string list;
    for (const auto& p : parameter_names_) list += (list.empty() ? "" : ", ") + p;
    throw UsageError("--set " + name, "model '" + spec_.name + "' has no parameter '" + name + "'" +
                                          DidYouMean(name, parameter_names_) +
                                          "; its parameters: " + list);
  }
  try {
    CheckValue(index, value, SourceMark{}, "--set " + name);
  } catch (const ModelError& e) {  // a value given by a flag or keyword, not by the file
    throw UsageError(e.key_path(), e.message());
  }
  params[index] = value;
}

void Model::CheckPhysical(const std::vector<double>& params) const {
  for (int i = 0; i < parameter_count(); ++i)
    CheckValue(i, params[i], parameter_marks_[i], parameter_names_[i]);
  const ValueSpec* where = nullptr;
  const std::string problem = LawViolation(params.data(), &where);
  if (!problem.empty()) throw ModelError(where->mark, where->key_path, problem);
  SourceMark mark;
  std::string key_path;
  const std::string conflict = SpeedConflict(params.data(), &mark, &key_path);
  if (!conflict.empty()) throw ModelError(mark, key_path, conflict);
}

std::string Model::LawViolation(const double* params, const ValueSpec** where) const {
  for (std::size_t i = 0; i < couplings_.size(); ++i) {
    const Coupling& c = couplings_[i];
    const CouplingSpec& spec = spec_.couplings[i];
    if (c.has_shaft && !(c.inner_diameter.Get(params) < c.outer_diameter.Get(params))) {
      if (where) *where = &spec.shaft.inner_diameter;
      return "the inner diameter " + Number(c.inner_diameter.Get(params)) +
             " of a shaft must be below its outer diameter " + Number(c.outer_diameter.Get(params));
    }
    if (!c.has_law) continue;
    auto increasing = [&](const std::vector<ValueRef>& breaks, const StagesSpec& stages) {
      for (std::size_t b = 1; b < breaks.size(); ++b) {
        const double lower = breaks[b - 1].Get(params), upper = breaks[b].Get(params);
        if (!(upper > lower)) {
          if (where) *where = &stages.breaks[b];
          return "the breaks of a spring must increase: " + Number(upper) + " follows " +
                 Number(lower);
        }
      }
      return std::string();
    };
    std::string problem = increasing(c.breaks, spec.spring);
    if (problem.empty()) problem = increasing(c.coast_breaks, spec.coast);
    if (!problem.empty()) return problem;
    if ((c.friction == FrictionLaw::kLuGre ||
         (c.friction == FrictionLaw::kCoulomb && spec.friction.has_static)) &&
        c.static_torque.Get(params) < c.coulomb.Get(params)) {
      if (where) *where = &spec.friction.static_torque;
      return "the static friction torque " + Number(c.static_torque.Get(params)) +
             " is below the sliding one " + Number(c.coulomb.Get(params));
    }
  }
  return "";
}

ValueRef Model::ResolveValue(const ValueSpec& value, bool positive, bool non_negative,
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

std::shared_ptr<const Model> Model::Compile(ModelSpec spec) {
  std::shared_ptr<Model> model(new Model());
  model->spec_ = std::move(spec);
  model->CompileParameters();
  model->CompileNodes();
  model->CompileCouplings();
  model->CompilePendulums();
  model->CompileGears();
  model->CompileTorques();
  model->CompileModalDamping();
  model->CheckMassless();
  model->CheckScenarios();
  model->CompileSignals();
  model->CompileObjectives();
  model->CheckStudy();
  model->CheckValues();
  model->CheckGrounded();
  model->CheckModalDamping();
  model->node_dof_.clear();  // only the passes need it
  return model;
}

// Design parameters first, then fixed ones; one namespace.
void Model::CompileParameters() {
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

void Model::CompileNodes() {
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
  }
  if (dof_names_.empty())
    throw ModelError(SourceMark{spec_.file, 0, 0}, "nodes", "the model has no inertia node");
}

int Model::NodeDof(const std::string& name, const SourceMark& mark, const std::string& path) const {
  const auto it = node_dof_.find(name);
  if (it == node_dof_.end()) {
    std::vector<std::string> names;
    for (const auto& n : spec_.nodes) names.push_back(n.name);
    throw ModelError(mark, path, "unknown node '" + name + "'" + DidYouMean(name, names));
  }
  return it->second;
}

template <typename Spec>
std::pair<int, int> Model::Ends(const Spec& spec, const std::string& kind) const {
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
template std::pair<int, int> Model::Ends(const CouplingSpec&, const std::string&) const;
template std::pair<int, int> Model::Ends(const GearSpec&, const std::string&) const;

void Model::CompileCouplings() {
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

void Model::CompileLaw(const CouplingSpec& c, Coupling& k) {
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
  physics_ = std::max(physics_, NetworkPhysics::kPiecewiseLinear);
  const FrictionSpec& f = c.friction;
  k.friction = f.law;
  if (f.law == FrictionLaw::kNone) return;
  k.coulomb = ResolveValue(f.coulomb, false, true, "friction torque" + of);
  k.static_torque = f.law == FrictionLaw::kLuGre || f.has_static
                        ? ResolveValue(f.static_torque, false, true, "static friction torque" + of)
                        : k.coulomb;
  if (f.law == FrictionLaw::kTanh) k.speed = ResolveValue(f.speed, true, false, "tanh speed" + of);
  if (f.law == FrictionLaw::kLuGre) {
    k.sigma0 = ResolveValue(f.sigma0, true, false, "bristle stiffness sigma0" + of);
    k.sigma1 = ResolveValue(f.sigma1, false, true, "bristle damping sigma1" + of);
    k.sigma2 = ResolveValue(f.sigma2, false, true, "viscous friction sigma2" + of);
    k.stribeck_speed = ResolveValue(f.stribeck_speed, true, false, "Stribeck speed" + of);
  }
  if (f.law == FrictionLaw::kTanh || f.law == FrictionLaw::kLuGre)
    physics_ = NetworkPhysics::kSmooth;
}

void Model::CompileTorques() {
  for (const auto& t : spec_.torques) {
    const std::string path = "torques." + t.name;
    const int dof = NodeDof(t.node, t.node_mark, path + ".on");
    if (dof < 0)
      throw ModelError(
          t.node_mark, path + ".on",
          "a torque on shaft '" + t.node + "' has no effect: the shaft's motion is prescribed");
    mean_torques_.push_back({dof, ResolveTabled(t.mean), t.mean.table});
    if (!t.profile.empty()) {
      if (const std::string problem = t.profile.Problem(); !problem.empty())
        throw ModelError(t.profile_mark, path + ".profile", problem);
      profiles_.emplace_back(dof, t.profile);
      warnings_.push_back(t.profile_mark.file + ":" + std::to_string(t.profile_mark.line) + ":" +
                          std::to_string(t.profile_mark.column) + ": " + path +
                          ".profile: acts in time histories and run-ups (--time, --runup); "
                          "evaluations, sweeps and studies leave it out");
    }
    for (const auto& h : t.harmonics)
      harmonics_.push_back(Harmonic{dof, h.order, ResolveTabled(h.amplitude),
                                    ResolveTabled(h.phase), h.amplitude.table, h.phase.table});
  }
}

ValueRef Model::ResolveTabled(const ValueSpec& value) {
  if (value.table.empty()) return ResolveValue(value, false, false, "");
  if (const std::string problem = value.table.Problem(); !problem.empty())
    throw ModelError(value.mark, value.key_path, problem);
  tabled_torques_ = true;
  const double low = spec_.speeds.from_rpm, high = spec_.speeds.to_rpm;
  if (low < value.table.rpm.front() || high > value.table.rpm.back())
    warnings_.push_back(value.mark.file + ":" + std::to_string(value.mark.line) + ":" +
                        std::to_string(value.mark.column) + ": " + value.key_path +
                        ": the table covers " + Number(value.table.rpm.front()) + "–" +
                        Number(value.table.rpm.back()) + " rpm, the speeds " + Number(low) + "–" +
                        Number(high) + " rpm: beyond its rows it holds the end values");
  return ValueRef{};
}

// Scenarios override fixed parameters only.
void Model::CheckScenarios() const {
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

void Model::CompileSignals() {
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

void Model::CompileObjectives() {
  for (const auto& o : spec_.objectives) {
    const std::string path = "objectives." + o.name;
    Objective obj;
    obj.name = o.name;
    obj.kind = o.kind;
    if (o.kind == ObjectiveSpec::Kind::kStdIntegral) {
      obj.signal = FindSignal(o.signal);
      if (obj.signal < 0) {
        std::string list;
        for (const auto& n : signal_names_) list += (list.empty() ? "" : ", ") + n;
        throw ModelError(o.signal_mark, path + ".std_of",
                         "unknown signal '" + o.signal + "'" + DidYouMean(o.signal, signal_names_) +
                             "; signals: " + list);
      }
    } else {
      for (std::size_t i = 0; i < o.sum_of.size(); ++i) {
        const int index = FindParameter(o.sum_of[i]);
        if (index < 0)
          throw ModelError(o.sum_marks[i], path + ".sum_of",
                           "unknown parameter '" + o.sum_of[i] + "'" +
                               DidYouMean(o.sum_of[i], parameter_names_));
        obj.sum_params.push_back(index);
      }
    }
    obj.divide_by = ResolveValue(o.divide_by, true, false, "divisor of objective '" + o.name + "'");
    objectives_.push_back(obj);
  }
}

// study.pareto names objectives of this model, and its reference point has one value each.
void Model::CheckStudy() const {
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
void Model::CheckValues() {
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
      warnings_.push_back(where(d) + ": nominal " + Number(d.nominal) +
                          " lies outside the bounds [" + Number(d.lower) + ", " + Number(d.upper) +
                          "]");
  }
  for (int i = 0; i < design_.size(); ++i) {
    bool used = false;
    for (const auto& o : objectives_)
      for (int p : o.sum_params) used = used || p == i;
    if (!used && constraints_[i].used_as.empty())
      warnings_.push_back(where(spec_.design[i]) + ": not used by any element");
  }
}

Network Model::Assemble(const double* params, const std::vector<int>& signals) const {
  Network net = AssembleNodes(params, signals);
  if (reduced_) net.ChangeCoordinates(NodeMap(params, net.K));
  net.rigid_modes = FindFreeParts(params).count;
  AddModalDamping(params, net);
  return net;
}

Eigen::VectorXd Model::FrameInertia(const double* params) const {
  const Network nodes = AssembleNodes(params, {});
  std::vector<double> factor;
  SourceMark mark;
  std::string key_path;
  SpeedConflict(params, &mark, &key_path, &factor);
  for (const Pendulum& p : pendulums_) factor[p.dof] = 0.0;
  const Eigen::VectorXd inertia =
      nodes.M * Eigen::Map<const Eigen::VectorXd>(factor.data(), nodes.dofs());
  if (!reduced_) return inertia;
  return NodeMap(params, nodes.K).transpose() * inertia;
}

Network Model::AssembleNodes(const double* params, const std::vector<int>& signals) const {
  const int n = static_cast<int>(dof_names_.size());
  Network net;
  net.M = Eigen::MatrixXd::Zero(n, n);
  net.C = Eigen::MatrixXd::Zero(n, n);
  net.K = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) net.M(i, i) = inertia_[i].Get(params);

  std::vector<int> law_of(couplings_.size(), -1);
  for (std::size_t i = 0; i < couplings_.size(); ++i) {
    const Coupling& c = couplings_[i];
    if (c.has_shaft) {
      StampShaft(c, params, net);
      continue;
    }
    if (!c.has_law) {
      StampCoupling(net.K, c.from, c.to, c.stiffness.Get(params));
      StampCoupling(net.C, c.from, c.to, c.damping.Get(params));
      continue;
    }
    law_of[i] = static_cast<int>(net.laws.size());
    net.laws.push_back(MakeLaw(c, params));
    net.laws.back().twist = Eigen::RowVectorXd::Zero(n);
    if (c.from >= 0) net.laws.back().twist(c.from) = 1.0;
    if (c.to >= 0) net.laws.back().twist(c.to) = -1.0;
  }
  net.mean_torque = Eigen::VectorXd::Zero(n);
  // Tabled values go to the network as speed torques, added at each speed (Network::AtSpeed).
  auto unit = [n](int dof) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(dof) = 1.0;
    return e;
  };
  for (const auto& t : mean_torques_) {
    if (t.table.empty())
      net.mean_torque(t.dof) += t.value.Get(params);
    else
      net.speed_torques.push_back({-1, unit(t.dof), t.table, SpeedTable::Constant(0.0)});
  }
  for (const auto& [dof, profile] : profiles_) net.time_torques.push_back({unit(dof), profile});
  for (const auto& h : harmonics_) {
    auto it = net.harmonics.begin();
    while (it != net.harmonics.end() && it->order != h.order) ++it;
    if (it == net.harmonics.end()) {
      net.harmonics.push_back(Network::Harmonic{h.order, Eigen::VectorXcd::Zero(n)});
      it = net.harmonics.end() - 1;
    }
    if (!h.amplitude_table.empty() || !h.phase_table.empty()) {
      const auto table_or = [&](const SpeedTable& table, const ValueRef& value) {
        return table.empty() ? SpeedTable::Constant(value.Get(params)) : table;
      };
      net.speed_torques.push_back({static_cast<int>(it - net.harmonics.begin()), unit(h.dof),
                                   table_or(h.amplitude_table, h.amplitude),
                                   table_or(h.phase_table, h.phase)});
      continue;
    }
    // a·sin(Ωt + φ) = Re(−i·a·e^{iφ} · e^{iΩt})
    it->torque(h.dof) +=
        std::complex<double>(0.0, -h.amplitude.Get(params)) * std::polar(1.0, h.phase.Get(params));
  }
  StampPendulums(params, net);
  for (int signal : signals) {
    Network::Output out{signal_names_[signal], Eigen::RowVectorXd::Zero(n),
                        Eigen::RowVectorXd::Zero(n)};
    const Signal& s = signals_[signal];
    if (s.kind == Signal::Kind::kCouplingTorque && law_of[s.index] >= 0) {
      out.law = law_of[s.index];
    } else if (s.kind == Signal::Kind::kCouplingTorque) {
      // A shaft's torque: that of its first element, at its `from` end.
      const Coupling& c = couplings_[s.index];
      const int elements = static_cast<int>(c.chain.size()) - 1;
      const int a = c.chain[0], b = c.chain[1];
      const double k = elements * ShaftStiffness(c, params), d = elements * c.damping.Get(params);
      if (a >= 0) out.angle(a) += k, out.speed(a) += d;
      if (b >= 0) out.angle(b) -= k, out.speed(b) -= d;
    } else if (s.kind == Signal::Kind::kAngle) {
      out.angle(s.index) = 1.0;
    } else {
      out.speed(s.index) = 1.0;
    }
    net.outputs.push_back(std::move(out));
  }
  return net;
}

}  // namespace torsion
