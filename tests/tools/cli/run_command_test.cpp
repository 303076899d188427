// SPDX-License-Identifier: MIT
// `dgap run` through the built dgap binary (../tools/dgap).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

TEST(RunCli, TrajectoryWritesTheCsvBesideTheRecord) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("run_command_traj");
  const test::DgapOutcome o =
      test::RunDgap("run " + test::SourcePath("scenarios/empty/empty_00.yaml") + " --trajectory " +
                    root + "/t.csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, ::testing::HasSubstr("\"outcome\""));
  const std::string csv = test::ReadText(root + "/t.csv");
  EXPECT_THAT(csv, ::testing::StartsWith("t,x,y,yaw,v,v_cmd,nearest_pedestrian,plan_status\n"));
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 100);
}

}  // namespace
}  // namespace dgap::tools
