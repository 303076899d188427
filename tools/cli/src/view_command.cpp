// SPDX-License-Identifier: MIT
// `dgap view INPUT... --out FILE.html`: one self-contained viewer page showing the inputs side
// by side in lockstep. An input is viewer data (`dgap run --viewer-data`, `dgap bench --viewer`)
// or an episode record (`dgap run`'s JSON, or one line of a results.jsonl), which is re-run
// deterministically from its scenario, planner and seed.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/arena_suite.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/data_dir.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/viewer_capture.hpp"
#include "dgap/viewer/viewer_data.hpp"
#include "dgap/viewer/viewer_page.hpp"

namespace dgap::tools {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ViewOptions {
  std::vector<std::string> inputs;
  std::string out;
  std::string arena_dir;
  double fps{10.0};
};

/// The scenario a record names: its scenario_file when that exists, else our world's file in
/// this checkout, else the Arena suite's.
sim::Scenario ScenarioOfRecord(const json& record, const std::string& input,
                               const std::string& arena_dir) {
  const std::string world = record.value("world", std::string());
  const std::string name = record.value("scenario", std::string());
  for (const char* map : kArenaMaps) {
    if (world == map) {
      const EpisodeSpec e =
          ArenaEpisode(ArenaDir(arena_dir), "", world, fs::path(name).filename().string());
      return sim::LoadScenario(e.scenario_file, e.map);
    }
  }
  const std::string file = record.value("scenario_file", std::string());
  if (!file.empty() && fs::is_regular_file(file)) return sim::LoadScenario(file);
  const fs::path ours = DataPath("scenarios") / world / (name + ".yaml");
  if (!fs::is_regular_file(ours)) {
    throw sim::InputError(input, 0, "scenario_file",
                          "the record's scenario is neither '" + file + "' nor " + ours.string());
  }
  return sim::LoadScenario(ours.string());
}

/// Re-runs the episode of `record` and returns its compressed viewer data.
std::string ViewRecord(const json& record, const std::string& input, const ViewOptions& o) {
  if (record.contains("config") && record["config"].contains("overrides")) {
    throw sim::InputError(input, 0, "config.overrides",
                          "the record was run with overrides; re-run it with `dgap run --set ... "
                          "--viewer-data FILE` and view that file");
  }
  sim::Scenario scenario = ScenarioOfRecord(record, input, o.arena_dir);
  if (record.contains("seed") && record["seed"].is_number_unsigned()) {
    scenario.seed = record["seed"].get<std::uint64_t>();
  }
  const std::string planner = record.value("planner", std::string());
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  const sim::SimConfig sim_config;
  const EpisodeConfig config;
  std::unique_ptr<Controller> controller = MakeController(planner, scenario, sim_config);
  std::string data;
  json replayed;
  RunViewedEpisode(
      map, scenario, sim_config, config, *controller, o.fps,
      [&](const EpisodeResult& result) {
        replayed = MakeEpisodeRecord(scenario, planner, sim_config, config, result);
        return replayed;
      },
      &data);
  const std::string hash = record.value("trajectory_hash", std::string());
  if (!hash.empty() && hash != replayed.value("trajectory_hash", std::string())) {
    std::fprintf(stderr,
                 "dgap view: warning: %s: the re-run's trajectory hash %s differs from the "
                 "record's %s (another build or configuration); showing the re-run\n",
                 input.c_str(), replayed.value("trajectory_hash", std::string()).c_str(),
                 hash.c_str());
  }
  return data;
}

/// Viewer data of one input: the file itself when it is viewer data, else its record re-run.
std::string ViewerDataOf(const std::string& input, const ViewOptions& o) {
  const std::string bytes = viewer::ReadFile(input);
  if (!bytes.empty() && static_cast<unsigned char>(bytes[0]) == 0x78) {  // zlib header
    try {
      viewer::DecompressViewerData(bytes, "");  // refuse damaged files here, not in the page
    } catch (const std::runtime_error& e) {
      throw sim::InputError(input, 0, "", std::string(e.what()).substr(2));  // drop ": "
    }
    return bytes;
  }
  const std::string first_line = bytes.substr(0, bytes.find('\n'));
  const json record = json::parse(first_line, nullptr, false);
  if (record.is_discarded() || !record.is_object() || !record.contains("planner")) {
    throw sim::InputError(input, 1, "",
                          "neither viewer data nor an episode record (a JSON object with "
                          "\"planner\", \"world\" and \"scenario\")");
  }
  return ViewRecord(record, input, o);
}

void View(const ViewOptions& o) {
  std::vector<std::string> episodes;
  for (const std::string& input : o.inputs) episodes.push_back(ViewerDataOf(input, o));
  const std::string page = viewer::ViewerPage(episodes, fs::path(o.inputs.front()).stem().string());
  viewer::WriteFile(o.out, page);
  std::fprintf(stderr, "dgap view: %zu episode%s in %s (%zu bytes)\n", episodes.size(),
               episodes.size() == 1 ? "" : "s", o.out.c_str(), page.size());
}

}  // namespace

void AddViewCommand(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write one HTML page replaying episodes side by side (viewer data or records)");
  cmd->add_option("inputs", o->inputs,
                  "Viewer data files (dgap run --viewer-data, dgap bench --viewer) or episode "
                  "records (dgap run's JSON, re-run from their scenario, planner and seed)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "The HTML file to write")->required();
  cmd->add_option("--fps", o->fps, "Frames per simulated second of re-run records [Hz]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--arena-dir", o->arena_dir, "Arena-Rosnav data folder, for Arena records");
  cmd->callback([o] { View(*o); });
}

}  // namespace dgap::tools
