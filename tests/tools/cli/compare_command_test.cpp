// SPDX-License-Identifier: MIT
// `dgap compare` through the built binary: one results folder with two planners, two folders
// with one each, the committed results, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string Line(const std::string& planner, int k, double time) {
  return "{\"episode_key\":\"" + planner + "/w/s" + std::to_string(k) + "\",\"planner\":\"" +
         planner + "\",\"world\":\"w\",\"scenario\":\"s" + std::to_string(k) +
         "\",\"outcome\":\"success\",\"reached_goal\":true,\"time_to_goal\":" +
         std::to_string(time) + "}\n";
}

std::string Results(const std::string& dir, const std::vector<std::string>& planners) {
  fs::create_directories(dir);
  std::ofstream out(dir + "/results.jsonl");
  for (const std::string& p : planners) {
    for (int k = 0; k < 6; ++k) out << Line(p, k, 10.0 * (k + 1) + (p == "b" ? k + 1 : 0));
  }
  return dir;
}

TEST(CompareCli, PrintsThePairedTableAndWritesMarkdownAndJson) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("compare_cli");
  const std::string both = Results(root + "/both", {"a", "b"});
  const test::DgapOutcome o =
      test::RunDgap("compare " + both + " --planners a,b --out " + root + "/out");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("a vs b: 6 paired episodes"));
  EXPECT_THAT(o.out, HasSubstr("time_to_goal [s]"));
  EXPECT_THAT(test::ReadText(root + "/out/compare.md"), HasSubstr("| `time_to_goal` | s | 6 |"));
  EXPECT_THAT(test::ReadText(root + "/out/compare.json"), HasSubstr("\"p_holm\""));
  // Two folders of one planner each: the planners are theirs.
  const test::DgapOutcome two =
      test::RunDgap("compare " + Results(root + "/a", {"a"}) + " " + Results(root + "/b", {"b"}));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(two.out, o.out);
}

TEST(CompareCli, TheCommittedResultsCompareDgapWithTeb) {
  REQUIRE_DGAP();
  const test::DgapOutcome o =
      test::RunDgap("compare " + test::SourcePath("results") + " --planners dgap,teb");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("dgap vs teb: 75 paired episodes"));
  EXPECT_THAT(o.out, HasSubstr("path_length [m]"));
}

TEST(CompareCli, BadInputExitsTwoNamingTheOption) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("compare_cli_bad");
  const std::string both = Results(root + "/both", {"a", "b"});
  const test::DgapOutcome one = test::RunDgap("compare " + both + " --planners a");
  EXPECT_EQ(one.exit_code, 2);
  EXPECT_THAT(one.err, HasSubstr("--planners: expected two planners"));
  const test::DgapOutcome none = test::RunDgap("compare " + both);
  EXPECT_EQ(none.exit_code, 2);
  const test::DgapOutcome unknown = test::RunDgap("compare " + both + " --planners a,z");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("share no world/scenario"));
  const test::DgapOutcome missing = test::RunDgap("compare " + root + "/nope --planners a,b");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("no such results file"));
}

}  // namespace
}  // namespace dgap::tools
