// SPDX-License-Identifier: MIT
#pragma once

// The adapter between the simulator and the renderer: turns World state, the latest scan and the
// controller's planner debug output into plain render::FrameRecord values at a fixed rate of
// simulated time, and collects the robot and pedestrian tracks and the collisions of an episode
// for the summary picture. The recorder only reads the world, so an episode runs exactly the
// same with or without one attached. GL-free (dgap_scene): the PNG renderer and the HTML viewer
// both consume its frames.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <span>

#include "dgap/planner.hpp"
#include "dgap/render/frame_record.hpp"
#include "dgap/render/frame_sampler.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

/// A planar pose in the world frame: the robot frame R at one instant.
struct Pose2 {
  Eigen::Vector2d p_W{0.0, 0.0};  ///< origin [m]
  double yaw{0.0};                ///< heading, counter-clockwise from +x [rad]

  /// A point given in this frame, expressed in the world frame.
  Eigen::Vector2d ToWorld(const Eigen::Vector2d& p_R) const;
};

/// The static world as the renderer draws it: wall segments, occupancy grid and, as the extent,
/// the walls' bounding box plus 0.5 m within the map's extent (the whole extent without walls).
render::MapRecord MakeMapRecord(const sim::StaticMap& map);

/// Converts the planner's last result into the renderer's debug record in the world frame.
/// `X_WR` is the robot pose at plan.scan_time (the frame R of every *_R quantity); the followed
/// trajectory is taken from trajectory_O, since the world frame serves as the odometry frame.
/// Gaps are the simplified gaps; a gap is infeasible when inflation or the feasibility check
/// rejected it. Replaces the contents of `out`.
void MakePlannerDebugRecord(const dgap::PlanResult& plan, const Pose2& X_WR,
                            std::span<const Eigen::Vector2d> mpc_prediction_W,
                            render::PlannerDebugRecord* out);

/// Records one episode: a frame at every frame step of a render::FrameSampler (handed to a sink
/// as it is made, frames are not kept), the tracks at the same rate and every collision.
class EpisodeRecorder {
 public:
  /// Receives each frame with its consecutive index 0, 1, 2, …; may throw to abort the episode.
  using FrameSink = std::function<void(const render::FrameRecord& frame, std::int64_t index)>;

  /// Records frame 0 (the initial state, before the first physics step) from a World built
  /// exactly like the episode's, because RunEpisode's observer first runs after one step.
  /// @param frame_rate frames per simulated second [Hz], > 0
  /// @throws std::invalid_argument for a bad frame rate or episode config.
  EpisodeRecorder(const sim::StaticMap& map, const sim::Scenario& scenario,
                  const sim::SimConfig& sim_config, const EpisodeConfig& config, double frame_rate,
                  FrameSink sink);

  /// The observer to pass to RunEpisode; it reads `controller`'s planner debug output, so
  /// `controller` and this recorder must outlive the episode.
  StepObserver Observer(const Controller& controller);

  /// One physics step: remembers scan poses, detects collisions, records a frame when due.
  void Observe(const sim::World& world, const Observation& obs, const Controller& controller);

  /// Sets the summary's outcome once the episode is over.
  void Finish(const EpisodeResult& result);

  /// Tracks, collisions, start, goal and map of the episode so far (no frames).
  const render::EpisodeRecord& episode() const { return episode_; }
  /// Frames handed to the sink so far.
  std::int64_t frame_count() const { return frame_count_; }

 private:
  /// Robot poses of the recent scans: enough to cover the planning period several times.
  static constexpr int kScanPoseHistory = 32;
  struct ScanPose {
    double time{-1.0};  // [s]; negative: unused slot
    Pose2 X_WR;
  };

  void RememberScanPose(double time, const sim::RobotState& robot);
  const Pose2* FindScanPose(double time) const;
  void RecordFrame(const sim::World& world, const sim::LaserScan& scan, double scan_time,
                   const Controller* controller);

  sim::SimConfig sim_config_;
  EpisodeConfig config_;
  render::FrameSampler sampler_;
  FrameSink sink_;
  int scan_every_{1};                                    // physics steps per scan
  std::array<ScanPose, kScanPoseHistory> scan_poses_{};  // ring buffer by scan number
  int collisions_seen_{0};
  std::int64_t frame_count_{0};
  render::FrameRecord frame_;  // reused for every frame
  render::EpisodeRecord episode_;
};

}  // namespace dgap::tools
