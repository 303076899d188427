// SPDX-License-Identifier: MIT
#include "dgap/tools/overrides.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>

#include "dgap/sim/static_map.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/config_section.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/ros_params.hpp"

namespace dgap::tools {

namespace {

/// Top-level sections that are not the planner's.
constexpr const char* kSimSection = "sim";
constexpr const char* kEpisodeSection = "episode";

bool IsPlannerSection(const std::string& key) {
  return key != kSimSection && key != kEpisodeSection;
}

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t dot = path.find('.', begin);
    parts.push_back(path.substr(begin, dot - begin));
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

bool IsKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

/// A dotted path of identifiers, "dgap.robot.inf_ratio".
bool IsKeyPath(const std::string& path) {
  for (const std::string& part : SplitPath(path)) {
    if (part.empty() || !std::all_of(part.begin(), part.end(), IsKeyChar)) return false;
  }
  return true;
}

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.size() >= prefix.size() && text.compare(0, prefix.size(), prefix) == 0;
}

/// Every leaf below `node` (scalars, sequences, empty mappings) as an entry of `path`.
void Flatten(const YAML::Node& node, const std::string& path, const std::string& file, int line,
             std::vector<OverrideEntry>* out) {
  if (!node.IsMap() || node.size() == 0) {
    out->push_back({path, node, file, line});
    return;
  }
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    const std::string child = path.empty() ? key : path + "." + key;
    if (!item.first.IsScalar() || !IsKeyPath(key)) {
      throw sim::InputError(file, sim::LineOf(item.first), child,
                            "expected a key of letters, digits and '_'");
    }
    Flatten(item.second, child, file, sim::LineOf(item.first), out);
  }
}

/// Reads the mapping `tree[section]`, when present, into `config` (the strict section reader).
template <class Config>
void ReadOverrideSection(const YAML::Node& tree, const char* section, Config* config) {
  if (!tree[section].IsDefined()) return;
  sim::YamlMap map(tree[section], "", section);
  ReadFields(map, [config](auto&& visit) { VisitFields(*config, visit); });
  map.Finish();
}

/// The override entry's path a key of an error is about: a key below the scenario's `planner:`
/// ("planner.dgap.robot.inf_ratio") is a top-level section of the overrides ("dgap.…").
std::string OverridePath(const std::string& key) {
  const std::string planner = "planner.";
  return StartsWith(key, planner) ? key.substr(planner.size()) : key;
}

}  // namespace

void Overrides::Add(OverrideEntry entry) { entries_.push_back(std::move(entry)); }

void Overrides::Set(const std::string& assignment, const std::string& origin_in) {
  const std::string origin = origin_in.empty() ? "--set " + assignment : origin_in;
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) {
    throw sim::InputError(origin, 0, "", "expected key=value (e.g. dgap.robot.inf_ratio=1.5)");
  }
  const std::string path = assignment.substr(0, eq);
  if (!IsKeyPath(path)) {
    throw sim::InputError(origin, 0, "",
                          "the key must be a dotted path of letters, digits and '_' (e.g. "
                          "dgap.robot.inf_ratio)");
  }
  const std::string text = assignment.substr(eq + 1);
  if (text.find_first_not_of(" \t") == std::string::npos) {
    throw sim::InputError(origin, 0, path, "no value after '='");
  }
  YAML::Node value = sim::LoadYamlString(text, origin);
  Add({path, value, origin, 0});
}

void Overrides::AddFile(const std::string& path) {
  const YAML::Node root = sim::LoadYamlFile(path);
  if (!root.IsMap()) {
    throw sim::InputError(path, sim::LineOf(root), "",
                          "expected a mapping of overrides (e.g. dgap: {robot: {inf_ratio: 1.5}})");
  }
  std::vector<OverrideEntry> entries;
  Flatten(root, "", path, 0, &entries);
  for (auto& e : entries) Add(std::move(e));
}

void Overrides::AddRosParams(const std::string& path, std::vector<std::string>* warnings) {
  for (auto& e : ReadRosParams(path, warnings)) Add(std::move(e));
}

