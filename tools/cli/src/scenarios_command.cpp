// SPDX-License-Identifier: MIT
// `dgap scenarios generate|list|check`: make, summarise and verify scenario files.

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/scenario_generator.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/data_dir.hpp"

namespace dgap::tools {

namespace {

namespace fs = std::filesystem;

struct GenerateOptions {
  std::string world;
  int count{25};
  std::uint64_t seed{0};
  std::string out;
  std::string behaviors{"none"};
  int groups{0};
};

struct ListOptions {
  std::vector<std::string> paths;
  std::string map;
};

/// Scenario files named by `paths`: files as given, folders' *.yaml and *.json sorted by name.
std::vector<std::string> ScenarioFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code error;
    if (!fs::is_directory(path, error)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(path, error)) {
      const fs::path ext = entry.path().extension();
      if (ext == ".yaml" || ext == ".json") found.push_back(entry.path().string());
    }
    if (found.empty()) throw sim::InputError(path, 0, "", "folder holds no scenario files");
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

sim::Scenario LoadAny(const std::string& path, const std::string& map) {
  return sim::LoadScenario(path, fs::path(path).extension() == ".json" ? map : "");
}

/// A short world label: the file stem, or its folder for ROS maps called map.yaml.
std::string WorldLabel(const std::string& world) {
  const fs::path path(world);
  return path.stem() == "map" ? path.parent_path().filename().string() : path.stem().string();
}

std::string Summary(const sim::Scenario& s) {
  double segments = 0.0;
  for (const sim::AgentSpec& agent : s.agents) {
    for (std::size_t i = 1; i < agent.waypoints.size(); ++i) {
      segments += (agent.waypoints[i] - agent.waypoints[i - 1]).norm();
    }
  }
  const double mean_segment = s.agents.empty() ? 0.0 : segments / s.agents.size();
  return fmt::format("{:<24} {:<20} start→goal {:6.2f} m  {:2} agents  mean walk {:5.2f} m", s.name,
                     WorldLabel(s.world), (s.goal - s.start).norm(), s.agents.size(), mean_segment);
}

void Generate(const GenerateOptions& options) {
  const sim::StaticMap map = sim::LoadWorld(WorldFile(options.world, "--world"));
  sim::GeneratorConfig config;
  config.behaviors = options.behaviors == "mix" ? sim::BehaviorMix::kMix : sim::BehaviorMix::kNone;
  config.groups = options.groups;
  if (3 * config.groups > config.agent_count) {
    throw sim::InputError("--groups", 0, "",
                          fmt::format("at most {} groups of up to 3 of the {} pedestrians",
                                      config.agent_count / 3, config.agent_count));
  }
  PrepareOutputFolder(options.out, "--out");
  for (int index = 0; index < options.count; ++index) {
    const sim::Scenario scenario = sim::GenerateScenario(map, config, options.seed, index);
    const std::string path = (fs::path(options.out) / (scenario.name + ".yaml")).string();
    sim::WriteScenario(scenario, path);
    fmt::print("{}  -> {}\n", Summary(scenario), path);
  }
}

void List(const ListOptions& options) {
  for (const std::string& file : ScenarioFiles(options.paths)) {
    fmt::print("{}\n", Summary(LoadAny(file, options.map)));
  }
}

/// Loads each scenario and its world and checks the generator's constraints.
void Check(const ListOptions& options) {
  const sim::GeneratorConfig config;
  std::map<std::string, sim::StaticMap> maps;
  int failed = 0;
  const std::vector<std::string> files = ScenarioFiles(options.paths);
  for (const std::string& file : files) {
    const sim::Scenario scenario = LoadAny(file, options.map);
    CheckPlannerOverrides(scenario, sim::SimConfig{});
    auto it = maps.find(scenario.world);
    if (it == maps.end()) it = maps.emplace(scenario.world, sim::LoadWorld(scenario.world)).first;
    const std::vector<std::string> problems =
        sim::CheckGeneratorConstraints(it->second, config, scenario);
    fmt::print("{}  {}\n", problems.empty() ? "ok  " : "FAIL", Summary(scenario));
    for (const std::string& problem : problems) fmt::print("      {}\n", problem);
    failed += problems.empty() ? 0 : 1;
  }
  if (failed > 0) {
    throw sim::InputError(
        "", 0, "",
        fmt::format("{} of {} scenarios break the generator's constraints", failed, files.size()));
  }
}

void AddListLikeOptions(CLI::App* command, const std::shared_ptr<ListOptions>& options) {
  command->add_option("paths", options->paths, "Scenario files or folders of them")->required();
  command->add_option("--map", options->map,
                      "ROS map_server YAML used as the world of Arena-Rosnav .json scenarios");
}

}  // namespace

void AddScenariosCommand(CLI::App& app) {
  CLI::App* scenarios = app.add_subcommand("scenarios", "Generate, list and check scenario files");
  scenarios->require_subcommand(1);

  auto generate_options = std::make_shared<GenerateOptions>();
  CLI::App* generate = scenarios->add_subcommand(
      "generate",
      "Write COUNT seeded scenarios (Arena protocol: start-goal 18-38 m, 15 agents, 0.4 m "
      "clearance) as OUT/<world>_<NN>.yaml");
  generate
      ->add_option("--world", generate_options->world,
                   "World name in <repo>/worlds (empty, factory, hospital) or a world file")
      ->required();
  generate->add_option("--count", generate_options->count, "Number of scenarios")
      ->check(IntegerValue(1))
      ->capture_default_str();
  generate->add_option("--seed", generate_options->seed, "Root seed of the series")
      ->check(SeedText())
      ->required();
  generate->add_option("--out", generate_options->out, "Output folder (created if missing)")
      ->required();
  generate
      ->add_option("--behaviors", generate_options->behaviors,
                   "Pedestrian behaviours: none (the sim's default) or mix (each drawn from "
                   "regular, impassive, surprised, curious, scared, threatening)")
      ->check(CLI::IsMember({"none", "mix"}))
      ->capture_default_str();
  generate
      ->add_option("--groups", generate_options->groups,
                   "Groups of 2-3 walking together, made from the pedestrians (at most 5)")
      ->check(IntegerValue(0))
      ->capture_default_str();
  generate->callback([generate_options] { Generate(*generate_options); });

  auto list_options = std::make_shared<ListOptions>();
  CLI::App* list =
      scenarios->add_subcommand("list", "Print one line per scenario: name, world, distance");
  AddListLikeOptions(list, list_options);
  list->callback([list_options] { List(*list_options); });

  auto check_options = std::make_shared<ListOptions>();
  CLI::App* check = scenarios->add_subcommand(
      "check", "Load scenarios and their worlds and verify the generator's constraints");
  AddListLikeOptions(check, check_options);
  check->callback([check_options] { Check(*check_options); });
}

}  // namespace dgap::tools
