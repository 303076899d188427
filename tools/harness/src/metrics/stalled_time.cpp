// SPDX-License-Identifier: MIT
// stalled_time: time the robot moved slower than metrics.stall_speed.
#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"stalled_time", "s", "time with robot speed < metrics.stall_speed (0.05 m/s)"},
};

class StalledTime final : public Metric {
 public:
  explicit StalledTime(double stall_speed) : stall_speed_(stall_speed) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState& s) override {
    if (s.robot->v_W.norm() < stall_speed_) stalled_ += s.dt;
  }
  void Write(nlohmann::json* record) const override { (*record)["stalled_time"] = stalled_; }

 private:
  double stall_speed_;
  double stalled_{0.0};
};

}  // namespace

std::unique_ptr<Metric> MakeStalledTime(const MetricsConfig& config) {
  return std::make_unique<StalledTime>(config.stall_speed);
}

}  // namespace dgap::tools::metrics
