/// @file
/// The names of the enumerations that model files and command lines spell out, in one table
/// each, beside its enumeration (EnumNames<E> specialized in E's header): ToString, Parse and
/// the list of names all read that table.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace torsion {

template <typename Enum>
struct EnumNames;

/// An enumerator's name (EnumNames<Enum>), "?" if it has none.
template <typename Enum>
const char* ToString(Enum value) {
  for (const auto& [e, name] : EnumNames<Enum>::kTable)
    if (e == value) return name;
  return "?";
}

/// The enumerator named `text`, if any.
template <typename Enum>
std::optional<Enum> Parse(const std::string& text) {
  for (const auto& [e, name] : EnumNames<Enum>::kTable)
    if (text == name) return e;
  return std::nullopt;
}

/// Every enumerator's name, in the table's order.
template <typename Enum>
std::vector<std::string> Names() {
  std::vector<std::string> names;
  for (const auto& entry : EnumNames<Enum>::kTable) names.push_back(entry.second);
  return names;
}

/// "'a' or 'b'", "'a', 'b' or 'c'": for messages.
inline std::string QuotedList(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("'" + names[i] + "'");
  return list;
}
/// Every enumerator's name quoted, for messages: "'a', 'b' or 'c'".
template <typename Enum>
std::string NameList() {
  return QuotedList(Names<Enum>());
}

}  // namespace torsion
