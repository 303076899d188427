// SPDX-License-Identifier: MIT
#include "dgap/sim/world.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/random.hpp"
#include "support/config_checks.hpp"

// Counts heap allocations so tests can check that the steady-state loop does not allocate.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace dgap::sim {
namespace {

constexpr double kDt = 0.005;

/// A w × h room with its lower-left corner at the origin, optional extra walls, no grid.
StaticMap Room(double w, double h, std::vector<Segment> extra = {}) {
  StaticMap map;
  map.name = "room";
  map.min = {0, 0};
  map.max = {w, h};
  const Eigen::Vector2d p00(0, 0), p10(w, 0), p11(w, h), p01(0, h);
  map.walls = {{p00, p10}, {p10, p11}, {p11, p01}, {p01, p00}};
  map.walls.insert(map.walls.end(), extra.begin(), extra.end());
  return map;
}

Scenario Robot(Eigen::Vector2d start, double yaw = 0.0) {
  Scenario s;
  s.name = "test";
  s.source = "test.yaml";
  s.start = start;
  s.start_yaw = yaw;
  s.goal = start;
  s.seed = 1;
  return s;
}

VelocityCommand Command(double vx, double vy, double w = 0.0) {
  return VelocityCommand{Eigen::Vector2d(vx, vy), w};
}

void StepFor(World* world, const VelocityCommand& command, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / world->config().physics_dt));
  for (int k = 0; k < steps; ++k) world->Step(command);
}

TEST(WorldRobotTest, TracksVelocityWithFirstOrderLag) {
  World world(Room(20, 20), Robot({5, 10}), SimConfig{});
  // 0.5 m/s keeps a = 5·(0.5 − v) below the 5 m/s² limit: a pure first-order lag, τ = 0.2 s.
  for (int k = 1; k <= 200; ++k) {
    world.Step(Command(0.5, 0.0));
    const double expected = 0.5 * (1.0 - std::pow(1.0 - 5.0 * kDt, k));  // discrete lag
    ASSERT_NEAR(world.robot().v_W.x(), expected, 1e-6) << "step " << k;
    ASSERT_EQ(world.robot().v_W.y(), 0.0);
  }
  // After one time constant (in continuous time) the lag has covered 1 − 1/e of the step.
  World fresh(Room(20, 20), Robot({5, 10}), SimConfig{});
  StepFor(&fresh, Command(0.5, 0.0), 0.2);
  EXPECT_NEAR(fresh.robot().v_W.x() / 0.5, 1.0 - std::exp(-1.0), 0.01);
  EXPECT_NEAR(fresh.time(), 0.2, 1e-12);
  EXPECT_EQ(fresh.step_count(), 40);
}

TEST(WorldRobotTest, RespectsAccelerationAndSpeedLimits) {
  World world(Room(20, 20), Robot({10, 10}), SimConfig{});
  double previous_x = 0.0;
  for (int k = 1; k <= 100; ++k) {
    world.Step(Command(3.0, -3.0, 4.0));
    const RobotState& r = world.robot();
    ASSERT_LE(std::abs(r.v_W.x()), 1.0 + 1e-7);
    ASSERT_LE(std::abs(r.v_W.y()), 1.0 + 1e-7);
    ASSERT_LE(std::abs(r.a_W.x()), 5.0 + 1e-9);
    ASSERT_LE(std::abs(r.yaw_rate), 1.0);
    if (k <= 39) {  // ramping at the acceleration limit: 5 m/s² reaches 1 m/s in 0.2 s
      ASSERT_NEAR(r.a_W.x(), 5.0, 1e-4) << "step " << k;
      ASSERT_NEAR(r.a_W.y(), -5.0, 1e-4) << "step " << k;
      ASSERT_NEAR(r.v_W.x(), 5.0 * kDt * k, 1e-6);
      ASSERT_NEAR(r.yaw_rate, 5.0 * kDt * k, 1e-12);
    }
    ASSERT_GE(r.v_W.x(), previous_x - 1e-9);
    previous_x = r.v_W.x();
  }
  EXPECT_NEAR(world.robot().v_W.x(), 1.0, 1e-7);
  EXPECT_NEAR(world.robot().v_W.y(), -1.0, 1e-7);
  EXPECT_NEAR(world.robot().a_W.x(), 0.0, 1e-4);
  EXPECT_DOUBLE_EQ(world.robot().yaw_rate, 1.0);
}

