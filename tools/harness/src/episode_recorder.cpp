// SPDX-License-Identifier: MIT
#include "dgap/tools/episode_recorder.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "dgap/sim/global_path.hpp"
#include "dgap/types.hpp"

namespace dgap::tools {

namespace {

/// Propagated gap sides drawn per gap: a few instants spread over the horizon, not every step.
constexpr int kPropagatedShown = 3;
/// Free border around the walls' bounding box in the drawn extent [m].
constexpr double kWallFramePadding = 0.5;

const char* PlanStatusName(dgap::PlanStatus status) {
  switch (status) {
    case dgap::PlanStatus::kFollowingGap:
      return "following gap";
    case dgap::PlanStatus::kGoToGoal:
      return "go to goal";
    case dgap::PlanStatus::kFollowingPath:
      return "following path";
    case dgap::PlanStatus::kStandStill:
      return "stand still";
    case dgap::PlanStatus::kNoTrajectory:
      return "no trajectory";
    case dgap::PlanStatus::kNoScan:
      return "no scan";
    case dgap::PlanStatus::kNoGlobalPath:
      return "no global path";
  }
  return "unknown";
}

Pose2 PoseOf(const sim::RobotState& robot) { return {robot.p_W, robot.yaw}; }

render::GapSides SidesToWorld(const Pose2& X_WR, const Eigen::Vector2d& left_R,
                              const Eigen::Vector2d& right_R) {
  return {X_WR.ToWorld(left_R), X_WR.ToWorld(right_R)};
}

dgap::RejectReason GapReject(const dgap::GapPlan& plan) {
  return plan.manipulated.reject != dgap::RejectReason::kNone ? plan.manipulated.reject
                                                              : plan.feasibility.reject;
}

/// A short word for the frame label of a rejected gap.
const char* RejectWord(dgap::RejectReason reason) {
  switch (reason) {
    case dgap::RejectReason::kNone:
      return "";
    case dgap::RejectReason::kTooNarrow:
      return " narrow";
    case dgap::RejectReason::kKinematicallyInfeasible:
      return " no intercept";
    case dgap::RejectReason::kClosesBeforeIntercept:
      return " closes";
    case dgap::RejectReason::kEndsInTheWay:
      return " end in way";
    case dgap::RejectReason::kCollision:
      return " collision";
  }
  return "";
}

}  // namespace

Eigen::Vector2d Pose2::ToWorld(const Eigen::Vector2d& p_R) const {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return p_W + Eigen::Vector2d(c * p_R.x() - s * p_R.y(), s * p_R.x() + c * p_R.y());
}

render::MapRecord MakeMapRecord(const sim::StaticMap& map) {
  render::MapRecord record;
  record.walls.reserve(map.walls.size());
  Eigen::Vector2d lo = map.max;
  Eigen::Vector2d hi = map.min;
  for (const sim::Segment& wall : map.walls) {
    record.walls.push_back({wall.a, wall.b});
    lo = lo.cwiseMin(wall.a).cwiseMin(wall.b);
    hi = hi.cwiseMax(wall.a).cwiseMax(wall.b);
  }
  // Show what is built: a ROS map's image is often mostly unknown space around the building.
  const bool framed = !map.walls.empty() && (hi - lo).minCoeff() > 0.0;
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(kWallFramePadding);
  record.min_W = framed ? (lo - pad).cwiseMax(map.min) : map.min;
  record.max_W = framed ? (hi + pad).cwiseMin(map.max) : map.max;
  record.occupancy.resolution = map.grid.resolution;
  record.occupancy.origin = map.grid.origin;
  record.occupancy.width = map.grid.width;
  record.occupancy.height = map.grid.height;
  record.occupancy.cells = map.grid.cells;
  return record;
}

void MakePlannerDebugRecord(const dgap::PlanResult& plan, const Pose2& X_WR,
                            std::span<const Eigen::Vector2d> mpc_prediction_W,
                            render::PlannerDebugRecord* out) {
  const dgap::PlanDebug& debug = plan.debug;
  out->gaps.clear();
  const std::size_t stride = debug.predicted_stride > 0 ? debug.predicted_stride : 0;
  for (std::size_t k = 0; k < debug.simplified_gaps.size(); ++k) {
    const dgap::Gap& gap = debug.simplified_gaps[k];
    render::GapRecord& record = out->gaps.emplace_back();
    record.sides = SidesToWorld(X_WR, gap.left.p_R, gap.right.p_R);
    const dgap::RejectReason reject =
        k < debug.gaps.size() ? GapReject(debug.gaps[k]) : dgap::RejectReason::kNone;
    const bool infeasible = reject != dgap::RejectReason::kNone;
    record.label = std::string(gap.radial ? "radial" : "swept") + RejectWord(reject);
    record.feasibility =
        infeasible ? render::GapFeasibility::kInfeasible : render::GapFeasibility::kFeasible;
    // predicted[k·stride + 0] is the present; show a few later instants, nearest first.
    if (stride > 1 && (k + 1) * stride <= debug.predicted.size()) {
      for (int m = 1; m <= kPropagatedShown; ++m) {
        const std::size_t j = std::max<std::size_t>(1, (stride - 1) * m / kPropagatedShown);
        const dgap::PredictedGap& p = debug.predicted[k * stride + j];
        record.propagated.push_back(SidesToWorld(X_WR, p.p_left, p.p_right));
      }
    }
  }
  out->candidates.clear();
  for (const dgap::Candidate& candidate : debug.candidates) {
    render::CandidateTrajectory& record = out->candidates.emplace_back();
    record.status = candidate.reject == dgap::RejectReason::kNone
                        ? render::CandidateStatus::kKept
                        : render::CandidateStatus::kRejected;
    record.path_W.reserve(candidate.poses_R.size());
    for (const dgap::TrajectoryPose& pose : candidate.poses_R) {
      record.path_W.push_back(X_WR.ToWorld(pose.p));
    }
  }
  out->selected_W.clear();
  for (const dgap::TrajectoryPose& pose : plan.trajectory_O) out->selected_W.push_back(pose.p);
  out->mpc_prediction_W.assign(mpc_prediction_W.begin(), mpc_prediction_W.end());
}

EpisodeRecorder::EpisodeRecorder(const sim::StaticMap& map, const sim::Scenario& scenario,
                                 const sim::SimConfig& sim_config, const EpisodeConfig& config,
                                 double frame_rate, FrameSink sink)
    : sim_config_(sim_config),
      config_(config),
      sampler_(frame_rate, sim_config.physics_dt),
      sink_(std::move(sink)) {
  episode_.map = MakeMapRecord(map);
  episode_.start_W = scenario.start;
  episode_.goal_W = scenario.goal;
  episode_.goal_radius = config.goal_radius;
  frame_.goal_W = scenario.goal;
  frame_.goal_radius = config.goal_radius;
  frame_.robot.radius = sim_config.robot.radius;
  // The same A* call RunEpisode makes (deterministic), so frame 0 shows the path too.
  frame_.global_path_W =
      sim::PlanGlobalPath(map, scenario.start, scenario.goal, sim_config.robot.radius);

  sim::World initial(map, scenario, sim_config);
  sim::LaserScan scan;
  initial.Scan(&scan);
  RememberScanPose(0.0, initial.robot());
  RecordFrame(initial, scan, 0.0, nullptr);
}

StepObserver EpisodeRecorder::Observer(const Controller& controller) {
  const double scan_rate = controller.rates().scan;
  if (!(scan_rate > 0.0)) throw std::invalid_argument("scan_rate must be > 0 [Hz]");
  scan_every_ =
      std::max(1, static_cast<int>(std::lround(1.0 / (scan_rate * sim_config_.physics_dt))));
  return [this, &controller](const sim::World& world, const Observation& obs) {
    Observe(world, obs, controller);
  };
}

void EpisodeRecorder::Observe(const sim::World& world, const Observation& obs,
                              const Controller& controller) {
  const std::int64_t step = world.step_count();
  if (world.collision_count() > collisions_seen_) {
    collisions_seen_ = world.collision_count();
    episode_.collisions.push_back({world.time(), world.robot().p_W});
  }
  // RunEpisode scans at the start of step `step` when step % scan_every == 0, from the state
  // this call sees; the scan in `obs` was taken at the last such step before this one.
  if (step % scan_every_ == 0) RememberScanPose(world.time(), world.robot());
  if (!sampler_.IsFrameStep(step)) return;
  assert(obs.scan != nullptr);
  const std::int64_t scan_step = (step - 1) / scan_every_ * scan_every_;
  RecordFrame(world, *obs.scan, static_cast<double>(scan_step) * sim_config_.physics_dt,
              &controller);
}

void EpisodeRecorder::Finish(const EpisodeResult& result) {
  episode_.outcome = ToString(result.outcome);
}

void EpisodeRecorder::RememberScanPose(double time, const sim::RobotState& robot) {
  const auto slot = static_cast<std::size_t>(
      std::llround(time / (scan_every_ * sim_config_.physics_dt)) % kScanPoseHistory);
  scan_poses_[slot] = {time, PoseOf(robot)};
}

const Pose2* EpisodeRecorder::FindScanPose(double time) const {
  const double tolerance = 0.5 * sim_config_.physics_dt;
  for (const ScanPose& entry : scan_poses_) {
    if (entry.time >= 0.0 && std::abs(entry.time - time) < tolerance) return &entry.X_WR;
  }
  return nullptr;
}

void EpisodeRecorder::RecordFrame(const sim::World& world, const sim::LaserScan& scan,
                                  double scan_time, const Controller* controller) {
  const sim::RobotState& robot = world.robot();
  const double ped_radius = sim_config_.pedestrians.radius;
  frame_.time = world.time();
  frame_.robot.p_W = robot.p_W;
  frame_.robot.heading = robot.yaw;
  frame_.robot.v_W = robot.v_W;
  frame_.speed = robot.v_W.norm();

  frame_.pedestrians.clear();
  const std::span<const sim::PedestrianState> peds = world.pedestrians();
  for (std::size_t i = 0; i < peds.size(); ++i) {
    frame_.pedestrians.push_back(
        {static_cast<int>(i), peds[i].p_W, peds[i].v_W, ped_radius,
         peds[i].running ? render::PedestrianGait::kRunning : render::PedestrianGait::kWalking});
  }

  frame_.laser.clear();
  if (const Pose2* X_WS = FindScanPose(scan_time)) {
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double r = scan.ranges[i];
      const double bearing = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      const Eigen::Vector2d p_S = r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
      frame_.laser.push_back({X_WS->ToWorld(p_S), IsReturn(r, scan.range_max)
                                                      ? render::LaserHit::kHit
                                                      : render::LaserHit::kNoHit});
    }
  }

