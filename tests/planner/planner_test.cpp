// SPDX-License-Identifier: MIT
#include "dgap/planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/scan_fixtures.hpp"
#include "support/violation_messages.hpp"

namespace dgap {
namespace {

using test::SyntheticScan;

// Corridor along x (walls at y = ±1.2) closed by a cross wall at x = 2 with a 0.8 m door
// between y = −0.9 and y = −0.1.
SyntheticScan DoorwayCorridor(int beams = 512) {
  SyntheticScan s(beams);
  s.Segment({-6, 1.2}, {8, 1.2}).Segment({-6, -1.2}, {8, -1.2});
  s.Segment({2, 1.2}, {2, -0.1}).Segment({2, -0.9}, {2, -1.2});
  return s;
}

const std::vector<Eigen::Vector2d> kPathThroughDoor{{0, 0}, {1.5, -0.5}, {2.5, -0.5}, {7, -0.5}};

void ExpectFinite(const PlanResult& r) {
  for (const auto& p : r.trajectory_O) {
    EXPECT_TRUE(std::isfinite(p.time) && std::isfinite(p.p.x()) && std::isfinite(p.p.y()) &&
                std::isfinite(p.yaw));
  }
  for (const auto& p : r.trajectory_R) {
    EXPECT_TRUE(std::isfinite(p.p.x()) && std::isfinite(p.p.y()));
  }
  for (const Gap& g : r.debug.simplified_gaps) {
    EXPECT_TRUE(g.left.v_R.allFinite() && g.right.v_R.allFinite());
  }
  for (const Candidate& c : r.debug.candidates) {
    EXPECT_FALSE(std::isnan(c.score.cost));
  }
}

// Where the straight continuation of the trajectory crosses x = x0 (robot frame).
double CrossingY(const PlanResult& r, double x0) {
  const Eigen::Vector2d a = r.trajectory_R.front().p, b = r.trajectory_R.back().p;
  return a.y() + (b.y() - a.y()) * (x0 - a.x()) / (b.x() - a.x());
}

TEST(PlannerTest, SelectedTrajectoryGoesThroughTheDoorway) {
  Planner planner{PlannerConfig{}};
  const SyntheticScan s = DoorwayCorridor();
  const std::vector<double> r = s.Cast();
  EXPECT_EQ(planner.UpdateScan(s.View(r), EgoState{}, 0.0), ScanStatus::kOk);
  const PlanResult& res = planner.Plan({kPathThroughDoor});
  ASSERT_EQ(res.status, PlanStatus::kFollowingGap);
  ASSERT_GE(res.trajectory_R.size(), 2u);
  ExpectFinite(res);
  const double y = CrossingY(res, 2.0);
  EXPECT_GT(y, -0.9 + 0.225);
  EXPECT_LT(y, -0.1 - 0.225);
  EXPECT_GT(res.trajectory_R.back().p.x(), 1.5);
  EXPECT_FALSE(res.debug.candidates.empty());
  EXPECT_GE(res.debug.timings.detect, 0.0);
}

TEST(PlannerTest, RobotFollowingItsTrajectoriesPassesTheDoorway) {
  // Closed loop at 25 Hz scans and 5 Hz plans: the robot (odometry frame = world, yaw 0)
  // tracks the selected trajectory with a first-order velocity response like the simulator's.
  Planner planner{PlannerConfig{}};
  const SyntheticScan s = DoorwayCorridor();
  EgoState ego;
  const double dt = 0.04;
  std::vector<TrajectoryPose> traj;
  for (int step = 0; step < 250 && ego.p_OR.x() < 3.0; ++step) {
    const double t = dt * step;
    const std::vector<double> r = s.Cast(ego.p_OR);
    planner.UpdateScan(s.View(r), ego, t);
    if (step % 5 == 0) {
      const PlanResult& res = planner.Plan({kPathThroughDoor});
      ExpectFinite(res);
      traj = res.trajectory_O;
    }
    // Velocity toward the trajectory's position one step ahead in time.
    Eigen::Vector2d target = traj.empty() ? ego.p_OR : traj.back().p;
    for (std::size_t i = 0; i + 1 < traj.size(); ++i) {
      if (traj[i + 1].time >= t + 0.2) {
        const double f =
            std::clamp((t + 0.2 - traj[i].time) / (traj[i + 1].time - traj[i].time), 0.0, 1.0);
        target = traj[i].p + f * (traj[i + 1].p - traj[i].p);
        break;
      }
    }
    Eigen::Vector2d v_cmd = (target - ego.p_OR) / 0.2;
    if (v_cmd.norm() > 1.0) v_cmd.normalize();
    Eigen::Vector2d a = 5.0 * (v_cmd - ego.v_R);
    a = a.cwiseMax(-5.0).cwiseMin(5.0);
    ego.a_R = a;
    ego.v_R += a * dt;
    ego.p_OR += ego.v_R * dt;
    // Never inside a wall.
    EXPECT_LT(std::abs(ego.p_OR.y()), 1.2 - 0.2) << t;
    const double to_posts = std::min((ego.p_OR - Eigen::Vector2d(2.0, -0.1)).norm(),
                                     (ego.p_OR - Eigen::Vector2d(2.0, -0.9)).norm());
    const bool in_wall_band =
        std::abs(ego.p_OR.x() - 2.0) < 0.225 && (ego.p_OR.y() > -0.1 || ego.p_OR.y() < -0.9);
    EXPECT_FALSE(in_wall_band) << t;
    EXPECT_GT(to_posts, 0.225) << t << " at " << ego.p_OR.transpose();
  }
  EXPECT_GT(ego.p_OR.x(), 3.0);
}

TEST(PlannerTest, ConstructorListsEveryViolation) {
  PlannerConfig c;
  c.robot.robot_radius = -1.0;
  c.robot.max_vel_x = 0.0;
  c.propagation.integrate_stept = std::numeric_limits<double>::quiet_NaN();
  try {
    Planner p{c};
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("robot.robot_radius: must be > 0 (got -1)"), std::string::npos) << what;
    EXPECT_NE(what.find("robot.max_vel_x"), std::string::npos);
    EXPECT_NE(what.find("propagation.integrate_stept: must be finite"), std::string::npos);
  }
  EXPECT_TRUE(Validate(PlannerConfig{}).empty());
}

TEST(PlannerTest, VisitFieldsNamesEveryFieldOnce) {
  PlannerConfig c;
  std::vector<std::string> keys;
  VisitFields(c, [&](const char* key, auto&) { keys.emplace_back(key); });
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "robot.robot_radius"), keys.end());
  double* radius = nullptr;
  VisitFields(c, [&](const char* key, auto& v) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(v)>, double>) {
      if (std::string(key) == "robot.inf_ratio") radius = &v;
    }
  });
  ASSERT_NE(radius, nullptr);
  *radius = 1.5;
  EXPECT_EQ(c.robot.inf_ratio, 1.5);
}

