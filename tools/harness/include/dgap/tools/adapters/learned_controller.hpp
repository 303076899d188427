// SPDX-License-Identifier: MIT
#pragma once

// The learned baselines RLCA and trail (DRL-VO style) behind the Controller interface: the last
// scans (kept at 10 Hz, the rate they were trained at), the goal or the sub-goal 2 m along the
// global path and, for trail, the ground-truth pedestrians (standing in for DRL-VO's tracker)
// are encoded as in training (dgap/baselines/learned_features.hpp); the network's mean command
// (v_x, v_y) in the robot frame, scaled to the speed limit, is applied with yaw fixed. Weights
// come from planner/weights/{rlca,trail}.json in the data folder. After construction no call
// allocates on the heap.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/baselines/learned_policies.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/planner_entry.hpp"

namespace dgap::tools {

enum class LearnedPolicy { kRlca, kTrail };
const char* ToString(LearnedPolicy policy);

/// A weights file: its header (JSON) and tensors, checked against the header (planner/weights/
/// README.md has the format).
struct WeightFile {
  std::string path;  ///< the JSON header's path
  nlohmann::json header;
  baselines::nn::TensorSet tensors;
};

/// Reads `json_path` and the data file it names; `architecture` must match its field.
/// @throws sim::InputError naming the file and the offending field (`tensors[3].shape`, ...).
WeightFile LoadWeightFile(const std::filesystem::path& json_path, const std::string& architecture);

/// The data folder's planner/weights/<name>.json.
std::filesystem::path DefaultWeightsPath(LearnedPolicy policy);

class LearnedController final : public Controller {
 public:
  /// `pedestrians`: how many the scenario has (buffer size). @throws sim::InputError when the
  /// weights do not fit the network (naming the file and the tensor).
  LearnedController(LearnedPolicy policy, const WeightFile& weights,
                    const sim::SimConfig& sim_config, std::size_t pedestrians);
  ~LearnedController() override;

  ControllerRates rates() const override { return {.scan = 10.0, .plan = 10.0, .control = 10.0}; }
  void OnScan(const Observation& obs) override;
  /// Encodes the observation and runs the network (timed by the episode loop as planner_time).
  PlanOutcome Plan(const Observation& obs) override;
  /// The command of the last Plan call, or of a forward pass on `obs` when none is pending.
  sim::VelocityCommand Control(const Observation& obs) override;
  void Report(EpisodeResult* result) const override;
  std::string_view name() const override { return ToString(policy_); }

  /// The network's input at the last Control call.
  std::span<const float> features() const { return features_; }

 private:
  Eigen::Vector2f Act(const Observation& obs);  // features_ and the network's mean, in [-1, 1]

  LearnedPolicy policy_;
  double range_max_;
  double max_speed_;
  int frames_;
  std::unique_ptr<baselines::RlcaPolicy> rlca_;
  std::unique_ptr<baselines::TrailPolicy> trail_;
  std::vector<double> scans_;        // frames_ × beams, oldest first
  std::vector<double> pedestrians_;  // N × (x, y, v_x, v_y) in R
  std::vector<float> features_;
  bool have_scan_{false};
  Eigen::Vector2f action_{Eigen::Vector2f::Zero()};  // the last Plan call's
  bool planned_{false};                              // action_ is for the next Control call
  int calls_{0};
  nlohmann::json config_;
};

/// The learned controller with the weights from the data folder. @throws sim::InputError.
std::unique_ptr<Controller> MakeLearnedController(LearnedPolicy policy,
                                                  const sim::Scenario& scenario,
                                                  const sim::SimConfig& sim_config);

/// The registry's entries for rlca and trail (they read no `planner:` section).
PlannerEntry RlcaPlannerEntry();
PlannerEntry TrailPlannerEntry();

}  // namespace dgap::tools
