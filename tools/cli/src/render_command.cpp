// SPDX-License-Identifier: MIT
// `dgap render SCENARIO --out DIR`: one episode drawn to PNG frames, a summary picture and
// optionally a video; its JSON record on stdout as for `dgap run`. Also the implementation of
// RunRenderedEpisode, which `dgap run --render DIR` shares.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/episode_recorder.hpp"
#include "dgap/tools/override_options.hpp"
#include "dgap/tools/render_episode.hpp"

#if defined(DGAP_HAVE_RENDER)
#include "dgap/render/frame_sampler.hpp"
#include "dgap/render/image.hpp"
#include "dgap/render/png_writer.hpp"
#include "dgap/render/renderer.hpp"
#include "dgap/render/video.hpp"
#endif

namespace dgap::tools {

namespace {

namespace fs = std::filesystem;

#if defined(DGAP_HAVE_RENDER)

/// Creates `dir` and `dir`/frames and removes stale frame files there.
/// @throws sim::InputError naming the directory and the reason.
fs::path PrepareOutputDirectory(const std::string& dir) {
  if (dir.empty()) throw sim::InputError("", 0, "--out", "the output directory is empty");
  const fs::path frames = fs::path(dir) / "frames";
  std::error_code error;
  fs::create_directories(frames, error);
  if (error || !fs::is_directory(frames)) {
    throw sim::InputError("", 0, "--out",
                          "cannot create the output directory '" + frames.string() +
                              "': " + (error ? error.message() : "not a directory"));
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(frames)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.starts_with("frame_") && name.ends_with(".png")) {
      fs::remove(entry.path());
    }
  }
  return frames;
}

render::RenderConfig MakeRenderConfig(const RenderOptions& options, const sim::StaticMap& map) {
  render::RenderConfig config;
  config.width = options.width;
  config.height = ImageHeight(options, map);
  config.legend = options.legend;
  config.view = options.view == RenderView::kFollowRobot ? render::ViewMode::kFollowRobot
                                                         : render::ViewMode::kFitMap;
  return config;
}

#endif  // DGAP_HAVE_RENDER

}  // namespace

constexpr int kMinImageSide = 24;    // [px]: the default margins, status line and legend fit
constexpr int kMaxImageSide = 8192;  // [px]

void ParseImageSize(const std::string& text, RenderOptions* options) {
  const std::size_t x = text.find('x');
  const auto side = [&text](const std::string& part) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || value < kMinImageSide || value > kMaxImageSide) {
      throw sim::InputError("", 0, "--size",
                            "must be W or WxH, whole numbers of pixels in [" +
                                std::to_string(kMinImageSide) + ", " +
                                std::to_string(kMaxImageSide) + "], got " + text);
    }
    return value;
  };
  options->width = side(text.substr(0, x));
  options->height = x == std::string::npos ? 0 : side(text.substr(x + 1));
}

int ImageHeight(const RenderOptions& options, const sim::StaticMap& map) {
  if (options.height > 0) return options.height;
  if (options.view == RenderView::kFollowRobot) return options.width;
  const render::MapRecord drawn = MakeMapRecord(map);
  const Eigen::Vector2d extent = drawn.max_W - drawn.min_W;
  const double ratio = extent.x() > 0.0 ? extent.y() / extent.x() : 1.0;
  return std::clamp(static_cast<int>(std::lround(options.width * ratio)), kMinImageSide,
                    kMaxImageSide);
}

#if defined(DGAP_HAVE_RENDER)

