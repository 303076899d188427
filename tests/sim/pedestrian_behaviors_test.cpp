// SPDX-License-Identifier: MIT
// Per-agent routes, behaviours and groups of the crowd, without physics: positions advanced by
// Crowd::AdvancePositions, the robot a scripted point.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "../../sim/src/pedestrians.hpp"

namespace dgap::sim {
namespace {

constexpr double kDt = 0.005;

/// The robot's scripted motion: position and velocity at time t.
struct RobotScript {
  Eigen::Vector2d start{0.0, 0.0};
  Eigen::Vector2d velocity{0.0, 0.0};
  Eigen::Vector2d At(double t) const { return start + t * velocity; }
};

/// Config without random inputs, so the signatures are the behaviours' alone.
PedestrianConfig Quiet() {
  PedestrianConfig config;
  config.random_factor = 0.0;
  config.run_toggle_probability = 0.0;
  return config;
}

AgentSpec Walker(Eigen::Vector2d a, Eigen::Vector2d b, Behavior behavior) {
  AgentSpec spec{{a, b}};
  spec.behavior = behavior;
  return spec;
}

/// Runs `seconds` with the robot scripted; calls `each(t)` after every step.
void Simulate(Crowd* crowd, const RobotScript& robot, double seconds,
              const std::function<void(double)>& each = nullptr) {
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int k = 0; k < steps; ++k) {
    const double t = k * kDt;
    crowd->UpdateVelocities(robot.At(t), robot.velocity);
    crowd->AdvancePositions();
    if (each) each(t + kDt);
  }
}

/// Minimum distance between agent 0 and the robot over the run.
double MinRobotDistance(Crowd* crowd, const RobotScript& robot, double seconds) {
  double best = std::numeric_limits<double>::infinity();
  Simulate(crowd, robot, seconds,
           [&](double t) { best = std::min(best, (crowd->states()[0].p_W - robot.At(t)).norm()); });
  return best;
}

TEST(CrowdBehaviorTest, ImpassiveIsTheDefaultAndIgnoresTheRobot) {
  // An agent with no behaviour of its own follows the config: impassive unless react_to_robot.
  PedestrianConfig config = Quiet();
  const std::vector<AgentSpec> plain{AgentSpec{{{0, 0}, {20, 0}}}};
  EXPECT_EQ(Crowd(config, plain, 1, kDt, nullptr).behavior(0), Behavior::kImpassive);
  config.react_to_robot = true;
  EXPECT_EQ(Crowd(config, plain, 1, kDt, nullptr).behavior(0), Behavior::kRegular);
  // An impassive agent walks the same with or without the robot in its way.
  config.react_to_robot = false;
  Crowd with_robot(config, plain, 1, kDt, nullptr);
  Crowd without(config, plain, 1, kDt, nullptr);
  Simulate(&with_robot, RobotScript{{6, 0.2}, {0, 0}}, 10.0);
  Simulate(&without, RobotScript{{-100, -100}, {0, 0}}, 10.0);
  EXPECT_EQ(with_robot.states()[0].p_W, without.states()[0].p_W);
}

TEST(CrowdBehaviorTest, TheConfigBehaviorAppliesToAgentsThatSetNone) {
  // sim.pedestrians.behavior: one behaviour for all, or mix (agent i the (i mod 6)-th); an
  // agent's own behavior key wins.
  std::vector<AgentSpec> agents(8, AgentSpec{{{0, 0}, {20, 0}}});
  agents[7].behavior = Behavior::kCurious;
  PedestrianConfig config = Quiet();
  config.behavior = CrowdBehavior::kScared;
  const Crowd scared(config, agents, 1, kDt, nullptr);
  for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(scared.behavior(i), Behavior::kScared) << i;
  EXPECT_EQ(scared.behavior(7), Behavior::kCurious);
  config.behavior = CrowdBehavior::kMix;
  const Crowd mix(config, agents, 1, kDt, nullptr);
  const Behavior expected[] = {Behavior::kRegular, Behavior::kImpassive, Behavior::kSurprised,
                               Behavior::kCurious, Behavior::kScared,    Behavior::kThreatening,
                               Behavior::kRegular, Behavior::kCurious};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(mix.behavior(i), expected[i]) << i;
  // regular is react_to_robot: the same tracks.
  config.behavior = CrowdBehavior::kRegular;
  Crowd regular(config, agents, 1, kDt, nullptr);
  config.behavior = CrowdBehavior::kImpassive;
  config.react_to_robot = true;
  Crowd reacting(config, agents, 1, kDt, nullptr);
  const RobotScript robot{{6, 0.2}, {0, 0}};
  Simulate(&regular, robot, 5.0);
  Simulate(&reacting, robot, 5.0);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(regular.states()[i].p_W, reacting.states()[i].p_W) << i;
  }
}

