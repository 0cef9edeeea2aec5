/// @file
/// FrictionLaw: one law of a coupling's `friction:` block — its name, its values and what each
/// must be, and how it acts. Each law is a unit of its own (`src/laws/NAME_friction.cpp`),
/// registered in FrictionLaws(); the loader and the JSON Schema, the compiler's checks, the
/// network's physics and the hybrid system ask the unit, so a new law is one file and one
/// registration line. The friction torque T_f acts in parallel with the coupling's spring and
/// damper, from `from` to `to`, at slip rate v = ẋ.
#pragma once

#include <string>
#include <vector>

namespace torsion {

/// A value of the law's block, [N·m], [rad/s], ….
struct FrictionValue {
  const char* key;      ///< its key in the block
  const char* meaning;  ///< in messages: "friction torque" (of coupling 'ps')
  const char* unit;     ///< for the model reference: "N·m"
  bool positive;        ///< > 0; else ≥ 0
  /// −1: required; else the block may leave it out and it is then the value at this index
  /// (Coulomb's `static` is its `torque` unless given).
  int absent_as = -1;

  /// One line for the schema and the model reference: "friction torque, >= 0 [N·m]".
  std::string Doc() const;
};

/// A smooth law at slip rate v and internal state z: T_f and, for a law with a state, ż, with
/// their partial derivatives (the stiff integrator's Jacobian).
struct FrictionRates {
  double torque = 0.0;      ///< T_f [N·m]
  double dtorque_dv = 0.0;  ///< ∂T_f/∂v
  double dtorque_dz = 0.0;  ///< ∂T_f/∂z
  double z_rate = 0.0;      ///< ż
  double dz_rate_dv = 0.0;  ///< ∂ż/∂v
  double dz_rate_dz = 0.0;  ///< ∂ż/∂z
};

/// A friction law (see the file's description).
struct FrictionLaw {
  const char* name;                   ///< the block's `law:`
  const char* doc;                    ///< one line, for the schema
  std::vector<FrictionValue> values;  ///< its values, in the block's order
  int sliding = 0;                    ///< index of the sliding torque T_c
  int holding = -1;  ///< index of the most a stuck coupling holds, T_s ≥ T_c; −1: none
  /// Stick–slip (Coulomb): T_f = ±T_c while sliding, a constraint torque up to ±T_s while stuck.
  /// Piecewise linear: the hybrid system solves its regimes exactly, event by event.
  bool sticks = false;
  /// Smooth laws: T_f (and ż) from the values, in the order declared, at v and z.
  FrictionRates (*rates)(const double* values, double v, double z) = nullptr;
  int states = 0;             ///< internal states (LuGre's bristle deflection): 0 or 1
  bool kink_at_rest = false;  ///< the rates have a kink at v = 0 (|v|): the integrator stops there
};

/// Every law, in the order the schema lists them.
const std::vector<const FrictionLaw*>& FrictionLaws();
const FrictionLaw* FindFrictionLaw(const std::string& name);  ///< nullptr if none
/// "'coulomb', 'tanh' or 'lugre'": for messages.
std::string FrictionLawNames();

/// A law with its values at one design: what the network carries.
struct Friction {
  const FrictionLaw* law = nullptr;  ///< nullptr: no friction
  std::vector<double> values;        ///< in the law's order

  /// Coulomb stick–slip: the hybrid system's domain.
  bool sticks() const { return law != nullptr && law->sticks; }
  /// A smooth law (tanh, LuGre): the integrator's domain.
  bool smooth() const { return law != nullptr && law->rates != nullptr; }
  /// The sliding torque T_c [N·m] (0 without friction).
  double sliding() const { return law ? values[law->sliding] : 0.0; }
  /// The most a stuck coupling holds, T_s ≥ T_c [N·m].
  double holding() const { return law && law->holding >= 0 ? values[law->holding] : sliding(); }
  /// A smooth law's torque and ż with their derivatives at slip rate v and state z.
  FrictionRates Rates(double v, double z) const { return law->rates(values.data(), v, z); }
};

}  // namespace torsion
