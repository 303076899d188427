// SPDX-License-Identifier: MIT
// time_to_goal: when the robot centre first came within goal_radius of the goal.
#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"time_to_goal", "s", "simulated time until the robot centre is within goal_radius of the goal",
     MetricScope::kSuccessful},
};

class TimeToGoal final : public Metric {
 public:
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState&) override {}
  void Finish(const EpisodeEnd& end) override {
    value_ = end.reached_goal ? nlohmann::json(end.time_to_goal) : nlohmann::json(nullptr);
  }
  void Write(nlohmann::json* record) const override { (*record)["time_to_goal"] = value_; }

 private:
  nlohmann::json value_;
};

}  // namespace

std::unique_ptr<Metric> MakeTimeToGoal() { return std::make_unique<TimeToGoal>(); }

}  // namespace dgap::tools::metrics
