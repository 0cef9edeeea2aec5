#include "torsion/time_profile.hpp"

#include <algorithm>

namespace torsion {

double TimeProfile::At(double t) const {
  if (t < time_s.front()) return value.front();
  // The last row at or before t; past it, the segment to the next row (none after a jump).
  const std::size_t i = std::upper_bound(time_s.begin(), time_s.end(), t) - time_s.begin() - 1;
  if (i + 1 >= time_s.size()) return value.back();
  const double u = (t - time_s[i]) / (time_s[i + 1] - time_s[i]);
  return value[i] + u * (value[i + 1] - value[i]);
}

std::string TimeProfile::Problem() const {
  if (time_s.empty()) return "a profile needs at least one row [time, value]";
  if (!(time_s.front() >= 0)) return "the times of a profile must not be negative";
  for (std::size_t i = 1; i < time_s.size(); ++i)
    if (!(time_s[i] >= time_s[i - 1])) return "the times of a profile must not decrease";
  for (std::size_t i = 2; i < time_s.size(); ++i)
    if (time_s[i] == time_s[i - 2])
      return "a profile jumps once at a time (three rows share one time)";
  return "";
}

}  // namespace torsion
