// SPDX-License-Identifier: MIT
// `dgap run --html / --viewer-data` and `dgap view` through the built dgap binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "dgap/viewer/viewer_data.hpp"
#include "dgap/viewer/viewer_page.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using nlohmann::json;

TEST(ViewCli, RecordingForTheViewerLeavesTheEpisodeUnchanged) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("view_command_same");
  const std::string scenario = test::SourcePath("scenarios/empty/empty_00.yaml");
  const test::DgapOutcome plain = test::RunDgap("run " + scenario + " --planner dgap");
  const test::DgapOutcome viewed = test::RunDgap("run " + scenario + " --planner dgap --html " +
                                                 root + "/e.html --viewer-data " + root + "/e.v");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(viewed.exit_code, 0) << viewed.err;
  const json a = json::parse(plain.out);
  const json b = json::parse(viewed.out);
  EXPECT_EQ(a["trajectory_hash"], b["trajectory_hash"]);
  const json doc = viewer::DecompressViewerData(test::ReadText(root + "/e.v"), "e.v");
  // One frame at t = 0 and one per 0.1 s of the episode.
  EXPECT_NEAR(doc["frames"]["count"].get<double>(), 10 * a["duration"].get<double>() + 1, 1.0);
  EXPECT_EQ(doc["record"]["trajectory_hash"], a["trajectory_hash"]);
  EXPECT_THAT(test::ReadText(root + "/e.html"), ::testing::HasSubstr("application/x-dgap-viewer"));
}

TEST(ViewCli, ReRunsARecordIntoTheSameEpisode) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("view_command_record");
  const test::DgapOutcome run =
      test::RunDgap("run " + test::SourcePath("scenarios/empty/empty_00.yaml") + " --planner path");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  viewer::WriteFile(root + "/record.json", run.out);
  const test::DgapOutcome view =
      test::RunDgap("view " + root + "/record.json --out " + root + "/v.html");
  ASSERT_EQ(view.exit_code, 0) << view.err;
  EXPECT_THAT(view.err, ::testing::Not(::testing::HasSubstr("warning")));
  EXPECT_THAT(test::ReadText(root + "/v.html"), ::testing::HasSubstr("application/x-dgap-viewer"));
}

TEST(ViewCli, RefusesAFileThatIsNeitherDataNorRecord) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("view_command_bad");
  viewer::WriteFile(root + "/bad.json", "[1, 2]\n");
  const test::DgapOutcome o = test::RunDgap("view " + root + "/bad.json --out " + root + "/x.html");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, ::testing::HasSubstr("bad.json:1"));
  EXPECT_THAT(o.err, ::testing::HasSubstr("neither viewer data nor an episode record"));
}

TEST(ViewCli, RefusesViewerDataOfAnotherFormatVersion) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("view_command_version");
  viewer::WriteFile(root + "/old.viewer",
                    viewer::CompressViewerData({{"format", "dgap-viewer"}, {"version", 1}}));
  const test::DgapOutcome o =
      test::RunDgap("view " + root + "/old.viewer --out " + root + "/x.html");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, ::testing::HasSubstr("old.viewer: viewer data of format version 1"));
}

}  // namespace
}  // namespace dgap::tools
