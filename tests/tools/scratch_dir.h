#pragma once
// An empty directory under the build tree for one test's files.
#include <filesystem>
#include <string>

namespace foisph::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(FOISPH_BINARY_DIR) / "tests" / "tools" / "scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace foisph::test