YAML::Node Overrides::Tree() const {
  YAML::Node tree(YAML::NodeType::Map);
  for (const OverrideEntry& e : entries_) {
    const std::vector<std::string> parts = SplitPath(e.path);
    // A clone: entries may share one value (a ROS name mapped onto two keys), and a shared
    // node would be dumped as an alias, which the layer's strict reader rejects.
    YAML::Node patch = YAML::Clone(e.value);
    for (std::size_t i = parts.size(); i-- > 0;) {
      YAML::Node parent(YAML::NodeType::Map);
      parent[parts[i]] = patch;
      patch.reset(parent);  // rebinds; operator= would write through to e.value
    }
    tree.reset(sim::Merged(tree, patch));
  }
  return tree;
}

namespace {

nlohmann::json YamlToJson(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& item : node) j[item.first.Scalar()] = YamlToJson(item.second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& item : node) j.push_back(YamlToJson(item));
    return j;
  }
  if (!node.IsScalar()) return nullptr;
  const std::string& text = node.Scalar();
  if (node.Tag() == "?") {  // plain: YAML's own reading of numbers and booleans
    bool b = false;
    if (YAML::convert<bool>::decode(node, b)) return b;
    long long i = 0;
    if (YAML::convert<long long>::decode(node, i)) return i;
    double d = 0.0;
    if (YAML::convert<double>::decode(node, d) && std::isfinite(d)) return d;
  }
  return text;
}

}  // namespace

nlohmann::json Overrides::ToJson() const { return YamlToJson(Tree()); }

std::vector<std::string> Overrides::Origins() const {
  std::vector<std::string> origins;
  for (const OverrideEntry& e : entries_) {
    if (std::find(origins.begin(), origins.end(), e.origin) == origins.end()) {
      origins.push_back(e.origin);
    }
  }
  return origins;
}

void Overrides::Apply(sim::Scenario* scenario, sim::SimConfig* sim_config,
                      EpisodeConfig* config) const {
  if (entries_.empty()) return;
  Guard([&] {
    const YAML::Node tree = Tree();
    YAML::Node planner(YAML::NodeType::Map);
    for (const auto& item : tree) {
      const std::string key = item.first.Scalar();
      if (IsPlannerSection(key)) planner[key] = item.second;
    }
    ReadOverrideSection(tree, kSimSection, sim_config);
    ReadOverrideSection(tree, kEpisodeSection, config);
    Violations violations = Prefixed(kSimSection, Validate(*sim_config));
    Append(Prefixed(kEpisodeSection, Validate(*config, sim_config->physics_dt)), &violations);
    ThrowIfViolated(violations, "", "", [](const std::string&) { return 0; });
    if (planner.size() > 0) {
      scenario->planner_overrides.push_back(YAML::Dump(planner));
    }
  });
}

sim::InputError Overrides::AtOrigin(const sim::InputError& error) const {
  std::vector<sim::InputError> each;
  for (const sim::InputError& e : error.Each()) {
    const std::string path = OverridePath(e.key());
    const auto entry = std::find_if(entries_.rbegin(), entries_.rend(), [&](const auto& o) {
      return !path.empty() &&
             (o.path == path || StartsWith(path, o.path + ".") || StartsWith(o.path, path + "."));
    });
    each.push_back(entry == entries_.rend()
                       ? e
                       : sim::InputError(entry->origin, entry->line, path, e.message()));
  }
  return each.size() == 1 ? each.front() : sim::InputError(std::move(each));
}

void CheckOverrides(const Overrides& overrides, const std::string& scenario_file,
                    const std::string& map_file, const std::vector<std::string>& planners) {
  if (overrides.empty()) return;
  sim::Scenario scenario = sim::LoadScenario(scenario_file, map_file);
  sim::SimConfig sim_config;
  EpisodeConfig config;
  overrides.Apply(&scenario, &sim_config, &config);
  overrides.Guard([&] {
    CheckPlannerOverrides(scenario, sim_config);
    for (const std::string& planner : planners) MakeController(planner, scenario, sim_config);
    const sim::StaticMap map = sim::LoadWorld(scenario.world);
    const sim::World world(map, scenario, sim_config);
  });
}

nlohmann::json RunConfigWith(const Overrides& overrides) {
  sim::Scenario scenario;
  sim::SimConfig sim_config;
  EpisodeConfig config;
  overrides.Apply(&scenario, &sim_config, &config);
  nlohmann::json run = {{"sim", ToJson(sim_config)},
                        {"episode", ToJson(config, ControllerRates{})}};
  if (!overrides.empty()) run["overrides"] = overrides.ToJson();
  return run;
}

}  // namespace dgap::tools