TEST(CrowdBehaviorTest, SurprisedStopsWithinOneAndAHalfSecondsFacingTheRobotThenGoesOn) {
  // Walking +x toward a standing robot 1 m off its line: within surprised.range (4 m) it
  // stops (below 0.05 m/s within 1.5 s: v decays as e^(−t/τ) from ≤ 0.5 m/s), turns to the
  // robot, stands for surprised.duration, then walks on.
  const PedestrianConfig config = Quiet();
  const std::vector<AgentSpec> agents{Walker({0, 0}, {20, 0}, Behavior::kSurprised)};
  Crowd crowd(config, agents, 1, kDt, nullptr);
  const RobotScript robot{{8, 1}, {0, 0}};
  double triggered = -1.0;  // times [s]
  double stopped = -1.0;
  double resumed = -1.0;
  double yaw_error_while_stopped = 0.0;
  Simulate(&crowd, robot, 30.0, [&](double t) {
    const PedestrianState& s = crowd.states()[0];
    if (triggered < 0.0 && crowd.Reacting(0)) {
      triggered = t;
      EXPECT_LE((robot.At(t) - s.p_W).norm(), config.behaviors.surprised_range + 1e-9);
    }
    if (triggered >= 0.0 && stopped < 0.0 && s.v_W.norm() < 0.05) stopped = t;
    if (stopped >= 0.0 && t > stopped + 1.0 && crowd.Reacting(0)) {
      const Eigen::Vector2d to_robot = robot.At(t) - s.p_W;
      const double facing = std::atan2(to_robot.y(), to_robot.x());
      yaw_error_while_stopped =
          std::max(yaw_error_while_stopped,
                   std::abs(std::remainder(s.yaw - facing, 2.0 * std::numbers::pi)));
    }
    if (stopped >= 0.0 && !crowd.Reacting(0) && resumed < 0.0 && s.v_W.norm() > 0.3) resumed = t;
  });
  ASSERT_GE(triggered, 0.0) << "never reacted";
  ASSERT_GE(stopped, 0.0) << "never stopped";
  EXPECT_LT(stopped - triggered, 1.5);
  EXPECT_LT(yaw_error_while_stopped, 1e-3) << "turned to the robot within a second";
  ASSERT_GE(resumed, 0.0) << "never went on";
  EXPECT_GE(resumed - triggered, config.behaviors.surprised_duration);
  EXPECT_GT(crowd.states()[0].p_W.x(), 10.0) << "walked on past the robot";
}

TEST(CrowdBehaviorTest, ScaredKeepsALargerDistanceThanRegular) {
  // The robot drives along the agent's line, head-on, 0.3 m to the side.
  const PedestrianConfig config = Quiet();
  const RobotScript robot{{12, 0.3}, {-0.5, 0}};
  double minimum[2];
  const Behavior behaviors[2] = {Behavior::kRegular, Behavior::kScared};
  for (int k = 0; k < 2; ++k) {
    const std::vector<AgentSpec> agents{Walker({0, 0}, {20, 0}, behaviors[k])};
    Crowd crowd(config, agents, 1, kDt, nullptr);
    minimum[k] = MinRobotDistance(&crowd, robot, 30.0);
  }
  EXPECT_GT(minimum[1], minimum[0] + 0.5)
      << "regular " << minimum[0] << " m, scared " << minimum[1] << " m";
  EXPECT_GT(minimum[1], 1.5);
}

