// SPDX-License-Identifier: MIT
// The bad-input corpus (tests/data/bad, README.md there): every case through the built dgap
// binary, which must exit with the listed code and print the listed fragment (file:line: key:).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;

using test::DgapBinary;  // $DGAP_BINARY counts the cases against another build

struct Case {
  std::string file;  ///< relative to tests/data/bad
  int exit_code{0};
  std::string fragment;
};

std::vector<Case> ReadCases(const std::string& dir) {
  std::ifstream in(dir + "/expected.tsv");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Case c;
    std::string code;
    std::getline(fields, c.file, '\t');
    std::getline(fields, code, '\t');
    std::getline(fields, c.fragment);
    c.exit_code = std::stoi(code);
    cases.push_back(c);
  }
  return cases;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

/// The dgap arguments of a case: by its area (the first folder), see README.md.
std::string Arguments(const std::string& dir, const Case& c, const std::string& tmp) {
  const std::string area = c.file.substr(0, c.file.find('/'));
  const std::string path = "'" + dir + "/" + c.file + "'";
  if (area == "scenario") return "run " + path + " --planner path";
  if (area == "world" || area == "rosmap") {
    return "scenarios generate --world " + path + " --count 1 --seed 1 --out " + tmp + "/g";
  }
  if (area == "arena") return "run " + path + " --map " + dir + "/support/map.yaml --planner path";
  if (area == "results") return "merge " + tmp + "/m " + path;
  std::string args = test::ReadText(dir + "/" + c.file);
  while (!args.empty() && args.back() == '\n') args.pop_back();
  return Replace(Replace(args, "{tmp}", tmp), "{src}", test::SourcePath(""));
}

TEST(BadInputCorpus, EveryCaseExitsWithItsCodeAndMessage) {
  REQUIRE_DGAP();
  const std::string dir = test::SourcePath("tests/data/bad");
  const std::vector<Case> cases = ReadCases(dir);
  ASSERT_GE(cases.size(), 80u);
  std::map<std::string, std::pair<int, int>> table;  // area -> (cases, clean)
  int index = 0;
  for (const Case& c : cases) {
    const std::string tmp = test::TempDir("bad_" + std::to_string(index++));
    const std::string err = tmp + "/stderr";
    // The cap only turns a hang into a failure; a clean case is rejected within a second.
    const std::string command = "timeout 30 " + DgapBinary() + " " + Arguments(dir, c, tmp) +
                                " >/dev/null 2>" + err + " </dev/null";
    const int status = std::system(command.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    const std::string message = test::ReadText(err);
    const bool clean = code == c.exit_code && message.find(c.fragment) != std::string::npos;
    EXPECT_TRUE(clean) << c.file << ": exit " << code << " (expected " << c.exit_code
                       << "), expected fragment '" << c.fragment << "' in:\n"
                       << message;
    auto& row = table[c.file.substr(0, c.file.find('/'))];
    ++row.first;
    row.second += clean ? 1 : 0;
  }
  std::printf("| area | cases | clean |\n|---|---|---|\n");
  for (const auto& [area, row] : table) {
    std::printf("| %s | %d | %d |\n", area.c_str(), row.first, row.second);
  }
}

}  // namespace
}  // namespace dgap::tools
