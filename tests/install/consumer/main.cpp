// SPDX-License-Identifier: MIT
// Plans once through a doorway-like gap with the installed dgap::planner and prints the status:
// a room wall 3 m ahead with a 2 m opening straight ahead, the goal 6 m beyond it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "dgap/planner.hpp"

int main() {
  constexpr int kBeams = 512;
  constexpr double kRangeMax = 5.0;
  const double increment = 2.0 * std::numbers::pi / kBeams;
  std::vector<double> ranges(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const double bearing = -std::numbers::pi + increment * i;
    const double ahead = std::cos(bearing);
    const double side = std::sin(bearing);
    const bool through_opening = ahead > 0.0 && std::abs(3.0 * side / ahead) < 1.0;
    ranges[i] = (ahead > 0.0 && !through_opening) ? std::min(kRangeMax, 3.0 / ahead) : kRangeMax;
  }
  dgap::Planner planner{dgap::PlannerConfig{}};
  const dgap::ScanView scan{-std::numbers::pi, increment, 0.0, kRangeMax, ranges};
  planner.UpdateScan(scan, dgap::EgoState{}, 0.0);
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {9.0, 0.0}};
  const dgap::PlanResult& result = planner.Plan(dgap::PlanInputs{path});
  const bool planned = !result.trajectory_R.empty();
  std::printf("status %d, %zu poses\n", static_cast<int>(result.status),
              result.trajectory_R.size());
  return planned ? 0 : 1;
}
