// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/baseline_support.hpp"

#include <map>

#include "dgap/types.hpp"

namespace dgap::tools {

void ScanToWorldPoints(const sim::LaserScan& scan, const sim::RobotState& robot,
                       std::vector<Eigen::Vector2d>* points_W) {
  const ScanView view{.angle_min = scan.angle_min,
                      .angle_increment = scan.angle_increment,
                      .range_min = scan.range_min,
                      .range_max = scan.range_max,
                      .ranges = scan.ranges};
  dgap::ScanToWorldPoints(view, robot.p_W, robot.yaw, points_W);
}

void SolveStatusCounts::WriteTo(const std::string& prefix,
                                std::map<std::string, int>* counters) const {
  for (int s = 0; s < baselines::kNumSolveStatus; ++s) {
    (*counters)[prefix + "." + std::string(ToString(static_cast<baselines::SolveStatus>(s)))] =
        counts[s];
  }
}

}  // namespace dgap::tools