  const dgap::PlanResult* plan = controller != nullptr ? controller->last_plan() : nullptr;
  const Pose2* X_WR = plan != nullptr ? FindScanPose(plan->scan_time) : nullptr;
  frame_.has_planner_debug = X_WR != nullptr;
  if (frame_.has_planner_debug) {
    MakePlannerDebugRecord(*plan, *X_WR, controller->mpc_prediction_W(), &frame_.planner);
  } else if (controller != nullptr && !controller->mpc_prediction_W().empty()) {
    frame_.has_planner_debug = true;
    frame_.planner = {};
    const auto mpc = controller->mpc_prediction_W();
    frame_.planner.mpc_prediction_W.assign(mpc.begin(), mpc.end());
  }

  // Planner status when there is a planner, else the controller's name ("path").
  const std::string_view status = controller == nullptr ? std::string_view("start")
                                  : plan != nullptr     ? PlanStatusName(plan->status)
                                                        : controller->name();
  char text[96];
  std::snprintf(text, sizeof text, "%.*s   collisions = %d", static_cast<int>(status.size()),
                status.data(), world.collision_count());
  frame_.status = text;

  render::AppendToTracks(frame_, &episode_);
  sink_(frame_, frame_count_);
  ++frame_count_;
}

}  // namespace dgap::tools
