// SPDX-License-Identifier: MIT
#include "support/test_paths.hpp"

#include <filesystem>

namespace dgap::test {

std::string SourcePath(const std::string& relative) {
  return std::string(DGAP_SOURCE_DIR) + "/" + relative;
}

std::string ArenaPath(const std::string& relative) {
  const std::filesystem::path root(DGAP_ARENA_DIR);
  if (!std::filesystem::is_directory(root)) return "";
  const std::filesystem::path p = root / relative;
  return std::filesystem::exists(p) ? p.string() : "";
}

std::string TempDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("dgap_test_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace dgap::test