TEST(WorldRobotTest, StopsAtWallAndCountsRisingEdges) {
  World world(Room(10, 10), Robot({5, 5}), SimConfig{});
  const double r = world.config().robot.radius;
  StepFor(&world, Command(1.0, 0.0), 8.0);  // reaches the wall after ~4.6 s, then presses on
  EXPECT_TRUE(world.in_contact());
  EXPECT_EQ(world.collision_count(), 1);
  EXPECT_LE(world.robot().p_W.x(), 10.0 - r + 0.006);  // at most Box2D's linear slop inside
  EXPECT_GE(world.robot().p_W.x(), 10.0 - r - 0.006);
  EXPECT_NEAR(world.robot().v_W.x(), 0.0, 0.05);
  StepFor(&world, Command(1.0, 0.0), 2.0);  // keeps pressing: still one event
  EXPECT_EQ(world.collision_count(), 1);

  StepFor(&world, Command(-1.0, 0.0), 1.0);
  EXPECT_FALSE(world.in_contact());
  EXPECT_EQ(world.collision_count(), 1);
  EXPECT_LT(world.robot().p_W.x(), 9.5);

  StepFor(&world, Command(1.0, 0.0), 3.0);
  EXPECT_TRUE(world.in_contact());
  EXPECT_EQ(world.collision_count(), 2);
}

TEST(WorldContactTest, ReportsWhoWasTouchedWhereAndHowFast) {
  World world(Room(10, 10), Robot({5, 5}), SimConfig{});
  int events = 0;
  ContactEvent wall;
  for (int k = 0; k < static_cast<int>(8.0 / kDt); ++k) {
    world.Step(Command(1.0, 0.0));
    for (const ContactEvent& e : world.contact_events()) {
      wall = e;
      ++events;
    }
    EXPECT_LE(world.contact_events().size(), 1u);
  }
  ASSERT_EQ(events, 1);  // one rising edge, as collision_count
  EXPECT_EQ(world.collision_count(), 1);
  EXPECT_EQ(wall.other, ContactBody::kWall);
  EXPECT_EQ(wall.pedestrian, -1);
  EXPECT_NEAR(wall.n_W.x(), 1.0, 1e-6);  // toward the wall at x = 10
  EXPECT_GT(wall.robot_closing, 0.5);
  EXPECT_EQ(wall.other_closing, 0.0);
  EXPECT_STREQ(ToString(wall.other), "wall");

  SimConfig config;
  config.pedestrians.react_to_robot = false;
  config.pedestrians.random_factor = 0.0;
  Scenario s = Robot({5, 5});
  s.agents.push_back(AgentSpec{{{5, 1}, {5, 9}}});  // walks straight into the standing robot
  World crowd(Room(10, 10), s, config);
  ContactEvent ped;
  for (int k = 0; k < static_cast<int>(14.0 / kDt) && ped.pedestrian < 0; ++k) {
    crowd.Step(Command(0, 0));
    for (const ContactEvent& e : crowd.contact_events()) ped = e;
  }
  EXPECT_EQ(ped.other, ContactBody::kPedestrian);
  EXPECT_EQ(ped.pedestrian, 0);
  EXPECT_LT(ped.n_W.y(), -0.9);  // the pedestrian comes from below
  EXPECT_GT(ped.other_closing, 0.3);
  EXPECT_EQ(ped.robot_closing, 0.0);
}

TEST(WorldRobotTest, CannotDriveThroughAThinWall) {
  // A single partition segment at x = 6 with room to get around it only far away.
  World world(Room(12, 10, {{{6, 0}, {6, 9}}}), Robot({3, 5}), SimConfig{});
  for (int k = 0; k < 2000; ++k) {
    world.Step(Command(1.0, 0.0));
    ASSERT_LT(world.robot().p_W.x(), 6.0 - 0.2) << "step " << k;
  }
  EXPECT_EQ(world.collision_count(), 1);
}

