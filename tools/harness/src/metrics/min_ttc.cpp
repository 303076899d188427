// SPDX-License-Identifier: MIT
// min_ttc: the smallest time-to-collision over physics steps and pedestrians when both keep
// their current velocities: the first t ≥ 0 at which the discs (radii summed) touch; 0 while
// they overlap, metrics.ttc_cap when on no collision course (or later than the cap).
#include <algorithm>
#include <cmath>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"min_ttc", "s",
     "smallest time until robot and a pedestrian touch at constant velocities, capped at "
     "metrics.ttc_cap (10 s; no collision course reads as the cap)"},
};

/// Time until |d + w·t| = radius first, for relative position d and velocity w; `cap` when
/// it never happens within cap.
double TimeToContact(const Eigen::Vector2d& d, const Eigen::Vector2d& w, double radius,
                     double cap) {
  const double c = d.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double a = w.squaredNorm();
  const double b = 2.0 * d.dot(w);
  if (a == 0.0 || b >= 0.0) return cap;  // not closing
  const double discriminant = b * b - 4.0 * a * c;
  if (discriminant < 0.0) return cap;  // passes by
  return std::min(cap, (-b - std::sqrt(discriminant)) / (2.0 * a));
}

class MinTtc final : public Metric {
 public:
  explicit MinTtc(double cap) : cap_(cap), min_(cap) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState& s) override {
    for (const sim::PedestrianState& p : s.pedestrians) {
      min_ = std::min(min_, TimeToContact(p.p_W - s.robot->p_W, p.v_W - s.robot->v_W,
                                          s.robot_radius + p.radius, cap_));
    }
  }
  void Write(nlohmann::json* record) const override { (*record)["min_ttc"] = min_; }

 private:
  double cap_;
  double min_;
};

}  // namespace

std::unique_ptr<Metric> MakeMinTtc(const MetricsConfig& config) {
  return std::make_unique<MinTtc>(config.ttc_cap);
}

}  // namespace dgap::tools::metrics
