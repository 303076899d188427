// SPDX-License-Identifier: MIT
#pragma once

// The dynamic gap planner (spec §1–5): perception at the scan rate (UpdateScan: clean → detect
// → simplify → associate → EKF, for raw and simplified gaps), planning at its own rate (Plan:
// propagate → manipulate → feasibility → generate → score → select/keep). Plain inputs, no
// simulator types. All planning happens in R, the robot frame at the last scan; the selected
// trajectory is returned in R and in the odometry frame O, with absolute times. Steady clock
// reads only fill the debug timings and never influence a decision. After construction no call
// allocates on the heap.

#include <chrono>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/gap_estimator.hpp"
#include "dgap/gap_feasibility.hpp"
#include "dgap/gap_manipulator.hpp"
#include "dgap/gap_propagator.hpp"
#include "dgap/trajectory_scorer.hpp"
#include "dgap/trajectory_selector.hpp"
#include "dgap/types.hpp"

namespace dgap {

/// What UpdateScan made of the scan.
enum class ScanStatus {
  kOk,
  kRepaired,         ///< some ranges were NaN, ±Inf, negative or out of [range_min, range_max]
  kEmpty,            ///< no ranges: the planner has no scan until the next good one
  kInvalidGeometry,  ///< non-finite or non-positive increment, or non-finite range limits
  kTooManyBeams,     ///< more beams than scan.max_beams
  kInvalidEgo,       ///< non-finite ego state or time
};

/// What Plan produced.
enum class PlanStatus {
  kFollowingGap,   ///< a gap pursuit trajectory is followed
  kGoToGoal,       ///< a straight go-to-goal trajectory is followed
  kFollowingPath,  ///< stall recovery: the visible global path is followed
  kStandStill,     ///< standing still scored best; the trajectory holds the current position
  kNoTrajectory,   ///< every candidate collides; trajectory empty, use a fallback command
  kNoScan,         ///< no valid scan yet (or the last one was rejected)
  kNoGlobalPath,   ///< the global path is empty
};
/// Number of PlanStatus values, for per-status counters.
inline constexpr int kNumPlanStatus = 7;
static_assert(static_cast<int>(PlanStatus::kNoGlobalPath) + 1 == kNumPlanStatus);
/// "following_gap", "go_to_goal", …: the names used in result files.
std::string_view ToString(PlanStatus status);

struct PlanInputs {
  std::span<const Eigen::Vector2d> global_path_O;  ///< global path in the odometry frame [m]
};

/// Per-stage wall times of the last UpdateScan/Plan [s] (steady clock, debug only).
struct StageTimings {
  double clean{0.0}, detect{0.0}, simplify{0.0}, estimate{0.0};
  double propagate{0.0}, manipulate{0.0}, feasibility{0.0}, generate{0.0}, score{0.0}, select{0.0};
};

/// What planning did with one simplified gap.
struct GapPlan {
  GapLifespan life;
  bool converted{false};  ///< radial gap conversion applied
  ManipulatedGap manipulated;
  GapFeasibility feasibility;  ///< reject = why the gap yields no trajectory
};

/// One candidate trajectory.
struct Candidate {
  CandidateKind kind{CandidateKind::kStandStill};
  int gap{-1};  ///< index into simplified gaps, −1 for stand-still
  TrajectoryScore score;
  RejectReason reject{RejectReason::kNone};  ///< kCollision when the score is infinite
  std::vector<TrajectoryPose> poses_R;       ///< times relative to the scan
};

struct PlanDebug {
  std::span<const Gap> raw_gaps;         ///< with model ids and gap-only velocities
  std::span<const Gap> simplified_gaps;  ///< idem
  std::span<const GapPlan> gaps;         ///< one per simplified gap
  /// Predicted ends of simplified gap k at t = j·dt: predicted[k·predicted_stride + j].
  std::span<const PredictedGap> predicted;
  int predicted_stride{0};
  std::span<const Candidate> candidates;
  int selected_candidate{-1};  ///< best candidate this cycle (−1: none), even if not adopted
  SwitchReason selection{SwitchReason::kNoCurrent};
  int moving_returns{0};       ///< scan returns predicted to move
  int repaired_ranges{0};      ///< ranges of the last scan replaced while cleaning
  bool gaps_truncated{false};  ///< more gaps than detection.max_gaps (extra ones dropped)
  StageTimings timings;
};

struct PlanResult {
  PlanStatus status{PlanStatus::kNoScan};
  /// Followed trajectory in R (robot frame at scan_time) and O, absolute times [s].
  std::vector<TrajectoryPose> trajectory_R;
  std::vector<TrajectoryPose> trajectory_O;
  double scan_time{0.0};                       ///< time of the scan planned on [s]
  Eigen::Vector2d local_waypoint_R{0.0, 0.0};  ///< farthest visible global-path point [m]
  bool robot_in_contact{false};                ///< a return closer than robot_radius
  PlanDebug debug;
};

class Planner final {
 public:
  /// @throws std::invalid_argument listing every violation of `config` (see Validate).
  explicit Planner(const PlannerConfig& config);
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Perception for one scan taken at `time` [s], with the ego state at that time. A rejected
  /// scan (kEmpty, kInvalid*, kTooManyBeams) leaves the planner without a scan and restarts
  /// the gap models. Does not allocate.
  ScanStatus UpdateScan(const ScanView& scan, const EgoState& ego, double time);