EpisodeResult RunRenderedEpisode(const sim::StaticMap& map, const sim::Scenario& scenario,
                                 const sim::SimConfig& sim_config, const EpisodeConfig& config,
                                 Controller& controller, const RenderOptions& options,
                                 std::ostream& log) {
  if (!(options.fps > 0.0)) {
    throw sim::InputError("", 0, "--fps", "the frame rate must be > 0 [Hz]");
  }
  const fs::path frames_dir = PrepareOutputDirectory(options.out_dir);
  const fs::path out_dir(options.out_dir);

  render::Renderer renderer(MakeRenderConfig(options, map), MakeMapRecord(map));
  render::Image image;
  double draw_seconds = 0.0;  // wall time in DrawFrame + WritePng, for the log line only
  auto write_frame = [&](const render::FrameRecord& frame, std::int64_t index) {
    const auto start = std::chrono::steady_clock::now();
    renderer.DrawFrame(frame, &image);
    render::WritePng((frames_dir / render::FrameFileName(index)).string(), image);
    draw_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  EpisodeRecorder recorder(map, scenario, sim_config, config, options.fps, write_frame);
  const EpisodeResult result =
      RunEpisode(map, scenario, sim_config, config, controller, recorder.Observer(controller));
  recorder.Finish(result);

  renderer.DrawSummary(recorder.episode(), &image);
  const fs::path summary = out_dir / "summary.png";
  render::WritePng(summary.string(), image);
  const std::int64_t frames = recorder.frame_count();
  log << "dgap render: " << frames << " frames in " << frames_dir.string() << " ("
      << (frames > 0 ? 1e3 * draw_seconds / static_cast<double>(frames) : 0.0)
      << " ms per frame), summary " << summary.string() << "\n";

  if (options.video) {
    std::string message;
    render::EncodeVideo(frames_dir.string(), options.fps, (out_dir / "episode.mp4").string(),
                        &message);
    log << "dgap render: " << message << "\n";
  }
  return result;
}

#else

EpisodeResult RunRenderedEpisode(const sim::StaticMap&, const sim::Scenario&, const sim::SimConfig&,
                                 const EpisodeConfig&, Controller&, const RenderOptions&,
                                 std::ostream&) {
  throw sim::InputError("", 0, "--render",
                        "this dgap was built without the renderer; configure with "
                        "-DDGAP_BUILD_RENDER=ON (needs libosmesa6-dev)");
}

#endif  // DGAP_HAVE_RENDER

namespace {

struct RenderCommandOptions {
  std::string scenario;
  std::string planner{"path"};
  std::string map;
  std::uint64_t seed{0};
  bool seed_given{false};
  bool follow{false};
  std::string size{"800"};  ///< --size W[xH]
  RenderOptions render;
  OverrideOptions overrides;
};

void Render(const RenderCommandOptions& options) {
  sim::Scenario scenario = sim::LoadScenario(options.scenario, options.map);
  if (options.seed_given) scenario.seed = options.seed;
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  const Overrides overrides = ResolveOverrides(options.overrides);
  sim::SimConfig sim_config;
  EpisodeConfig config;
  overrides.Apply(&scenario, &sim_config, &config);
  overrides.Guard([&] { GuardEpisodeCost(scenario, sim_config, options.overrides); });
  overrides.Guard([&] {
    CheckPlannerOverrides(scenario, sim_config);  // as `run`: every planner's sections
    std::unique_ptr<Controller> controller = MakeController(options.planner, scenario, sim_config);
    RenderOptions render = options.render;
    render.view = options.follow ? RenderView::kFollowRobot : RenderView::kWholeMap;
    ParseImageSize(options.size, &render);
    const EpisodeResult result =
        RunRenderedEpisode(map, scenario, sim_config, config, *controller, render, std::cerr);
    std::cout << MakeEpisodeRecord(scenario, options.planner, sim_config, config, result, overrides)
                     .dump()
              << "\n";
  });
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Run one episode and draw it: PNG frames, a summary picture, optionally a video");
  cmd->add_option("scenario", options->scenario,
                  "Scenario file (ours, .yaml; or an Arena-Rosnav .json together with --map)")
      ->required();
  cmd->add_option("--planner", options->planner, PlannersOptionHelp("Local planner"))
      ->check(PlannerName())
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Override the scenario's root seed")
      ->check(SeedText())
      ->each([options](const std::string&) { options->seed_given = true; });
  cmd->add_option("--map", options->map, "ROS map_server YAML, for Arena-Rosnav JSON scenarios");
  cmd->add_option("--out", options->render.out_dir,
                  "Output directory: frames/frame_NNNNNN.png, summary.png, episode.mp4")
      ->required();
  cmd->add_option("--fps", options->render.fps, "Frames per simulated second [Hz]")
      ->check(PositiveValue())
      ->capture_default_str();
  cmd->add_flag("--video", options->render.video, "Also encode episode.mp4 (needs ffmpeg)");
  cmd->add_flag("--legend", options->render.legend, "Draw a legend in every frame");
  cmd->add_flag("--follow", options->follow, "Follow the robot instead of showing the whole map");
  cmd->add_option("--size", options->size,
                  "Image size W or WxH [px]; with W alone the whole-map view takes the map's "
                  "aspect ratio (the follow view is square)")
      ->capture_default_str();
  AddOverrideOptions(cmd, &options->overrides);
  cmd->callback([options] { Render(*options); });
}

}  // namespace dgap::tools
