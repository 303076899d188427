// SPDX-License-Identifier: MIT
// path_length and mean_speed: the robot's travelled distance (EpisodeEnd::path_length, summed
// over physics steps by the episode loop).
#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"path_length", "m", "distance the robot centre travelled (sum over physics steps)",
     MetricScope::kSuccessful},
    {"mean_speed", "m/s", "path_length / duration"},
};

class PathLength final : public Metric {
 public:
  std::span<const MetricField> fields() const override { return kFields; }
  void Finish(const EpisodeEnd& end) override {
    length_ = end.path_length;
    duration_ = end.duration;
  }
  void Write(nlohmann::json* record) const override {
    (*record)["path_length"] = length_;
    (*record)["mean_speed"] = duration_ > 0.0 ? length_ / duration_ : 0.0;
  }

 private:
  double length_{0.0};
  double duration_{0.0};
};

}  // namespace

std::unique_ptr<Metric> MakePathLength() { return std::make_unique<PathLength>(); }

}  // namespace dgap::tools::metrics
