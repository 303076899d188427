// SPDX-License-Identifier: MIT
// Our YAML scenario format: strict loading and exact write-back.

#include "dgap/sim/scenario.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/sim/yaml_reader.hpp"

namespace dgap::sim {

namespace {

namespace fs = std::filesystem;

/// Plausibility bounds of an agent's own speed and radius (a running person, a wide trolley).
constexpr double kMaxPedestrianSpeed = 10.0;  ///< [m/s]
constexpr double kMaxPedestrianRadius = 2.0;  ///< [m]

bool HasJsonExtension(const std::string& path) { return fs::path(path).extension() == ".json"; }

/// Marks an optional key as read when it is absent or null, so Finish() accepts `key: ~`.
void AcceptAbsent(YamlMap& map, const std::string& key) {
  if (!map.Has(key)) static_cast<void>(map.Get<bool>(key, false));
}

std::string FormatLimit(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

/// `world` is relative to the scenario file's folder; the result is lexically normal.
std::string ResolveWorld(YamlMap& top, const std::string& scenario_path) {
  const std::string text = top.Get<std::string>("world");
  if (text.empty()) top.Fail("world", "must name a world file");
  fs::path world(text);
  if (world.is_relative()) world = fs::path(scenario_path).parent_path() / world;
  world = world.lexically_normal();
  std::error_code error;
  if (fs::exists(world, error) && !fs::is_regular_file(world, error)) {
    top.Fail("world", "world file '" + world.string() + "' is not a regular file");
  }
  if (!fs::is_regular_file(world, error)) {
    top.Fail("world", "world file '" + world.string() +
                          "' does not exist (paths are relative to the scenario file's folder)");
  }
  return world.string();
}

/// A point of the scenario: finite, within kMaxCoordinate, its line (the key's, or the list
/// item's) remembered for geometry errors.
Eigen::Vector2d ReadPoint(const YAML::Node& node, const std::string& file, const std::string& key,
                          int line, Scenario* scenario) {
  const Eigen::Vector2d p = ReadVec2(node, file, key);
  if (p.cwiseAbs().maxCoeff() > kMaxCoordinate) {
    throw InputError(file, line, key,
                     "coordinates must be within ±" + FormatLimit(kMaxCoordinate) + " m");
  }
  scenario->lines[key] = line;
  return p;
}

void ReadRobot(YamlMap robot, Scenario* scenario) {
  scenario->start = ReadPoint(robot.Node("start"), robot.file(), "robot.start",
                              robot.LineOfKey("start"), scenario);
  scenario->start_yaw = robot.Get<double>("start_yaw", 0.0);
  scenario->goal =
      ReadPoint(robot.Node("goal"), robot.file(), "robot.goal", robot.LineOfKey("goal"), scenario);
  scenario->goal_yaw = robot.Get<double>("goal_yaw", 0.0);
  robot.Finish();
}

constexpr Behavior kBehaviors[] = {Behavior::kRegular,   Behavior::kImpassive,
                                   Behavior::kSurprised, Behavior::kCurious,
                                   Behavior::kScared,    Behavior::kThreatening};
constexpr WaypointLoop kLoops[] = {WaypointLoop::kCycle, WaypointLoop::kShuttle,
                                   WaypointLoop::kOnce};

/// The enum value whose ToString is the text at `key`; fails listing the accepted names.
template <class Enum, std::size_t N>
Enum ReadEnum(YamlMap& map, const std::string& key, const Enum (&values)[N]) {
  const std::string text = map.Get<std::string>(key);
  std::string names;
  for (const Enum value : values) {
    if (text == ToString(value)) return value;
    names += std::string(names.empty() ? "" : " | ") + ToString(value);
  }
  map.Fail(key, "unknown value '" + text + "' (expected " + names + ")");
}

/// A positive, finite optional number (the map's Get checks finiteness).
std::optional<double> ReadPositive(YamlMap& map, const std::string& key, const char* unit) {
  if (!map.Has(key)) {
    AcceptAbsent(map, key);
    return std::nullopt;
  }
  const double value = map.Get<double>(key);
  if (!(value > 0.0)) map.Fail(key, std::string("must be > 0 ") + unit);
  return value;
}

/// Waypoint `index`: `[x, y]`, or `{at: [x, y], wait: SECONDS}`; returns its wait (0 without).
double ReadWaypoint(const YAML::Node& node, const std::string& file, const std::string& key,
                    Scenario* scenario, AgentSpec* spec) {
  if (!node.IsMap()) {
    spec->waypoints.push_back(ReadPoint(node, file, key, LineOf(node), scenario));
    return 0.0;
  }
  YamlMap waypoint(node, file, key);
  spec->waypoints.push_back(
      ReadPoint(waypoint.Node("at"), file, key, waypoint.LineOfKey("at"), scenario));
  const double wait = waypoint.Get<double>("wait", 0.0);
  if (!(wait >= 0.0)) waypoint.Fail("wait", "must be >= 0 [s]");
  if (wait > kMaxTimeout) {
    waypoint.Fail("wait", "must be at most " + FormatLimit(kMaxTimeout) + " [s] (one day)");
  }
  waypoint.Finish();
  return wait;
}

/// @param leaders the index of each group's first member so far (group id → agent index)
AgentSpec ReadAgent(const YAML::Node& node, const std::string& file, const std::string& key,
                    std::map<std::string, std::size_t>* leaders, Scenario* scenario) {
  YamlMap agent(node, file, key);
  const YAML::Node waypoints = agent.Node("waypoints");
  const std::string waypoints_key = agent.KeyPath("waypoints");
  if (!waypoints.IsSequence()) {
    agent.Fail("waypoints", "expected a list of [x, y] points or {at: [x, y], wait: s}");
  }
  if (waypoints.size() < 1) agent.Fail("waypoints", "needs at least 1 waypoint (got 0)");
  if (waypoints.size() > kMaxWaypoints) {
    agent.Fail("waypoints", "at most " + std::to_string(kMaxWaypoints) +
                                " waypoints per agent (got " + std::to_string(waypoints.size()) +
                                ")");
  }
  AgentSpec spec;
  std::vector<double> waits;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    waits.push_back(ReadWaypoint(waypoints[i], file, waypoints_key + "[" + std::to_string(i) + "]",
                                 scenario, &spec));
  }
  if (std::any_of(waits.begin(), waits.end(), [](double w) { return w > 0.0; })) {
    spec.waits = std::move(waits);
  }
  spec.loop = agent.Has("loop") ? ReadEnum(agent, "loop", kLoops) : WaypointLoop::kCycle;
  AcceptAbsent(agent, "loop");
  spec.speed = ReadPositive(agent, "speed", "[m/s]");
  if (spec.speed && *spec.speed > kMaxPedestrianSpeed) {
    agent.Fail("speed", "must be at most " + FormatLimit(kMaxPedestrianSpeed) + " [m/s]");
  }
  spec.radius = ReadPositive(agent, "radius", "[m]");
  if (spec.radius && *spec.radius > kMaxPedestrianRadius) {
    agent.Fail("radius", "must be at most " + FormatLimit(kMaxPedestrianRadius) + " [m]");
  }
  if (agent.Has("behavior")) spec.behavior = ReadEnum(agent, "behavior", kBehaviors);
  AcceptAbsent(agent, "behavior");
  if (agent.Has("group")) {
    spec.group = agent.Get<std::string>("group");
    if (spec.group.empty()) agent.Fail("group", "must be a non-empty id");
    const auto [leader, first] = leaders->try_emplace(spec.group, scenario->agents.size());
    const std::string led_by = "agents[" + std::to_string(leader->second) + "] leads group '" +
                               spec.group + "' and owns its route";
    if (!first && waypoints.size() > 1) {
      agent.Fail("waypoints", led_by + ": a later member gives only its start (1 waypoint)");
    }
    if (!first && !spec.waits.empty()) agent.Fail("waypoints", led_by + ": set waits there");
    if (!first && agent.Has("loop")) agent.Fail("loop", led_by + ": set the loop there");
  }
  AcceptAbsent(agent, "group");
  agent.Finish();
  return spec;
}

void ReadAgents(YamlMap& top, Scenario* scenario) {
  if (!top.Has("agents")) {
    AcceptAbsent(top, "agents");
    return;
  }
  const YAML::Node agents = top.Node("agents");
  if (!agents.IsSequence()) top.Fail("agents", "expected a list of agents (- waypoints: [...])");
  if (agents.size() > kMaxAgents) {
    top.Fail("agents", "at most " + std::to_string(kMaxAgents) + " agents per scenario (got " +
                           std::to_string(agents.size()) + ")");
  }
  std::map<std::string, std::size_t> leaders;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    scenario->agents.push_back(ReadAgent(agents[i], top.file(),
                                         top.KeyPath("agents") + "[" + std::to_string(i) + "]",
                                         &leaders, scenario));
  }
}

/// The `planner:` value of the top-level mapping `root` as YAML text that parses to the same
/// mapping at the same lines and columns: `text` (the file) with every line outside the block
/// emptied and the key with its colon blanked. A flow-style top level (`{seed: 1, planner: …}`)
/// has no line extent: its block is re-emitted in flow style on the value's own line.
std::string PlannerBlockText(const std::string& text, const YAML::Node& root,
                             const YAML::Node& planner) {
  const int key_line = LineOfKey(root, "planner");
  int end_line = std::numeric_limits<int>::max();
  for (const auto& item : root) {
    const int line = LineOf(item.first);
    if (line > key_line) end_line = std::min(end_line, line);
  }
  std::string out;
  out.reserve(text.size());
  bool key_blanked = false;
  int line = 1;
  for (std::size_t begin = 0;; ++line) {
    const std::size_t newline = text.find('\n', begin);
    const std::size_t end = newline == std::string::npos ? text.size() : newline;
    if (line == key_line) {
      std::string key = text.substr(begin, end - begin);
      const std::size_t name = key.find("planner");
      const std::size_t colon = name == std::string::npos ? name : key.find(':', name + 7);
      if (colon != std::string::npos) {
        key.replace(0, colon + 1, colon + 1, ' ');
        key_blanked = true;
      }
      out += key;
    } else if (line > key_line && line < end_line) {
      out.append(text, begin, end - begin);
    }
    if (newline == std::string::npos) break;
    out += '\n';
    begin = newline + 1;
  }
  if (root.Style() != YAML::EmitterStyle::Flow && key_blanked) return out;
  YAML::Emitter flow;
  flow << YAML::Flow << planner;
  const YAML::Mark at = planner.Mark();
  return std::string(std::max(at.line, 0), '\n') + std::string(std::max(at.column, 0), ' ') +
         flow.c_str() + "\n";
}

void ReadPlanner(YamlMap& top, const std::string& text, const YAML::Node& root,
                 Scenario* scenario) {
  if (!top.Has("planner")) {
    AcceptAbsent(top, "planner");
    return;
  }
  const YAML::Node planner = top.Node("planner");
  if (!planner.IsMap()) top.Fail("planner", "expected a mapping of planner overrides");
  scenario->planner_yaml = PlannerBlockText(text, root, planner);
}

/// Shortest decimal text that parses back to exactly `value`.
std::string FormatDouble(double value) {
  assert(std::isfinite(value) && "scenario values are finite by construction");
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  assert(result.ec == std::errc());
  return std::string(buffer, result.ptr);
}

std::string FormatPoint(const Eigen::Vector2d& p) {
  return "[" + FormatDouble(p.x()) + ", " + FormatDouble(p.y()) + "]";
}

/// A YAML scalar, quoted only when needed.
std::string FormatString(const std::string& text) {
  YAML::Emitter out;
  out << text;
  return out.c_str();
}

/// `world` relative to `output`'s folder when both are on the same root, else absolute.
std::string RelativeWorld(const std::string& world, const std::string& output) {
  const fs::path world_abs = fs::absolute(world).lexically_normal();
  const fs::path dir_abs = fs::absolute(output).lexically_normal().parent_path();
  const fs::path relative = world_abs.lexically_relative(dir_abs);
  return relative.empty() ? world_abs.string() : relative.string();
}

}  // namespace

