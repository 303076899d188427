// SPDX-License-Identifier: MIT
// `dgap run SCENARIO`: one episode, its JSON record on stdout.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/override_options.hpp"
#include "dgap/tools/render_episode.hpp"
#include "dgap/tools/trajectory_csv.hpp"
#include "dgap/tools/viewer_capture.hpp"
#include "dgap/tools/world_cache.hpp"
#include "dgap/viewer/viewer_page.hpp"

namespace dgap::tools {

namespace {

struct RunOptions {
  std::string scenario;
  std::string planner{"path"};
  std::string map;
  std::uint64_t seed{0};
  bool seed_given{false};
  bool pretty{false};
  RenderOptions render;     ///< drawn when render.out_dir is set (--render DIR)
  std::string trajectory;   ///< per-step CSV when set (--trajectory FILE.csv)
  std::string html;         ///< viewer page when set (--html FILE.html)
  std::string viewer_data;  ///< compressed viewer document when set (--viewer-data FILE)
  OverrideOptions overrides;
};

void RunWith(const RunOptions& options, const sim::Scenario& scenario, const sim::StaticMap& map,
             const sim::SimConfig& sim_config, const EpisodeConfig& config,
             const Overrides& overrides);

void Run(const RunOptions& options) {
  sim::Scenario scenario = sim::LoadScenario(options.scenario, options.map);
  if (options.seed_given) scenario.seed = options.seed;
  const sim::StaticMap& map = CachedWorld(scenario.world);
  const Overrides overrides = ResolveOverrides(options.overrides);
  sim::SimConfig sim_config;
  EpisodeConfig config;
  overrides.Apply(&scenario, &sim_config, &config);
  overrides.Guard([&] { GuardEpisodeCost(scenario, sim_config, options.overrides); });
  overrides.Guard([&] { RunWith(options, scenario, map, sim_config, config, overrides); });
}

void RunWith(const RunOptions& options, const sim::Scenario& scenario, const sim::StaticMap& map,
             const sim::SimConfig& sim_config, const EpisodeConfig& config,
             const Overrides& overrides) {
  // Every planner's sections, whichever runs: a scenario's overrides fail the same way for each
  // (each a config read, no controller built; bench's workers repeat it per episode).
  CheckPlannerOverrides(scenario, sim_config);
  std::unique_ptr<Controller> controller = MakeController(options.planner, scenario, sim_config);
  const bool viewed = !options.html.empty() || !options.viewer_data.empty();
  const bool observed = viewed || !options.trajectory.empty();
  if (!options.render.out_dir.empty() && observed) {
    throw sim::InputError("", 0, "--render",
                          "give --render without --trajectory, --html and --viewer-data");
  }
  const auto record_of = [&](const EpisodeResult& result) {
    return MakeEpisodeRecord(scenario, options.planner, sim_config, config, result, overrides);
  };
  EpisodeResult result;
  std::string viewer_data;
  if (!options.render.out_dir.empty()) {
    result = RunRenderedEpisode(map, scenario, sim_config, config, *controller, options.render,
                                std::cerr);
  } else if (!observed) {
    result = RunEpisode(map, scenario, sim_config, config, *controller);
  } else if (options.trajectory.empty()) {
    result = RunViewedEpisode(map, scenario, sim_config, config, *controller, options.render.fps,
                              record_of, &viewer_data);
  } else {
    // The tap forwards every call, so the episode is the one without it.
    CommandTap tap(*controller);
    TrajectoryCsv csv(options.trajectory);
    std::optional<ViewerCapture> capture;
    if (viewed) capture.emplace(map, scenario, sim_config, config, options.render.fps);
    const StepObserver to_csv = csv.Observer(tap);
    const StepObserver to_viewer = capture ? capture->Observer(tap) : StepObserver{};
    result = RunEpisode(map, scenario, sim_config, config, tap,
                        [&](const sim::World& world, const Observation& obs) {
                          to_csv(world, obs);
                          if (to_viewer) to_viewer(world, obs);
                        });
    csv.Finish();
    WritePedestrianTracksCsv(PedestrianTracksPath(options.trajectory), result);
    if (capture) viewer_data = capture->Finish(result, record_of(result));
  }
  if (!options.viewer_data.empty()) viewer::WriteFile(options.viewer_data, viewer_data);
  if (!options.html.empty()) {
    viewer::WriteFile(options.html, viewer::ViewerPage({viewer_data}, scenario.name + " \u2014 " +
                                                                          options.planner));
  }
  std::cout << record_of(result).dump(options.pretty ? 2 : -1) << "\n";
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one episode and print its JSON record");
  run->add_option("scenario", options->scenario,
                  "Scenario file (ours, .yaml; or an Arena-Rosnav .json together with --map)")
      ->required();
  run->add_option("--planner", options->planner, PlannersOptionHelp("Local planner"))
      ->check(PlannerName())
      ->capture_default_str();
  run->add_option("--seed", options->seed, "Override the scenario's root seed")
      ->check(SeedText())
      ->each([options](const std::string&) { options->seed_given = true; });
  run->add_option("--map", options->map, "ROS map_server YAML, for Arena-Rosnav JSON scenarios");
  run->add_flag("--pretty", options->pretty, "Indent the JSON record");
  run->add_option("--render", options->render.out_dir,
                  "Also draw the episode into this directory (as `dgap render --out`)");
  run->add_option("--fps", options->render.fps,
                  "Frames per simulated second with --render and --html [Hz]")
      ->check(PositiveValue())
      ->capture_default_str();
  run->add_option("--trajectory", options->trajectory,
                  "Also write the robot's state at every physics step to this CSV file, and the "
                  "pedestrians' at every sample to FILE_pedestrians.csv");
  run->add_flag("--video", options->render.video, "With --render, also encode episode.mp4");
  run->add_option(
      "--html", options->html,
      "Also write a self-contained HTML page replaying the episode (open in a browser)");
  run->add_option("--viewer-data", options->viewer_data,
                  "Also write the episode's compressed viewer data (for dgap view / dgap report)");
  AddOverrideOptions(run, &options->overrides);
  run->callback([options] { Run(*options); });
}

}  // namespace dgap::tools
