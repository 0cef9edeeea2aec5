// Damping given as modal ratios (`damping: {modal: ζ}`): compiled to parameter references, and
// turned into an ordinary damping matrix C = M·Φ·diag(2ζ_k ω_k)·Φᵀ·M per design, so that every
// solver sees a C like any other and the modes come out with exactly those ratios.
#include <Eigen/Eigenvalues>
#include <cmath>

#include "model/model_compiler.hpp"

namespace torsion {

void internal::ModelCompiler::CompileModalDamping() {
  // The modes of a network with pendulums change with the speed, and a C fixed by their
  // ratios would too: such damping belongs to the couplings and the pendulums themselves.
  if (spec_.damping.given && !pendulums_.empty())
    throw ModelError(spec_.damping.mark, "damping.modal",
                     "modal damping and centrifugal pendulums do not mix (the modes change with "
                     "the speed): give the couplings and pendulums their own 'damping'");
  for (std::size_t i = 0; i < spec_.damping.ratios.size(); ++i) {
    const ValueSpec& r = spec_.damping.ratios[i];
    modal_damping_.push_back(ResolveValue(r, false, true, "modal damping ratio"));
    // Legal, but hardly meant: a ratio above 1 overdamps its mode (no oscillation left).
    if (const double ratio = modal_damping_.back().Get(nominal_.data()); ratio > 1)
      warnings_.push_back(
          LocatedText(r.mark, r.key_path,
                      "a modal damping ratio of " + ShortestText(ratio) +
                          " overdamps the mode (ratios are fractions of critical: 0.02 is 2%)"));
  }
}

// One ratio for all elastic modes, or a list of exactly one per elastic mode (a list of one
// for a network of two modes is as wrong as a list of two for three).
void internal::ModelCompiler::CheckModalDamping() const {
  if (!spec_.damping.per_mode) return;
  const Network net = Assemble(nominal_.data(), {});
  const int elastic = net.dofs() - FindFreeParts(nominal_.data()).count;
  if (static_cast<int>(modal_damping_.size()) != elastic)
    throw ModelError(spec_.damping.mark, "damping.modal",
                     "the network has " + std::to_string(elastic) + " elastic modes, the list " +
                         std::to_string(modal_damping_.size()) +
                         " ratios: give one ratio for all, or one per elastic mode");
}

void Model::AddModalDamping(const double* params, Network& net) const {
  if (modal_damping_.empty()) return;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(net.ReferenceStiffness(),
                                                                        net.M);
  const Eigen::MatrixXd m_phi = net.M * modes.eigenvectors();  // Φ is M-normalized
  const int rigid = net.rigid_modes;
  for (int k = rigid; k < net.dofs(); ++k) {
    const double ratio =
        modal_damping_.size() == 1
            ? modal_damping_[0].Get(params)
            : modal_damping_[std::min<std::size_t>(k - rigid, modal_damping_.size() - 1)].Get(
                  params);
    const double omega = std::sqrt(std::max(modes.eigenvalues()(k), 0.0));
    net.C.noalias() += 2 * ratio * omega * m_phi.col(k) * m_phi.col(k).transpose();
  }
}

}  // namespace torsion
