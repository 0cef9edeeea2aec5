// How the nodes of a Model hang together: gear clusters, massless nodes, free parts, and the
// map from the inertia nodes to the network's degrees of freedom (Model::NodeMap).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>

#include "model/model_compiler.hpp"

namespace torsion {

void internal::ModelCompiler::CompileGears() {
  const int n = static_cast<int>(dof_names_.size());
  // Union–find over the nodes and one ground vertex (n) for every shaft: a gear that joins
  // two vertices already joined closes a rigid loop (or ties a shaft to a shaft).
  std::vector<int> parent(n + 1);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& g : spec_.gears) {
    const std::string path = "gears." + g.name;
    Gear gear;
    std::tie(gear.from, gear.to) = Ends(g, "gear");
    if (g.ratio.parameter.empty() && g.ratio.number < 0)
      throw ModelError(g.ratio.mark, path + ".ratio",
                       "a gear ratio is a magnitude and must be positive; a stage whose output "
                       "turns against its input says so with 'reverses: true'");
    gear.ratio = ResolveValue(g.ratio, true, false, "ratio of gear '" + g.name + "'");
    gear.reverses = g.reverses;
    if (gear.ratio.parameter >= 0 && gear.ratio.parameter < design_.size())
      throw ModelError(g.ratio.mark, path + ".ratio",
                       "a gear ratio cannot be a design parameter (scenarios select the gear)");
    const int a = gear.from < 0 ? n : gear.from, b = gear.to < 0 ? n : gear.to;
    if (find(a) == find(b))
      throw ModelError(g.mark, path,
                       "gear '" + g.name +
                           "' closes a loop of rigid gears (or ties a shaft to a shaft): "
                           "such a loop locks; make one of its stages an elastic coupling");
    parent[find(a)] = find(b);
    gears_.push_back(gear);
  }
  reduced_ = reduced_ || !gears_.empty();
  // Clusters: the nodes each gear set ties together; first node = the one of lowest index.
  Clusters& c = clusters_;
  c.of_node.assign(n, -1);
  std::vector<int> cluster_of_set(n + 1, -1);
  for (int i = 0; i < n; ++i) {
    const int set = find(i);
    if (set == find(n)) continue;  // tied to a shaft
    if (cluster_of_set[set] < 0) {
      cluster_of_set[set] = static_cast<int>(c.root.size());
      c.root.push_back(i);
    }
    c.of_node[i] = cluster_of_set[set];
  }
  c.massless.assign(c.root.size(), true);
  for (int i = 0; i < n; ++i)
    if (c.of_node[i] >= 0 && !massless_[i]) c.massless[c.of_node[i]] = false;
  // The gears in an order where one end's scale is known, spreading from every root.
  std::vector<bool> known(n, false), done(gears_.size(), false);
  for (int r : c.root) known[r] = true;
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t k = 0; k < gears_.size(); ++k) {
      const Gear& g = gears_[k];
      if (done[k] || g.from < 0 || g.to < 0 || c.of_node[g.from] < 0) continue;
      if (known[g.from] || known[g.to]) {
        c.order.emplace_back(static_cast<int>(k), known[g.from]);
        known[g.from] = known[g.to] = true;
        done[k] = true;
        progress = true;
      }
    }
  }
}

