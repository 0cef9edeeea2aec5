#include "torsion/objective_kind.hpp"

#include "objectives/objective_kinds.hpp"

namespace torsion {

const std::vector<const ObjectiveKind*>& ObjectiveKinds() {
  static const std::vector<const ObjectiveKind*> kinds = {
      &internal::StdOverSpeeds(),
      &internal::SumOfParameters(),
  };
  return kinds;
}

std::string ObjectiveKindList() {
  const auto& kinds = ObjectiveKinds();
  std::string list;
  for (std::size_t i = 0; i < kinds.size(); ++i)
    list += (i == 0                  ? ""
             : i + 1 == kinds.size() ? " or "
                                     : ", ") +
            std::string("'") + kinds[i]->key() + "' (" + kinds[i]->takes() + ")";
  return list;
}

}  // namespace torsion
