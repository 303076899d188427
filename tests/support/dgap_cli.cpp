// SPDX-License-Identifier: MIT
#include "support/dgap_cli.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/test_paths.hpp"

namespace dgap::test {

namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string DgapBinary() {
  if (const char* binary = std::getenv("DGAP_BINARY")) return binary;
  namespace fs = std::filesystem;
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path dgap = self.parent_path().parent_path() / "tools" / "dgap";
  return fs::exists(dgap) ? dgap.string() : "";
}

DgapOutcome RunDgap(const std::string& args, const std::string& env) {
  const std::string dir = TempDir("dgap_cli_io");
  const std::string command =
      env + " " + DgapBinary() + " " + args + " >" + dir + "/out 2>" + dir + "/err </dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(dir + "/out"),
          ReadFile(dir + "/err")};
}

}  // namespace dgap::test
