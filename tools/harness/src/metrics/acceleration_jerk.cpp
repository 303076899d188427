// SPDX-License-Identifier: MIT
// mean/max |a| and |jerk|: finite differences of the robot velocity at the recorded samples
// (sample_rate), a_k = (v_k − v_{k−1})/Δ, j_k = (v_k − 2v_{k−1} + v_{k−2})/Δ².
#include <algorithm>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"mean_acceleration", "m/s²", "mean |Δv/Δt| over the velocity samples at sample_rate"},
    {"max_acceleration", "m/s²", "largest |Δv/Δt| over the velocity samples at sample_rate"},
    {"mean_jerk", "m/s³", "mean |Δ²v/Δt²| over the velocity samples at sample_rate"},
    {"max_jerk", "m/s³", "largest |Δ²v/Δt²| over the velocity samples at sample_rate"},
};

class AccelerationJerk final : public Metric {
 public:
  explicit AccelerationJerk(double sample_rate) : dt_(1.0 / sample_rate) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void Begin(const StepState& s) override { Add(s.robot->v_W); }
  void AfterStep(const StepState& s) override {
    if (s.sample) Add(s.robot->v_W);
  }
  void Write(nlohmann::json* record) const override {
    (*record)["mean_acceleration"] = accel_count_ > 0 ? accel_sum_ / accel_count_ : 0.0;
    (*record)["max_acceleration"] = accel_max_;
    (*record)["mean_jerk"] = jerk_count_ > 0 ? jerk_sum_ / jerk_count_ : 0.0;
    (*record)["max_jerk"] = jerk_max_;
  }

 private:
  void Add(const Eigen::Vector2d& v) {
    if (samples_ >= 1) {
      const double a = (v - v1_).norm() / dt_;
      accel_sum_ += a;
      accel_max_ = std::max(accel_max_, a);
      ++accel_count_;
    }
    if (samples_ >= 2) {
      const double j = (v - 2.0 * v1_ + v2_).norm() / (dt_ * dt_);
      jerk_sum_ += j;
      jerk_max_ = std::max(jerk_max_, j);
      ++jerk_count_;
    }
    v2_ = v1_;
    v1_ = v;
    ++samples_;
  }

  double dt_;
  Eigen::Vector2d v1_{0.0, 0.0};  ///< previous sample
  Eigen::Vector2d v2_{0.0, 0.0};  ///< the one before
  int samples_{0};
  double accel_sum_{0.0}, accel_max_{0.0}, jerk_sum_{0.0}, jerk_max_{0.0};
  int accel_count_{0}, jerk_count_{0};
};

}  // namespace

std::unique_ptr<Metric> MakeAccelerationJerk(double sample_rate) {
  return std::make_unique<AccelerationJerk>(sample_rate);
}

}  // namespace dgap::tools::metrics
