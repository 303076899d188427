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

TEST(SocialForceTest, SwappingTheAgentsNegatesTheForceExactly) {
  // The crowd evaluates each pair once and gives the other agent the negation: that must be
  // bit-identical to evaluating the swapped call (zeros may differ in sign only).
  Rng rng(7);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d p_i(rng.Uniform(-5, 5), rng.Uniform(-5, 5));
    const Eigen::Vector2d p_j(rng.Uniform(-5, 5), rng.Uniform(-5, 5));
    const Eigen::Vector2d v_i(rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const Eigen::Vector2d v_j(rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const Eigen::Vector2d f = SocialForce(p_i, v_i, p_j, v_j);
    const Eigen::Vector2d g = SocialForce(p_j, v_j, p_i, v_i);
    ASSERT_EQ(f.x(), -g.x()) << k;
    ASSERT_EQ(f.y(), -g.y()) << k;
  }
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

/// One step of a single agent placed at `p` at rest next to the plate x = 0, y ∈ [3, 7];
/// returns its velocity after the step.
Eigen::Vector2d AlongWallStep(const PedestrianConfig& config, const Eigen::Vector2d& p,
                              const Eigen::Vector2d& target, const Eigen::Vector2d& v) {
  const std::vector<Segment> plate{{Eigen::Vector2d(0, 3), Eigen::Vector2d(0, 7)}};
  const WallIndex index(plate, {-5, 0}, {5, 10}, 0.5);
  const std::vector<AgentSpec> agents{Agent(p, target)};
  Crowd crowd(config, agents, 3, kDt, &index);
  crowd.SetBodyState(0, p, v);
  crowd.UpdateVelocities(Eigen::Vector2d(-100, -100), Eigen::Vector2d::Zero());
  return crowd.states()[0].v_W;
}

TEST(CrowdAlongWallTest, PushesAlongTheWallOnlyWhenSlowCloseAndWalkingIntoIt) {
  PedestrianConfig config;
  config.random_factor = 0.0;
  config.run_toggle_probability = 0.0;
  config.obstacle_factor = 0.0;  // isolate the push along the wall
  // 0.5 m from the plate, target behind it a little to +y: the desired force has a small +y
  // part (0.1·v0/τ); the push adds along_wall_factor along +y, the end the target lies toward.
  const Eigen::Vector2d p(0.5, 5.0), target(-3.0, 5.3);
  const double pushed = AlongWallStep(config, p, target, Eigen::Vector2d::Zero()).y();
  PedestrianConfig off = config;
  off.along_wall_factor = 0.0;
  const double unpushed = AlongWallStep(off, p, target, Eigen::Vector2d::Zero()).y();
  EXPECT_GT(unpushed, 0.0);
  EXPECT_NEAR(pushed - unpushed, kDt * config.along_wall_factor, 1e-12);
  // The other way round: target to −y, push to −y.
  EXPECT_NEAR(AlongWallStep(config, p, {-3.0, 4.7}, Eigen::Vector2d::Zero()).y() -
                  AlongWallStep(off, p, {-3.0, 4.7}, Eigen::Vector2d::Zero()).y(),
              -kDt * config.along_wall_factor, 1e-12);
  // Each gate alone turns it off: faster than along_wall_speed, farther than
  // along_wall_distance, or the wall more than along_wall_angle off the desired direction.
  const Eigen::Vector2d fast(-0.25, 0.0);
  EXPECT_EQ(AlongWallStep(config, p, target, fast), AlongWallStep(off, p, target, fast));
  const Eigen::Vector2d far(0.7, 5.0);
  EXPECT_EQ(AlongWallStep(config, far, target, Eigen::Vector2d::Zero()),
            AlongWallStep(off, far, target, Eigen::Vector2d::Zero()));
  const Eigen::Vector2d oblique(-3.0, 7.0);  // 30° off the wall normal
  EXPECT_EQ(AlongWallStep(config, p, oblique, Eigen::Vector2d::Zero()),
            AlongWallStep(off, p, oblique, Eigen::Vector2d::Zero()));
}

/// Time [s] agent 0, walking from (2, 5) at the plate x = 0, y ∈ [3, 7] toward `target` behind
/// it, first gets past the plate's upper end (y > 7); +inf within 60 s.
double TimeToPassThePlate(const PedestrianConfig& config, const Eigen::Vector2d& target) {
  const std::vector<Segment> plate{{Eigen::Vector2d(0, 3), Eigen::Vector2d(0, 7)}};
  const WallIndex index(plate, {-15, 0}, {5, 10}, 0.5);
  const std::vector<AgentSpec> agents{Agent({2.0, 5.0}, target)};
  Crowd crowd(config, agents, 3, kDt, &index);
  for (int k = 0; k < static_cast<int>(60.0 / kDt); ++k) {
    StepCrowd(&crowd, 1);
    if (crowd.states()[0].p_W.y() > 7.0) return k * kDt;
  }
  return std::numeric_limits<double>::infinity();
}

TEST(CrowdAlongWallTest, SpeedsUpTheSlideTowardTheTargetsSide) {
  // The wall force holds the agent where the desired force balances it (gap 1/(v0/τ) = 1 m,
  // centre 1.3 m from the plate); the along-wall gate is widened to reach it there. The target
  // lies 12° off the plate's normal: the desired force alone slides the agent along the plate
  // at v0·sin 12° ≈ 0.1 m/s, the push keeps it near along_wall_speed.
  PedestrianConfig config;
  config.random_factor = 0.0;
  config.run_toggle_probability = 0.0;
  config.stuck_window = 0;
  config.along_wall_distance = 1.5;
  const Eigen::Vector2d target(-10.0, 7.5);
  const double pushed = TimeToPassThePlate(config, target);
  config.along_wall_factor = 0.0;
  const double unpushed = TimeToPassThePlate(config, target);
  EXPECT_LT(pushed, 0.7 * unpushed) << pushed << " s against " << unpushed << " s";
}

TEST(CrowdAlongWallTest, TargetStraightBehindTheWallHoldsTheAgent) {
  // As in pedsim, the push points to the side the target lies on, so the foot of the
  // perpendicular from the target is where the agent stays: the force does not free an agent
  // whose target is straight behind a wall (the stuck rule does).
  PedestrianConfig config;
  config.random_factor = 0.0;
  config.run_toggle_probability = 0.0;
  config.stuck_window = 0;
  config.along_wall_distance = 1.5;
  EXPECT_EQ(TimeToPassThePlate(config, {-2.0, 5.0}), std::numeric_limits<double>::infinity());
}

/// Steps one agent for `seconds`; returns the times [s] of the steps that changed its target
/// (the time at the start of the step). With `pin`, the agent is held there at rest after every
/// step, as a physics engine holds a body against a wall.
std::vector<double> TargetChanges(Crowd* crowd, double seconds,
                                  const Eigen::Vector2d* pin = nullptr) {
  std::vector<double> changes;
  int target = crowd->states()[0].target;
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int k = 0; k < steps; ++k) {
    StepCrowd(crowd, 1);
    if (pin != nullptr) crowd->SetBodyState(0, *pin, Eigen::Vector2d::Zero());
    if (crowd->states()[0].target != target) {
      target = crowd->states()[0].target;
      changes.push_back(k * kDt);
    }
  }
  return changes;
}

TEST(CrowdStuckTest, AgentPressedIntoAWallTurnsBackOnceTheWindowIsFull) {
  // Waypoint 1 lies behind the wall x = 0: the agent walks into the wall and stays there, held
  // by the wall force. 30 samples 1.5 s apart fill the ring at 45 s; the first check on a full
  // ring sends it back to waypoint 0.
  const auto walls = Box(10, 10);
  const WallIndex index(walls, {0, 0}, {10, 10}, 0.5);
  PedestrianConfig config;
  const std::vector<AgentSpec> agents{Agent({4, 5}, {-2, 5})};
  Crowd crowd(config, agents, 7, kDt, &index);
  const std::vector<double> before = TargetChanges(&crowd, 45.0);  // steps at 0 … 45 − dt
  EXPECT_TRUE(before.empty()) << "turned at " << before.front() << " s";
  const double x_pinned = crowd.states()[0].p_W.x();
  EXPECT_LT(x_pinned, 1.6) << "it did reach the wall";
  EXPECT_EQ(crowd.StuckSwitches(0), 0);
  StepCrowd(&crowd, 1);  // the step at t = 45 s
  EXPECT_EQ(crowd.states()[0].target, 0);
  EXPECT_FALSE(crowd.states()[0].running) << "a switch sets the agent walking";
  EXPECT_EQ(crowd.StuckSwitches(0), 1);
  // It walks back towards waypoint 0: the wall no longer holds it.
  StepCrowd(&crowd, static_cast<int>(3.0 / kDt));
  EXPECT_GT(crowd.states()[0].p_W.x(), x_pinned + 0.8);
}

TEST(CrowdStuckTest, RuleOffKeepsThePinnedAgentAtTheWall) {
  const auto walls = Box(10, 10);
  const WallIndex index(walls, {0, 0}, {10, 10}, 0.5);
  PedestrianConfig config;
  config.stuck_window = 0;
  const std::vector<AgentSpec> agents{Agent({4, 5}, {-2, 5})};
  Crowd crowd(config, agents, 7, kDt, &index);
  EXPECT_TRUE(TargetChanges(&crowd, 120.0).empty());
  EXPECT_EQ(crowd.StuckSwitches(0), 0);
  EXPECT_LT(crowd.states()[0].p_W.x(), 1.6);
}

TEST(CrowdStuckTest, FreeWalkerNeverTurns) {
  // A 300 m leg in the open, walking and running as pedsim's agents do (RMS speed ≈ 0.8 m/s),
  // and a steady walker just above the threshold (0.6² = 0.36 > 0.3).
  PedestrianConfig runner;
  PedestrianConfig walker;
  walker.v0 = 0.6;
  walker.run_toggle_probability = 0.0;
  for (const PedestrianConfig& config : {runner, walker}) {
    const std::vector<AgentSpec> agents{Agent({0, 0}, {300, 0})};
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      Crowd crowd(config, agents, seed, kDt, nullptr);
      const std::vector<double> changes = TargetChanges(&crowd, 240.0);
      EXPECT_TRUE(changes.empty())
          << "v0 " << config.v0 << " seed " << seed << " turned at " << changes.front() << " s";
      EXPECT_EQ(crowd.StuckSwitches(0), 0);
    }
  }
}