TEST(PlannerRobustnessTest, BadRangesAreRepairedAndNothingIsNaN) {
  Planner planner{PlannerConfig{}};
  const SyntheticScan s = DoorwayCorridor();
  std::vector<double> r = s.Cast();
  r[0] = std::numeric_limits<double>::quiet_NaN();
  r[100] = std::numeric_limits<double>::infinity();
  r[200] = -std::numeric_limits<double>::infinity();
  r[300] = -1.0;
  r[400] = 1e9;
  EXPECT_EQ(planner.UpdateScan(s.View(r), EgoState{}, 0.0), ScanStatus::kRepaired);
  const PlanResult& res = planner.Plan({kPathThroughDoor});
  EXPECT_EQ(res.debug.repaired_ranges, 5);
  EXPECT_EQ(res.status, PlanStatus::kFollowingGap);
  ExpectFinite(res);
  std::vector<double> all_nan(512, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(planner.UpdateScan(s.View(all_nan), EgoState{}, 0.04), ScanStatus::kRepaired);
  ExpectFinite(planner.Plan({kPathThroughDoor}));
}

TEST(PlannerRobustnessTest, EmptyOrBrokenScanMeansNoScan) {
  Planner planner{PlannerConfig{}};
  EXPECT_EQ(planner.Plan({kPathThroughDoor}).status, PlanStatus::kNoScan);
  std::vector<double> none;
  ScanView v{-3.14, 0.01, 0.0, 5.0, none};
  EXPECT_EQ(planner.UpdateScan(v, EgoState{}, 0.0), ScanStatus::kEmpty);
  EXPECT_EQ(planner.Plan({kPathThroughDoor}).status, PlanStatus::kNoScan);
  std::vector<double> some(10, 1.0);
  v.ranges = some;
  v.angle_increment = 0.0;
  EXPECT_EQ(planner.UpdateScan(v, EgoState{}, 0.0), ScanStatus::kInvalidGeometry);
  v.angle_increment = 0.1;
  EgoState bad;
  bad.v_R.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner.UpdateScan(v, bad, 0.0), ScanStatus::kInvalidEgo);
  std::vector<double> huge(5000, 1.0);
  v.ranges = huge;
  EXPECT_EQ(planner.UpdateScan(v, EgoState{}, 0.0), ScanStatus::kTooManyBeams);
  EXPECT_EQ(planner.Plan({kPathThroughDoor}).status, PlanStatus::kNoScan);
  EXPECT_TRUE(planner.Plan({kPathThroughDoor}).trajectory_O.empty());
  EXPECT_EQ(planner.Plan({}).status, PlanStatus::kNoScan);
}

