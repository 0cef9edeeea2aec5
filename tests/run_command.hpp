// For the end-to-end tests: run a shell command (exit status, stdout, stderr); read a file.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace torsion::testing {

struct CommandResult {
  int status = -1;  // exit status; -1 if it did not exit normally
  std::string out, err;
};

inline CommandResult RunCommand(const std::string& command) {
  const auto err_file =
      std::filesystem::temp_directory_path() / ("torsion_test_err_" + std::to_string(::getpid()));
  FILE* pipe = popen((command + " 2>" + err_file.string()).c_str(), "r");
  CommandResult result;
  std::array<char, 4096> buffer;
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe))
    result.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  result.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  std::filesystem::remove(err_file);
  return result;
}

// The whole file ("" if it cannot be read).
inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace torsion::testing