const char* ToString(Behavior behavior) {
  switch (behavior) {
    case Behavior::kRegular:
      return "regular";
    case Behavior::kImpassive:
      return "impassive";
    case Behavior::kSurprised:
      return "surprised";
    case Behavior::kCurious:
      return "curious";
    case Behavior::kScared:
      return "scared";
    case Behavior::kThreatening:
      return "threatening";
  }
  return "?";
}

const char* ToString(WaypointLoop loop) {
  switch (loop) {
    case WaypointLoop::kCycle:
      return "cycle";
    case WaypointLoop::kShuttle:
      return "shuttle";
    case WaypointLoop::kOnce:
      return "once";
  }
  return "?";
}

Scenario LoadScenario(const std::string& path) {
  if (HasJsonExtension(path)) {
    throw InputError(path, 0, "",
                     "an Arena JSON scenario needs a ROS map as its world: pass it with --map "
                     "MAP.yaml");
  }
  const std::string text = ReadYamlText(path);
  const YAML::Node root = LoadYamlString(text, path);
  YamlMap top(root, path);
  Scenario scenario;
  scenario.source = path;
  scenario.name = top.Get<std::string>("name", fs::path(path).stem().string());
  scenario.world = ResolveWorld(top, path);
  scenario.seed = top.Get<std::uint64_t>("seed");
  scenario.timeout = top.Get<double>("timeout", scenario.timeout);
  if (scenario.timeout <= 0.0) top.Fail("timeout", "must be positive [s]");
  if (scenario.timeout > kMaxTimeout) {
    top.Fail("timeout", "must be at most " + FormatLimit(kMaxTimeout) + " [s] (one day)");
  }
  ReadRobot(top.Map("robot"), &scenario);
  ReadAgents(top, &scenario);
  ReadPlanner(top, text, root, &scenario);
  top.Finish();
  return scenario;
}

