#include "torsion/option_fields.hpp"

namespace torsion {

std::string LimitText(double value) {
  if (value == std::floor(value) && std::abs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  return ShortestText(value);
}

Domain Domain::OpenBelow() const {
  Domain out = *this;
  out.low_open = true;
  return out;
}

Domain Domain::OpenAbove() const {
  Domain out = *this;
  out.high_open = true;
  return out;
}

Domain Domain::Even() const {
  Domain out = *this;
  out.even = true;
  return out;
}

bool Domain::Contains(double value) const {
  // Written so that NaN is in no domain.
  const bool above = low_open ? value > low : value >= low;
  const bool below = high_open ? value < high : value <= high;
  return above && below && (!even || std::fmod(value, 2.0) == 0.0);
}

std::string Domain::Constraint(const std::string& key) const {
  const bool has_low = std::isfinite(low), has_high = std::isfinite(high);
  std::string bounds;
  if (has_low && has_high)
    bounds = LimitText(low) + (low_open ? " < " : " <= ") + key + (high_open ? " < " : " <= ") +
             LimitText(high);
  else if (has_low)
    bounds = key + (low_open ? " > " : " >= ") + LimitText(low);
  else if (has_high)
    bounds = key + (high_open ? " < " : " <= ") + LimitText(high);
  if (!even) return bounds;
  return key + " even" + (bounds.empty() ? "" : " and " + bounds);
}

}  // namespace torsion
