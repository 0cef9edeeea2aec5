// Engines (EngineSpec): the compile pass that places each cylinder on its throw at its firing
// angle, and the assembly of their torques (crank_train.hpp) into a node network.
#include <cmath>

#include "model/model_compiler.hpp"

namespace torsion {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPascalPerBar = 1e5;

}  // namespace

void internal::ModelCompiler::CompileEngines() {
  for (const EngineSpec& e : spec_.engines) {
    const std::string path = "engines." + e.name, of = " of engine '" + e.name + "'";
    Engine engine;
    const std::size_t cylinders = e.firing_order.size();
    for (std::size_t c = 0; c < cylinders; ++c) {
      const std::size_t t = e.throws.size() == 1 ? 0 : c;
      const std::string throw_path = path + ".throws[" + std::to_string(t) + "]";
      const int dof = NodeDof(e.throws[t], e.throw_marks[t], throw_path);
      if (dof < 0)
        throw ModelError(e.throw_marks[t], throw_path,
                         "a throw on shaft '" + e.throws[t] +
                             "' has no effect: the shaft's motion is prescribed");
      if (massless_[dof])
        throw ModelError(e.throw_marks[t], throw_path,
                         "a throw carries its cylinder's reciprocating inertia; '" + e.throws[t] +
                             "' is massless (give it an inertia)");
      engine.dofs.push_back(dof);
      engine.sources.push_back(e.throws.size() == 1 ? "cylinder" + std::to_string(c + 1)
                                                    : e.throws[t]);
    }
    // Even firing: the k-th cylinder of the firing order fires k·cycle/N after the first.
    const double cycle = CycleAngle(e.cycle);
    engine.firing.assign(cylinders, 0.0);
    for (std::size_t k = 0; k < cylinders; ++k) {
      const int cylinder = e.firing_order[k] - 1;
      engine.firing[cylinder] =
          e.firing_angles.empty() ? cycle * k / cylinders : e.firing_angles[cylinder] * kPi / 180;
    }
    engine.bore = ResolveValue(e.bore, true, false, "bore" + of);
    engine.stroke = ResolveValue(e.stroke, true, false, "stroke" + of);
    engine.conrod = ResolveValue(e.conrod, true, false, "conrod" + of);
    const std::string in_metres =
        " no engine has: the crank train's lengths are in metres (79 mm is 0.079)";
    WarnOutside(e.bore, engine.bore, 0.005, 1.0, "a bore [m]" + in_metres);
    WarnOutside(e.stroke, engine.stroke, 0.005, 2.5, "a stroke [m]" + in_metres);
    WarnOutside(e.conrod, engine.conrod, 0.01, 5.0, "a connecting rod [m]" + in_metres);
    engine.mass = ResolveValue(e.reciprocating_mass, false, true, "reciprocating mass" + of);
    engine.load = ResolveValue(e.load, false, true, "load" + of);
    if (!(e.reciprocating_mass.parameter.empty() && e.reciprocating_mass.number == 0))
      oscillating_masses_ = true;
    if (e.tangential_orders.empty()) {
      engine.orders = CycleOrders(e.cycle, e.max_order);
      engine.pressure_pa = SamplePressure(e.pressure_degrees, e.pressure_bar, e.cycle);
    } else {
      engine.orders = e.tangential_orders;
      for (const auto& [sine, cosine] : e.tangential_coefficients)
        engine.tangential.push_back(std::complex<double>(cosine, -sine));
    }
    if (e.bore.parameter.empty() && e.stroke.parameter.empty() && e.conrod.parameter.empty())
      engine.unit =
          CylinderTorqueHarmonics(CrankTrain{e.bore.number, e.stroke.number, e.conrod.number},
                                  e.cycle, engine.pressure_pa, 1.0, engine.orders);
    engines_.push_back(std::move(engine));
  }
}