TEST(CrowdBehaviorTest, CuriousApproachesToItsDistanceThenGoesOn) {
  // The robot stands 3 m off the agent's line. An impassive agent passes 3 m from it; a curious
  // one walks over, stands about curious.distance from it, and after curious.duration walks on.
  const PedestrianConfig config = Quiet();
  const RobotScript robot{{8, 3}, {0, 0}};
  const std::vector<AgentSpec> impassive{Walker({0, 0}, {20, 0}, Behavior::kImpassive)};
  Crowd passer(config, impassive, 1, kDt, nullptr);
  EXPECT_GT(MinRobotDistance(&passer, robot, 40.0), 2.9);

  const std::vector<AgentSpec> curious{Walker({0, 0}, {20, 0}, Behavior::kCurious)};
  Crowd crowd(config, curious, 1, kDt, nullptr);
  double closest = std::numeric_limits<double>::infinity();
  double max_speed_reacting = 0.0;  // after 1.5 s of slowing down
  double reacting_since = -1.0;
  bool went_on = false;
  Simulate(&crowd, robot, 60.0, [&](double t) {
    const PedestrianState& s = crowd.states()[0];
    closest = std::min(closest, (s.p_W - robot.At(t)).norm());
    if (crowd.Reacting(0) && reacting_since < 0.0) reacting_since = t;
    if (crowd.Reacting(0) && t > reacting_since + 1.5) {
      max_speed_reacting = std::max(max_speed_reacting, s.v_W.norm());
    }
    if (!crowd.Reacting(0) && s.p_W.x() > 15.0) went_on = true;
  });
  EXPECT_NEAR(closest, config.behaviors.curious_distance, 0.15);
  EXPECT_LE(max_speed_reacting, config.behaviors.curious_speed_factor * config.v0 + 0.05)
      << "approaches slowly";
  EXPECT_TRUE(went_on);
}

TEST(CrowdBehaviorTest, ThreateningStepsIntoTheRobotsPath) {
  // The robot drives +x along y = 0; the agent crosses 6 m ahead of it, from y = 3 to y = −5.
  // An impassive agent crosses and is gone; a threatening one turns to the point
  // threatening.lookahead ahead of the robot and stays in front of it.
  const PedestrianConfig config = Quiet();
  const RobotScript robot{{0, 0}, {0.4, 0}};
  const auto in_path_time = [&](Behavior behavior) {
    const std::vector<AgentSpec> agents{Walker({6, 3}, {6, -5}, behavior)};
    Crowd crowd(config, agents, 1, kDt, nullptr);
    double time = 0.0;
    Simulate(&crowd, robot, 25.0, [&](double t) {
      const Eigen::Vector2d rel = crowd.states()[0].p_W - robot.At(t);
      // Ahead of the robot within 2 m, at most 0.5 m off its line.
      if (rel.x() > 0.0 && rel.x() < 2.0 && std::abs(rel.y()) < 0.5) time += kDt;
    });
    return time;
  };
  EXPECT_LT(in_path_time(Behavior::kImpassive), 0.5);
  EXPECT_GT(in_path_time(Behavior::kThreatening), 10.0);
}

TEST(CrowdBehaviorTest, ThreateningWalksAroundTheRobotToGetInFront) {
  // The agent starts 3 m behind a robot driving +x: to block it must overtake it, and it
  // passes beside the robot's body (robot 0.225 m + agent 0.3 m), not through it.
  const PedestrianConfig config = Quiet();
  const RobotScript robot{{0, 0}, {0.3, 0}};
  const std::vector<AgentSpec> agents{Walker({-3, 0.05}, {20, 0.05}, Behavior::kThreatening)};
  Crowd crowd(config, agents, 1, kDt, nullptr);
  double closest = std::numeric_limits<double>::infinity();
  double ahead_time = 0.0;
  Simulate(&crowd, robot, 25.0, [&](double t) {
    const Eigen::Vector2d rel = crowd.states()[0].p_W - robot.At(t);
    closest = std::min(closest, rel.norm());
    if (rel.x() > 0.5 && rel.x() < 2.0 && std::abs(rel.y()) < 0.5) ahead_time += kDt;
  });
  EXPECT_GT(closest, 0.525);
  EXPECT_GT(ahead_time, 5.0);
}

