// SPDX-License-Identifier: MIT
// Wall clearance: the robot's surface distance to the nearest wall, its minimum over physics
// steps and its mean over the recorded samples. A nearest-wall query far from every wall visits
// many buckets, so the minimum is kept with few queries: the distance changes by at most the
// distance moved (it is 1-Lipschitz), so a step needs a query only when the last queried
// distance minus the motion since could undercut the minimum by more than 1 % of it (the
// reported minimum is within 1 % of the centre-to-wall distance, exact to millimetres near a
// wall, where it matters and queries are cheap).
#include <algorithm>
#include <limits>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"min_wall_clearance", "m",
     "smallest distance robot centre → nearest wall − robot radius (to 1 % of the distance)"},
    {"mean_wall_clearance", "m", "mean of the same clearance over the samples at sample_rate"},
};

class WallClearance final : public Metric {
 public:
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState& s) override {
    const Eigen::Vector2d& p = s.robot->p_W;
    const double bound = queried_ - (p - queried_at_).norm();
    if (s.sample || bound < (1.0 - kTolerance) * min_) Query(s, p);
    if (s.sample) {
      sum_ += queried_ - s.robot_radius;
      ++samples_;
    }
  }
  void Write(nlohmann::json* record) const override {
    (*record)["min_wall_clearance"] = FiniteOrNull(min_ - radius_);
    (*record)["mean_wall_clearance"] = samples_ > 0 ? FiniteOrNull(sum_ / samples_) : nullptr;
  }

 private:
  void Query(const StepState& s, const Eigen::Vector2d& p) {
    queried_ = s.map->WallDistance(p);
    queried_at_ = p;
    min_ = std::min(min_, queried_);
    radius_ = s.robot_radius;
  }

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kTolerance = 0.01;  ///< relative, of the minimum centre distance
  double queried_{-kInf};                     ///< the last exact distance (centre to wall) [m]
  Eigen::Vector2d queried_at_{0.0, 0.0};
  double min_{kInf};  ///< smallest centre distance so far [m]
  double radius_{0.0};
  double sum_{0.0};
  int samples_{0};
};

}  // namespace

std::unique_ptr<Metric> MakeWallClearance() { return std::make_unique<WallClearance>(); }

}  // namespace dgap::tools::metrics