// The gas torque is linear in the load and the oscillating masses' in the mass: with the
// geometry literal, both are taken once (load 1, mass 1) and a design only scales them.
CylinderHarmonics Model::CylinderOf(const Engine& e, EngineCycle cycle,
                                    const double* params) const {
  const double load = e.load.Get(params), mass = e.mass.Get(params);
  CylinderHarmonics h =
      e.unit ? *e.unit
             : CylinderTorqueHarmonics(
                   CrankTrain{e.bore.Get(params), e.stroke.Get(params), e.conrod.Get(params)},
                   cycle, e.pressure_pa, 1.0, e.orders);
  h.gas_mean *= load;
  for (std::size_t q = 0; q < e.orders.size(); ++q) h.gas[q] *= load, h.inertia[q] *= mass;
  if (!e.tangential.empty()) {  // T_q = A·r·p_t,q
    const CrankTrain crank{e.bore.Get(params), e.stroke.Get(params), e.conrod.Get(params)};
    const double scale = crank.area() * crank.radius() * kPascalPerBar * load;
    for (std::size_t q = 0; q < e.orders.size(); ++q) h.gas[q] = scale * e.tangential[q];
  }
  return h;
}

std::vector<Model::EngineExcitation> Model::EngineExcitations(const double* params) const {
  std::vector<EngineExcitation> out;
  for (std::size_t i = 0; i < engines_.size(); ++i) {
    const Engine& e = engines_[i];
    const EngineSpec& spec = spec_.engines[i];
    EngineExcitation x;
    x.name = spec.name;
    x.sources = e.sources;
    x.firing = e.firing;
    x.crank = CrankTrain{e.bore.Get(params), e.stroke.Get(params), e.conrod.Get(params)};
    x.cycle = spec.cycle;
    x.mass = e.mass.Get(params);
    x.load = e.load.Get(params);
    x.pressure_pa = e.pressure_pa;
    for (double& p : x.pressure_pa) p *= x.load;
    x.one = CylinderOf(e, spec.cycle, params);
    x.added_inertia = 0.5 * x.mass * x.crank.radius() * x.crank.radius();
    out.push_back(std::move(x));
  }
  return out;
}

void Model::StampEngines(const double* params, Network& net) const {
  if (engines_.empty()) return;
  const int n = net.dofs();
  for (std::size_t i = 0; i < engines_.size(); ++i) {
    const Engine& e = engines_[i];
    const CylinderHarmonics one = CylinderOf(e, spec_.engines[i].cycle, params);
    const double radius = 0.5 * e.stroke.Get(params);
    for (std::size_t c = 0; c < e.dofs.size(); ++c) {
      net.M(e.dofs[c], e.dofs[c]) += 0.5 * e.mass.Get(params) * radius * radius;
      net.mean_torque(e.dofs[c]) += one.gas_mean;
    }
    for (std::size_t q = 0; q < e.orders.size(); ++q) {
      auto it = net.harmonics.begin();
      while (it != net.harmonics.end() && it->order != e.orders[q]) ++it;
      if (it == net.harmonics.end()) {
        net.harmonics.push_back(Network::Harmonic{e.orders[q], Eigen::VectorXcd::Zero(n), {}});
        it = net.harmonics.end() - 1;
      }
      if (oscillating_masses_ && it->torque_speed.size() == 0)
        it->torque_speed = Eigen::VectorXcd::Zero(n);
      // Cylinder c's torque is the first one's ψ_c later: T(φ − ψ_c), T_q·e^{−iqψ_c}.
      for (std::size_t c = 0; c < e.dofs.size(); ++c) {
        const std::complex<double> shift = std::polar(1.0, -e.orders[q] * e.firing[c]);
        it->torque(e.dofs[c]) += one.gas[q] * shift;
        if (oscillating_masses_) it->torque_speed(e.dofs[c]) += one.inertia[q] * shift;
      }
    }
  }
}

}  // namespace torsion