TEST(CrowdRouteTest, WaitingAgentDoesNotMove) {
  // Stands 5 s at its start, walks to waypoint 1, stands 5 s there, walks back.
  const PedestrianConfig config = Quiet();
  AgentSpec spec{{{0, 0}, {5, 0}}};
  spec.waits = {5.0, 10.0};
  const std::vector<AgentSpec> agents{spec};
  Crowd crowd(config, agents, 1, kDt, nullptr);
  const RobotScript away{{-100, -100}, {0, 0}};
  Simulate(&crowd, away, 4.9);
  EXPECT_EQ(crowd.states()[0].p_W, Eigen::Vector2d(0, 0)) << "stood exactly still";
  EXPECT_TRUE(crowd.Standing(0));
  // Walks 4.7 m at 0.5 m/s: arrives (within 0.3 m) about 14.6 s in and stands 10 s there.
  double arrived = -1.0;
  bool walked = false;
  Simulate(&crowd, away, 10.5, [&](double t) {
    walked = walked || !crowd.Standing(0);
    if (walked && arrived < 0.0 && crowd.Standing(0)) arrived = 4.9 + t;
  });
  ASSERT_GT(arrived, 14.0);
  EXPECT_LT(arrived, 15.0);
  Simulate(&crowd, away, 3.0);  // the body settles: v decays as e^(−t/τ)
  const Eigen::Vector2d p = crowd.states()[0].p_W;
  Simulate(&crowd, away, 5.0);
  EXPECT_TRUE(crowd.Standing(0));
  EXPECT_LT((crowd.states()[0].p_W - p).norm(), 1e-3) << "does not move while it waits";
  Simulate(&crowd, away, 3.0);
  EXPECT_FALSE(crowd.Standing(0));
  EXPECT_EQ(crowd.states()[0].target, 0) << "on its way back";
  EXPECT_LT(crowd.states()[0].p_W.x(), 4.5);
}

/// The waypoint indices agent 0 walks to, in order, over `seconds`.
std::vector<int> Targets(const AgentSpec& spec, double seconds) {
  const std::vector<AgentSpec> agents{spec};
  Crowd crowd(Quiet(), agents, 1, kDt, nullptr);
  std::vector<int> targets{crowd.states()[0].target};
  Simulate(&crowd, RobotScript{{-100, -100}, {0, 0}}, seconds, [&](double) {
    if (crowd.states()[0].target != targets.back()) targets.push_back(crowd.states()[0].target);
  });
  return targets;
}

TEST(CrowdRouteTest, LoopOrders) {
  AgentSpec spec{{{0, 0}, {3, 0}, {6, 0}}};
  EXPECT_EQ(Targets(spec, 40.0), (std::vector<int>{1, 2, 0, 1, 2, 0}));
  spec.loop = WaypointLoop::kShuttle;
  EXPECT_EQ(Targets(spec, 40.0), (std::vector<int>{1, 2, 1, 0, 1, 2, 1}));
  spec.loop = WaypointLoop::kOnce;
  EXPECT_EQ(Targets(spec, 40.0), (std::vector<int>{1, 2}));
  const std::vector<AgentSpec> agents{spec};
  Crowd crowd(Quiet(), agents, 1, kDt, nullptr);
  Simulate(&crowd, RobotScript{{-100, -100}, {0, 0}}, 30.0);
  EXPECT_TRUE(crowd.Standing(0)) << "a finished once route stands";
  EXPECT_LT((crowd.states()[0].p_W - Eigen::Vector2d(6, 0)).norm(), 0.6);
}

TEST(CrowdRouteTest, OwnSpeedAndRadius) {
  AgentSpec spec{{{0, 0}, {100, 0}}};
  spec.speed = 1.2;
  spec.radius = 0.4;
  const std::vector<AgentSpec> agents{spec, AgentSpec{{{0, 5}, {100, 5}}}};
  Crowd crowd(Quiet(), agents, 1, kDt, nullptr);
  EXPECT_EQ(crowd.states()[0].radius, 0.4);
  EXPECT_EQ(crowd.states()[1].radius, PedestrianConfig{}.radius);
  Simulate(&crowd, RobotScript{{-100, -100}, {0, 0}}, 10.0);
  EXPECT_NEAR(crowd.states()[0].v_W.norm(), 1.2, 0.01);
  EXPECT_NEAR(crowd.states()[1].v_W.norm(), PedestrianConfig{}.v0, 0.01);
}