  /// One planning cycle on the last accepted scan. The result stays valid until the next
  /// call of any non-const method. Does not allocate.
  const PlanResult& Plan(const PlanInputs& inputs);

  /// Forgets the scan, every gap model and the followed trajectory.
  void Reset();

  /// Returns of the last accepted scan that move with a tracked agent (robot frame at the
  /// scan's time, gap-only velocities); empty without a scan or for GapModel::kStatic. Valid
  /// until the next UpdateScan or Reset.
  std::span<const MovingReturn> moving_returns_R() const;

  const PlannerConfig& config() const { return config_; }

 private:
  void PlanGaps(const Eigen::Vector2d& goal_R, bool goal_visible);
  /// What makes a point visible: the ray to it, or also a clear sight line (the local
  /// waypoint's test, trajectory.sight_line_factor).
  enum class Sight { kRay, kSightLine };
  template <class Visit>
  void MarchVisiblePath(std::span<const Eigen::Vector2d> path_O, const Transform2& X_RO,
                        Sight sight, Visit&& visit) const;
  Eigen::Vector2d LocalWaypoint(std::span<const Eigen::Vector2d> path_O,
                                const Transform2& X_RO) const;
  bool Visible(const Eigen::Vector2d& p_R, Sight sight = Sight::kRay) const;
  /// Poses along the visible part of the global path from its closest point, at
  /// trajectory.stall_speed, every integrate_stept, ending at the local waypoint (at most the
  /// horizon).
  void GeneratePathFollowing(std::span<const Eigen::Vector2d> path_O, const Transform2& X_RO,
                             std::vector<TrajectoryPose>* out) const;
  /// Tracks since when stand-still has been selected; disarms the stall recovery once a gap or
  /// go-to-goal trajectory is selected (Plan arms it after trajectory.stall_time).
  void UpdateStall(CandidateKind selected);
  Candidate& NextCandidate(CandidateKind kind, int gap);
  /// The robot's speed limit in R: max_vel_x per axis of the odometry frame, or on the norm for
  /// a unicycle's look-ahead point (robot.max_vel_theta > 0).
  SpeedLimit RobotSpeedLimit() const;
  /// The lowest-cost usable candidate, or −1.
  int PickCandidate() const;
  void Emit(PlanStatus status);
  /// Points scan_.directions at the beam directions of its geometry (recomputed on a change).
  void UpdateDirections();

  PlannerConfig config_;
  // Perception state.
  std::vector<double> ranges_;  // cleaned ranges of the last scan
  // Beam directions of scans with this geometry, computed once (scan_.directions views them).
  std::vector<Eigen::Vector2d> directions_;
  double directions_angle_min_{0.0};
  double directions_increment_{0.0};
  ScanData scan_;
  bool has_scan_{false};
  double scan_time_{0.0};
  EgoState ego_;
  int repaired_{0};
  bool truncated_{false};
  std::vector<Gap> raw_gaps_, simplified_gaps_;
  GapEstimator raw_estimator_, simplified_estimator_;
  // Planning stages and buffers.
  TrajectoryScorer scorer_;
  TrajectorySelector selector_;
  std::vector<GapPlan> gap_plans_;
  std::vector<PredictedGap> predicted_;
  std::vector<Candidate> candidates_;  // fixed slots; num_candidates_ in use
  int num_candidates_{0};
  std::vector<GapId> feasible_ids_;
  double still_since_{-1.0};  // scan time stand-still was first selected, −1: moving
  bool stall_recovery_{false};
  StageTimings timings_;
  PlanResult result_;
};

}  // namespace dgap
