#include "torsion/model.hpp"

#include <cmath>
#include <sstream>
#include <tuple>

namespace torsion {
namespace {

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
  law.friction.law = c.friction;
  law.friction.values = Values(c.friction_values, params);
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

std::string Model::WhyNotAffine(int m) const {
  const Objective& objective = objectives_[m];
  if (!objective.kind->linear())
    return "'" + objective.name + "' is " + objective.kind->what() +
           ", not a sum of design parameters";
  const int d = design_.size();
  if (objective.divide_by.parameter >= 0 && objective.divide_by.parameter < d)
    return "'" + objective.name + "' is divided by the design parameter '" +
           parameter_names_[objective.divide_by.parameter] + "'";
  // Fixed parameters among the summed ones are a constant offset (a·x + b): fine, unless
  // nothing of the design is summed and no level can be moved.
  for (int p : objective.parameters)
    if (p < d) return "";
  return "'" + objective.name + "' sums no design parameter (it is the same for every design)";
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

std::string Model::ValueProblem(int parameter, double value) const {
  const Constraint& c = constraints_[parameter];
  const std::string& name = parameter_names_[parameter];
  if (!std::isfinite(value)) return name + " = " + ShortestText(value) + " is not a finite number";
  if (c.positive && !(value > 0))
    return name + " = " + ShortestText(value) + " is impossible: it is the " + c.used_as +
           ", which must be positive";
  if (c.non_negative && value < 0)
    return name + " = " + ShortestText(value) + " is impossible: it is the " + c.used_as +
           ", which must not be negative";
  return "";
}

std::string Model::DesignProblem(const double* params) const {
  for (int p = 0; p < design_.size(); ++p)
    if (std::string problem = ValueProblem(p, params[p]); !problem.empty()) return problem;
  return "";
}

void Model::CheckValue(int parameter, double value, const SourceMark& mark,
                       const std::string& key_path) const {
  if (const std::string problem = ValueProblem(parameter, value); !problem.empty())
    throw ModelError(mark, key_path, problem);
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
  for (std::size_t i = 0; i < engines_.size(); ++i) {
    const Engine& e = engines_[i];
    const CrankTrain crank{e.bore.Get(params), e.stroke.Get(params), e.conrod.Get(params)};
    if (const std::string problem = crank.Problem(); !problem.empty()) {
      if (where) *where = &spec_.engines[i].conrod;
      return problem;
    }
  }
  for (std::size_t i = 0; i < couplings_.size(); ++i) {
    const Coupling& c = couplings_[i];
    const CouplingSpec& spec = spec_.couplings[i];
    if (c.has_shaft && !(c.inner_diameter.Get(params) < c.outer_diameter.Get(params))) {
      if (where) *where = &spec.shaft.inner_diameter;
      return "the inner diameter " + ShortestText(c.inner_diameter.Get(params)) +
             " of a shaft must be below its outer diameter " +
             ShortestText(c.outer_diameter.Get(params));
    }
    if (!c.has_law) continue;
    auto increasing = [&](const std::vector<ValueRef>& breaks, const StagesSpec& stages) {
      for (std::size_t b = 1; b < breaks.size(); ++b) {
        const double lower = breaks[b - 1].Get(params), upper = breaks[b].Get(params);
        if (!(upper > lower)) {
          if (where) *where = &stages.breaks[b];
          return "the breaks of a spring must increase: " + ShortestText(upper) + " follows " +
                 ShortestText(lower);
        }
      }
      return std::string();
    };
    std::string problem = increasing(c.breaks, spec.spring);
    if (problem.empty()) problem = increasing(c.coast_breaks, spec.coast);
    if (!problem.empty()) return problem;
    if (!c.friction || c.friction->holding < 0) continue;
    const double holding = c.friction_values[c.friction->holding].Get(params);
    const double sliding = c.friction_values[c.friction->sliding].Get(params);
    if (holding < sliding) {
      if (where) *where = &spec.friction.values[c.friction->holding];
      return "the static friction torque " + ShortestText(holding) + " is below the sliding one " +
             ShortestText(sliding);
    }
  }
  return "";
}

Network Model::Assemble(const double* params, const std::vector<int>& signals) const {
  Network net = AssembleNodes(params, signals);
  if (reduced_) net.ChangeCoordinates(NodeMap(params, net.K));
  net.rigid_modes = FindFreeParts(params).count;
  AddModalDamping(params, net);
  net.BalanceMeanTorque();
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
    if (t.balance)
      net.balance_directions.push_back(unit(t.dof));
    else if (t.table.empty())
      net.mean_torque(t.dof) += t.value.Get(params);
    else
      net.speed_torques.push_back({-1, unit(t.dof), t.table, SpeedTable::Constant(0.0)});
  }
  for (const auto& [dof, profile] : profiles_) net.time_torques.push_back({unit(dof), profile});
  for (const auto& h : harmonics_) {
    auto it = net.harmonics.begin();
    while (it != net.harmonics.end() && it->order != h.order) ++it;
    if (it == net.harmonics.end()) {
      net.harmonics.push_back(Network::Harmonic{h.order, Eigen::VectorXcd::Zero(n), {}});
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
  StampEngines(params, net);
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
