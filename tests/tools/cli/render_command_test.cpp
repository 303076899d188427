// SPDX-License-Identifier: MIT
#if defined(DGAP_HAVE_RENDER)

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dgap/render/frame_sampler.hpp"
#include "dgap/render/png_writer.hpp"
#include "dgap/render/renderer.hpp"
#include "dgap/render/video.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/adapters/path_follower.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/episode_recorder.hpp"
#include "dgap/tools/render_episode.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;

sim::Scenario ShortScenario(const std::string& relative, double timeout) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath(relative));
  s.timeout = timeout;
  return s;
}

/// The metrics of a result without the wall-clock timings, which differ between any two runs.
nlohmann::json Metrics(const EpisodeResult& result) { return CanonicalRecord(ToJson(result)); }

RenderOptions SmallRender(const std::string& dir) {
  RenderOptions options;
  options.out_dir = dir;
  options.width = 200;
  options.height = 200;
  return options;
}

TEST(RenderCommandTest, RenderingChangesNoMetricAndWritesOneFramePerPeriod) {
  const sim::Scenario scenario = ShortScenario("scenarios/empty/empty_00.yaml", 10.0);
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  PathFollower plain_follower;
  const EpisodeResult plain =
      RunEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{}, plain_follower);

  const std::string dir = test::TempDir("render_metrics");
  PathFollower follower;
  std::ostringstream log;
  const EpisodeResult drawn = RunRenderedEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{},
                                                 follower, SmallRender(dir), log);
  EXPECT_EQ(Metrics(drawn), Metrics(plain));
  EXPECT_EQ(drawn.trajectory_hash, plain.trajectory_hash);
  EXPECT_EQ(drawn.samples.size(), plain.samples.size());

  // floor(duration × 10 Hz) + 1 frames, numbered without gaps, nothing beyond.
  const auto expected = static_cast<std::int64_t>(std::floor(drawn.duration * 10.0 + 1e-9)) + 1;
  ASSERT_GT(expected, 1);
  const fs::path frames = fs::path(dir) / "frames";
  for (std::int64_t i = 0; i < expected; ++i) {
    EXPECT_TRUE(fs::is_regular_file(frames / render::FrameFileName(i))) << i;
  }
  EXPECT_FALSE(fs::exists(frames / render::FrameFileName(expected)));
  EXPECT_EQ(std::distance(fs::directory_iterator(frames), fs::directory_iterator{}), expected);

  const render::Image summary = render::ReadPng((fs::path(dir) / "summary.png").string());
  EXPECT_EQ(summary.width, 200);
  EXPECT_EQ(summary.height, 200);
  EXPECT_NE(log.str().find("frames in"), std::string::npos) << log.str();
}

TEST(RenderCommandTest, FirstFrameShowsTheRobotAtTheStartAndAWall) {
  const sim::Scenario scenario = ShortScenario("scenarios/hospital/hospital_00.yaml", 0.2);
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  const std::string dir = test::TempDir("render_pixels");
  PathFollower follower;
  std::ostringstream log;
  RunRenderedEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{}, follower, SmallRender(dir),
                     log);
  const render::Image frame =
      render::ReadPng((fs::path(dir) / "frames" / render::FrameFileName(0)).string());

  render::RenderConfig config;
  config.width = config.height = 200;
  const render::Renderer renderer(config, MakeMapRecord(map));
  render::FrameRecord at_start;
  at_start.robot.p_W = scenario.start;
  const render::ViewTransform view = renderer.FrameView(at_start);
  // Behind the robot's centre: the white heading line runs from the centre forward.
  const double r = sim::SimConfig{}.robot.radius;
  const Eigen::Vector2d behind =
      scenario.start -
      0.5 * r * Eigen::Vector2d(std::cos(scenario.start_yaw), std::sin(scenario.start_yaw));
  const Eigen::Vector2i px = view.WorldToPixelIndex(behind);
  ASSERT_TRUE(frame.Contains(px.x(), px.y()));
  EXPECT_EQ(frame.At(px.x(), px.y()), config.palette.robot) << px.transpose();

  // Walls are drawn opaque in their palette colour.
  int wall_pixels = 0;
  for (int y = renderer.status_line_height(); y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) wall_pixels += frame.At(x, y) == config.palette.wall;
  }
  EXPECT_GT(wall_pixels, 100);
}

