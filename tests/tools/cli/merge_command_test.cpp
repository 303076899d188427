// SPDX-License-Identifier: MIT
// `dgap merge` through the built dgap binary (../tools/dgap).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

TEST(MergeCli, ConflictingShardsAreAnError) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("cli_conflict");
  nlohmann::json a = {
      {"episode_key", "path/w/1"}, {"world", "w"}, {"planner", "path"}, {"outcome", "success"}};
  nlohmann::json b = a;
  b["outcome"] = "collision";
  WriteResultsAtomically(dir + "/a.jsonl", {a});
  WriteResultsAtomically(dir + "/b.jsonl", {b});
  const test::DgapOutcome o =
      test::RunDgap("merge " + dir + "/out " + dir + "/a.jsonl " + dir + "/b.jsonl");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, ::testing::HasSubstr("'path/w/1' is also in"));
}

}  // namespace
}  // namespace dgap::tools
