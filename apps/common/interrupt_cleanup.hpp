// What a program leaves when SIGINT or SIGTERM ends it: the files it had finished, and nothing
// half-written. A temporary (a result file before its rename, a PNG gnuplot is drawing) is
// registered while it exists; on the signal the handler removes every registered temporary,
// stops the gnuplot child, and ends the program as the signal would (exit status 128 + N).
// torsion-opt has its own handler (it stops between generations and writes what it has).
#pragma once

#include <sys/types.h>

#include <string>

namespace torsion::app {

// Installs the handler for SIGINT and SIGTERM (torsion-sim, torsion-gsa).
void RemoveTemporariesOnSignal();

// A temporary file, registered for the handler from construction to destruction (the file
// itself is the caller's to create, rename or remove).
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& path);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

 private:
  int slot_;  // −1: more temporaries at once than the handler keeps (not registered)
};

// The child process (gnuplot) the handler stops; 0: none.
void SetChildProcess(pid_t pid);

}  // namespace torsion::app