TEST(RenderCommandTest, VideoWithoutFfmpegSaysSoAndIsNoError) {
  const sim::Scenario scenario = ShortScenario("scenarios/empty/empty_00.yaml", 0.3);
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  const std::string dir = test::TempDir("render_video");
  RenderOptions options = SmallRender(dir);
  options.video = true;
  PathFollower follower;
  std::ostringstream log;
  RunRenderedEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{}, follower, options, log);
  if (render::FindInPath("ffmpeg").empty()) {
    EXPECT_NE(log.str().find("ffmpeg not found"), std::string::npos) << log.str();
  } else {
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir) / "episode.mp4")) << log.str();
  }
}

TEST(RenderCommandTest, StaleFramesOfAnEarlierRunAreRemoved) {
  const std::string dir = test::TempDir("render_stale");
  fs::create_directories(fs::path(dir) / "frames");
  const fs::path stale = fs::path(dir) / "frames" / render::FrameFileName(999);
  std::ofstream(stale) << "old";
  const sim::Scenario scenario = ShortScenario("scenarios/empty/empty_00.yaml", 0.1);
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  PathFollower follower;
  std::ostringstream log;
  RunRenderedEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{}, follower, SmallRender(dir),
                     log);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(fs::path(dir) / "frames" / render::FrameFileName(1)));
}

/// Parses a `dgap` command line in-process, as main does.
void ParseDgap(std::vector<std::string> args) {
  CLI::App app;
  app.require_subcommand(1);
  AddAllCommands(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last-first
  app.parse(args);
}

TEST(RenderCommandTest, AnOutputPathBelowAFileIsAClearInputError) {
  const std::string dir = test::TempDir("render_bad_out");
  const std::string file = (fs::path(dir) / "a_file").string();
  std::ofstream(file) << "x";
  const std::string scenario = test::SourcePath("scenarios/empty/empty_00.yaml");
  for (const auto& args : {std::vector<std::string>{"render", scenario, "--out", file + "/sub"},
                           std::vector<std::string>{"run", scenario, "--render", file}}) {
    try {
      ParseDgap(args);
      ADD_FAILURE() << "expected an InputError for " << args[0];
    } catch (const sim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot create the output directory"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
}

TEST(RenderCommandTest, RejectsANonPositiveFrameRateOnTheCommandLine) {
  const std::string scenario = test::SourcePath("scenarios/empty/empty_00.yaml");
  EXPECT_THROW(ParseDgap({"render", scenario, "--out", "/tmp/x", "--fps", "0"}),
               CLI::ValidationError);
}

}  // namespace
}  // namespace dgap::tools

#endif  // DGAP_HAVE_RENDER

// Image size parsing needs no renderer.
#include <gtest/gtest.h>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/render_episode.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

TEST(ParseImageSize, ReadsWidthAloneOrBothSides) {
  RenderOptions o;
  ParseImageSize("640", &o);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 0);
  ParseImageSize("640x360", &o);
  EXPECT_EQ(o.width, 640);
  EXPECT_EQ(o.height, 360);
  for (const char* bad : {"", "x", "640x", "12", "640x9000", "6.5", "640y480", "-640"}) {
    EXPECT_THROW(ParseImageSize(bad, &o), sim::InputError) << bad;
  }
}

TEST(ImageHeight, TakesTheDrawnExtentsAspectUnlessGivenOrFollowing) {
  sim::StaticMap map;
  map.min = {0.0, 0.0};
  map.max = {40.0, 40.0};
  map.walls = {{{5.0, 5.0}, {25.0, 5.0}}, {{5.0, 5.0}, {5.0, 15.0}}};  // 20 m × 10 m of walls
  RenderOptions o;
  o.width = 800;
  EXPECT_EQ(ImageHeight(o, map), 419);  // 800 × (10 + 2 × 0.5) / (20 + 2 × 0.5), rounded
  o.view = RenderView::kFollowRobot;
  EXPECT_EQ(ImageHeight(o, map), 800);
  o.height = 300;
  EXPECT_EQ(ImageHeight(o, map), 300);
}

}  // namespace
}  // namespace dgap::tools
