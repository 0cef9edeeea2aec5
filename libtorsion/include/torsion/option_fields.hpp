/// @file
/// One declaration per option field (after Drake's Serialize visitors): each options struct lists
/// its fields once, in a static Fields(self, visit), each with its model-file key, its domain and
/// a line of doc. From that list come the loader's key table and the JSON Schema, the limit check
/// and its message, the checkpoint fingerprint, the programs' flags and the Python keywords, so a
/// new field is written once, plus the code that uses it.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "torsion/error.hpp"

namespace torsion {

/// The values a numeric field may take: an interval, each end closed or open, whole numbers
/// optionally even. Not for cross-field rules (elite_count <= population): those stay in Check().
struct Domain {
  double low = -std::numeric_limits<double>::infinity();  ///< the lower end (−∞: none)
  double high = std::numeric_limits<double>::infinity();  ///< the upper end (+∞: none)
  bool low_open = false;                                  ///< the lower end is excluded
  bool high_open = false;                                 ///< the upper end is excluded
  bool even = false;                                      ///< whole numbers that are even only

  /// Every value.
  static Domain Any() { return {}; }
  /// low <= value <= high.
  static Domain Closed(double low, double high) { return {low, high}; }
  /// value >= low.
  static Domain AtLeast(double low) { return {low}; }
  /// value > low.
  static Domain Above(double low) { return {low, Any().high, true}; }
  /// value <= high.
  static Domain AtMost(double high) { return {Any().low, high}; }
  Domain OpenBelow() const;  ///< the same with the low end open (0 < cov)
  Domain OpenAbove() const;  ///< the same with the high end open (cov < 1)
  /// The same, even whole numbers only.
  Domain Even() const;

  /// Whether `value` lies in the domain.
  bool Contains(double value) const;
  /// What `key` must satisfy, as the messages say it: "even and 4 <= population <= 100000".
  std::string Constraint(const std::string& key) const;
};

/// A limit as the messages and the JSON Schema write it: whole numbers as integers ("100000",
/// not "1e+05"), others by ShortestText.
std::string LimitText(double value);

/// A field's declaration. `key` is the field's name, its model-file key and (with '_' as '-')
/// its flag; `doc` one line for --help, keyword help and the model reference.
struct OptionInfo {
  const char* key;  ///< the field's name: its model-file key and (with '_' as '-') its flag
  Domain domain;    ///< the values it may take
  const char* doc;  ///< one line for --help, keyword help and the model reference
  /// A setting of the run, not of the study (threads: the results do not depend on it): set by
  /// the program (its --threads, a Python threads= keyword), not in the model file, not in the
  /// fingerprint.
  bool run_setting = false;
  /// Offered as a flag by the program that runs the study (torsion-opt, torsion-gsa).
  bool flag = false;
  /// A key its block in the model file must give (speeds.from); otherwise the default holds.
  bool required = false;

  /// The same, offered as a flag.
  OptionInfo Flag() const {
    OptionInfo out = *this;
    out.flag = true;
    return out;
  }
  /// The same, a setting of the run (see run_setting).
  OptionInfo RunSetting() const {
    OptionInfo out = *this;
    out.run_setting = true;
    return out;
  }
  /// The same, required in its block.
  OptionInfo Required() const {
    OptionInfo out = *this;
    out.required = true;
    return out;
  }
};

/// Every field an options struct declares, in order.
template <typename Options>
std::vector<OptionInfo> DeclaredOptions() {
  std::vector<OptionInfo> out;
  const Options defaults{};
  Options::Fields(defaults, [&](const auto&, const OptionInfo& info) { out.push_back(info); });
  return out;
}

/// The doc of the field declared as `key` ("" if none): for help texts that name the field.
template <typename Options>
std::string DeclaredDoc(const std::string& key) {
  for (const OptionInfo& info : DeclaredOptions<Options>())
    if (key == info.key) return info.doc;
  return "";
}

/// The first field of `options` outside its declared domain (bool and enum fields have none).
template <typename Options>
std::optional<Violation> DomainViolation(const Options& options) {
  std::optional<Violation> found;
  Options::Fields(options, [&](const auto& value, const OptionInfo& info) {
    using V = std::decay_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<V> && !std::is_same_v<V, bool>) {
      if (!found && !info.domain.Contains(static_cast<double>(value)))
        found = Violation{info.key, info.domain.Constraint(info.key),
                          ShortestText(static_cast<double>(value))};
    }
  });
  return found;
}

}  // namespace torsion
