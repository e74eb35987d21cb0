#include "DirectoryLock.hpp"

#include "TimeText.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

namespace rheodrum {

namespace {

std::string read_all(int fd) {
  std::string s;
  char buf[512];
  if (::lseek(fd, 0, SEEK_SET) < 0) return s;
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) s.append(buf, static_cast<std::size_t>(n));
  return s;
}

// "pid 1234, `dem run`, since 2026-12-24 23:59:00 UTC" from the file's lines.
std::string holder_text(std::string lines) {
  while (!lines.empty() && (lines.back() == '\n' || lines.back() == ' ')) lines.pop_back();
  std::string joined;
  for (char c : lines) joined += c == '\n' ? std::string(", ") : std::string(1, c);
  return joined;
}

}  // namespace

std::string lock_file(const std::string& dir) { return dir + "/.lock"; }

DirectoryLock::DirectoryLock(const std::string& dir, const std::string& command) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error(dir + ": cannot create output directory" + (ec ? ": " + ec.message() : std::string()));
  const std::string path = lock_file(dir);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open the output directory's lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = holder_text(read_all(fd_));
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK) throw std::runtime_error(path + ": cannot lock: " + std::strerror(err));
    throw DirectoryBusy(dir + ": in use by another run (" + (holder.empty() ? "holder not yet written" : holder) +
                        "; lock " + path + "); wait for it to end, or choose another --out");
  }
  stale_ = holder_text(read_all(fd_));
  const std::string me = "pid " + std::to_string(::getpid()) + "\n`" + command + "`\nsince " + now_text() + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
    throw std::runtime_error(path + ": cannot write the lock's holder: " + std::strerror(errno));
}

DirectoryLock::DirectoryLock(DirectoryLock&& other) noexcept : fd_(other.fd_), stale_(std::move(other.stale_)) {
  other.fd_ = -1;
}

DirectoryLock::~DirectoryLock() {
  if (fd_ < 0) return;
  if (::ftruncate(fd_, 0) != 0) {
    // The holder lines stay: the next run reports them as a stale holder, which is harmless.
  }
  ::close(fd_);  // releases the flock
}

}  // namespace rheodrum
