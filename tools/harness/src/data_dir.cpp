// SPDX-License-Identifier: MIT
#include "dgap/tools/data_dir.hpp"

#include <algorithm>
#include <cstdlib>
#include <system_error>
#include <vector>

#include "dgap/sim/input_error.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;

namespace {

constexpr int kLevelsAbove = 3;

}  // namespace

fs::path ExecutableDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return fs::current_path();
  return exe.parent_path();
}

fs::path DataDir() {
  if (const char* env = std::getenv("DGAP_DATA_DIR"); env != nullptr && *env != '\0') {
    std::error_code error;
    if (!fs::is_directory(env, error)) {
      throw sim::InputError(env, 0, "DGAP_DATA_DIR", "not a folder");
    }
    return fs::path(env);
  }
  fs::path dir = ExecutableDir();
  std::string tried;
  for (int level = 0; level <= kLevelsAbove; ++level) {
    const fs::path candidate = dir / "share" / "dgap";
    std::error_code error;
    if (fs::is_directory(candidate, error)) return candidate;
    tried += (tried.empty() ? "" : ", ") + candidate.string();
    if (!dir.has_parent_path() || dir.parent_path() == dir) break;
    dir = dir.parent_path();
  }
  throw sim::InputError("", 0, "DGAP_DATA_DIR",
                        "no dgap data folder (tried " + tried +
                            "); set DGAP_DATA_DIR to a folder holding worlds/ and scenarios/");
}

fs::path DataPath(const std::string& relative) { return DataDir() / relative; }

std::string WorldFile(const std::string& argument, const std::string& option) {
  std::error_code error;
  if (fs::is_regular_file(argument, error)) return argument;
  const fs::path worlds = DataPath("worlds");
  const fs::path named = worlds / (argument + ".yaml");
  if (argument.find('/') == std::string::npos && fs::is_regular_file(named, error)) {
    return named.string();
  }
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(worlds, error)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string available;
  for (const std::string& name : names) available += (available.empty() ? "" : ", ") + name;
  throw sim::InputError("", 0, option,
                        "'" + argument + "' is neither a file nor a world in " + worlds.string() +
                            " (available: " + (available.empty() ? "none" : available) + ")");
}

}  // namespace dgap::tools