TEST(CrowdStuckTest, SteadyWalkAtHalfAMetrePerSecondCountsAsStuck) {
  // pedsim's threshold is on the mean of |v|² (0.3 m²/s²): an agent that never runs at
  // v0 = 0.5 m/s (|v|² = 0.25) turns back after the first full window, as in Arena.
  PedestrianConfig config;
  config.run_toggle_probability = 0.0;
  const std::vector<AgentSpec> agents{Agent({0, 0}, {300, 0})};
  Crowd crowd(config, agents, 1, kDt, nullptr);
  const std::vector<double> changes = TargetChanges(&crowd, 50.0);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_NEAR(changes[0], 45.0, 1e-9);
}

TEST(CrowdStuckTest, CheckAfterASwitchWaitsPeriodPlusBackoff) {
  // An agent held at rest stays stuck: it switches at 45 s, then every period + backoff,
  // cycling through its three waypoints (none within the arrival radius of where it is held).
  PedestrianConfig config;
  const std::vector<AgentSpec> agents{AgentSpec{{{1, 1}, {5, 1}, {5, 5}}}};
  const Eigen::Vector2d held(3, 3);
  for (const double backoff : {10.0, 0.0, 3.25}) {
    config.stuck_backoff = backoff;
    Crowd crowd(config, agents, 1, kDt, nullptr);
    const std::vector<double> changes =
        TargetChanges(&crowd, 45.0 + 3 * (1.5 + backoff) + 0.1, &held);
    ASSERT_EQ(changes.size(), 4u) << "backoff " << backoff;
    for (std::size_t k = 0; k < changes.size(); ++k) {
      EXPECT_NEAR(changes[k], 45.0 + static_cast<double>(k) * (1.5 + backoff), 1e-9)
          << "backoff " << backoff << " switch " << k;
    }
    EXPECT_EQ(crowd.states()[0].target, 2);  // 1 → 2 → 0 → 1 → 2
    EXPECT_EQ(crowd.StuckSwitches(0), 4);
  }
}

