// SPDX-License-Identifier: MIT
// Hall's proxemic zones of the nearest pedestrian, by surface distance (as HuNavSim): the
// share of the episode's time in the intimate, personal and social zones, and the entries
// into the personal zone (intimate included; rising edges, being inside at the start counts).
#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"intimate_share", "-",
     "share of time the nearest pedestrian's surface distance is < 0.45 m (metrics.intimate_zone)"},
    {"personal_share", "-", "share of time it is in [0.45, 1.2) m (metrics.personal_zone)"},
    {"social_share", "-", "share of time it is in [1.2, 3.6) m (metrics.social_zone)"},
    {"personal_intrusions", "count",
     "entries into surface distance < 1.2 m (rising edges; inside at the start counts)"},
};

class HallZones final : public Metric {
 public:
  explicit HallZones(const MetricsConfig& c)
      : intimate_(c.intimate_zone), personal_(c.personal_zone), social_(c.social_zone) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void Begin(const StepState& s) override { Enter(s.nearest_pedestrian_surface < personal_); }
  void AfterStep(const StepState& s) override {
    const double d = s.nearest_pedestrian_surface;
    time_ += s.dt;
    if (d < intimate_) {
      intimate_time_ += s.dt;
    } else if (d < personal_) {
      personal_time_ += s.dt;
    } else if (d < social_) {
      social_time_ += s.dt;
    }
    Enter(d < personal_);
  }
  void Write(nlohmann::json* record) const override {
    (*record)["intimate_share"] = ShareOrNull(intimate_time_, time_);
    (*record)["personal_share"] = ShareOrNull(personal_time_, time_);
    (*record)["social_share"] = ShareOrNull(social_time_, time_);
    (*record)["personal_intrusions"] = intrusions_;
  }

 private:
  void Enter(bool inside) {
    if (inside && !inside_) ++intrusions_;
    inside_ = inside;
  }

  double intimate_, personal_, social_;
  double time_{0.0}, intimate_time_{0.0}, personal_time_{0.0}, social_time_{0.0};
  bool inside_{false};
  int intrusions_{0};
};

}  // namespace

std::unique_ptr<Metric> MakeHallZones(const MetricsConfig& config) {
  return std::make_unique<HallZones>(config);
}

}  // namespace dgap::tools::metrics
