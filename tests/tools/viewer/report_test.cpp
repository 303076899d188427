// SPDX-License-Identifier: MIT
#include "dgap/viewer/report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "dgap/viewer/viewer_data.hpp"
#include "dgap/viewer/viewer_page.hpp"
#include "support/test_paths.hpp"

namespace dgap::viewer {
namespace {

namespace fs = std::filesystem;

TEST(WriteReport, OneRowPerEpisodeAndAPageForEachRecordedOne) {
  const fs::path dir = test::TempDir("report");
  WriteFile((dir / "results.jsonl").string(),
            R"({"episode_key":"dgap/empty/empty_00","outcome":"success","path_length":3.5})"
            "\n"
            R"({"episode_key":"dwa/empty/empty_00","outcome":"collision","collisions":2})"
            "\n");
  WriteFile((dir / "arena" / "results.jsonl").string(),
            R"({"episode_key":"dgap/factory/1","outcome":"timeout"})"
            "\n");
  // A folder of results at any depth is a section named by its path; viewer/ is not one.
  WriteFile((dir / "diffdrive" / "arena" / "results.jsonl").string(),
            R"({"episode_key":"teb/factory/2","outcome":"success"})"
            "\n");
  WriteFile((dir / "viewer" / "x" / "results.jsonl").string(),
            R"({"episode_key":"not/a/result","outcome":"success"})"
            "\n");
  WriteFile((dir / "outcomes.png").string(), "png");
  ViewerDataWriter writer(render::MapRecord{}, 10.0);
  WriteFile(ViewerDataPath(dir.string(), "dgap/empty/empty_00"),
            CompressViewerData(writer.Finish({}, nullptr)));

  const ReportSummary s = WriteReport(dir.string(), (dir / "report").string());
  EXPECT_EQ(s.sections, 3);
  EXPECT_EQ(s.episodes, 4);
  EXPECT_EQ(s.viewers, 1);
  const std::string index = ReadFile((dir / "report" / "index.html").string());
  EXPECT_NE(index.find("\"key\":\"dwa/empty/empty_00\""), std::string::npos);
  EXPECT_NE(index.find("\"title\":\"diffdrive/arena\""), std::string::npos);
  EXPECT_EQ(index.find("not/a/result"), std::string::npos);
  EXPECT_NE(index.find("\"viewer\":\"episodes/"), std::string::npos);
  EXPECT_NE(index.find("\"src\":\"../outcomes.png\""), std::string::npos);
  EXPECT_NE(index.find("\"metric_columns\":[\"path_length\",\"collisions\"]"), std::string::npos);
  EXPECT_TRUE(
      fs::exists(dir / "report" / "episodes" / dir.filename() / "dgap_empty_empty_00.html"));
}

TEST(WriteReport, RefusesAFolderWithoutResults) {
  const fs::path dir = test::TempDir("report_empty");
  EXPECT_THROW(WriteReport(dir.string(), (dir / "report").string()), std::runtime_error);
}

}  // namespace
}  // namespace dgap::viewer