TEST(CrowdStuckTest, WindowAndThresholdAreTheConfiguredOnes) {
  // A 10-sample window of 0.5 s samples is full at 5 s; a threshold of 0 never fires.
  PedestrianConfig config;
  config.stuck_period = 0.5;
  config.stuck_window = 10;
  const std::vector<AgentSpec> agents{Agent({1, 1}, {5, 1})};
  const Eigen::Vector2d held(3, 3);
  Crowd crowd(config, agents, 1, kDt, nullptr);
  const std::vector<double> changes = TargetChanges(&crowd, 5.2, &held);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_NEAR(changes[0], 5.0, 1e-9);
  config.stuck_mean_speed_sq = 0.0;
  Crowd never(config, agents, 1, kDt, nullptr);
  EXPECT_TRUE(TargetChanges(&never, 60.0, &held).empty());
}

TEST(CrowdTest, NeighbourGridLayoutDoesNotChangeTheTracks) {
  // 40 walkers over a 60 × 40 m floor (many pairs beyond the 10 m range, many across cell
  // borders) plus one agent standing far away, which only moves the grid: at 70 m it adds a
  // few 10 m cells, at 5 km it makes the grid coarsen its cells to fit its buffers. The walkers'
  // tracks must be the same bit for bit.
  Rng rng(11);
  std::vector<AgentSpec> agents;
  for (int i = 0; i < 40; ++i) {
    agents.push_back(
        Agent({rng.Uniform(0, 60), rng.Uniform(0, 40)}, {rng.Uniform(0, 60), rng.Uniform(0, 40)}));
  }
  const auto tracks = [&](const Eigen::Vector2d& far) {
    std::vector<AgentSpec> all = agents;
    all.push_back(AgentSpec{{far}});
    Crowd crowd(PedestrianConfig{}, all, 5, kDt, nullptr);
    std::vector<Eigen::Vector2d> out;
    for (int k = 0; k < 2000; ++k) {
      StepCrowd(&crowd, 1);
      for (std::size_t i = 0; i < agents.size(); ++i) out.push_back(crowd.states()[i].p_W);
    }
    return out;
  };
  const std::vector<Eigen::Vector2d> near = tracks({130, 40});
  EXPECT_TRUE(near == tracks({5000, -3000}));
  EXPECT_TRUE(near == tracks({-70, 110}));
}

