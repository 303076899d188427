// SPDX-License-Identifier: MIT
// mean_curvature: Arena-Rosnav's Menger curvature, 4·area/(|p0p1|·|p1p2|·|p0p2|) of every
// triple of consecutive positions sampled at metrics.curvature_rate (its recorder's 2.5 Hz),
// 0 for a degenerate triple; normalised: times |p0p1| + |p1p2|.
#include <cmath>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"mean_curvature", "1/m",
     "mean Menger curvature 4A/(d01·d12·d02) of consecutive position triples at 2.5 Hz "
     "(metrics.curvature_rate), 0 when degenerate (Arena-Rosnav)"},
    {"mean_normalized_curvature", "-", "mean of curvature · (d01 + d12) over the same triples"},
};

class Curvature final : public Metric {
 public:
  explicit Curvature(double rate) : rate_(rate) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void Begin(const StepState& s) override {
    every_ = StepsIn(1.0 / rate_, s.dt);
    Add(s.robot->p_W);
  }
  void AfterStep(const StepState& s) override {
    if (++steps_ % every_ == 0) Add(s.robot->p_W);
  }
  void Write(nlohmann::json* record) const override {
    (*record)["mean_curvature"] = ShareOrNull(curvature_sum_, triples_);
    (*record)["mean_normalized_curvature"] = ShareOrNull(normalized_sum_, triples_);
  }

 private:
  void Add(const Eigen::Vector2d& p2) {
    if (points_ >= 2) {
      const Eigen::Vector2d a = p1_ - p0_;
      const Eigen::Vector2d b = p2 - p0_;
      const double area = 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
      const double d01 = a.norm();
      const double d12 = (p2 - p1_).norm();
      const double sides = d01 * d12 * b.norm();
      const double k = sides > 0.0 ? 4.0 * area / sides : 0.0;
      curvature_sum_ += k;
      normalized_sum_ += k * (d01 + d12);
      ++triples_;
    }
    p0_ = p1_;
    p1_ = p2;
    ++points_;
  }

  double rate_;
  int every_{1};
  long steps_{0};
  Eigen::Vector2d p0_{0.0, 0.0}, p1_{0.0, 0.0};
  int points_{0};
  double curvature_sum_{0.0}, normalized_sum_{0.0};
  double triples_{0.0};
};

}  // namespace

std::unique_ptr<Metric> MakeCurvature(const MetricsConfig& config) {
  return std::make_unique<Curvature>(config.curvature_rate);
}

}  // namespace dgap::tools::metrics
