// SPDX-License-Identifier: MIT
// `dgap render SCENARIO --out DIR`: one episode drawn to PNG frames, a summary picture and
// optionally a video; its JSON record on stdout as for `dgap run`. Also the implementation of
// RunRenderedEpisode, which `dgap run --render DIR` shares.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <system_error>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/override_options.hpp"
#include "dgap/tools/render_episode.hpp"

#if defined(DGAP_HAVE_RENDER)
#include "dgap/render/frame_sampler.hpp"
#include "dgap/render/image.hpp"
#include "dgap/render/png_writer.hpp"
#include "dgap/render/renderer.hpp"
#include "dgap/render/video.hpp"
#include "dgap/tools/episode_recorder.hpp"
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

render::RenderConfig MakeRenderConfig(const RenderOptions& options) {
  render::RenderConfig config;
  config.width = options.size;
  config.height = options.size;
  config.legend = options.legend;
  config.view = options.view == RenderView::kFollowRobot ? render::ViewMode::kFollowRobot
                                                         : render::ViewMode::kFitMap;
  return config;
}

#endif  // DGAP_HAVE_RENDER

}  // namespace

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

  render::Renderer renderer(MakeRenderConfig(options), MakeMapRecord(map));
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
    std::unique_ptr<Controller> controller = MakeController(options.planner, scenario, sim_config);
    RenderOptions render = options.render;
    render.view = options.follow ? RenderView::kFollowRobot : RenderView::kWholeMap;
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
  cmd->add_option("--planner", options->planner, "Local planner")
      ->check(CLI::IsMember(ControllerNames()))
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
  // The smallest picture the default margins, status line and legend fit into.
  cmd->add_option("--size", options->render.size, "Image width and height, 24 to 8192 [px]")
      ->check(IntegerValue(24, 8192))
      ->capture_default_str();
  AddOverrideOptions(cmd, &options->overrides);
  cmd->callback([options] { Render(*options); });
}

}  // namespace dgap::tools