TEST(WorldPedestrianTest, PedestrianPressedAgainstWallDoesNotPassThrough) {
  for (const PedestrianBody body : {PedestrianBody::kDisc, PedestrianBody::kLegs}) {
    SimConfig config;
    config.pedestrians.body = body;
    config.pedestrians.v0 = 2.0;               // hard push ...
    config.pedestrians.obstacle_factor = 0.0;  // ... with no wall force to hold it back
    Scenario s = Robot({1, 1});
    s.agents.push_back(AgentSpec{{{4, 5}, {9, 5}}});  // partition at x = 6 in between
    World world(Room(12, 10, {{{6, 0}, {6, 10}}}), s, config);
    double max_x = 0.0;
    for (int k = 0; k < 4000; ++k) {
      world.Step(Command(0, 0));
      max_x = std::max(max_x, world.pedestrians()[0].p_W.x());
    }
    const double reach = body == PedestrianBody::kDisc ? 0.3 : 0.13;
    EXPECT_LT(max_x, 6.0 - reach + 0.02) << "body " << static_cast<int>(body);
    EXPECT_GT(max_x, 6.0 - 0.35);  // it did reach the wall
  }
}

TEST(WorldPedestrianTest, PedestrianPinnedByAPartitionTurnsBackAfterTheStuckWindow) {
  // Its next waypoint is behind a partition with no way round, and no wall force holds it off:
  // the physics stops the body at the partition, its speed samples are near zero, and the stuck
  // rule (45 s window) sends it back to waypoint 0. With the rule off it stays pinned.
  for (const int window : {30, 0}) {
    SimConfig config;
    config.pedestrians.obstacle_factor = 0.0;
    config.pedestrians.stuck_window = window;
    Scenario s = Robot({1, 1});
    s.agents.push_back(AgentSpec{{{4, 5}, {9, 5}}});
    World world(Room(12, 10, {{{6, 0}, {6, 10}}}), s, config);
    double switched_at = -1.0;
    for (int k = 0; k < static_cast<int>(60.0 / kDt) && switched_at < 0.0; ++k) {
      world.Step(Command(0, 0));
      if (world.pedestrians()[0].target == 0) switched_at = world.time();
    }
    if (window == 0) {
      EXPECT_LT(switched_at, 0.0);
      EXPECT_GT(world.pedestrians()[0].p_W.x(), 5.5) << "pinned at the partition";
      continue;
    }
    EXPECT_GE(switched_at, 45.0);
    EXPECT_LE(switched_at, 45.0 + 1.5);
    double min_x = world.pedestrians()[0].p_W.x();
    for (int k = 0; k < static_cast<int>(5.0 / kDt); ++k) {
      world.Step(Command(0, 0));
      min_x = std::min(min_x, world.pedestrians()[0].p_W.x());
    }
    EXPECT_LT(min_x, 4.0 + config.pedestrians.arrival_radius) << "it walked back to waypoint 0";
  }
}

TEST(WorldPedestrianTest, RobotOverlapCountsButDoesNotPush) {
  for (const bool react : {false, true}) {
    SimConfig config;
    config.pedestrians.react_to_robot = react;
    config.pedestrians.random_factor = 0.0;
    Scenario s = Robot({5, 5});
    s.agents.push_back(AgentSpec{{{5, 1}, {5, 9}}});  // walks straight through the robot
    World world(Room(10, 10), s, config);
    double min_distance = std::numeric_limits<double>::infinity();
    bool released = false;  // in contact once, then apart again
    for (int k = 0; k < static_cast<int>(14.0 / kDt); ++k) {
      world.Step(Command(0, 0));
      min_distance = std::min(min_distance, world.NearestPedestrianDistance());
      released = released || (world.collision_count() > 0 && !world.in_contact());
      ASSERT_EQ(world.robot().p_W, Eigen::Vector2d(5, 5)) << "the robot was pushed";
    }
    if (react) {
      // Arena's social force has zero body radii, so it keeps the centres apart only weakly.
      EXPECT_GT(min_distance, 0.25) << "a reacting pedestrian keeps some distance";
    } else {
      EXPECT_LT(min_distance, 0.05);
      EXPECT_GE(world.collision_count(), 1);
      EXPECT_TRUE(released);
    }
  }
}

