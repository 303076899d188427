// SPDX-License-Identifier: MIT
// `dgap run SCENARIO`: one episode, its JSON record on stdout.
#include <cstdio>
#include <iostream>
#include <memory>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/override_options.hpp"
#include "dgap/tools/render_episode.hpp"
#include "dgap/tools/trajectory_csv.hpp"
#include "dgap/tools/world_cache.hpp"

namespace dgap::tools {

namespace {

struct RunOptions {
  std::string scenario;
  std::string planner{"path"};
  std::string map;
  std::uint64_t seed{0};
  bool seed_given{false};
  bool pretty{false};
  RenderOptions render;    ///< drawn when render.out_dir is set (--render DIR)
  std::string trajectory;  ///< per-step CSV when set (--trajectory FILE.csv)
  OverrideOptions overrides;
};

void RunWith(const RunOptions& options, const sim::Scenario& scenario, const sim::StaticMap& map,
             const sim::SimConfig& sim_config, const EpisodeConfig& config,
             const Overrides& overrides);

void Run(const RunOptions& options) {
  sim::Scenario scenario = sim::LoadScenario(options.scenario, options.map);
  if (options.seed_given) scenario.seed = options.seed;
  if (const std::string warning = sim::CostWarning(scenario); !warning.empty()) {
    std::fprintf(stderr, "dgap: warning: %s\n", warning.c_str());
  }
  const sim::StaticMap& map = CachedWorld(scenario.world);
  const Overrides overrides = ResolveOverrides(options.overrides);
  sim::SimConfig sim_config;
  EpisodeConfig config;
  overrides.Apply(&scenario, &sim_config, &config);
  overrides.Guard([&] { RunWith(options, scenario, map, sim_config, config, overrides); });
}

void RunWith(const RunOptions& options, const sim::Scenario& scenario, const sim::StaticMap& map,
             const sim::SimConfig& sim_config, const EpisodeConfig& config,
             const Overrides& overrides) {
  std::unique_ptr<Controller> controller = MakeController(options.planner, scenario, sim_config);
  EpisodeResult result;
  if (!options.trajectory.empty()) {
    if (!options.render.out_dir.empty()) {
      throw sim::InputError("", 0, "--trajectory", "give either --trajectory or --render");
    }
    TrajectoryCsv csv(options.trajectory);
    CommandTap tap(*controller);
    result = RunEpisode(map, scenario, sim_config, config, tap, csv.Observer(tap));
    csv.Finish();
    WritePedestrianTracksCsv(PedestrianTracksPath(options.trajectory), result);
  } else if (options.render.out_dir.empty()) {
    result = RunEpisode(map, scenario, sim_config, config, *controller);
  } else {
    result = RunRenderedEpisode(map, scenario, sim_config, config, *controller, options.render,
                                std::cerr);
  }
  const nlohmann::json record =
      MakeEpisodeRecord(scenario, options.planner, sim_config, config, result, overrides);
  std::cout << record.dump(options.pretty ? 2 : -1) << "\n";
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one episode and print its JSON record");
  run->add_option("scenario", options->scenario,
                  "Scenario file (ours, .yaml; or an Arena-Rosnav .json together with --map)")
      ->required();
  run->add_option("--planner", options->planner, "Local planner")
      ->check(CLI::IsMember(ControllerNames()))
      ->capture_default_str();
  run->add_option("--seed", options->seed, "Override the scenario's root seed")
      ->check(SeedText())
      ->each([options](const std::string&) { options->seed_given = true; });
  run->add_option("--map", options->map, "ROS map_server YAML, for Arena-Rosnav JSON scenarios");
  run->add_flag("--pretty", options->pretty, "Indent the JSON record");
  run->add_option("--render", options->render.out_dir,
                  "Also draw the episode into this directory (as `dgap render --out`)");
  run->add_option("--fps", options->render.fps, "Frames per simulated second with --render [Hz]")
      ->check(PositiveValue())
      ->capture_default_str();
  run->add_option("--trajectory", options->trajectory,
                  "Also write the robot's state at every physics step to this CSV file, and the "
                  "pedestrians' at every sample to FILE_pedestrians.csv");
  run->add_flag("--video", options->render.video, "With --render, also encode episode.mp4");
  AddOverrideOptions(run, &options->overrides);
  run->callback([options] { Run(*options); });
}

}  // namespace dgap::tools