TEST(CrowdTest, SocialSumsAreSocialForceSummedInIndexOrderBitForBit) {
  // 80 walkers in a 20 × 15 m room, about two thousand pairs within the 10 m range: many blocks
  // of the crowd's batched pair evaluation and a partial last one. After they have mixed, one
  // step's velocities must equal the model written out pair by pair with SocialForce, the sum
  // over the neighbours j in index order, bit for bit. No walls, random force, run toggle or
  // stuck rule, so the desired and social forces are all that act.
  PedestrianConfig config;
  config.random_factor = 0.0;
  config.run_toggle_probability = 0.0;
  config.stuck_window = 0;
  Rng rng(3);
  std::vector<AgentSpec> agents;
  for (int i = 0; i < 80; ++i) {
    agents.push_back(
        Agent({rng.Uniform(1, 19), rng.Uniform(1, 14)}, {rng.Uniform(1, 19), rng.Uniform(1, 14)}));
  }
  Crowd crowd(config, agents, 9, kDt, nullptr);
  StepCrowd(&crowd, 400);
  const std::vector<PedestrianState> before(crowd.states().begin(), crowd.states().end());
  crowd.UpdateVelocities(Eigen::Vector2d(-100, -100), Eigen::Vector2d::Zero());
  ASSERT_GT(crowd.neighbour_pairs(), 1000u);
  ASSERT_NE(crowd.neighbour_pairs() % 64, 0u);
  const double range2 = config.neighbour_range * config.neighbour_range;
  for (std::size_t i = 0; i < before.size(); ++i) {
    const PedestrianState& a = before[i];
    const auto target = static_cast<std::size_t>(crowd.states()[i].target);
    const Eigen::Vector2d to_target = agents[i].waypoints[target] - a.p_W;
    const Eigen::Vector2d desired =
        (config.v0 * (to_target / to_target.norm()) - a.v_W) / config.tau;
    Eigen::Vector2d social = Eigen::Vector2d::Zero();
    for (std::size_t j = 0; j < before.size(); ++j) {
      if (j == i || (before[j].p_W - a.p_W).squaredNorm() > range2) continue;
      social += SocialForce(a.p_W, a.v_W, before[j].p_W, before[j].v_W);
    }
    Eigen::Vector2d v = a.v_W + kDt * (desired + config.social_factor * social);
    const double speed = v.norm();
    if (speed > config.v0) v *= std::sqrt(config.v0 * speed) / speed;
    EXPECT_EQ(crowd.states()[i].v_W, v) << "agent " << i;
  }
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
