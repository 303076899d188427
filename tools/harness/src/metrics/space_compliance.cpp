// SPDX-License-Identifier: MIT
// space_compliance: the share of time a pedestrian centre is within metrics.compliance_distance
// of the robot centre (iGibson's PSC is 1 − this; lower is better).
#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"space_compliance", "-",
     "share of time a pedestrian centre is within 0.5 m (metrics.compliance_distance) of the "
     "robot centre (lower is better; iGibson's PSC = 1 − this)"},
};

class SpaceCompliance final : public Metric {
 public:
  explicit SpaceCompliance(double distance) : distance_(distance) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState& s) override {
    time_ += s.dt;
    if (s.nearest_pedestrian < distance_) inside_ += s.dt;
  }
  void Write(nlohmann::json* record) const override {
    (*record)["space_compliance"] = ShareOrNull(inside_, time_);
  }

 private:
  double distance_;
  double time_{0.0};
  double inside_{0.0};
};

}  // namespace

std::unique_ptr<Metric> MakeSpaceCompliance(const MetricsConfig& config) {
  return std::make_unique<SpaceCompliance>(config.compliance_distance);
}

}  // namespace dgap::tools::metrics