Scenario LoadScenario(const std::string& path, const std::string& arena_map_yaml) {
  if (HasJsonExtension(path)) {
    if (arena_map_yaml.empty()) return LoadScenario(path);  // throws the "needs a map" error
    return ImportArenaScenario(path, arena_map_yaml);
  }
  if (!arena_map_yaml.empty()) {
    throw InputError(path, 0, "",
                     "a map is only used with Arena .json scenarios; our YAML scenarios name "
                     "their world themselves");
  }
  return LoadScenario(path);
}

double EpisodeCost(const Scenario& scenario, double physics_dt) {
  // The issue measured 500 agents at 3 s of wall time per simulated second; pairwise forces
  // make it grow with agents². A committed episode: 15 agents, 300 s, 0.005 s steps.
  const auto work = [](double agents, double steps) {
    return (1.0 + agents / 15.0) * (1.0 + agents / 100.0) * steps;
  };
  const double steps = scenario.timeout / physics_dt;
  return work(static_cast<double>(scenario.agents.size()), steps) / work(15.0, 300.0 / 0.005);
}

std::string CheckEpisodeCost(const Scenario& scenario, double physics_dt, bool allow_long) {
  const double cost = EpisodeCost(scenario, physics_dt);
  if (!(cost > limits::kWarnEpisodeCost)) return "";
  char buffer[320];
  std::snprintf(buffer, sizeof buffer,
                "predicted work %.3g committed episodes (%zu agents for up to %g s simulated in "
                "%.3g physics steps of %g s; the cost grows with agents² × steps)",
                cost, scenario.agents.size(), scenario.timeout, scenario.timeout / physics_dt,
                physics_dt);
  if (cost > limits::kMaxEpisodeCost && !allow_long) {
    // A non-default physics step came from an override: the key lets the caller's
    // Overrides::Guard name the --set or --config that set it.
    const bool own_dt = physics_dt == SimConfig{}.physics_dt;
    throw InputError(
        scenario.source, own_dt ? scenario.LineOf("timeout") : 0, own_dt ? "timeout" : "physics_dt",
        std::string(buffer) + ": refused above " + FormatLimit(limits::kMaxEpisodeCost) +
            "; pass --allow-long (Python: allow_long=True) to run it anyway");
  }
  return scenario.source + ": " + buffer + ": this episode may take minutes or more";
}

