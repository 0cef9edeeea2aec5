// The names of the enumerations that model files and command lines spell out, in one table
// each: ToString, Parse and the list of names all read the same table.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "torsion/coupling_law.hpp"
#include "torsion/protocol.hpp"
#include "torsion/response_solver.hpp"
#include "torsion/study_options.hpp"

namespace torsion {

template <typename Enum>
struct EnumNames;

template <>
struct EnumNames<Protocol::Kind> {
  static constexpr std::pair<Protocol::Kind, const char*> kTable[] = {
      {Protocol::Kind::kTransient, "transient"}, {Protocol::Kind::kSteady, "steady"}};
};
template <>
struct EnumNames<TransientMethod> {
  static constexpr std::pair<TransientMethod, const char*> kTable[] = {
      {TransientMethod::kAuto, "auto"},
      {TransientMethod::kExact, "exact"},
      {TransientMethod::kVanLoan, "vanloan"},
      {TransientMethod::kIntegrator, "integrator"}};
};
template <>
struct EnumNames<FrictionLaw> {
  static constexpr std::pair<FrictionLaw, const char*> kTable[] = {
      {FrictionLaw::kCoulomb, "coulomb"},
      {FrictionLaw::kTanh, "tanh"},
      {FrictionLaw::kLuGre, "lugre"}};
};
template <>
struct EnumNames<SensitivityOptions::Distribution> {
  static constexpr std::pair<SensitivityOptions::Distribution, const char*> kTable[] = {
      {SensitivityOptions::Distribution::kNormal, "normal"},
      {SensitivityOptions::Distribution::kUniform, "uniform"}};
};

template <typename Enum>
const char* ToString(Enum value) {
  for (const auto& [e, name] : EnumNames<Enum>::kTable)
    if (e == value) return name;
  return "?";
}

template <typename Enum>
std::optional<Enum> Parse(const std::string& text) {
  for (const auto& [e, name] : EnumNames<Enum>::kTable)
    if (text == name) return e;
  return std::nullopt;
}

template <typename Enum>
std::vector<std::string> Names() {
  std::vector<std::string> names;
  for (const auto& entry : EnumNames<Enum>::kTable) names.push_back(entry.second);
  return names;
}

// "'a' or 'b'", "'a', 'b' or 'c'": for messages.
template <typename Enum>
std::string NameList() {
  const auto names = Names<Enum>();
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("'" + names[i] + "'");
  return list;
}

}  // namespace torsion
