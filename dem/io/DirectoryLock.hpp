#pragma once
// One writer per output directory: DIR/.lock, held with flock(2) for as long as the run lives.
// The kernel releases the lock when its holder ends, however it ends, so a lock file left by a
// killed run never blocks a new one. The file says who holds it (pid, command, since when) and is
// emptied on a clean release: a file that still names a holder while nobody holds it is the trace
// of a run that was killed. ./Allrun writes the same file, in the same format, for its --out.
#include <stdexcept>
#include <string>

namespace rheodrum {

// Another process holds the directory: the message names it and says how to go on.
class DirectoryBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DirectoryLock {
 public:
  // Creates `dir` if needed and takes DIR/.lock. Throws DirectoryBusy while another process holds
  // it; std::runtime_error if it cannot be made.
  // `command`: what this process is, for the holder line ("dem run", "dem sweep").
  DirectoryLock(const std::string& dir, const std::string& command);
  ~DirectoryLock();
  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  // The holder lines a killed run left (empty after a clean release): what was taken over.
  const std::string& stale_holder() const { return stale_; }

 private:
  int fd_ = -1;
  std::string stale_;
};

// DIR/.lock
std::string lock_file(const std::string& dir);

}  // namespace rheodrum