TEST(WorldLaserTest, ScanMatchesRoomAndIgnoresRobot) {
  World world(Room(10, 8), Robot({3, 4.5}, 0.7), SimConfig{});
  SimConfig far;
  far.laser.range_max = 20.0;
  World wide(Room(10, 8), Robot({3, 4.5}, 0.7), far);
  LaserScan scan;
  wide.Scan(&scan);
  const Eigen::Vector2d p = wide.robot().p_W;
  const double yaw = wide.robot().yaw;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle = yaw + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    const double tx = d.x() > 0 ? (10 - p.x()) / d.x() : -p.x() / d.x();
    const double ty = d.y() > 0 ? (8 - p.y()) / d.y() : -p.y() / d.y();
    const double expected = std::min(tx, ty);
    ASSERT_NEAR(scan.ranges[i], expected, 1e-6 * expected) << "beam " << i;
    ASSERT_GT(scan.ranges[i], world.config().robot.radius);  // never the robot's own disc
  }
  world.Scan(&scan);
  EXPECT_EQ(scan.range_max, 5.0);
  int free_rays = 0;
  for (const double r : scan.ranges) free_rays += r == 5.0 ? 1 : 0;
  EXPECT_GT(free_rays, 50);  // towards the far walls (7 m and more)
}

TEST(WorldLaserTest, SeesPedestrians) {
  for (const PedestrianBody body : {PedestrianBody::kDisc, PedestrianBody::kLegs}) {
    SimConfig config;
    config.pedestrians.body = body;
    config.pedestrians.v0 = 0.0;
    config.pedestrians.random_factor = 0.0;
    config.pedestrians.obstacle_factor = 0.0;
    Scenario s = Robot({3, 5});
    s.agents.push_back(AgentSpec{{{6, 5}, {6, 5}}});  // stands still, heading +x
    World world(Room(10, 10), s, config);
    world.Step(Command(0, 0));
    LaserScan scan;
    world.Scan(&scan);
    // Bearing 0 is beam 256. Legs sit at y = 5 ± 0.19, so the centre ray passes between them
    // and hits the wall; a ray at the leg's bearing hits the leg.
    if (body == PedestrianBody::kDisc) {
      EXPECT_NEAR(scan.ranges[256], 2.7, 1e-5);
    } else {
      EXPECT_EQ(scan.ranges[256], 5.0);
      const double bearing = std::atan2(0.19, 3.0);
      const auto beam = static_cast<std::size_t>(std::lround(256 + bearing / scan.angle_increment));
      EXPECT_LT(scan.ranges[beam], 3.0);
    }
  }
}

