// SPDX-License-Identifier: MIT
// Social-force pedestrians without physics: positions advanced by Crowd::AdvancePositions.

#include "../../sim/src/pedestrians.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dgap::sim {
namespace {

constexpr double kDt = 0.005;

std::vector<Segment> Box(double w, double h) {
  const Eigen::Vector2d p00(0, 0), p10(w, 0), p11(w, h), p01(0, h);
  return {{p00, p10}, {p10, p11}, {p11, p01}, {p01, p00}};
}

AgentSpec Agent(Eigen::Vector2d a, Eigen::Vector2d b) { return AgentSpec{{a, b}}; }

/// Runs `steps` steps; returns the minimum distance between agents 0 and 1 when there are two.
double StepCrowd(Crowd* crowd, int steps) {
  double min_distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < steps; ++k) {
    crowd->UpdateVelocities(Eigen::Vector2d(-100, -100), Eigen::Vector2d::Zero());
    crowd->AdvancePositions();
    if (crowd->size() >= 2) {
      min_distance =
          std::min(min_distance, (crowd->states()[0].p_W - crowd->states()[1].p_W).norm());
    }
  }
  return min_distance;
}

TEST(SocialForceTest, PushesAwayFromNeighbourAhead) {
  // Neighbour 1 m ahead, both at rest: the braking term points straight back.
  const Eigen::Vector2d f =
      SocialForce({0, 0}, Eigen::Vector2d::Zero(), {1, 0}, Eigen::Vector2d::Zero());
  EXPECT_LT(f.x(), 0.0);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  // Closer neighbour pushes harder.
  const Eigen::Vector2d g =
      SocialForce({0, 0}, Eigen::Vector2d::Zero(), {0.5, 0}, Eigen::Vector2d::Zero());
  EXPECT_GT(g.norm(), f.norm());
}

TEST(SocialForceTest, SidestepsAwayFromNeighbourOnTheLeft) {
  // Walking along +x towards a neighbour slightly to the left: pushed to the right (−y).
  const Eigen::Vector2d f = SocialForce({0, 0}, {1, 0}, {2, 0.3}, {-1, 0});
  EXPECT_LT(f.y(), 0.0);
  EXPECT_LT(f.x(), 0.0);
}

TEST(CrowdTest, ShuttlesBetweenTwoWaypoints) {
  const auto walls = Box(20, 20);
  const WallIndex index(walls, {0, 0}, {20, 20}, 0.5);
  PedestrianConfig config;
  const std::vector<AgentSpec> agents{Agent({5, 10}, {15, 10})};
  Crowd crowd(config, agents, 7, kDt, &index);
  EXPECT_EQ(crowd.states()[0].target, 1);
  EXPECT_EQ(crowd.states()[0].p_W, Eigen::Vector2d(5, 10));
  int switches = 0;
  int target = 1;
  double closest_to_b = 1e9;
  double closest_to_a_after = 1e9;
  for (int k = 0; k < static_cast<int>(120.0 / kDt); ++k) {
    crowd.UpdateVelocities(Eigen::Vector2d(-100, -100), Eigen::Vector2d::Zero());
    crowd.AdvancePositions();
    const PedestrianState& s = crowd.states()[0];
    if (s.target != target) {
      ++switches;
      target = s.target;
    }
    closest_to_b = std::min(closest_to_b, (s.p_W - Eigen::Vector2d(15, 10)).norm());
    if (switches >= 1)
      closest_to_a_after = std::min(closest_to_a_after, (s.p_W - Eigen::Vector2d(5, 10)).norm());
    EXPECT_LT(std::abs(s.p_W.y() - 10.0), 1.5) << "strays far from the line at step " << k;
  }
  // 10 m legs at 0.5–1 m/s in 120 s: at least 8 legs.
  EXPECT_GE(switches, 8);
  EXPECT_LT(closest_to_b, config.arrival_radius);
  EXPECT_LT(closest_to_a_after, config.arrival_radius);
}

TEST(CrowdTest, HeadOnPedestriansDeflectWithoutOverlapping) {
  const auto walls = Box(30, 20);
  const WallIndex index(walls, {0, 0}, {30, 20}, 0.5);
  PedestrianConfig config;
  config.run_toggle_probability = 0.0;  // both walk at v0
  const std::vector<AgentSpec> agents{Agent({5, 10}, {25, 10}), Agent({25, 10}, {5, 10})};
  Crowd crowd(config, agents, 11, kDt, &index);
  double min_distance = std::numeric_limits<double>::infinity();
  double max_lateral = 0.0;
  for (int k = 0; k < static_cast<int>(45.0 / kDt); ++k) {
    crowd.UpdateVelocities(Eigen::Vector2d(-100, -100), Eigen::Vector2d::Zero());
    crowd.AdvancePositions();
    const auto s = crowd.states();
    min_distance = std::min(min_distance, (s[0].p_W - s[1].p_W).norm());
    max_lateral = std::max({max_lateral, std::abs(s[0].p_W.y() - 10), std::abs(s[1].p_W.y() - 10)});
  }
  // They passed each other (both near their targets' side) ...
  EXPECT_GT(crowd.states()[0].p_W.x(), 20.0);
  EXPECT_LT(crowd.states()[1].p_W.x(), 10.0);
  // ... by stepping aside rather than walking through each other.
  EXPECT_GT(max_lateral, 0.2);
  EXPECT_GT(min_distance, 0.45) << "two 0.3 m bodies overlap by more than a quarter";
}