/// Largest distance of any member of agents [0, n) from their centre over the run.
double MaxSpread(Crowd* crowd, std::size_t n, double seconds, double settle = 0.0) {
  double spread = 0.0;
  Simulate(crowd, RobotScript{{-100, -100}, {0, 0}}, seconds, [&](double t) {
    if (t < settle) return;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) centre += crowd->states()[i].p_W;
    centre /= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
      spread = std::max(spread, (crowd->states()[i].p_W - centre).norm());
    }
  });
  return spread;
}

TEST(CrowdGroupTest, WalkingGroupSpreadStaysBounded) {
  // Three members start 2.4 m apart across the route; they close up and walk the leader's
  // route together. Alone, the same three would keep their lanes 2.4 m apart all the way.
  std::vector<AgentSpec> agents{AgentSpec{{{0, 0}, {30, 0}, {30, 10}}}, AgentSpec{{{0, 1.2}}},
                                AgentSpec{{{0, -1.2}}}};
  for (AgentSpec& spec : agents) spec.group = "g";
  Crowd group(Quiet(), agents, 1, kDt, nullptr);
  EXPECT_LT(MaxSpread(&group, 3, 60.0, 5.0), 1.2);
  EXPECT_EQ(group.states()[1].target, group.states()[0].target) << "one route";
}

TEST(CrowdGroupTest, StandingGroupHoldsAnFFormation) {
  // The group walks to waypoint 1 (slower than v0: the gaze force holds back whoever is ahead;
  // its centre arrives about 33 s in) and stands there 40 s: the members settle on the circle
  // of group_formation_radius around it.
  const PedestrianConfig config = Quiet();
  AgentSpec leader{{{0, 0}, {10, 0}}};
  leader.waits = {0.0, 40.0};
  std::vector<AgentSpec> agents{leader, AgentSpec{{{0, 1}}}, AgentSpec{{{0, -1}}},
                                AgentSpec{{{-1, 0}}}};
  for (AgentSpec& spec : agents) spec.group = "talk";
  Crowd crowd(config, agents, 1, kDt, nullptr);
  const RobotScript away{{-100, -100}, {0, 0}};
  Simulate(&crowd, away, 60.0);
  ASSERT_TRUE(crowd.Standing(0));
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const PedestrianState& s = crowd.states()[i];
    EXPECT_NEAR((s.p_W - Eigen::Vector2d(10, 0)).norm(), config.group_formation_radius, 0.25)
        << "member " << i;
    EXPECT_LT(s.v_W.norm(), 0.05) << "member " << i;
  }
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (std::size_t j = i + 1; j < agents.size(); ++j) {
      EXPECT_GT((crowd.states()[i].p_W - crowd.states()[j].p_W).norm(), 0.45)
          << "members " << i << " and " << j << " stand apart";
    }
  }
}

TEST(CrowdBehaviorTest, SameSeedSameTracks) {
  // Every behaviour, a group, waits and loops, the default random inputs and a moving robot.
  std::vector<AgentSpec> agents;
  const Behavior all[] = {Behavior::kRegular, Behavior::kImpassive, Behavior::kSurprised,
                          Behavior::kCurious, Behavior::kScared,    Behavior::kThreatening};
  for (int k = 0; k < 6; ++k) {
    AgentSpec spec{{{0.0, 2.0 * k}, {20.0, 2.0 * k}, {10.0, 2.0 * k + 1.0}}};
    spec.behavior = all[k];
    spec.loop = k % 2 == 0 ? WaypointLoop::kShuttle : WaypointLoop::kCycle;
    spec.waits = {0.0, 1.5, 0.0};
    agents.push_back(spec);
  }
  agents.push_back(AgentSpec{{{5, -3}, {15, -3}}});
  agents.push_back(AgentSpec{{{5, -4}}});
  agents[6].group = agents[7].group = "pair";
  const PedestrianConfig config;
  const RobotScript robot{{20, 5}, {-0.4, 0.05}};
  const auto track = [&](std::uint64_t seed) {
    Crowd crowd(config, agents, seed, kDt, nullptr);
    std::vector<Eigen::Vector2d> out;
    Simulate(&crowd, robot, 40.0, [&](double) {
      for (const PedestrianState& s : crowd.states()) out.push_back(s.p_W);
    });
    return out;
  };
  const std::vector<Eigen::Vector2d> a = track(5), b = track(5), c = track(6);
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
}

}  // namespace
}  // namespace dgap::sim
