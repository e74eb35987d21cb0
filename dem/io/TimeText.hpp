#pragma once
// The wall-clock time as the logs and lock files write it.
#include <ctime>
#include <string>

namespace rheodrum {

// "2026-12-18 03:10:15 UTC"
inline std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

}  // namespace rheodrum
