// A fresh folder in the temp directory for one test (temp/<name>_<pid>), removed with the object.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace torsion::testing {

struct TempDir {
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::filesystem::path path;
};

}  // namespace torsion::testing