TEST(PlannerRobustnessTest, MissingGlobalPathIsReported) {
  Planner planner{PlannerConfig{}};
  const SyntheticScan s = DoorwayCorridor();
  const std::vector<double> r = s.Cast();
  planner.UpdateScan(s.View(r), EgoState{}, 0.0);
  const PlanResult& res = planner.Plan({});
  EXPECT_EQ(res.status, PlanStatus::kNoGlobalPath);
  EXPECT_TRUE(res.trajectory_O.empty());
}

TEST(PlannerRobustnessTest, RobotTouchingAWallGetsAStatusAndFiniteOutput) {
  Planner planner{PlannerConfig{}};
  SyntheticScan s(512);
  s.Segment({-5, 0.1}, {5, 0.1});  // wall 0.1 m to the left, inside the robot disc
  const std::vector<double> r = s.Cast();
  EXPECT_EQ(planner.UpdateScan(s.View(r), EgoState{}, 0.0), ScanStatus::kOk);
  const PlanResult& res = planner.Plan({std::vector<Eigen::Vector2d>{{0, 0}, {3, -1}}});
  EXPECT_TRUE(res.robot_in_contact);
  ExpectFinite(res);
  // Standing still keeps touching the wall; whatever is selected moves away from it.
  EXPECT_NE(res.status, PlanStatus::kStandStill);
  if (!res.trajectory_R.empty()) {
    EXPECT_LT(res.trajectory_R.back().p.y(), 0.0);
  }
}

TEST(PlannerRobustnessTest, FullyBlockedRobotHasNoTrajectory) {
  Planner planner{PlannerConfig{}};
  std::vector<double> r(512, 0.15);  // inside a tight ring
  SyntheticScan s(512);
  planner.UpdateScan(s.View(r), EgoState{}, 0.0);
  const PlanResult& res = planner.Plan({kPathThroughDoor});
  EXPECT_EQ(res.status, PlanStatus::kNoTrajectory);
  EXPECT_TRUE(res.trajectory_O.empty());
  EXPECT_TRUE(res.robot_in_contact);
}

TEST(PlannerRobustnessTest, ZeroSpeedAndRepeatedTimesAreFine) {
  Planner planner{PlannerConfig{}};
  const SyntheticScan s = DoorwayCorridor();
  const std::vector<double> r = s.Cast();
  for (int k = 0; k < 5; ++k) {
    planner.UpdateScan(s.View(r), EgoState{}, 0.0);  // same time every call
    ExpectFinite(planner.Plan({kPathThroughDoor}));
  }
  planner.UpdateScan(s.View(r), EgoState{}, -1.0);  // time going back restarts models
  EXPECT_EQ(planner.Plan({kPathThroughDoor}).status, PlanStatus::kFollowingGap);
}

TEST(PlannerTest, KeepsTheCurrentTrajectoryWhileItsGapStaysFeasible) {
  Planner planner{PlannerConfig{}};
  const SyntheticScan s = DoorwayCorridor();
  const std::vector<double> r = s.Cast();
  planner.UpdateScan(s.View(r), EgoState{}, 0.0);
  EXPECT_EQ(planner.Plan({kPathThroughDoor}).debug.selection, SwitchReason::kNoCurrent);
  planner.UpdateScan(s.View(r), EgoState{}, 0.04);
  const PlanResult& res = planner.Plan({kPathThroughDoor});
  EXPECT_EQ(res.debug.selection, SwitchReason::kKept);
}

