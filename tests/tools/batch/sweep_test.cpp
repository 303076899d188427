// SPDX-License-Identifier: MIT
// Sweeps: parsing of --sweep, the cartesian grid, the expanded batch, its records and summary.
#include "dgap/tools/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench_summary.hpp"
#include "support/bench_test_support.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(SweepTest, ParsesValuesKeepingCommasInsideListsAndQuotes) {
  const SweepAxis a = ParseSweep("dgap.robot.inf_ratio=1.0, 1.5,2.0");
  EXPECT_EQ(a.path, "dgap.robot.inf_ratio");
  EXPECT_THAT(a.values, ElementsAre("1.0", "1.5", "2.0"));
  EXPECT_THAT(ParseSweep("dwa.x=[1, 2],[3,4],{a: 1, b: 2}").values,
              ElementsAre("[1, 2]", "[3,4]", "{a: 1, b: 2}"));
  EXPECT_THAT(ParseSweep("teb.s=\"a,b\",c").values, ElementsAre("\"a,b\"", "c"));
}

TEST(SweepTest, MalformedSweepsNameTheOption) {
  for (const std::string bad : {"dgap.robot.inf_ratio", "=1,2", "dgap..x=1", "dgap.x=1,,2",
                                "dgap.x=1,1", "dgap.x=1/2", "dgap.x="}) {
    try {
      ParseSweep(bad);
      ADD_FAILURE() << bad;
    } catch (const sim::InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--sweep " + bad)) << bad;
    }
  }
  EXPECT_THROW(SweepGrid({ParseSweep("dgap.x=1,2"), ParseSweep("dgap.x=3")}), sim::InputError);
}

TEST(SweepTest, TheGridIsTheCartesianProductFirstAxisSlowest) {
  const std::vector<SweepCell> cells =
      SweepGrid({ParseSweep("dgap.robot.inf_ratio=1.0,1.5"),
                 ParseSweep("sim.pedestrians.react_to_robot=false,true,false_")});
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[0].label, "inf_ratio=1.0,react_to_robot=false");
  EXPECT_EQ(cells[1].label, "inf_ratio=1.0,react_to_robot=true");
  EXPECT_EQ(cells[3].label, "inf_ratio=1.5,react_to_robot=false");
  EXPECT_THAT(cells[4].sets,
              ElementsAre("dgap.robot.inf_ratio=1.5", "sim.pedestrians.react_to_robot=true"));
  // No axes: one cell, no label, the batch as it is.
  const std::vector<SweepCell> none = SweepGrid({});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].label, "");
  EXPECT_TRUE(none[0].sets.empty());
}

TEST(SweepTest, KeysSharingTheirLastPartAreLabelledByTheFullPath) {
  const std::vector<SweepCell> cells =
      SweepGrid({ParseSweep("mpc.v_max=0.5"), ParseSweep("projection.v_max=0.6")});
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].label, "mpc.v_max=0.5,projection.v_max=0.6");
}

TEST(SweepTest, ExpandedBatchHasOneEpisodePerCellWithDistinctKeys) {
  const std::vector<EpisodeSpec> base = test::FakeEpisodes(1, 2, 2);
  const std::vector<EpisodeSpec> grid =
      ExpandSweep(base, SweepGrid({ParseSweep("dgap.robot.inf_ratio=2,10,1.5")}));
  ASSERT_EQ(grid.size(), 12u);
  EXPECT_EQ(grid[0].Key(), "p0[inf_ratio=1.5]/w0/s0");
  EXPECT_EQ(grid[4].Key(), "p0[inf_ratio=2]/w0/s0");  // natural order: 2 before 10
  EXPECT_EQ(grid[8].Key(), "p0[inf_ratio=10]/w0/s0");
  EXPECT_THAT(grid[8].sets, ElementsAre("dgap.robot.inf_ratio=10"));
  EXPECT_EQ(grid[8].planner, "p0");
}

TEST(SweepTest, RecordsAndSummaryGetOneRowPerValueAndResumeKeepsWorking) {
  const std::vector<EpisodeSpec> grid = ExpandSweep(
      test::FakeEpisodes(1, 1, 3), SweepGrid({ParseSweep("dgap.robot.inf_ratio=1.0,1.5")}));
  BatchSpec spec;
  spec.episodes = grid;
  spec.out_dir = test::TempDir("sweep_batch");
  test::FakeLauncher stopped(false, 4);
  EXPECT_TRUE(RunBatch(spec, stopped).interrupted);
  spec.resume = true;
  test::FakeLauncher launcher;
  const BatchReport report = RunBatch(spec, launcher);
  EXPECT_EQ(report.progress.done, 6);
  EXPECT_EQ(report.progress.resumed, 4);
  EXPECT_EQ(launcher.finished(), 2);
  const std::vector<nlohmann::json> records = test::RecordsIn(spec.out_dir);
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[0]["planner"], "p0[inf_ratio=1.0]");
  EXPECT_EQ(records[0]["sweep"]["dgap.robot.inf_ratio"], "1.0");
  const nlohmann::json summary = Summarise(records);
  const nlohmann::json& rows = summary["worlds"][0]["planners"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["planner"], "p0[inf_ratio=1.0]");
  EXPECT_EQ(rows[1]["planner"], "p0[inf_ratio=1.5]");
  EXPECT_EQ(rows[1]["episodes"], 3);
  EXPECT_THAT(SummaryMarkdown(summary), HasSubstr("p0[inf_ratio=1.5]"));
}

TEST(SweepTest, KnownPlannersKeepTheirOrderAcrossSweepCells) {
  std::vector<nlohmann::json> records;
  for (const std::string p : {"path[v=1]", "dgap[v=10]", "dgap[v=2]"}) {
    records.push_back({{"episode_key", p + "/w/s"},
                       {"world", "w"},
                       {"planner", p},
                       {"outcome", "success"},
                       {"collisions", 0}});
  }
  const nlohmann::json summary = Summarise(records);
  const nlohmann::json& rows = summary["worlds"][0]["planners"];
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["planner"], "dgap[v=2]");
  EXPECT_EQ(rows[1]["planner"], "dgap[v=10]");
  EXPECT_EQ(rows[2]["planner"], "path[v=1]");
}

}  // namespace
}  // namespace dgap::tools
