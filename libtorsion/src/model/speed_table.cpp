#include "torsion/speed_table.hpp"

#include <algorithm>
#include <cmath>

namespace torsion {

double SpeedTable::At(double speed_rpm) const {
  if (speed_rpm <= rpm.front()) return value.front();
  if (speed_rpm >= rpm.back()) return value.back();
  const std::size_t i = std::upper_bound(rpm.begin(), rpm.end(), speed_rpm) - rpm.begin();
  const double u = (speed_rpm - rpm[i - 1]) / (rpm[i] - rpm[i - 1]);
  return value[i - 1] + u * (value[i] - value[i - 1]);
}

std::string SpeedTable::Problem() const {
  if (rpm.size() < 2) return "a table needs at least two rows [rpm, value]";
  if (!(rpm.front() > 0)) return "the speeds of a table must be positive";
  for (std::size_t i = 1; i < rpm.size(); ++i)
    if (!(rpm[i] > rpm[i - 1])) return "the speeds of a table must increase row by row";
  return "";
}

}  // namespace torsion
