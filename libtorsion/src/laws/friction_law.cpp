#include "torsion/friction_law.hpp"

#include "laws/friction_laws.hpp"
#include "torsion/enum_names.hpp"

namespace torsion {

const std::vector<const FrictionLaw*>& FrictionLaws() {
  static const std::vector<const FrictionLaw*> laws = {
      &internal::CoulombFriction(),
      &internal::TanhFriction(),
      &internal::LuGreFriction(),
  };
  return laws;
}

const FrictionLaw* FindFrictionLaw(const std::string& name) {
  for (const FrictionLaw* law : FrictionLaws())
    if (name == law->name) return law;
  return nullptr;
}

std::string FrictionLawNames() {
  std::vector<std::string> names;
  for (const FrictionLaw* law : FrictionLaws()) names.push_back(law->name);
  return QuotedList(names);
}

std::string FrictionValue::Doc() const {
  return std::string(meaning) + (positive ? ", > 0" : ", >= 0") + " [" + unit + "]";
}

}  // namespace torsion