// The robot in a corridor beside a 0.6 m door in its 0.4 m thick left wall (hospital_05): the
// door, seen from the side, gives only a stub of a pursuit that cannot out-score standing
// still, while the global path turns through the door's middle.
TEST(PlannerTest, StallRecoveryFollowsTheGlobalPathThroughASideDoor) {
  PlannerConfig config;
  Planner planner{config};
  SyntheticScan s(512);
  s.Segment({-6, 0.55}, {-0.91, 0.55}).Segment({-0.31, 0.55}, {8, 0.55});
  s.Segment({-6, 0.95}, {-0.91, 0.95}).Segment({-0.31, 0.95}, {8, 0.95});
  s.Segment({-0.91, 0.55}, {-0.91, 0.95}).Segment({-0.31, 0.55}, {-0.31, 0.95});
  s.Segment({-6, -0.65}, {8, -0.65}).Segment({-6, 3.5}, {8, 3.5});
  const std::vector<double> r = s.Cast();
  const std::vector<Eigen::Vector2d> path{{0, 0}, {-0.61, 0}, {-0.61, 0.75}, {-0.61, 3}};
  PlanStatus status = PlanStatus::kNoScan;
  double t = 0.0;
  for (; t < config.trajectory.stall_time - 1e-9; t += 0.2) {
    planner.UpdateScan(s.View(r), EgoState{}, t);
    status = planner.Plan({path}).status;
    ASSERT_EQ(status, PlanStatus::kStandStill) << "t = " << t;
  }
  planner.UpdateScan(s.View(r), EgoState{}, t);
  planner.Plan({path});  // stood still for stall_time (up to rounding)
  planner.UpdateScan(s.View(r), EgoState{}, t + 0.2);
  const PlanResult& res = planner.Plan({path});
  ASSERT_EQ(res.status, PlanStatus::kFollowingPath);
  ExpectFinite(res);
  // It runs along the path: first left in the corridor, then up through the door's middle,
  // at the recovery's speed.
  bool through = false;
  for (std::size_t i = 1; i < res.trajectory_R.size(); ++i) {
    const TrajectoryPose& a = res.trajectory_R[i - 1];
    const TrajectoryPose& b = res.trajectory_R[i];
    EXPECT_LE((b.p - a.p).norm(), config.trajectory.stall_speed * (b.time - a.time) + 1e-6);
    if (b.p.y() > 0.75) {
      through = true;
      EXPECT_NEAR(b.p.x(), -0.61, 0.1);
    }
  }
  EXPECT_TRUE(through);
}

// Arena's hospital start room: the robot just below a 1.3 m door in a 0.3 m thick wall (its
// faces at y = 0.14 and 0.44), a corridor beyond, and the global path turning east in it.
SyntheticScan ThickWallDoor() {
  SyntheticScan s(512);
  for (const double y : {0.14, 0.44}) s.Segment({-6, y}, {-0.73, y}).Segment({0.57, y}, {6, y});
  s.Segment({-0.73, 0.14}, {-0.73, 0.44}).Segment({0.57, 0.14}, {0.57, 0.44});
  s.Segment({-6, 1.64}, {6, 1.64}).Segment({-6, -3}, {6, -3});
  return s;
}

const std::vector<Eigen::Vector2d> kPathThroughThickDoor{{0, 0}, {0, 0.9}, {6, 0.9}};

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const double f = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + f * (b - a) - p).norm();
}

// The ray test alone sees the corridor east of the door past the post's corner at a grazing
// angle, so the local waypoint jumped behind the post (the robot then dithered in the doorway
// for minutes). With the sight line the waypoint stays where the robot could drive straight.
TEST(PlannerTest, LocalWaypointKeepsItsSightLineClearOfADoorPost) {
  const SyntheticScan s = ThickWallDoor();
  const std::vector<double> r = s.Cast();
  const Eigen::Vector2d corner{0.57, 0.44};
  PlannerConfig ray_only;
  ray_only.trajectory.sight_line_factor = 0.0;
  for (const PlannerConfig& config : {PlannerConfig{}, ray_only}) {
    Planner planner{config};
    planner.UpdateScan(s.View(r), EgoState{}, 0.0);
    const Eigen::Vector2d wp = planner.Plan({kPathThroughThickDoor}).local_waypoint_R;
    const double w = config.trajectory.sight_line_factor * config.robot.robot_radius;
    const double clearance = DistanceToSegment(corner, Eigen::Vector2d::Zero(), wp);
    // Through the door in both cases, on the path's corridor leg.
    EXPECT_NEAR(wp.y(), 0.9, 1e-9);
    if (w > 0.0) {
      EXPECT_GE(clearance, w - 0.01) << wp.transpose();
    } else {
      EXPECT_LT(clearance, 0.05) << wp.transpose();  // grazing the corner
    }
  }
}

TEST(PlannerTest, SightLineFactorIsValidated) {
  PlannerConfig config;
  config.trajectory.sight_line_factor = -0.5;
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("trajectory.sight_line_factor"), std::string::npos);
}

}  // namespace
}  // namespace dgap
