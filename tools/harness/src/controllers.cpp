// SPDX-License-Identifier: MIT
#include "dgap/tools/controllers.hpp"

#include <algorithm>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/adapters/dgap_controller.hpp"
#include "dgap/tools/adapters/dwa_controller.hpp"
#include "dgap/tools/adapters/learned_controller.hpp"
#include "dgap/tools/adapters/look_ahead_drive.hpp"
#include "dgap/tools/adapters/mpc_local_controller.hpp"
#include "dgap/tools/adapters/path_follower.hpp"
#include "dgap/tools/adapters/teb_controller.hpp"

namespace dgap::tools {

const std::vector<PlannerEntry>& Planners() {
  static const std::vector<PlannerEntry> planners = {
      DgapPlannerEntry(), PgapPlannerEntry(), DwaPlannerEntry(),  TebPlannerEntry(),
      MpcPlannerEntry(),  PathPlannerEntry(), RlcaPlannerEntry(), TrailPlannerEntry()};
  return planners;
}

std::vector<std::string> ControllerNames() {
  std::vector<std::string> names;
  for (const PlannerEntry& p : Planners()) names.push_back(p.name);
  return names;
}

std::vector<std::string> PlannerSections() {
  std::vector<std::string> sections;
  for (const PlannerEntry& p : Planners()) {
    for (const std::string& s : p.sections) {
      if (std::find(sections.begin(), sections.end(), s) == sections.end()) sections.push_back(s);
    }
  }
  return sections;
}

std::string UnknownPlannerMessage(const std::string& name) {
  std::string available;
  for (const PlannerEntry& p : Planners()) {
    if (p.name == name) return "";
    available += (available.empty() ? "" : ", ") + p.name;
  }
  return "unknown planner '" + name + "'; available: " + available;
}

std::string PlannersHelp() {
  std::string help;
  for (const PlannerEntry& p : Planners()) {
    help += "\n  " + p.name + std::string(7 - std::min<std::size_t>(p.name.size(), 6), ' ') +
            p.description;
  }
  return help;
}

namespace {

/// The line of the deepest key of `key_path` written below `map`; `line` when none is.
int KeyPathLine(const YAML::Node& map, const std::string& key_path, int line) {
  const std::size_t dot = key_path.find('.');
  const std::string key = key_path.substr(0, dot);
  const int key_line = sim::LineOfKey(map, key);
  if (key_line == 0) return line;
  if (dot == std::string::npos) return key_line;
  // (Assigning YAML::Node would overwrite the referenced node: recurse on const nodes only.)
  const YAML::Node child = map[key];
  return KeyPathLine(child, key_path.substr(dot + 1), key_line);
}

}  // namespace

YAML::Node PlannerOverrides(const sim::Scenario& scenario) {
  YAML::Node tree;
  if (!scenario.planner_yaml.empty()) {
    tree = sim::LoadYamlString(scenario.planner_yaml, scenario.source);
  }
  for (const std::string& layer : scenario.planner_overrides) {
    tree.reset(sim::Merged(tree, sim::LoadYamlString(layer, "overrides")));
  }
  return tree;
}

int PlannerKeyLine(const sim::Scenario& scenario, const std::string& key_path) {
  if (scenario.planner_yaml.empty()) return 0;  // lines are the file's only
  const YAML::Node planner = sim::LoadYamlString(scenario.planner_yaml, scenario.source);
  if (!planner || !planner.IsMap()) return 0;
  return KeyPathLine(planner, key_path, sim::LineOf(planner));
}

void ThrowIfPlannerViolated(const sim::Scenario& scenario, const Violations& violations) {
  ThrowIfViolated(violations, "planner", scenario.source,
                  [&](const std::string& key) { return PlannerKeyLine(scenario, key); });
}

namespace {

/// Every top-level section of the scenario's `planner:` must be one some planner reads: a
/// scenario may tune several planners, and a misspelt section is an error for all of them.
void CheckPlannerSections(const sim::Scenario& scenario) {
  if (scenario.planner_yaml.empty() && scenario.planner_overrides.empty()) return;
  sim::YamlMap root(PlannerOverrides(scenario), scenario.source, "planner");
  for (const std::string& section : PlannerSections()) {
    if (root.Has(section)) root.Node(section);
  }
  root.Finish();
}

}  // namespace

void CheckPlannerOverrides(const sim::Scenario& scenario, const sim::SimConfig& sim_config) {
  CheckPlannerSections(scenario);
  std::vector<PlannerEntry::Check> done;
  std::vector<sim::InputError> problems;
  for (const PlannerEntry& p : Planners()) {
    if (!p.check || std::find(done.begin(), done.end(), p.check) != done.end()) continue;
    done.push_back(p.check);  // pgap reads dgap's sections: checked once
    try {
      p.check(scenario, sim_config);
    } catch (const sim::InputError& e) {
      for (const sim::InputError& each : e.Each()) problems.push_back(each);
    }
  }
  if (!problems.empty()) throw sim::InputError(std::move(problems));
}

std::unique_ptr<Controller> MakeController(const std::string& name, const sim::Scenario& scenario,
                                           const sim::SimConfig& sim_config) {
  const auto& planners = Planners();
  const auto entry = std::find_if(planners.begin(), planners.end(),
                                  [&](const PlannerEntry& p) { return p.name == name; });
  if (entry == planners.end()) {
    throw sim::InputError("", 0, "--planner", UnknownPlannerMessage(name));
  }
  CheckPlannerSections(scenario);
  const bool diff_drive = sim_config.robot.model == sim::RobotModel::kDiffDrive;
  if (diff_drive && entry->diff_drive == PlannerEntry::DiffDrive::kRefused) {
    throw sim::InputError("", 0, "sim.robot.model",
                          "planner '" + name +
                              "' is holonomic only and cannot drive a diff_drive robot: use "
                              "--robot rto or a planner with a diff-drive form");
  }
  std::unique_ptr<Controller> controller = entry->make(scenario, sim_config);
  if (diff_drive && entry->diff_drive == PlannerEntry::DiffDrive::kLookAhead) {
    // The look-ahead point at the body's edge: as close as control stays well conditioned.
    return std::make_unique<LookAheadDrive>(std::move(controller), sim_config.robot,
                                            sim_config.robot.radius);
  }
  return controller;
}

}  // namespace dgap::tools
