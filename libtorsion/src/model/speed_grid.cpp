#include "torsion/speed_grid.hpp"

namespace torsion {

std::vector<double> SpeedGrid::Speeds() const {
  std::vector<double> speeds(points);
  for (int i = 0; i < points; ++i)
    speeds[i] = points == 1 ? from_rpm : from_rpm + (to_rpm - from_rpm) * i / (points - 1);
  return speeds;
}

std::optional<Violation> SpeedGrid::Check() const {
  if (auto violation = DomainViolation(*this)) return violation;
  if (!(to_rpm > from_rpm))
    return Violation{"to", "to > from (objectives integrate over the speed range)",
                     ShortestText(to_rpm)};
  return std::nullopt;
}

}  // namespace torsion
