// SPDX-License-Identifier: MIT
#include "support/test_paths.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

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
  // Per process: ctest -j runs tests (and other checkouts their suites) side by side, and a
  // shared directory let one test's remove_all delete another's files. Removed at exit.
  static std::vector<std::filesystem::path> created;
  if (created.empty()) {
    std::atexit([] {
      std::error_code ignored;
      for (const std::filesystem::path& p : created) std::filesystem::remove_all(p, ignored);
    });
  }
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("dgap_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  if (std::find(created.begin(), created.end(), p) == created.end()) created.push_back(p);
  return p.string();
}

}  // namespace dgap::test