void WriteScenario(const Scenario& scenario, const std::string& path) {
  std::ostringstream out;
  out << "# dgap scenario; format in scenarios/README.md\n";
  out << "name: " << FormatString(scenario.name) << "\n";
  out << "world: " << FormatString(RelativeWorld(scenario.world, path)) << "\n";
  out << "seed: " << scenario.seed << "\n";
  out << "timeout: " << FormatDouble(scenario.timeout) << "\n";
  out << "robot:\n";
  out << "  start: " << FormatPoint(scenario.start) << "\n";
  out << "  start_yaw: " << FormatDouble(scenario.start_yaw) << "\n";
  out << "  goal: " << FormatPoint(scenario.goal) << "\n";
  if (scenario.goal_yaw != 0.0) out << "  goal_yaw: " << FormatDouble(scenario.goal_yaw) << "\n";
  out << "agents:" << (scenario.agents.empty() ? " []" : "") << "\n";
  for (const AgentSpec& agent : scenario.agents) {
    out << "  - waypoints: [";
    for (std::size_t i = 0; i < agent.waypoints.size(); ++i) {
      out << (i == 0 ? "" : ", ");
      if (agent.waits.empty()) {
        out << FormatPoint(agent.waypoints[i]);
      } else {
        out << "{at: " << FormatPoint(agent.waypoints[i])
            << ", wait: " << FormatDouble(agent.waits[i]) << "}";
      }
    }
    out << "]\n";
    if (agent.loop != WaypointLoop::kCycle) out << "    loop: " << ToString(agent.loop) << "\n";
    if (agent.speed) out << "    speed: " << FormatDouble(*agent.speed) << "\n";
    if (agent.radius) out << "    radius: " << FormatDouble(*agent.radius) << "\n";
    if (agent.behavior) out << "    behavior: " << ToString(*agent.behavior) << "\n";
    if (!agent.group.empty()) out << "    group: " << FormatString(agent.group) << "\n";
  }
  if (!scenario.planner_yaml.empty() || !scenario.planner_overrides.empty()) {
    YAML::Node tree;
    if (!scenario.planner_yaml.empty()) tree = LoadYamlString(scenario.planner_yaml, path);
    for (const std::string& layer : scenario.planner_overrides) {
      tree.reset(Merged(tree, LoadYamlString(layer, scenario.source)));
    }
    YAML::Emitter planner;
    planner << YAML::BeginMap << YAML::Key << "planner" << YAML::Value << tree << YAML::EndMap;
    out << planner.c_str() << "\n";
  }
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << out.str();
  file.close();
  if (!file) throw InputError(path, 0, "", "cannot write the scenario file");
}

}  // namespace dgap::sim
