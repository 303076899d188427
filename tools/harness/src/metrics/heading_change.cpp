// SPDX-License-Identifier: MIT
// heading_change: cumulative |change| of the velocity's direction between consecutive
// recorded samples (sample_rate) at which the robot moves at least metrics.stall_speed (the
// direction of a standing robot is undefined), in rad and per metre travelled.
#include <cmath>
#include <numbers>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"heading_change", "rad",
     "Σ |Δ direction of the velocity| between consecutive samples both at speed ≥ "
     "stall_speed"},
    {"heading_change_per_metre", "rad/m", "heading_change / path_length"},
};

double Wrapped(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

class HeadingChange final : public Metric {
 public:
  explicit HeadingChange(double stall_speed) : stall_speed_(stall_speed) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void Begin(const StepState& s) override { Add(s.robot->v_W); }
  void AfterStep(const StepState& s) override {
    if (s.sample) Add(s.robot->v_W);
  }
  void Finish(const EpisodeEnd& end) override { length_ = end.path_length; }
  void Write(nlohmann::json* record) const override {
    (*record)["heading_change"] = total_;
    (*record)["heading_change_per_metre"] = ShareOrNull(total_, length_);
  }

 private:
  void Add(const Eigen::Vector2d& v) {
    const bool moving = v.norm() >= stall_speed_;
    const double heading = std::atan2(v.y(), v.x());
    if (moving && was_moving_) total_ += std::abs(Wrapped(heading - last_heading_));
    was_moving_ = moving;
    last_heading_ = heading;
  }

  double stall_speed_;
  double length_{0.0};
  double total_{0.0};
  double last_heading_{0.0};
  bool was_moving_{false};
};

}  // namespace

std::unique_ptr<Metric> MakeHeadingChange(const MetricsConfig& config) {
  return std::make_unique<HeadingChange>(config.stall_speed);
}

}  // namespace dgap::tools::metrics