TEST(WorldTest, StepAndScanDoNotAllocate) {
  Scenario s = Robot({2, 2});
  Rng rng(3);
  for (int i = 0; i < 15; ++i) {
    s.agents.push_back(AgentSpec{
        {{rng.Uniform(1, 19), rng.Uniform(1, 19)}, {rng.Uniform(1, 19), rng.Uniform(1, 19)}}});
  }
  SimConfig config;
  config.laser.noise_stddev = 0.01;
  World world(Room(20, 20), s, config);
  LaserScan scan;
  world.Step(Command(0.5, 0.3));
  world.Scan(&scan);
  const long before = g_allocations.load();
  for (int k = 0; k < 1000; ++k) {
    world.Step(Command(0.5, 0.3, 0.2));
    if (k % 8 == 0) world.Scan(&scan);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

Scenario Crowded(std::uint64_t seed) {
  Scenario s = Robot({2, 2});
  s.seed = seed;
  Rng rng(99);  // same waypoints for every seed
  for (int i = 0; i < 15; ++i) {
    s.agents.push_back(AgentSpec{
        {{rng.Uniform(1, 19), rng.Uniform(1, 19)}, {rng.Uniform(1, 19), rng.Uniform(1, 19)}}});
  }
  return s;
}

TEST(WorldTest, SameSeedIsBitIdenticalAndSeedsDiffer) {
  const StaticMap map = Room(20, 20, {{{10, 5}, {10, 15}}, {{4, 10}, {8, 10}}});
  World a(map, Crowded(5), SimConfig{});
  World b(map, Crowded(5), SimConfig{});
  World c(map, Crowded(6), SimConfig{});
  EXPECT_EQ(a.StateHash(), b.StateHash());
  bool differs = false;
  for (int k = 0; k < 2000; ++k) {
    const VelocityCommand command = Command(std::sin(k * 0.01), std::cos(k * 0.013), 0.5);
    a.Step(command);
    b.Step(command);
    c.Step(command);
    ASSERT_EQ(a.StateHash(), b.StateHash()) << "step " << k;
    differs = differs || a.StateHash() != c.StateHash();
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.collision_count(), b.collision_count());
  LaserScan sa, sb;
  a.Scan(&sa);
  b.Scan(&sb);
  EXPECT_EQ(sa.ranges, sb.ranges);
}

TEST(WorldValidationTest, RejectsImpossibleGeometryNamingTheKey) {
  const StaticMap map = Room(10, 10, {{{5, 0}, {5, 10}}});
  const auto expect_error = [&](const Scenario& s, const SimConfig& c, const std::string& key,
                                const std::string& fragment, bool from_scenario = true) {
    try {
      World world(map, s, c);
      ADD_FAILURE() << "expected InputError for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(e.file(), from_scenario ? s.source : "");
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_error(Robot({5.1, 3}), SimConfig{}, "robot.start", "(5.100, 3.000)");
  expect_error(Robot({-1, 3}), SimConfig{}, "robot.start", "outside the map");
  Scenario bad_goal = Robot({2, 3});
  bad_goal.goal = {9.9, 3};
  expect_error(bad_goal, SimConfig{}, "robot.goal", "(9.900, 3.000)");
  Scenario bad_waypoint = Robot({2, 3});
  bad_waypoint.agents.push_back(AgentSpec{{{2, 5}, {3, 5}}});
  bad_waypoint.agents.push_back(AgentSpec{{{2, 6}, {4.8, 6}}});
  expect_error(bad_waypoint, SimConfig{}, "agents[1].waypoints[1]", "(4.800, 6.000)");
  SimConfig planned;
  planned.pedestrians.plan_around_walls = true;
  expect_error(Robot({2, 3}), planned, "pedestrians.plan_around_walls", "not implemented", false);

  for (const auto& [field, key] :
       std::vector<std::pair<int, std::string>>{{0, "pedestrians.stuck_period"},
                                                {1, "pedestrians.stuck_window"},
                                                {2, "pedestrians.stuck_window"},
                                                {3, "pedestrians.stuck_mean_speed_sq"},
                                                {4, "pedestrians.stuck_backoff"},
                                                {5, "pedestrians.stuck_backoff"}}) {
    SimConfig bad;
    PedestrianConfig& p = bad.pedestrians;
    switch (field) {
      case 0:
        p.stuck_period = 0.0;
        break;
      case 1:
        p.stuck_window = -1;
        break;
      case 2:
        p.stuck_window = PedestrianConfig::kMaxStuckWindow + 1;
        break;
      case 3:
        p.stuck_mean_speed_sq = std::numeric_limits<double>::quiet_NaN();
        break;
      case 4:
        p.stuck_backoff = -1.0;
        break;
      default:
        p.stuck_backoff = std::numeric_limits<double>::infinity();
        break;
    }
    expect_error(Robot({2, 3}), bad, key, "must be", false);
  }
  SimConfig off;
  off.pedestrians.stuck_window = 0;
  off.pedestrians.stuck_backoff = 0.0;
  off.pedestrians.stuck_mean_speed_sq = 0.0;
  EXPECT_NO_THROW(World(map, Robot({2, 3}), off));

  // A start in an occupied grid cell (a filled obstacle whose outline is far away) is rejected.
  StaticMap with_grid = map;
  with_grid.grid.resolution = 1.0;
  with_grid.grid.width = 10;
  with_grid.grid.height = 10;
  with_grid.grid.cells.assign(100, 0);
  with_grid.grid.cells[3 * 10 + 2] = 1;  // cell (2, 3)
  try {
    World world(with_grid, Robot({2.5, 3.5}), SimConfig{});
    ADD_FAILURE() << "start in an occupied cell accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "robot.start");
  }
  EXPECT_NO_THROW(World(with_grid, Robot({1.5, 1.5}), SimConfig{}));
}

TEST(SimConfigTest, EveryVisitedKeyIsValidatedAndEachBadKeyIsOneViolation) {
  dgap::test::ExpectEveryFieldValidated(SimConfig{}, [](const SimConfig& c) { return Validate(c); });
}

}  // namespace
}  // namespace dgap::sim
