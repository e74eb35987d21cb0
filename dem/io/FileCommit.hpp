#pragma once
// Write-then-rename: a file is written under a temporary name and renamed when complete, so that
// nothing partial ever looks complete.
#include <string>

namespace rheodrum {

// Rename `tmp` to `path` (same directory), so readers never see a half-written file.
void commit_file(const std::string& tmp, const std::string& path);

}  // namespace rheodrum
