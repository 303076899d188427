// SPDX-License-Identifier: MIT
// progress_failures: the back-to-back windows of metrics.progress_window from the start in
// which the goal came less than metrics.progress_distance closer (complete windows only).
#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"progress_failures", "count",
     "back-to-back 5 s windows (metrics.progress_window) in which the distance to the goal "
     "shrank by < 0.1 m (metrics.progress_distance)"},
};

class ProgressFailures final : public Metric {
 public:
  ProgressFailures(double window, double distance) : window_(window), distance_(distance) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void Begin(const StepState& s) override {
    window_steps_ = StepsIn(window_, s.dt);
    start_distance_ = (s.goal - s.robot->p_W).norm();
  }
  void AfterStep(const StepState& s) override {
    if (++steps_ < window_steps_) return;
    const double now = (s.goal - s.robot->p_W).norm();
    if (start_distance_ - now < distance_) ++failures_;
    start_distance_ = now;
    steps_ = 0;
  }
  void Write(nlohmann::json* record) const override { (*record)["progress_failures"] = failures_; }

 private:
  double window_;
  double distance_;
  int window_steps_{1};
  int steps_{0};
  double start_distance_{0.0};
  int failures_{0};
};

}  // namespace

std::unique_ptr<Metric> MakeProgressFailures(const MetricsConfig& config) {
  return std::make_unique<ProgressFailures>(config.progress_window, config.progress_distance);
}

}  // namespace dgap::tools::metrics
