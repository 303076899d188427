// SPDX-License-Identifier: MIT
#pragma once

// Plain data the renderer reads: one FrameRecord per drawn instant, one MapRecord for the static
// world, one EpisodeRecord for the summary picture. Producers (sim, planner, tools) fill these;
// the renderer never sees Box2D or planner types. World frame W: x right, y up, metres, radians
// counter-clockwise from +x. Nothing here is interpreted physically; it is only drawn.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dgap::render {

/// A point or vector in the world frame [m] (or [m/s] for velocities).
using Point2 = Eigen::Vector2d;
/// An open polyline in the world frame [m].
using Polyline = std::vector<Point2>;

/// The robot at the frame's instant.
struct RobotState {
  Point2 p_W{0.0, 0.0};  ///< centre position [m]
  double heading{0.0};   ///< yaw, counter-clockwise from +x [rad]
  double radius{0.2};    ///< body radius [m]
  Point2 v_W{0.0, 0.0};  ///< velocity [m/s]
};

/// A pedestrian's current behaviour, where the simulator has one.
enum class PedestrianGait : std::uint8_t { kWalking, kRunning };

/// One pedestrian at the frame's instant.
struct PedestrianState {
  int id{0};                                      ///< stable id across frames (matches tracks)
  Point2 p_W{0.0, 0.0};                           ///< centre position [m]
  Point2 v_W{0.0, 0.0};                           ///< velocity [m/s]
  double radius{0.3};                             ///< body radius [m]
  PedestrianGait gait{PedestrianGait::kWalking};  ///< shown by the viewer
};

/// Whether a laser ray hit something within range.
enum class LaserHit : std::uint8_t { kHit, kNoHit };

/// One laser return: the ray's end point in the world frame.
struct LaserReturn {
  Point2 p_W{0.0, 0.0};          ///< hit point, or the ray end at max range for kNoHit [m]
  LaserHit hit{LaserHit::kHit};  ///< kNoHit returns are drawn fainter
};

/// A gap's two side points at one instant (world frame).
struct GapSides {
  Point2 left_W{0.0, 0.0};   ///< left gap point [m] (counter-clockwise end seen from the robot)
  Point2 right_W{0.0, 0.0};  ///< right gap point [m] (clockwise end seen from the robot)
};

/// Whether the planner judged a gap passable.
enum class GapFeasibility : std::uint8_t { kFeasible, kInfeasible };

/// One detected gap, as the planner's debug record describes it.
struct GapRecord {
  GapSides sides;     ///< current side points
  std::string label;  ///< e.g. "radial", "swept"
  GapFeasibility feasibility{
      GapFeasibility::kFeasible};    ///< infeasible gaps are drawn red and crossed
  std::vector<GapSides> propagated;  ///< predicted future sides, nearest first; drawn fading out
};

/// Whether a candidate trajectory survived scoring.
enum class CandidateStatus : std::uint8_t { kKept, kRejected };

/// One candidate trajectory of the planner.
struct CandidateTrajectory {
  Polyline path_W;                                 ///< positions along the trajectory [m]
  CandidateStatus status{CandidateStatus::kKept};  ///< rejected candidates are drawn greyed
};

/// Optional planner debug output for one frame.
struct PlannerDebugRecord {
  std::vector<GapRecord> gaps;                  ///< detected gaps
  std::vector<CandidateTrajectory> candidates;  ///< drawn dashed
  Polyline selected_W;                          ///< chosen trajectory, drawn bold (may be empty)
  Polyline mpc_prediction_W;                    ///< MPC predicted positions (may be empty)
};

/// Everything drawn for one instant. Strings and vectors are read only during DrawFrame.
struct FrameRecord {
  double time{0.0};                          ///< simulated time [s]
  RobotState robot;                          ///< robot state
  std::vector<PedestrianState> pedestrians;  ///< every pedestrian
  std::vector<LaserReturn> laser;            ///< laser returns (may be empty)
  Polyline global_path_W;                    ///< global plan (may be empty)
  Point2 goal_W{0.0, 0.0};                   ///< navigation goal [m]
  double goal_radius{0.3};                   ///< goal tolerance circle [m]
  double speed{0.0};                         ///< robot speed shown in the status line [m/s]
  std::string status;                        ///< free status text, e.g. "running", "collision"
  bool has_planner_debug{false};             ///< whether `planner` holds data to draw
  PlannerDebugRecord planner;                ///< planner debug part (see has_planner_debug)
};

/// Optional occupancy raster of the static map. Row 0 is the bottom row (y = origin.y).
struct OccupancyRecord {
  double resolution{0.05};          ///< cell edge [m]
  Point2 origin{0.0, 0.0};          ///< world position of the lower-left corner of cell (0,0) [m]
  int width{0};                     ///< cells along x
  int height{0};                    ///< cells along y
  std::vector<std::uint8_t> cells;  ///< width*height, row-major from the bottom; != 0 occupied
};

/// A straight wall edge [m].
struct WallSegment {
  Point2 a_W{0.0, 0.0};  ///< one end [m]
  Point2 b_W{0.0, 0.0};  ///< other end [m]
};

/// The static world, drawn once per Renderer and cached.
struct MapRecord {
  Point2 min_W{0.0, 0.0};          ///< lower-left corner of the extent to show [m]
  Point2 max_W{10.0, 10.0};        ///< upper-right corner of the extent to show [m]
  std::vector<WallSegment> walls;  ///< wall edges
  OccupancyRecord occupancy;       ///< drawn when occupancy.width * height > 0
};

/// One sample of a moving body's track.
struct TrackPoint {
  double time{0.0};      ///< simulated time [s]
  Point2 p_W{0.0, 0.0};  ///< position [m]
};

/// The track of one body over the episode, in time order.
struct Track {
  int id{0};                       ///< pedestrian id (unused for the robot)
  std::vector<TrackPoint> points;  ///< samples in increasing time
};

/// A collision event for the summary.
struct CollisionRecord {
  double time{0.0};      ///< simulated time [s]
  Point2 p_W{0.0, 0.0};  ///< where the robot was [m]
};

/// A whole episode for the summary picture (frames are optional; tracks are what is drawn).
struct EpisodeRecord {
  MapRecord map;                            ///< static world
  std::vector<FrameRecord> frames;          ///< recorded frames (may be empty)
  Track robot_track;                        ///< robot path, coloured by time in the summary
  std::vector<Track> pedestrian_tracks;     ///< pedestrian paths, drawn thin and faded
  std::vector<CollisionRecord> collisions;  ///< marked with red crosses
  Point2 start_W{0.0, 0.0};                 ///< robot start [m]
  Point2 goal_W{0.0, 0.0};                  ///< goal [m]
  double goal_radius{0.3};                  ///< goal tolerance circle [m]
  std::string outcome;                      ///< e.g. "success", "collision", "timeout"
};

/// Appends the robot and pedestrian positions of `frame` to the tracks of `episode`, creating a
/// pedestrian track the first time an id appears. Tracks stay in id order of first appearance.
void AppendToTracks(const FrameRecord& frame, EpisodeRecord* episode);

}  // namespace dgap::render
