// SPDX-License-Identifier: MIT
// Import of Arena-Rosnav scenario JSON (arena-benchmark-notes §2.1) into our Scenario.
// Errors name the line and the JSON key path (e.g. obstacles.dynamic[3].waypoints[1]); the
// lines come from one scan of the text (json_lines.hpp), as nlohmann::json keeps none.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <system_error>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/json_lines.hpp"
#include "dgap/sim/random.hpp"
#include "dgap/sim/scenario.hpp"

namespace dgap::sim {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using limits::kMaxJsonBytes;  // Arena scenarios are a few kilobytes

std::string ReadText(const std::string& path) {
  std::error_code error;
  RequireRegularFile(path);
  if (fs::file_size(path, error) > kMaxJsonBytes) {
    throw InputError(path, 0, "",
                     "file larger than " + std::to_string(kMaxJsonBytes >> 20) + " MiB");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// FNV-1a 64-bit hash of the bytes.
std::uint64_t HashBytes(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

/// Strict access to one parsed JSON document; errors name the file and the key path.
class JsonReader {
 public:
  JsonReader(std::string file, const JsonLines& lines) : file_(std::move(file)), lines_(lines) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(file_, lines_.Line(key), key, what);
  }

  int Line(const std::string& key) const { return lines_.Line(key); }

  const Json& Object(const Json& value, const std::string& key) const {
    if (!value.is_object()) Fail(key, "expected an object");
    return value;
  }

  const Json& Array(const Json& value, const std::string& key) const {
    if (!value.is_array()) Fail(key, "expected a list");
    return value;
  }

  /// The member `name` of object `object` (at `key`); required.
  const Json& Member(const Json& object, const std::string& key, const std::string& name) const {
    const auto it = object.find(name);
    if (it == object.end()) {
      throw InputError(file_, lines_.Line(key), Join(key, name), "missing required key");
    }
    return *it;
  }

  /// Rejects members of `object` outside `known`.
  void OnlyKeys(const Json& object, const std::string& key,
                const std::set<std::string>& known) const {
    for (const auto& [name, value] : object.items()) {
      if (known.count(name) == 0) Fail(Join(key, name), "unknown key (not supported)");
    }
  }

  double Number(const Json& value, const std::string& key) const {
    if (!value.is_number()) Fail(key, "expected a number (quoted numbers are strings)");
    const double number = value.get<double>();
    if (!std::isfinite(number)) Fail(key, "must be finite");
    return number;
  }

  /// [x, y] or [x, y, third]; `third` (yaw or z) receives the third value or 0.
  Eigen::Vector2d Point(const Json& value, const std::string& key, double* third) const {
    Array(value, key);
    if (value.size() != 2 && value.size() != 3) {
      Fail(key, "expected [x, y] or [x, y, z], got " + std::to_string(value.size()) + " values");
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < value.size(); ++i) {
      v.push_back(Number(value[i], key + "[" + std::to_string(i) + "]"));
    }
    if (third != nullptr) *third = v.size() == 3 ? v[2] : 0.0;
    return {v[0], v[1]};
  }

  void ExpectString(const Json& object, const std::string& key, const std::string& name) const {
    const auto it = object.find(name);
    if (it != object.end() && !it->is_string()) Fail(Join(key, name), "expected a string");
  }

  static std::string Join(const std::string& key, const std::string& name) {
    return key.empty() ? name : key + "." + name;
  }

 private:
  std::string file_;
  const JsonLines& lines_;
};

void ImportRobot(const JsonReader& reader, const Json& root, Scenario* scenario) {
  const Json& robots = reader.Array(reader.Member(root, "", "robots"), "robots");
  if (robots.size() != 1) {
    reader.Fail("robots", "expected exactly one robot, got " + std::to_string(robots.size()));
  }
  const Json& robot = reader.Object(robots[0], "robots[0]");
  reader.OnlyKeys(robot, "robots[0]", {"start", "goal"});
  scenario->start = reader.Point(reader.Member(robot, "robots[0]", "start"), "robots[0].start",
                                 &scenario->start_yaw);
  scenario->goal = reader.Point(reader.Member(robot, "robots[0]", "goal"), "robots[0].goal",
                                &scenario->goal_yaw);
  scenario->lines["robot.start"] = reader.Line("robots[0].start");
  scenario->lines["robot.goal"] = reader.Line("robots[0].goal");
  scenario->source_keys["robot.start"] = "robots[0].start";
  scenario->source_keys["robot.goal"] = "robots[0].goal";
}

AgentSpec ImportAgent(const JsonReader& reader, const Json& entry, const std::string& key) {
  reader.Object(entry, key);
  reader.OnlyKeys(entry, key, {"name", "pos", "type", "model", "waypoints", "waypoint_mode"});
  for (const char* name : {"name", "type", "model"}) reader.ExpectString(entry, key, name);
  const auto mode = entry.find("waypoint_mode");
  if (mode != entry.end() && !(mode->is_number_integer() && (*mode == 0 || *mode == 1))) {
    reader.Fail(key + ".waypoint_mode", "expected 0 (loop) or 1 (random)");
  }
  const std::string waypoints_key = key + ".waypoints";
  const Json& waypoints = reader.Array(reader.Member(entry, key, "waypoints"), waypoints_key);
  // With two waypoints both Arena modes shuttle between them, which is what our pedestrians do.
  if (waypoints.size() != 2) {
    reader.Fail(waypoints_key, "expected exactly 2 waypoints (got " +
                                   std::to_string(waypoints.size()) +
                                   "): only shuttling agents are supported");
  }
  AgentSpec agent;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    agent.waypoints.push_back(
        reader.Point(waypoints[i], waypoints_key + "[" + std::to_string(i) + "]", nullptr));
  }
  const auto pos = entry.find("pos");
  if (pos != entry.end() && reader.Point(*pos, key + ".pos", nullptr) != agent.waypoints[0]) {
    reader.Fail(key + ".pos", "must equal the first waypoint (agents start at waypoints[0])");
  }
  return agent;
}

void ImportObstacles(const JsonReader& reader, const Json& root, Scenario* scenario) {
  const Json& obstacles = reader.Object(reader.Member(root, "", "obstacles"), "obstacles");
  reader.OnlyKeys(obstacles, "obstacles", {"static", "interactive", "dynamic"});
  for (const char* kind : {"static", "interactive"}) {
    const auto it = obstacles.find(kind);
    if (it == obstacles.end()) continue;
    const std::string key = std::string("obstacles.") + kind;
    if (!reader.Array(*it, key).empty()) {
      reader.Fail(key, "obstacle models are not supported (Arena's DGap scenarios have none)");
    }
  }
  const Json& dynamic =
      reader.Array(reader.Member(obstacles, "obstacles", "dynamic"), "obstacles.dynamic");
  if (dynamic.size() > kMaxAgents) {
    reader.Fail("obstacles.dynamic", "at most " + std::to_string(kMaxAgents) +
                                         " agents per scenario (got " +
                                         std::to_string(dynamic.size()) + ")");
  }
  for (std::size_t i = 0; i < dynamic.size(); ++i) {
    const std::string key = "obstacles.dynamic[" + std::to_string(i) + "]";
    scenario->agents.push_back(ImportAgent(reader, dynamic[i], key));
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string suffix = ".waypoints[" + std::to_string(k) + "]";
      const std::string ours = "agents[" + std::to_string(i) + "]" + suffix;
      scenario->lines[ours] = reader.Line(key + suffix);
      scenario->source_keys[ours] = key + suffix;
    }
  }
}

}  // namespace

Scenario ImportArenaScenario(const std::string& json_path, const std::string& map_yaml_path) {
  const std::string text = ReadText(json_path);
  JsonLines lines;
  const Json root = ParseStrictJson(text, json_path, 1, &lines);
  const JsonReader reader(json_path, lines);
  reader.Object(root, "");
  reader.OnlyKeys(root, "", {"robots", "obstacles"});

  std::error_code error;
  const fs::path map = fs::path(map_yaml_path).lexically_normal();
  if (map_yaml_path.empty() || !fs::is_regular_file(map, error)) {
    throw InputError(map_yaml_path, 0, "", "map file does not exist");
  }
  Scenario scenario;
  scenario.source = json_path;
  const fs::path json(json_path);
  const std::string folder = json.parent_path().filename().string();
  scenario.name = folder.empty() ? json.stem().string() : folder + "/" + json.stem().string();
  scenario.world = map.string();
  scenario.seed = Mix64(HashBytes(text));
  ImportRobot(reader, root, &scenario);
  ImportObstacles(reader, root, &scenario);
  return scenario;
}

}  // namespace dgap::sim
