// SPDX-License-Identifier: MIT
// Distances to the nearest pedestrian at every physics step: the smallest centre and surface
// distances, and the time a pedestrian centre is within episode.personal_space.
#include <algorithm>
#include <limits>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"min_pedestrian_distance", "m", "smallest centre-to-centre distance robot ↔ pedestrian"},
    {"min_pedestrian_surface_distance", "m",
     "smallest centre distance − robot radius − that pedestrian's own radius (< 0: overlap)"},
    {"time_near_pedestrians", "s",
     "time with a pedestrian centre within episode.personal_space (1 m) of the robot centre"},
};

class PedestrianDistance final : public Metric {
 public:
  explicit PedestrianDistance(double personal_space) : personal_space_(personal_space) {}
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState& s) override {
    min_ = std::min(min_, s.nearest_pedestrian);
    min_surface_ = std::min(min_surface_, s.nearest_pedestrian_surface);
    if (s.nearest_pedestrian < personal_space_) near_ += s.dt;
  }
  void Write(nlohmann::json* record) const override {
    (*record)["min_pedestrian_distance"] = FiniteOrNull(min_);
    (*record)["min_pedestrian_surface_distance"] = FiniteOrNull(min_surface_);
    (*record)["time_near_pedestrians"] = near_;
  }

 private:
  double personal_space_;
  double min_{std::numeric_limits<double>::infinity()};
  double min_surface_{std::numeric_limits<double>::infinity()};
  double near_{0.0};
};

}  // namespace

std::unique_ptr<Metric> MakePedestrianDistance(double personal_space) {
  return std::make_unique<PedestrianDistance>(personal_space);
}

}  // namespace dgap::tools::metrics