// Static condensation keeps springs only: a massless cluster may carry no torque, no damper
// and no coupling law (they would need a state of their own).
void internal::ModelCompiler::CheckMassless() const {
  auto massless = [&](int node) {
    return node >= 0 && clusters_.of_node[node] >= 0 && clusters_.massless[clusters_.of_node[node]];
  };
  for (std::size_t i = 0; i < couplings_.size(); ++i) {
    const Coupling& k = couplings_[i];
    const CouplingSpec& c = spec_.couplings[i];
    if (!massless(k.from) && !massless(k.to)) continue;
    const std::string node = massless(k.from) ? c.from : c.to;
    const std::string path = "couplings." + c.name;
    if (k.has_law)
      throw ModelError(c.mark, path,
                       "a coupling law (stages, backlash, friction) at massless node '" + node +
                           "': static condensation takes linear springs only; give the node an "
                           "inertia");
    if (!(c.damping.parameter.empty() && c.damping.number == 0.0))
      throw ModelError(c.damping.mark, path + ".damping",
                       "a damper at massless node '" + node +
                           "' needs a state of its own: give the node an inertia, or damping 0");
  }
  for (const auto& t : spec_.torques)
    if (massless(NodeDof(t.node, t.node_mark, "torques." + t.name + ".on")))
      throw ModelError(t.node_mark, "torques." + t.name + ".on",
                       "a torque on massless node '" + t.node +
                           "': static condensation leaves it no motion of its own; give the node "
                           "an inertia");
}

Eigen::MatrixXd Model::NodeInertiaMatrix(const double* params) const {
  return AssembleNodes(params, {}).M;
}

std::vector<double> Model::CouplingStiffnesses(const double* params) const {
  std::vector<double> k;
  for (const auto& c : couplings_)
    k.push_back(c.has_law ? MakeLaw(c, params).elastic.FirstContact().first
                          : ShaftStiffness(c, params));
  return k;
}

std::vector<double> Model::CouplingStrain(const double* params, const Eigen::VectorXd& shape,
                                          const LawSlopes* slopes) const {
  std::vector<double> stiffness = CouplingStiffnesses(params);
  if (slopes)
    for (std::size_t i = 0, law = 0; i < couplings_.size(); ++i)
      if (couplings_[i].has_law) stiffness[i] = slopes->stiffness[law++];
  auto angle = [&](int node) { return node < 0 ? 0.0 : shape(node); };
  std::vector<double> strain;
  for (std::size_t i = 0; i < couplings_.size(); ++i) {
    const Coupling& c = couplings_[i];
    const double elements = static_cast<double>(c.chain.size() - 1);
    double sum = 0.0;
    for (std::size_t e = 0; e + 1 < c.chain.size(); ++e) {
      const double x = angle(c.chain[e]) - angle(c.chain[e + 1]);
      sum += elements * stiffness[i] * x * x;
    }
    strain.push_back(sum);
  }
  return strain;
}

