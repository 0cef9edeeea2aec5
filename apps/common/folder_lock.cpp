#include "folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "app_support.hpp"
#include "torsion/error.hpp"

namespace torsion::app {

FolderLock::FolderLock(const std::string& dir) {
  if (!WritesResults()) return;  // an MPI worker: rank 0 holds the lock for the run
  std::filesystem::create_directories(dir);
  const std::string path = (std::filesystem::path(dir) / ".lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw ModelError(SourceMark{dir, 0, 0}, "",
                     std::string("cannot create the lock file: ") + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw ModelError(
          SourceMark{dir, 0, 0}, "",
          "another run is writing into this folder; wait for it to finish, or use --out");
    throw ModelError(SourceMark{dir, 0, 0}, "",
                     std::string("cannot lock the folder: ") + std::strerror(error));
  }
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

}  // namespace torsion::app
