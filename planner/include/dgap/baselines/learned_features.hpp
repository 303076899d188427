// SPDX-License-Identifier: MIT
#pragma once

// The observation encoders of the learned baselines RLCA and trail (DRL-VO style), shared by the
// C++ controllers and, through the Python binding, by the trainers (python/train/), so the
// network sees the same numbers in training and in the benchmark. Layouts are in
// planner/weights/README.md. Inputs are plain robot-frame numbers (no simulator types).

#include <Eigen/Core>
#include <span>

namespace dgap::baselines {

/// RLCA (Long et al. 2018), scaled to our 512-beam 360° laser.
struct RlcaLayout {
  static constexpr int kBeams = 512;  ///< beams per scan [-]
  static constexpr int kFrames = 3;   ///< scans in the history, oldest first [-]
  static constexpr int kExtra = 5;    ///< goal (d/10, cos, sin) and velocity (v_x, v_y) [-]
  static constexpr int kSize = kFrames * kBeams + kExtra;
  static constexpr double kGoalScale = 10.0;  ///< goal distance clipped at and divided by [m]
};

/// trail (Xie & Dames 2023, DRL-VO), reduced: a 3 × 32 × 32 map (lidar min/mean map of the last
/// 8 scans over 32 sectors, tiled 2×; pedestrian v_x and v_y maps over 8 m × 8 m centred on the
/// robot, 0.25 m cells) and the sub-goal on the global path.
struct TrailLayout {
  static constexpr int kBeams = 512;
  static constexpr int kFrames = 8;      ///< scans in the history, oldest first [-]
  static constexpr int kSectors = 32;    ///< lidar sectors of kBeams / kSectors beams [-]
  static constexpr int kGrid = 32;       ///< map side [cells]
  static constexpr double kCell = 0.25;  ///< pedestrian map cell side [m]
  static constexpr int kMapSize = 3 * kGrid * kGrid;
  static constexpr int kSize = kMapSize + 2;  ///< map, then sub-goal / 2 (x, y) [-]
  static constexpr double kLookahead = 2.0;   ///< sub-goal distance along the global path [m]
};

/// Writes RLCA's input: kFrames scans (ranges [m], oldest first, each kBeams) as
/// r/range_max − 0.5, then min(d, 10)/10, cos and sin of the goal bearing, then the robot-frame
/// velocity divided by `max_speed`. `out` has RlcaLayout::kSize entries.
void EncodeRlca(std::span<const double> scans, double range_max, double goal_distance,
                double goal_bearing, const Eigen::Vector2d& v_R, double max_speed,
                std::span<float> out);

/// Writes trail's input: channel 0 the lidar map (rows 2f and 2f + 1 hold scan f's sector
/// minima and means as 2r/range_max − 1, f oldest first; the 16 rows are repeated to 32, as
/// DRL-VO tiles its 20 rows to 80), channels 1–2 the pedestrian v_x/2 and v_y/2 maps (cell [i][j]
/// holds the last pedestrian with i = ⌊(x + 4)/0.25⌋, j = ⌊(y + 4)/0.25⌋), then the sub-goal (x,
/// y)/2 in the robot frame. `pedestrians_R` is N × (x, y, v_x, v_y) in the robot frame. `out` has
/// TrailLayout::kSize entries.
void EncodeTrail(std::span<const double> scans, double range_max,
                 std::span<const double> pedestrians_R, const Eigen::Vector2d& subgoal_R,
                 std::span<float> out);

/// The pure-pursuit point `lookahead` metres along `path_W` from the point of the path closest
/// to `p_W` (the path's end when it is nearer); `p_W` itself for an empty path.
Eigen::Vector2d PathLookahead(std::span<const Eigen::Vector2d> path_W, const Eigen::Vector2d& p_W,
                              double lookahead);

}  // namespace dgap::baselines
