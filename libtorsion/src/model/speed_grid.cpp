#include "torsion/speed_grid.hpp"

#include <string>

namespace torsion {

std::vector<double> SpeedGrid::Speeds() const {
  std::vector<double> speeds(points);
  for (int i = 0; i < points; ++i)
    speeds[i] = points == 1 ? from_rpm : from_rpm + (to_rpm - from_rpm) * i / (points - 1);
  return speeds;
}

std::optional<Violation> SpeedGrid::Check() const {
  if (!(from_rpm > 0)) return Violation{"from", "from > 0 rpm", ShortestText(from_rpm)};
  if (!(to_rpm > from_rpm))
    return Violation{"to", "to > from (objectives integrate over the speed range)",
                     ShortestText(to_rpm)};
  if (to_rpm > 1e5) return Violation{"to", "to <= 1e5 rpm", ShortestText(to_rpm)};
  if (points < 2 || points > 100000)
    return Violation{"points",
                     "2 <= points <= 100000 (objectives integrate over the speeds; one speed is "
                     "torsion-sim --time)",
                     std::to_string(points)};
  return std::nullopt;
}

}  // namespace torsion
