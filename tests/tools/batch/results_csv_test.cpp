// SPDX-License-Identifier: MIT
#include "dgap/tools/results_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "dgap/tools/metrics.hpp"
#include "support/bench_test_support.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<nlohmann::json> Records() {
  return {{{"episode_key", "path/empty/empty_00"},
           {"planner", "path"},
           {"world", "empty"},
           {"scenario", "empty_00"},
           {"seed", 7},
           {"outcome", "success"},
           {"reached_goal", true},
           {"time_to_goal", 12.5},
           {"collisions", 0},
           {"planner_time", {{"mean", 0.25}, {"p95", 0.5}, {"count", 3}}}},
          {{"episode_key", "path/empty/empty_01"},
           {"planner", "path"},
           {"outcome", "error"},
           {"time_to_goal", nullptr},
           {"error", "worker \"x\" killed, signal 9"}}};
}

TEST(ResultsCsv, OneHeaderAndOneRowPerRecordWithNestedMetricsFlattened) {
  const std::vector<std::string> lines = Lines(ResultsCsv(Records()));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_THAT(lines[0], StartsWith("episode_key,planner,world,scenario,seed,outcome,"));
  EXPECT_THAT(lines[0], HasSubstr(",planner_time_mean,planner_time_p95,"));
  EXPECT_THAT(lines[0], StartsWith("episode_key,planner,world,scenario,seed,outcome,reached_goal,"
                                   "duration,collisions,time_to_goal,path_length,"));
  EXPECT_THAT(lines[1],
              StartsWith("path/empty/empty_00,path,empty,empty_00,7,success,true,,0,12.5,"));
  EXPECT_THAT(lines[1], HasSubstr(",0.25,0.5,"));
}

TEST(ResultsCsv, AColumnPerMetricOfTheList) {
  const std::string header = Lines(ResultsCsv(Records()))[0];
  for (const MetricField& f : MetricList()) {
    EXPECT_THAT(header, HasSubstr("," + std::string(f.name) + ",")) << f.name;
  }
}

TEST(ResultsCsv, NullsAreEmptyAndTextWithCommasOrQuotesIsQuoted) {
  const std::vector<std::string> lines = Lines(ResultsCsv(Records()));
  EXPECT_THAT(lines[2], StartsWith("path/empty/empty_01,path,,,,error,,,"));
  EXPECT_THAT(lines[2], HasSubstr(",\"worker \"\"x\"\" killed, signal 9\""));
  const std::size_t columns = std::count(lines[0].begin(), lines[0].end(), ',');
  EXPECT_EQ(std::count(lines[1].begin(), lines[1].end(), ','), columns);
}

TEST(WriteResultsCsv, WritesTheTableAndNoTemporaryFile) {
  const std::string dir = test::TempDir("results_csv");
  WriteResultsCsv(dir + "/results.csv", Records());
  EXPECT_EQ(test::ReadText(dir + "/results.csv"), ResultsCsv(Records()));
  EXPECT_FALSE(std::filesystem::exists(dir + "/results.csv.tmp"));
}

}  // namespace
}  // namespace dgap::tools
