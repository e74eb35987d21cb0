#include "FileCommit.hpp"

#include <filesystem>
#include <stdexcept>

namespace rheodrum {

void commit_file(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot rename from " + tmp + ": " + ec.message());
}

}  // namespace rheodrum
