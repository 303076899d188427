// SPDX-License-Identifier: MIT
// spl: success weighted by path length (Anderson et al. 2018) against the A* global path.
#include <algorithm>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"spl", "-", "success · ℓ*/max(ℓ, ℓ*): ℓ the path length, ℓ* the A* global path's length"},
};

class Spl final : public Metric {
 public:
  std::span<const MetricField> fields() const override { return kFields; }
  void Begin(const StepState& s) override { last_ = s.robot->p_W; }
  void AfterStep(const StepState& s) override {
    length_ += (s.robot->p_W - last_).norm();
    last_ = s.robot->p_W;
  }
  void Finish(const EpisodeEnd& end) override {
    const double best = end.global_path_length;
    const double longer = std::max(length_, best);
    value_ = !end.success ? 0.0 : longer > 0.0 ? best / longer : 1.0;
  }
  void Write(nlohmann::json* record) const override { (*record)["spl"] = value_; }

 private:
  Eigen::Vector2d last_{0.0, 0.0};
  double length_{0.0};
  double value_{0.0};
};

}  // namespace

std::unique_ptr<Metric> MakeSpl() { return std::make_unique<Spl>(); }

}  // namespace dgap::tools::metrics
