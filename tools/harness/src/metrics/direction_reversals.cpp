// SPDX-License-Identifier: MIT
// direction_reversals: back-and-forth dithering, counted at the recorded samples.
#include <cmath>
#include <deque>
#include <numbers>
#include <utility>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr double kMovingSpeed = 0.2;  // below it a heading is noise [m/s]
constexpr double kReversalAngle = 2.0 * std::numbers::pi / 3.0;  // 120° [rad]
constexpr double kWindow = 1.0;                                  // [s]

constexpr MetricField kFields[] = {
    {"direction_reversals", "count",
     "recorded samples (robot faster than 0.2 m/s) whose velocity heading turned by more than "
     "120 degrees from one within the last 1 s"},
};

class DirectionReversals final : public Metric {
 public:
  std::span<const MetricField> fields() const override { return kFields; }
  void Begin(const StepState& s) override { AfterStep(s); }
  void AfterStep(const StepState& s) override {
    if (!s.sample) return;
    const Eigen::Vector2d& v = s.robot->v_W;
    if (v.norm() <= kMovingSpeed) return;
    const double heading = std::atan2(v.y(), v.x());
    while (!recent_.empty() && s.time - recent_.front().first > kWindow) recent_.pop_front();
    for (const auto& [time, earlier] : recent_) {
      if (std::abs(std::remainder(heading - earlier, 2.0 * std::numbers::pi)) > kReversalAngle) {
        ++reversals_;
        recent_.clear();  // one reversal, then the window starts afresh
        break;
      }
    }
    recent_.emplace_back(s.time, heading);
  }
  void Write(nlohmann::json* record) const override {
    (*record)["direction_reversals"] = reversals_;
  }

 private:
  std::deque<std::pair<double, double>> recent_;  // (time, heading) of the last kWindow
  int reversals_{0};
};

}  // namespace

std::unique_ptr<Metric> MakeDirectionReversals() { return std::make_unique<DirectionReversals>(); }

}  // namespace dgap::tools::metrics
