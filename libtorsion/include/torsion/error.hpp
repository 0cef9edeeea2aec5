/// @file
/// Input errors, by kind. A problem with a model file is a ModelError that names the place
/// (file:line:col) and the key path that led there, so a user can jump straight to it; a bad
/// command-line flag or Python keyword is a UsageError that names the flag or keyword. The apps
/// turn both into exit status 2, the Python module into ValueErrors.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace torsion {

/// Where something came from in a model file. line and column are 1-based; 0 means unknown
/// (a value built in code, or given on the command line).
struct SourceMark {
  std::string file;  ///< the file's path as given
  int line = 0;      ///< 1-based; 0: unknown
  int column = 0;    ///< 1-based; 0: unknown
};

/// "file:line:col: key.path: message", as a ModelError and a compiler warning say it.
std::string LocatedText(const SourceMark& mark, const std::string& key_path,
                        const std::string& message);

/// A problem in a model file (or a value for it): its place, its key path and what is wrong.
class ModelError : public std::runtime_error {
 public:
  /// Formats "file:line:col: key.path: message" (omitting what is unknown).
  ModelError(const SourceMark& mark, const std::string& key_path, const std::string& message);

  /// Where the problem is.
  const SourceMark& mark() const { return mark_; }
  /// The key it is at ("couplings.ps.stiffness"); "" if none.
  const std::string& key_path() const { return key_path_; }
  /// What is wrong, without the place.
  const std::string& message() const { return message_; }

 private:
  SourceMark mark_;
  std::string key_path_;
  std::string message_;
};

/// A bad flag, keyword or option value: its name as the user spelt it and what is wrong.
class UsageError : public std::invalid_argument {
 public:
  /// Formats "name: message"; `name` as the user spelt it ("--population", "population").
  UsageError(const std::string& name, const std::string& message);

  /// The flag or keyword, as given.
  const std::string& name() const { return name_; }
  /// What is wrong, without the name.
  const std::string& message() const { return message_; }

 private:
  std::string name_;
  std::string message_;
};

/// A violated constraint of an options struct (Ceres style). `field` is the struct's field name,
/// which is also its key in a model file, so the loader can point at the key's line and column
/// and an app at its flag; `constraint` says what the field must satisfy ("population >= 4 and
/// even"), `value` what it holds.
struct Violation {
  std::string field;       ///< the field's name, which is also its model-file key
  std::string constraint;  ///< what it must satisfy ("population >= 4 and even")
  std::string value;       ///< what it holds
  /// "Owner::field = value. Violated constraint: constraint"
  std::string Message(const std::string& owner) const;
  /// "must satisfy constraint, found value": what a ModelError or UsageError says of it.
  std::string Requirement() const;
};

/// For IsValid(error): true if there is no violation, else false with its message in *error.
bool NoViolation(const std::optional<Violation>& violation, const std::string& owner,
                 std::string* error);

/// A violation in a ModelError: at `mark` (the key's place in a model file) under `key` (its
/// key path).
ModelError ViolationError(const Violation& violation, const SourceMark& mark,
                          const std::string& key);
/// A violation in a UsageError under `name`, the flag or keyword as the user spelt it.
UsageError ViolationUsageError(const Violation& violation, const std::string& name);

/// The shortest text that reads back to the same double ("0.1", "1e+15", "inf").
std::string ShortestText(double value);

/// The number `text` spells, read as model files and command-line values are: a finite decimal
/// ("2683", "-0.5", "1.2e-3"); none for hexadecimal, inf, nan, an overflow, trailing text or "".
std::optional<double> ParseNumberText(const std::string& text);

/// " (did you mean 'x'?)" for the closest of `options` to a misspelled `name`, or "".
std::string DidYouMean(const std::string& name, const std::vector<std::string>& options);

}  // namespace torsion
