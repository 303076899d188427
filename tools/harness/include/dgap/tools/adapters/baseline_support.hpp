// SPDX-License-Identifier: MIT
#pragma once

// Shared plumbing of the classical baseline controllers (MPC local planner, TEB): strict
// reading of one flat `planner:` section (config_section.hpp), scan → world points, per-status
// counters.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/baselines/solve_status.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/config_section.hpp"

namespace dgap::tools {

/// The fields of `config` as a JSON object.
template <class Config>
nlohmann::json FieldsToJson(const Config& config) {
  nlohmann::json j = nlohmann::json::object();
  VisitFields(config, [&](const char* key, const auto& value) { j[key] = value; });
  return j;
}

/// dgap::ScanToWorldPoints (dgap/types.hpp) on the simulator's scan taken at `robot`.
void ScanToWorldPoints(const sim::LaserScan& scan, const sim::RobotState& robot,
                       std::vector<Eigen::Vector2d>* points_W);

/// Appends without ever growing the buffer (statistics stop at capacity).
inline void PushSample(std::vector<double>* samples, double value) {
  if (samples->size() < samples->capacity()) samples->push_back(value);
}

/// Per-status solve counters, written as "<prefix>.<status>".
struct SolveStatusCounts {
  int counts[baselines::kNumSolveStatus]{};
  void Add(baselines::SolveStatus status) { ++counts[static_cast<int>(status)]; }
  void WriteTo(const std::string& prefix, std::map<std::string, int>* counters) const;
};

}  // namespace dgap::tools
