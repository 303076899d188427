// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/baseline_support.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <map>

#include "dgap/types.hpp"

namespace dgap::tools {

void ScanToWorldPoints(const sim::LaserScan& scan, const sim::RobotState& robot,
                       std::vector<Eigen::Vector2d>* points_W) {
  points_W->clear();
  const Eigen::Matrix2d R_WR = Eigen::Rotation2Dd(robot.yaw).toRotationMatrix();
  for (std::size_t i = 0; i < scan.ranges.size() && points_W->size() < points_W->capacity(); ++i) {
    const double r = scan.ranges[i];
    if (r < scan.range_min || !IsReturn(r, scan.range_max)) continue;
    const double bearing = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    points_W->push_back(robot.p_W +
                        R_WR * Eigen::Vector2d(r * std::cos(bearing), r * std::sin(bearing)));
  }
}

void SolveStatusCounts::WriteTo(const std::string& prefix,
                                std::map<std::string, int>* counters) const {
  for (int s = 0; s < baselines::kNumSolveStatus; ++s) {
    (*counters)[prefix + "." + std::string(ToString(static_cast<baselines::SolveStatus>(s)))] =
        counts[s];
  }
}

}  // namespace dgap::tools
