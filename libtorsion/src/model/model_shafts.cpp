// Couplings given as shafts by their geometry (ShaftSpec): the compile pass that makes their
// internal nodes, and their stiffness, damping and own inertia in a node network.
#include "model/model_compiler.hpp"

namespace torsion {
namespace {

constexpr double kPi = 3.14159265358979323846;

// J_p = π(D⁴ − d⁴)/32 [m⁴].
double PolarMoment(double outer, double inner) {
  return kPi * (outer * outer * outer * outer - inner * inner * inner * inner) / 32.0;
}

bool LiteralZero(const ValueSpec& v) { return v.parameter.empty() && v.number == 0.0; }

}  // namespace

void internal::ModelCompiler::CompileShaft(const CouplingSpec& spec, Coupling& k) {
  const ShaftSpec& s = spec.shaft;
  const std::string of = " of shaft '" + spec.name + "'";
  k.has_shaft = true;
  k.length = ResolveValue(s.length, true, false, "length" + of);
  k.outer_diameter = ResolveValue(s.outer_diameter, true, false, "outer diameter" + of);
  k.inner_diameter = ResolveValue(s.inner_diameter, false, true, "inner diameter" + of);
  k.shear_modulus = ResolveValue(s.shear_modulus, true, false, "shear modulus" + of);
  k.density = ResolveValue(s.density, false, true, "density" + of);
  const std::string in_metres = " no shaft has: its dimensions are in metres (40 mm is 0.04)";
  WarnOutside(s.length, k.length, 1e-3, 100.0, "a length [m]" + in_metres);
  WarnOutside(s.outer_diameter, k.outer_diameter, 1e-3, 3.0, "a diameter [m]" + in_metres);
  if (!LiteralZero(s.density))
    WarnOutside(s.density, k.density, 500.0, 25000.0,
                "a density [kg/m³] no shaft has (steel 7850, aluminium 2700); a massless shaft "
                "is written density: 0");
  k.lumped = s.lumped;
  // Element ends: from, the internal nodes "<name>.1" … "<name>.<n−1>", to. A shaft with mass
  // gives its end nodes inertia (an `inertia: 0` end is then not massless); internal nodes of a
  // massless shaft are condensed out like any massless node.
  const bool massless = LiteralZero(s.density);
  for (int e = 1; e < s.elements; ++e) {
    k.chain.insert(k.chain.end() - 1, static_cast<int>(dof_names_.size()));
    dof_names_.push_back(spec.name + "." + std::to_string(e));
    inertia_.push_back(ValueRef{});
    massless_.push_back(massless);
    reduced_ = reduced_ || massless;
  }
  if (!massless)
    for (int end : {k.from, k.to})
      if (end >= 0) massless_[end] = false;
}

double Model::ShaftStiffness(const Coupling& c, const double* params) {
  if (!c.has_shaft) return c.stiffness.Get(params);
  return c.shear_modulus.Get(params) *
         PolarMoment(c.outer_diameter.Get(params), c.inner_diameter.Get(params)) /
         c.length.Get(params);
}

void Model::StampShaft(const Coupling& c, const double* params, Network& net) {
  const int elements = static_cast<int>(c.chain.size()) - 1;
  const double k = elements * ShaftStiffness(c, params), d = elements * c.damping.Get(params);
  const double inertia = c.density.Get(params) *
                         PolarMoment(c.outer_diameter.Get(params), c.inner_diameter.Get(params)) *
                         c.length.Get(params) / elements;
  for (int e = 0; e < elements; ++e) {
    const int a = c.chain[e], b = c.chain[e + 1];
    StampCoupling(net.K, a, b, k);
    StampCoupling(net.C, a, b, d);
    // Consistent: J_e/6·[[2, 1], [1, 2]]; lumped: J_e/2 at each end. A shaft end drops out.
    const double diagonal = c.lumped ? inertia / 2 : inertia / 3;
    if (a >= 0) net.M(a, a) += diagonal;
    if (b >= 0) net.M(b, b) += diagonal;
    if (!c.lumped && a >= 0 && b >= 0) net.M(a, b) += inertia / 6, net.M(b, a) += inertia / 6;
  }
}

}  // namespace torsion
