// Input errors. Every problem with a model file or a command-line value is reported as a
// ModelError that names the place (file:line:col) and the key path that led there, so a user
// can jump straight to it. The apps turn it into exit status 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace torsion {

// Where something came from in a model file. line and column are 1-based; 0 means unknown
// (a value built in code, or given on the command line).
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
};

class ModelError : public std::runtime_error {
 public:
  // Formats "file:line:col: key.path: message" (omitting what is unknown).
  ModelError(const SourceMark& mark, const std::string& key_path, const std::string& message);

  const SourceMark& mark() const { return mark_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& message() const { return message_; }

 private:
  SourceMark mark_;
  std::string key_path_;
  std::string message_;
};

// " (did you mean 'x'?)" for the closest of `options` to a misspelled `name`, or "".
std::string DidYouMean(const std::string& name, const std::vector<std::string>& options);

}  // namespace torsion
