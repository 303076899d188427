// SPDX-License-Identifier: MIT
// `dgap worlds export`: write one of our worlds as a ROS map_server map (YAML + PGM), and
// optionally copies of scenarios that run on it.

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/map_export.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/data_dir.hpp"

namespace dgap::tools {

namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string world;
  double resolution{0.1};
  std::string out;
  std::string scenarios;
};

/// "hospital" at 0.1 → "hospital_0.1m": the exported map's file stem and so its world name.
std::string ExportStem(const std::string& name, double resolution) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), resolution);
  return name + "_" + std::string(buffer, r.ptr) + "m";
}

void Export(const ExportOptions& o) {
  const sim::StaticMap map = sim::LoadWorld(WorldFile(o.world, "WORLD"));
  const sim::OccupancyGrid grid = sim::RasteriseMap(map, o.resolution);
  PrepareOutputFolder(o.out, "--out");
  const std::string stem = ExportStem(map.name, o.resolution);
  const fs::path yaml = fs::path(o.out) / (stem + ".yaml");
  sim::WriteRosMap(grid, yaml.string());
  const long occupied = std::count(grid.cells.begin(), grid.cells.end(), std::uint8_t{1});
  fmt::print("{}: {} x {} pixels at {} m, {} obstacle pixels -> {}\n", map.name, grid.width,
             grid.height, o.resolution, occupied, yaml.string());
  if (o.scenarios.empty()) return;

  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(o.scenarios, error)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  if (error || files.empty()) {
    throw sim::InputError(o.scenarios, 0, "--scenarios", "no folder of .yaml scenario files");
  }
  std::sort(files.begin(), files.end());
  // The folder's name is bench's world label: the exported map's stem.
  const fs::path scenario_dir = fs::path(o.out) / stem;
  PrepareOutputFolder(scenario_dir.string(), "--out");
  for (const fs::path& file : files) {
    sim::Scenario scenario = sim::LoadScenario(file.string());
    scenario.world = yaml.string();
    sim::WriteScenario(scenario, (scenario_dir / file.filename()).string());
  }
  fmt::print("{} scenarios from {} on the exported map -> {}\n", files.size(), o.scenarios,
             scenario_dir.string());
}

}  // namespace

void AddWorldsCommand(CLI::App& app) {
  CLI::App* worlds = app.add_subcommand("worlds", "Convert worlds");
  worlds->require_subcommand(1);
  auto options = std::make_shared<ExportOptions>();
  CLI::App* exporter = worlds->add_subcommand(
      "export",
      "Write WORLD as a ROS map_server map OUT/<world>_<R>m.{yaml,pgm} (a pixel is an obstacle "
      "when a wall passes through its interior or it is more than half inside a solid shape)");
  exporter
      ->add_option("world", options->world,
                   "World name in <repo>/worlds (empty, factory, hospital) or a world file")
      ->required();
  // Checked by RasteriseMap, which names the option (exit code 2).
  exporter->add_option("--resolution", options->resolution, "Pixel size [m], > 0")
      ->capture_default_str();
  exporter->add_option("--out", options->out, "Output folder (created if missing)")->required();
  exporter->add_option(
      "--scenarios", options->scenarios,
      "Folder of our scenarios on WORLD: also write them to OUT/<world>_<R>m/ "
      "with the exported map as their world (run them with dgap bench --scenarios)");
  exporter->callback([options] { Export(*options); });
}

}  // namespace dgap::tools
