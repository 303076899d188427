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
  void Finish(const EpisodeEnd& end) override {
    const double best = end.global_path_length;
    const double longer = std::max(end.path_length, best);
    value_ = !end.success ? 0.0 : longer > 0.0 ? best / longer : 1.0;
  }
  void Write(nlohmann::json* record) const override { (*record)["spl"] = value_; }

 private:
  double value_{0.0};
};

}  // namespace

std::unique_ptr<Metric> MakeSpl() { return std::make_unique<Spl>(); }

}  // namespace dgap::tools::metrics