Model::FreeParts Model::FindFreeParts(const double* params) const {
  const int n = static_cast<int>(dof_names_.size());
  // Union–find over the nodes and the ground (n), once along springs and gears, once along
  // dampers too.
  std::vector<int> spring(n + 1), any(n + 1);
  std::iota(spring.begin(), spring.end(), 0);
  std::iota(any.begin(), any.end(), 0);
  auto find = [](std::vector<int>& parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto join = [&](std::vector<int>& parent, int a, int b) {
    parent[find(parent, a < 0 ? n : a)] = find(parent, b < 0 ? n : b);
  };
  const std::vector<double> stiffness = CouplingStiffnesses(params);
  for (std::size_t i = 0; i < couplings_.size(); ++i) {
    const Coupling& c = couplings_[i];
    for (std::size_t e = 0; e + 1 < c.chain.size(); ++e) {
      if (stiffness[i] > 0) join(spring, c.chain[e], c.chain[e + 1]);
      if (stiffness[i] > 0 || c.damping.Get(params) > 0) join(any, c.chain[e], c.chain[e + 1]);
    }
  }
  for (const auto& g : gears_) join(spring, g.from, g.to), join(any, g.from, g.to);
  // A pendulum's swing is held by its centrifugal stiffness (at any speed above 0).
  for (const auto& p : pendulums_) join(spring, p.dof, -1), join(any, p.dof, -1);
  FreeParts free;
  free.held_by_dampers = true;
  std::vector<bool> counted(n + 1, false);
  for (int i = 0; i < n; ++i) {
    const int part = find(spring, i);
    if (part == find(spring, n)) continue;
    free.nodes.push_back(dof_names_[i]);
    if (!counted[part]) counted[part] = true, ++free.count;
    free.held_by_dampers = free.held_by_dampers && find(any, i) == find(any, n);
  }
  return free;
}

std::string Model::ForcedAnalysisProblem(const double* params) const {
  const FreeParts free = FindFreeParts(params);
  if (free.count == 0) return "";
  const Network net = Assemble(params, {});
  if (net.MeanTorqueBalanced()) return "";
  std::string nodes;
  for (const auto& name : free.nodes) nodes += (nodes.empty() ? "" : ", ") + name;
  std::ostringstream out;
  out.precision(6);
  out << "node(s) " << nodes << " have no spring path to a shaft ("
      << (free.held_by_dampers ? "they are held only by dampers" : "they turn freely")
      << ") and the mean torques on them do not balance";
  if (free.count == 1) {
    // The rigid mode scaled to turn the first free node by 1 rad: Φᵀf is then the net torque
    // referred to that node.
    const Eigen::VectorXd mode = net.RigidModes().col(0);
    const Eigen::VectorXd angles =
        net.node_map.size() ? Eigen::VectorXd(net.node_map * mode) : mode;
    const int first = static_cast<int>(
        std::find(dof_names_.begin(), dof_names_.end(), free.nodes[0]) - dof_names_.begin());
    out << " (net " << mode.dot(net.mean_torque) / angles(first) << " N·m, referred to "
        << free.nodes[0] << ")";
  }
  out << ": in the frame turning at the engine's mean speed they would accelerate away. Add a "
         "load torque that takes the mean (`mean:` of the opposite sign on one of them), or a "
         "spring to a shaft. (Modes, the Campbell diagram and time histories need neither.)";
  return out.str();
}

// `mean: balance` needs a free part to balance, and one such torque per free part.
void internal::ModelCompiler::CheckBalancingTorques(const Network& net) const {
  if (net.balance_directions.empty()) return;
  std::vector<const TorqueSpec*> balancing;
  for (const auto& t : spec_.torques)
    if (t.balance) balancing.push_back(&t);
  auto fail = [](const TorqueSpec& t, const std::string& why) {
    throw ModelError(t.mean.mark, "torques." + t.name + ".mean", "balance: " + why);
  };
  if (net.rigid_modes == 0)
    fail(*balancing[0],
         "every node is held by a spring to a shaft, so no free part has a mean torque to "
         "balance: give the mean as a number");
  const Eigen::MatrixXd rigid = net.RigidModes();
  const double scale = rigid.cwiseAbs().maxCoeff();
  Eigen::MatrixXd drive(rigid.cols(), 0);
  for (std::size_t b = 0; b < balancing.size(); ++b) {
    const Eigen::VectorXd column = rigid.transpose() * net.balance_directions[b];
    if (column.norm() <= 1e-9 * scale * net.balance_directions[b].norm())
      fail(*balancing[b], "'" + balancing[b]->node +
                              "' is held by a spring to a shaft: there is no free part for its "
                              "mean to balance; give the mean as a number");
    drive.conservativeResize(Eigen::NoChange, drive.cols() + 1);
    drive.col(drive.cols() - 1) = column;
    if (Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(drive).rank() < drive.cols())
      fail(*balancing[b],
           "it and an earlier balancing torque act on the same free part: how "
           "they share its mean is not determined; give one of them a number");
  }
}

// Free parts are allowed (modes, Campbell diagrams); what is held must be well held.
void internal::ModelCompiler::CheckGrounded() {
  const FreeParts free = FindFreeParts(nominal_.data());
  const Network net = Assemble(nominal_.data(), {}).AtSpeed(spec_.speeds.from_rpm);
  if (!net.K.allFinite()) {
    // A massless cluster no coupling touches, named at its first node; else (springs of zero
    // stiffness at the nominal design) the couplings as a whole.
    for (std::size_t n = 0; n < dof_names_.size(); ++n) {
      const int cluster = clusters_.of_node[n];
      if (cluster < 0 || !clusters_.massless[cluster]) continue;
      const bool held = std::any_of(couplings_.begin(), couplings_.end(), [&](const Coupling& c) {
        return (c.from >= 0 && clusters_.of_node[c.from] == cluster) ||
               (c.to >= 0 && clusters_.of_node[c.to] == cluster);
      });
      if (held) continue;
      const auto node = std::find_if(spec_.nodes.begin(), spec_.nodes.end(),
                                     [&](const NodeSpec& s) { return s.name == dof_names_[n]; });
      throw ModelError(node->mark, "nodes." + node->name,
                       "the massless node '" + node->name +
                           "' is held by no spring: static condensation needs one at every "
                           "massless node (give it an inertia, or a coupling)");
    }
    throw ModelError(SourceMark{spec_.file, 0, 0}, "couplings",
                     "a massless node is held by no spring at the nominal design: static "
                     "condensation needs a spring at every massless node");
  }
  CheckBalancingTorques(net);
  if (free.count > 0 || net.dofs() == 0) return;
  // A tiny but positive ground stiffness: solvable, but badly conditioned.
  const Eigen::VectorXd eig = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(
                                  net.ReferenceStiffness(), net.M, Eigen::EigenvaluesOnly)
                                  .eigenvalues();
  if (eig.minCoeff() < 1e-12 * eig.maxCoeff()) {
    std::ostringstream out;
    out.precision(3);
    out << spec_.file << ": couplings: the network is nearly free at the nominal design: its "
        << "lowest and highest stiffness eigenvalues differ by " << eig.maxCoeff() / eig.minCoeff()
        << "×, so its static and slow responses lose most of their digits";
    warnings_.push_back(out.str());
  }
}

std::string Model::SpeedConflict(const double* params, SourceMark* mark, std::string* key_path,
                                 std::vector<double>* factors) const {
  const int n = static_cast<int>(dof_names_.size());
  // σ per node, spread from the shafts (σ = 1) and, where none is reached, from a first node.
  std::vector<double> sigma(n, std::nan(""));
  auto at = [&](int node) { return node < 0 ? 1.0 : sigma[node]; };
  auto number = [](double v) {
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
  };
  std::string conflict;
  // σ_b = σ_a / factor along one coupling (factor 1) or gear; true if it set a new σ. A damper
  // alone (`damper`) does not wind up between different speeds: it drags, which no model here
  // includes, and says so.
  auto relate = [&](int a, int b, double factor, const std::string& what, const std::string& b_name,
                    const SourceMark& at_mark, const std::string& path, bool damper = false) {
    const double sa = at(a), sb = at(b);
    if (std::isnan(sa) && std::isnan(sb)) return false;
    if (!std::isnan(sa) && !std::isnan(sb)) {
      if (std::abs(sb - sa / factor) > 1e-12 * std::abs(sb) && conflict.empty()) {
        conflict =
            damper ? what + " is a damper alone between nodes turning at " + number(sa) + " and " +
                         number(sb) +
                         " × the engine's mean speed: it would carry a mean drag torque "
                         "c·Δω, which the model does not include. A damper to ground behind a "
                         "gear goes to a node geared from a shaft by the same ratio (docs/guide/"
                         "drivelines.md)"
                   : what + " would make '" + b_name + "' turn at " + number(sa / factor) +
                         " × the engine's mean speed, but another path turns it at " + number(sb) +
                         " ×: a coupling between them would wind up without bound";
        *mark = at_mark;
        *key_path = path;
      }
      return false;
    }
    if (std::isnan(sb)) sigma[b] = sa / factor;
    if (std::isnan(sa)) sigma[a] = sb * factor;
    return true;
  };
  // Springs and gears settle first, dampers alone after (so a conflict is the damper's).
  auto relate_couplings = [&](bool dampers) {
    bool progress = false;
    for (std::size_t i = 0; i < couplings_.size(); ++i) {
      const CouplingSpec& c = spec_.couplings[i];
      const Coupling& k = couplings_[i];
      const bool damper =
          !k.has_law && !k.has_shaft && k.stiffness.parameter < 0 && k.stiffness.constant == 0.0;
      if (damper != dampers) continue;
      for (std::size_t e = 0; e + 1 < k.chain.size(); ++e)
        progress = relate(k.chain[e], k.chain[e + 1], 1.0, "coupling '" + c.name + "'", c.to,
                          c.mark, "couplings." + c.name, damper) ||
                   progress;
    }
    return progress;
  };
  auto spread = [&] {
    for (bool progress = true; progress;) {
      progress = relate_couplings(false);
      for (std::size_t i = 0; i < gears_.size(); ++i) {
        const GearSpec& g = spec_.gears[i];
        progress = relate(gears_[i].from, gears_[i].to, gears_[i].SignedRatio(params),
                          "gear '" + g.name + "'", g.to, g.mark, "gears." + g.name) ||
                   progress;
      }
      if (!progress) progress = relate_couplings(true);
    }
  };
  spread();
  for (int i = 0; i < n; ++i)
    if (std::isnan(sigma[i])) sigma[i] = 1.0, spread();
  if (factors) *factors = sigma;
  return conflict;
}

Eigen::MatrixXd Model::NodeMap(const double* params, const Eigen::MatrixXd& node_stiffness) const {
  const int n = static_cast<int>(dof_names_.size());
  const Clusters& c = clusters_;
  const int clusters = static_cast<int>(c.root.size());
  // Gears: θ_from = i·θ_to, so each node's angle is its scale times its cluster's coordinate.
  std::vector<double> scale(n, 0.0);
  for (int r : c.root) scale[r] = 1.0;
  for (const auto& [k, from_known] : c.order) {
    const Gear& g = gears_[k];
    const double ratio = g.SignedRatio(params);
    if (from_known)
      scale[g.to] = scale[g.from] / ratio;
    else
      scale[g.from] = scale[g.to] * ratio;
  }
  Eigen::MatrixXd map = Eigen::MatrixXd::Zero(n, clusters);
  for (int i = 0; i < n; ++i)
    if (c.of_node[i] >= 0) map(i, c.of_node[i]) = scale[i];
  // Massless clusters z: K_zz·q_z + K_zm·q_m = 0 (no inertia, damper or torque there).
  std::vector<int> kept, condensed;
  for (int k = 0; k < clusters; ++k) (c.massless[k] ? condensed : kept).push_back(k);
  if (condensed.empty()) return map;
  const Eigen::MatrixXd k = map.transpose() * node_stiffness * map;
  const int z = static_cast<int>(condensed.size()), m = static_cast<int>(kept.size());
  Eigen::MatrixXd kzz(z, z), kzm(z, m);
  for (int i = 0; i < z; ++i) {
    for (int j = 0; j < z; ++j) kzz(i, j) = k(condensed[i], condensed[j]);
    for (int j = 0; j < m; ++j) kzm(i, j) = k(condensed[i], kept[j]);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(kzz);
  const Eigen::MatrixXd follow = llt.info() == Eigen::Success
                                     ? Eigen::MatrixXd(-llt.solve(kzm))
                                     : Eigen::MatrixXd::Constant(z, m, std::nan(""));
  Eigen::MatrixXd condense = Eigen::MatrixXd::Zero(clusters, m);
  for (int j = 0; j < m; ++j) condense(kept[j], j) = 1.0;
  for (int i = 0; i < z; ++i) condense.row(condensed[i]) = follow.row(i);
  return map * condense;
}

}  // namespace torsion
