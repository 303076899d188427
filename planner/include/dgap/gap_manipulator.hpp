// SPDX-License-Identifier: MIT
#pragma once

// Gap manipulation (spec §4, notes §1.4–1.5 and §5.1): radial gap conversion, inflation of
// both sides by r_infl (rotating each bearing inward by asin(r_infl/ρ)), and the gap goal.

#include <Eigen/Core>

#include "dgap/config.hpp"
#include "dgap/types.hpp"

namespace dgap {

/// A gap prepared for planning, in the robot frame of the scan.
struct ManipulatedGap {
  Eigen::Vector2d p_left{0.0, 0.0}, p_right{0.0, 0.0};          ///< inflated ends [m]
  Eigen::Vector2d p_left_end{0.0, 0.0}, p_right_end{0.0, 0.0};  ///< the ends before inflation [m]
  Eigen::Vector2d v_left{0.0, 0.0}, v_right{0.0, 0.0};          ///< their velocities [m/s]
  Eigen::Vector2d p_goal{0.0, 0.0};                             ///< gap goal [m]
  Eigen::Vector2d v_goal{0.0, 0.0};                             ///< gap goal velocity [m/s]
  bool converted{false};  ///< radial gap conversion moved the far end (now static)
  RejectReason reject{RejectReason::kNone};  ///< kTooNarrow if inflation failed
};

/// Radial gap conversion (notes §1.4): rotates the far end about the near end by rgc_angle
/// into the opening and pulls it in to the nearest scan point of the swept sector. Leaves
/// swept gaps, and gaps whose near end is faster than rgc_max_pivot_speed, unchanged.
/// @return whether the gap was converted.
bool ConvertRadialGap(const PlannerConfig& config, const ScanData& scan, Gap* gap);

/// Inflation and gap goal. `waypoint_R` biases the goal of gaps at least π wide.
ManipulatedGap ManipulateGap(const PlannerConfig& config, const Gap& gap,
                             const Eigen::Vector2d& waypoint_R);

}  // namespace dgap
