// SPDX-License-Identifier: MIT
// Rejection sampling of scenarios: draw uniformly in the map's extent, keep what meets the
// constraints, give up with an explanation after a bounded number of draws.

#include "dgap/sim/scenario_generator.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "dgap/sim/global_path.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/random.hpp"

namespace dgap::sim {

namespace {

std::string Metres(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f m", value);
  return text;
}

std::string PointText(const Eigen::Vector2d& p) {
  char text[64];
  std::snprintf(text, sizeof(text), "(%.2f, %.2f)", p.x(), p.y());
  return text;
}

[[noreturn]] void TooCramped(const StaticMap& map, const std::string& what) {
  throw InputError(map.source, 0, "",
                   "world '" + map.name + "' is too cramped for the scenario generator: " + what);
}

/// Dividing by the inverse (exact for steps like 0.01 or 0.05) gives the double nearest to
/// k·step, which prints as a short decimal.
double Snap(double value, double step) {
  const double inverse = 1.0 / step;
  return std::round(value * inverse) / inverse;
}

/// A uniform draw in the map's extent, snapped to the coordinate grid, free with `clearance`.
Eigen::Vector2d SampleFreePoint(const StaticMap& map, const GeneratorConfig& config, Rng& rng) {
  for (int attempt = 0; attempt < config.max_point_attempts; ++attempt) {
    const Eigen::Vector2d p(Snap(rng.Uniform(map.min.x(), map.max.x()), config.coordinate_step),
                            Snap(rng.Uniform(map.min.y(), map.max.y()), config.coordinate_step));
    if (map.IsFree(p, config.clearance)) return p;
  }
  TooCramped(map, "no point " + Metres(config.clearance) + " from the walls in " +
                      std::to_string(config.max_point_attempts) + " draws");
}

/// `start` moved by `distance` in a uniform direction, snapped to the coordinate grid.
Eigen::Vector2d Offset(const GeneratorConfig& config, const Eigen::Vector2d& start, double distance,
                       Rng& rng) {
  const double heading = rng.Uniform(-std::numbers::pi, std::numbers::pi);
  const Eigen::Vector2d goal =
      start + distance * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  return {Snap(goal.x(), config.coordinate_step), Snap(goal.y(), config.coordinate_step)};
}

double SegmentClearance(const GeneratorConfig& config) {
  return config.pedestrian_radius + config.line_of_sight_margin;
}

bool StartGoalDistanceOk(const GeneratorConfig& config, const Eigen::Vector2d& start,
                         const Eigen::Vector2d& goal) {
  const double d = (goal - start).norm();
  return d >= config.min_start_goal_distance && d <= config.max_start_goal_distance;
}

/// The cheap constraints on a pedestrian's waypoints (all but reachability).
bool AgentGeometryOk(const StaticMap& map, const GeneratorConfig& config, const Scenario& scenario,
                     const Eigen::Vector2d& w0, const Eigen::Vector2d& w1) {
  if ((w0 - scenario.start).norm() < config.min_agent_robot_distance) return false;
  for (const AgentSpec& other : scenario.agents) {
    if ((w0 - other.waypoints[0]).norm() < config.min_agent_spacing) return false;
  }
  const double length = (w1 - w0).norm();
  if (length < config.min_agent_segment || length > config.max_agent_segment) return false;
  return map.SegmentClear(w0, w1, SegmentClearance(config));
}

// The distance is drawn first and kept while starts and directions are redrawn, so distances
// spread over everything the map allows (Arena's goals lie across the map, mean 28-31 m);
// uniform pairs of free points would crowd near the 18 m minimum.
void SampleRobot(const StaticMap& map, const GeneratorConfig& config, Rng& rng,
                 Scenario* scenario) {
  if ((map.max - map.min).norm() < config.min_start_goal_distance) {
    TooCramped(map, "its extent's diagonal is shorter than the minimum start-goal distance " +
                        Metres(config.min_start_goal_distance));
  }
  for (int attempt = 0; attempt < config.max_robot_attempts; ++attempt) {
    const double distance =
        rng.Uniform(config.min_start_goal_distance, config.max_start_goal_distance);
    for (int draw = 0; draw < config.max_goal_draws; ++draw) {
      const Eigen::Vector2d start = SampleFreePoint(map, config, rng);
      const Eigen::Vector2d goal = Offset(config, start, distance, rng);
      if (!map.IsFree(goal, config.clearance) || !StartGoalDistanceOk(config, start, goal)) {
        continue;
      }
      if (PlanGlobalPath(map, start, goal, config.robot_radius).empty()) break;  // new distance
      scenario->start = start;
      scenario->goal = goal;
      return;
    }
  }
  TooCramped(map, "no robot start and goal " + Metres(config.min_start_goal_distance) + " to " +
                      Metres(config.max_start_goal_distance) +
                      " apart with a path between them in " +
                      std::to_string(config.max_robot_attempts) + " tries");
}

AgentSpec SampleAgent(const StaticMap& map, const GeneratorConfig& config, Rng& rng,
                      const Scenario& scenario) {
  for (int attempt = 0; attempt < config.max_agent_attempts; ++attempt) {
    const Eigen::Vector2d w0 = SampleFreePoint(map, config, rng);
    const Eigen::Vector2d w1 = SampleFreePoint(map, config, rng);
    if (!AgentGeometryOk(map, config, scenario, w0, w1)) continue;
    if (PlanGlobalPath(map, scenario.start, w0, config.robot_radius).empty()) continue;
    return AgentSpec{{w0, w1}};
  }
  TooCramped(map, "no waypoint pair for pedestrian " + std::to_string(scenario.agents.size()) +
                      " in line of sight, " + Metres(config.min_agent_segment) + " to " +
                      Metres(config.max_agent_segment) + " long, in " +
                      std::to_string(config.max_agent_attempts) + " tries");
}

std::string IndexText(int index) {
  char text[16];
  std::snprintf(text, sizeof(text), "%02d", index);
  return text;
}

/// Turns pedestrians 3g+1 and (drawn) 3g+2 into followers of pedestrian 3g for every group g:
/// each keeps only a start within group_spread of the leader's, free and apart from the others.
void AddGroups(const StaticMap& map, const GeneratorConfig& config, Rng& rng, Scenario* scenario) {
  for (int g = 0; g < config.groups; ++g) {
    const auto leader = static_cast<std::size_t>(3 * g);
    const std::size_t members = 2 + rng.Index(2);
    const std::string id = "g" + std::to_string(g);
    scenario->agents[leader].group = id;
    const Eigen::Vector2d centre = scenario->agents[leader].waypoints.front();
    for (std::size_t m = 1; m < members; ++m) {
      AgentSpec& follower = scenario->agents[leader + m];
      bool placed = false;
      for (int attempt = 0; attempt < config.max_point_attempts && !placed; ++attempt) {
        const double r = rng.Uniform(0.5, config.group_spread);
        const double a = rng.Uniform(-std::numbers::pi, std::numbers::pi);
        const Eigen::Vector2d p(Snap(centre.x() + r * std::cos(a), config.coordinate_step),
                                Snap(centre.y() + r * std::sin(a), config.coordinate_step));
        if (!map.IsFree(p, config.clearance) ||
            !map.SegmentClear(centre, p, SegmentClearance(config))) {
          continue;
        }
        bool apart = true;
        for (std::size_t k = 0; k < scenario->agents.size(); ++k) {
          if (k == leader + m) continue;
          apart = apart && (scenario->agents[k].waypoints.front() - p).norm() >= 0.5;
        }
        if (!apart) continue;
        follower = AgentSpec{{p}};
        follower.group = id;
        placed = true;
      }
      if (!placed) TooCramped(map, "no start for a member of group " + id);
    }
  }
}

}  // namespace

std::vector<std::string> GeneratorConfig::Validate() const {
  std::vector<std::string> errors;
  auto require = [&errors](bool ok, const std::string& what) {
    if (!ok) errors.push_back(what);
  };
  require(min_start_goal_distance >= 0.0 && min_start_goal_distance <= max_start_goal_distance,
          "need 0 <= min_start_goal_distance <= max_start_goal_distance");
  require(robot_radius > 0.0, "robot_radius must be positive");
  require(clearance >= 0.0, "clearance must be non-negative");
  require(agent_count >= 0, "agent_count must be non-negative");
  require(pedestrian_radius > 0.0, "pedestrian_radius must be positive");
  require(line_of_sight_margin >= 0.0, "line_of_sight_margin must be non-negative");
  require(min_agent_segment > 0.0 && min_agent_segment <= max_agent_segment,
          "need 0 < min_agent_segment <= max_agent_segment");
  require(min_agent_robot_distance >= 0.0, "min_agent_robot_distance must be non-negative");
  require(min_agent_spacing >= 0.0, "min_agent_spacing must be non-negative");
  require(timeout > 0.0, "timeout must be positive");
  require(coordinate_step > 0.0, "coordinate_step must be positive");
  require(groups >= 0 && 3 * groups <= agent_count,
          "groups must be in [0, agent_count / 3] (each takes up to 3 pedestrians)");
  require(group_spread > 0.0, "group_spread must be positive");
  require(max_point_attempts > 0 && max_robot_attempts > 0 && max_goal_draws > 0 &&
              max_agent_attempts > 0,
          "attempt budgets must be positive");
  return errors;
}

Scenario GenerateScenario(const StaticMap& map, const GeneratorConfig& config, std::uint64_t seed,
                          int index) {
  const std::vector<std::string> errors = config.Validate();
  if (!errors.empty()) {
    std::string all;
    for (const std::string& e : errors) all += (all.empty() ? "" : "; ") + e;
    throw InputError("", 0, "generator", all);
  }
  if (index < 0) throw InputError("", 0, "index", "must be non-negative");
  const std::uint64_t stream_seed =
      SplitSeed(seed, Stream::kScenario, static_cast<std::uint64_t>(index));
  Rng rng(stream_seed);
  Scenario scenario;
  scenario.name = (map.name.empty() ? std::string("world") : map.name) + "_" + IndexText(index);
  scenario.world = map.source;
  scenario.seed = stream_seed;
  scenario.timeout = config.timeout;
  SampleRobot(map, config, rng, &scenario);
  for (int i = 0; i < config.agent_count; ++i) {
    scenario.agents.push_back(SampleAgent(map, config, rng, scenario));
  }
  Rng extras(SplitSeed(stream_seed, Stream::kScenario, 1));
  AddGroups(map, config, extras, &scenario);
  if (config.behaviors == BehaviorMix::kMix) {
    constexpr Behavior kAll[] = {Behavior::kRegular, Behavior::kImpassive, Behavior::kSurprised,
                                 Behavior::kCurious, Behavior::kScared,    Behavior::kThreatening};
    for (AgentSpec& agent : scenario.agents) agent.behavior = kAll[extras.Index(6)];
  }
  return scenario;
}

std::vector<std::string> CheckGeneratorConstraints(const StaticMap& map,
                                                   const GeneratorConfig& config,
                                                   const Scenario& scenario) {
  std::vector<std::string> problems;
  auto free_check = [&](const Eigen::Vector2d& p, const std::string& what) {
    if (!map.IsFree(p, config.clearance)) {
      problems.push_back(what + " " + PointText(p) + " is not " + Metres(config.clearance) +
                         " clear of walls");
    }
  };
  free_check(scenario.start, "robot start");
  free_check(scenario.goal, "robot goal");
  if (!StartGoalDistanceOk(config, scenario.start, scenario.goal)) {
    problems.push_back("start-goal distance " + Metres((scenario.goal - scenario.start).norm()) +
                       " is outside [" + Metres(config.min_start_goal_distance) + ", " +
                       Metres(config.max_start_goal_distance) + "]");
  }
  if (PlanGlobalPath(map, scenario.start, scenario.goal, config.robot_radius).empty()) {
    problems.push_back("no robot path from start to goal");
  }
  if (static_cast<int>(scenario.agents.size()) != config.agent_count) {
    problems.push_back(std::to_string(scenario.agents.size()) + " agents instead of " +
                       std::to_string(config.agent_count));
  }
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    const std::vector<Eigen::Vector2d>& w = scenario.agents[i].waypoints;
    const std::string agent = "agent " + std::to_string(i);
    if (w.size() == 1 && !scenario.agents[i].group.empty()) {
      free_check(w[0], agent + " (a group member) start");
      continue;
    }
    if (w.size() != 2) {
      problems.push_back(agent + " has " + std::to_string(w.size()) + " waypoints instead of 2");
      continue;
    }
    free_check(w[0], agent + " waypoint 0");
    free_check(w[1], agent + " waypoint 1");
    const double length = (w[1] - w[0]).norm();
    if (length < config.min_agent_segment || length > config.max_agent_segment) {
      problems.push_back(agent + " segment length " + Metres(length) + " is out of range");
    }
    if (!map.SegmentClear(w[0], w[1], SegmentClearance(config))) {
      problems.push_back(agent + " waypoints are not in line of sight with " +
                         Metres(SegmentClearance(config)) + " clearance");
    }
    if ((w[0] - scenario.start).norm() < config.min_agent_robot_distance) {
      problems.push_back(agent + " starts closer than " + Metres(config.min_agent_robot_distance) +
                         " to the robot");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const std::vector<Eigen::Vector2d>& other = scenario.agents[j].waypoints;
      if (!other.empty() && (w[0] - other[0]).norm() < config.min_agent_spacing) {
        problems.push_back(agent + " starts closer than " + Metres(config.min_agent_spacing) +
                           " to agent " + std::to_string(j));
      }
    }
    if (PlanGlobalPath(map, scenario.start, w[0], config.robot_radius).empty()) {
      problems.push_back(agent + " starts where the robot cannot reach");
    }
  }
  return problems;
}

}  // namespace dgap::sim
