// SPDX-License-Identifier: MIT
// barn_score: the BARN Challenge's time score, success · OT / clip(AT, 2·OT, 8·OT), with the
// optimal time OT = (A* global path length) / (robot speed limit) and AT the time to goal.
#include <algorithm>

#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"barn_score", "-",
     "success · OT/clip(AT, 2·OT, 8·OT), OT = A* path length / max speed, AT = time to goal "
     "(0.125–0.5 on success, else 0)"},
};

class BarnScore final : public Metric {
 public:
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState&) override {}
  void Finish(const EpisodeEnd& end) override {
    const double optimal = end.max_speed > 0.0 ? end.global_path_length / end.max_speed : 0.0;
    if (!(optimal > 0.0)) {
      value_ = nullptr;
    } else {
      value_ =
          end.success ? optimal / std::clamp(end.time_to_goal, 2.0 * optimal, 8.0 * optimal) : 0.0;
    }
  }
  void Write(nlohmann::json* record) const override { (*record)["barn_score"] = value_; }

 private:
  nlohmann::json value_;
};

}  // namespace

std::unique_ptr<Metric> MakeBarnScore() { return std::make_unique<BarnScore>(); }

}  // namespace dgap::tools::metrics
