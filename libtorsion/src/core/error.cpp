#include "torsion/error.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace torsion {

std::string LocatedText(const SourceMark& mark, const std::string& key_path,
                        const std::string& message) {
  std::string out;
  if (!mark.file.empty()) out += mark.file + ":";
  if (mark.line > 0) out += std::to_string(mark.line) + ":" + std::to_string(mark.column) + ":";
  if (!out.empty()) out += " ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

namespace {

// Levenshtein distance, small strings only.
int Distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string DidYouMean(const std::string& name, const std::vector<std::string>& options) {
  std::string best_name;
  int best = 3;  // more than two edits away is no longer a typo
  // Case aside: 'SLSQP' is a typo of 'slsqp' (names are case-sensitive).
  const auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  for (const auto& option : options) {
    const int d = Distance(lower(name), lower(option));
    if (d < best) best = d, best_name = option;
  }
  return best_name.empty() ? "" : " (did you mean '" + best_name + "'?)";
}

ModelError::ModelError(const SourceMark& mark, const std::string& key_path,
                       const std::string& message)
    : std::runtime_error(LocatedText(mark, key_path, message)),
      mark_(mark),
      key_path_(key_path),
      message_(message) {}

std::string ShortestText(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::optional<double> ParseNumberText(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    return std::nullopt;
  // strtod also takes "inf", "nan" and hexadecimal; no user of ours means them.
  if (text.find_first_of("xXnN") != std::string::npos) return std::nullopt;
  return value;
}

UsageError::UsageError(const std::string& name, const std::string& message)
    : std::invalid_argument(name + ": " + message), name_(name), message_(message) {}

std::string Violation::Message(const std::string& owner) const {
  return owner + "::" + field + " = " + value + ". Violated constraint: " + constraint;
}

std::string Violation::Requirement() const {
  return "must satisfy " + constraint + ", found " + value;
}

bool NoViolation(const std::optional<Violation>& violation, const std::string& owner,
                 std::string* error) {
  if (violation && error) *error = violation->Message(owner);
  return !violation;
}

ModelError ViolationError(const Violation& violation, const SourceMark& mark,
                          const std::string& key) {
  return ModelError(mark, key, violation.Requirement());
}

UsageError ViolationUsageError(const Violation& violation, const std::string& name) {
  return UsageError(name, violation.Requirement());
}

}  // namespace torsion