TEST(CrowdTest, UpdateIsTwoPhaseAndOrderIndependent) {
  // Without random inputs, swapping the agents' order must give bitwise the same motion:
  // every agent decides from the same snapshot.
  PedestrianConfig config;
  config.random_factor = 0.0;
  config.run_toggle_probability = 0.0;
  const AgentSpec a = Agent({2, 2}, {8, 3});
  const AgentSpec b = Agent({8, 2.5}, {2, 2});
  const std::vector<AgentSpec> ab{a, b};
  const std::vector<AgentSpec> ba{b, a};
  Crowd first(config, ab, 1, kDt, nullptr);
  Crowd second(config, ba, 1, kDt, nullptr);
  for (int k = 0; k < 2000; ++k) {
    StepCrowd(&first, 1);
    StepCrowd(&second, 1);
    ASSERT_EQ(first.states()[0].p_W, second.states()[1].p_W) << "step " << k;
    ASSERT_EQ(first.states()[1].v_W, second.states()[0].v_W) << "step " << k;
  }
}

TEST(CrowdTest, SoftSpeedCapKeepsWalkersNearV0) {
  PedestrianConfig config;
  config.run_toggle_probability = 0.0;
  const std::vector<AgentSpec> agents{Agent({0, 0}, {100, 0})};
  Crowd crowd(config, agents, 3, kDt, nullptr);
  double max_speed = 0.0;
  for (int k = 0; k < static_cast<int>(30.0 / kDt); ++k) {
    StepCrowd(&crowd, 1);
    max_speed = std::max(max_speed, crowd.states()[0].v_W.norm());
  }
  EXPECT_GT(max_speed, 0.45);
  EXPECT_LT(max_speed, 0.55);  // the random force can push |v| a little past v0 (soft cap)
}

TEST(CrowdTest, WalkRunToggleFollowsItsPeriodAndProbability) {
  PedestrianConfig config;
  config.run_toggle_probability = 1.0;  // toggles at every period boundary
  const std::vector<AgentSpec> agents{Agent({0, 0}, {100, 0})};
  Crowd crowd(config, agents, 3, kDt, nullptr);
  const int period = static_cast<int>(std::lround(config.run_toggle_period / kDt));
  for (int k = 0; k < 5 * period; ++k) {
    StepCrowd(&crowd, 1);
    const bool expect_running = ((k / period) % 2) == 1;
    ASSERT_EQ(crowd.states()[0].running, expect_running) << "step " << k;
    ASSERT_DOUBLE_EQ(crowd.MaxSpeed(0), expect_running ? 2.0 * config.v0 : config.v0);
  }

  // Default p = 0.1 every 0.5 s: about half of the time running over a long run.
  PedestrianConfig defaults;
  Crowd long_run(defaults, agents, 5, kDt, nullptr);
  int running_steps = 0;
  const int steps = static_cast<int>(600.0 / kDt);
  for (int k = 0; k < steps; ++k) {
    StepCrowd(&long_run, 1);
    running_steps += long_run.states()[0].running ? 1 : 0;
  }
  const double fraction = static_cast<double>(running_steps) / steps;
  EXPECT_GT(fraction, 0.25);
  EXPECT_LT(fraction, 0.75);
}

TEST(CrowdTest, WallForcePushesAwayFromNearestWall) {
  const auto walls = Box(10, 10);
  const WallIndex index(walls, {0, 0}, {10, 10}, 0.5);
  PedestrianConfig config;
  config.random_factor = 0.0;
  config.run_toggle_probability = 0.0;
  // Walking along the wall x = 0 at 0.6 m from it: the desired force is along +y only.
  const std::vector<AgentSpec> agents{Agent({0.6, 2.0}, {0.6, 8.0})};
  Crowd crowd(config, agents, 3, kDt, &index);
  StepCrowd(&crowd, 10);
  const Eigen::Vector2d v = crowd.states()[0].v_W;
  // Wall force 1/(0.6 − 0.3) m/s² for 0.05 s, then capped with the rest by the soft cap.
  EXPECT_GT(v.x(), 0.05);
  EXPECT_GT(v.y(), 0.0);

  PedestrianConfig no_walls = config;
  no_walls.obstacle_factor = 0.0;
  Crowd free_walker(no_walls, agents, 3, kDt, &index);
  StepCrowd(&free_walker, 10);
  EXPECT_EQ(free_walker.states()[0].v_W.x(), 0.0);
}

TEST(CrowdTest, SeedsSelectIndependentStreams) {
  const std::vector<AgentSpec> agents{Agent({1, 1}, {9, 9}), Agent({9, 1}, {1, 9})};
  PedestrianConfig config;
  Crowd a(config, agents, 42, kDt, nullptr);
  Crowd b(config, agents, 42, kDt, nullptr);
  Crowd c(config, agents, 43, kDt, nullptr);
  StepCrowd(&a, 3000);
  StepCrowd(&b, 3000);
  StepCrowd(&c, 3000);
  EXPECT_EQ(a.states()[0].p_W, b.states()[0].p_W);
  EXPECT_EQ(a.states()[1].v_W, b.states()[1].v_W);
  EXPECT_NE(a.states()[0].p_W, c.states()[0].p_W);
}

}  // namespace
}  // namespace dgap::sim
