// SPDX-License-Identifier: MIT
// Plans once with the installed dgap::baselines: TEB on its Ceres backend (the one dependency
// private to that library), the goal 3 m ahead, one obstacle point beside the straight line.
#include <cstdio>
#include <string>
#include <vector>

#include "dgap/baselines/teb_planner.hpp"

int main() {
  dgap::baselines::TebConfig config;
  config.solver = "ceres";
  dgap::baselines::TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {3.0, 0.0}};
  const std::vector<Eigen::Vector2d> obstacles = {{1.5, 0.6}};
  dgap::baselines::TebInputs in;
  in.path = path;
  in.obstacles = obstacles;
  const dgap::baselines::TebResult& result = planner.Plan(in);
  std::printf("teb status %s, %zu poses\n", std::string(ToString(result.status)).c_str(),
              result.poses.size());
  return dgap::baselines::TebBandUsable(result.status) && result.poses.size() > 2 ? 0 : 1;
}
