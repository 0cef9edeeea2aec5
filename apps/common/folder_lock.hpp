// An exclusive lock on a results folder for the life of a run, so that two runs never write
// into the same folder at once. flock(2) on DIR/.lock: the kernel drops it when the process
// ends, however it ends (SIGKILL included), so a killed run leaves no stale lock behind.
#pragma once

#include <string>

namespace torsion::app {

class FolderLock {
 public:
  // Creates the folder if needed and takes its lock; throws ModelError (exit status 2) naming
  // the folder if another process holds it.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock& operator=(FolderLock&&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace torsion::app
