// SPDX-License-Identifier: MIT
// The list of metrics, in the order records, tables and docs show them.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "metric_factories.hpp"

namespace dgap::tools {

namespace metrics {

int StepsIn(double period, double dt) {
  return std::max(1, static_cast<int>(std::lround(period / dt)));
}

nlohmann::json ShareOrNull(double value, double total) {
  return total > 0.0 ? nlohmann::json(value / total) : nlohmann::json(nullptr);
}

}  // namespace metrics

double NearestSurfaceDistance(const Eigen::Vector2d& robot, double robot_radius,
                              std::span<const sim::PedestrianState> pedestrians) {
  double best = std::numeric_limits<double>::infinity();
  for (const sim::PedestrianState& p : pedestrians) {
    // The square root only where it can lower the minimum: |d| < best + both radii.
    const double reach = best + robot_radius + p.radius;
    const double d2 = (p.p_W - robot).squaredNorm();
    if (d2 < reach * reach) best = std::min(best, std::sqrt(d2) - robot_radius - p.radius);
  }
  return best;
}

nlohmann::json FiniteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

Violations Validate(const MetricsConfig& c, double physics_dt) {
  Violations v;
  VisitFields(c, [&v](const char* key, double value) {
    Require(std::isfinite(value) && value > 0.0, key, "must be > 0", value, &v);
  });
  if (physics_dt > 0.0 && c.curvature_rate > 0.0) {
    CheckRate("curvature_rate", c.curvature_rate, physics_dt, &v);
  }
  if (c.progress_window > 0.0 && physics_dt > 0.0) {
    Require(StepsPerPeriod(1.0 / c.progress_window, physics_dt) > 0, "progress_window",
            "must be a whole number of physics steps of " + ValueText(physics_dt) + " s",
            c.progress_window, &v);
  }
  Require(c.intimate_zone < c.personal_zone && c.personal_zone < c.social_zone, "personal_zone",
          "the zones must grow: intimate_zone < personal_zone < social_zone", c.personal_zone, &v);
  return v;
}

std::vector<std::unique_ptr<Metric>> MakeMetrics(const EpisodeConfig& config) {
  using namespace metrics;
  const MetricsConfig& m = config.metrics;
  std::vector<std::unique_ptr<Metric>> list;
  list.push_back(MakeTimeToGoal());
  list.push_back(MakePathLength());
  list.push_back(MakeSpl());
  list.push_back(MakeBarnScore());
  list.push_back(MakeStalledTime(m));
  list.push_back(MakeProgressFailures(m));
  list.push_back(MakeAccelerationJerk(config.sample_rate));
  list.push_back(MakeHeadingChange(m));
  list.push_back(MakeCurvature(m));
  list.push_back(MakeDirectionReversals());
  list.push_back(MakeCollisionSplit());
  list.push_back(MakePedestrianDistance(config.personal_space));
  list.push_back(MakeMinTtc(m));
  list.push_back(MakeWallClearance());
  list.push_back(MakeHallZones(m));
  list.push_back(MakeSpaceCompliance(m));
  list.push_back(MakeSocialImpulse());
  return list;
}

const std::vector<MetricField>& MetricList() {
  static const std::vector<MetricField> list = [] {
    std::vector<MetricField> fields;
    for (const auto& metric : MakeMetrics(EpisodeConfig{})) {
      for (const MetricField& f : metric->fields()) fields.push_back(f);
    }
    return fields;
  }();
  return list;
}

const MetricField* FindMetric(std::string_view name) {
  for (const MetricField& f : MetricList()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

namespace {

/// `text` with its '|' escaped, for a Markdown table cell.
std::string CellText(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string MetricTableMarkdown() {
  std::string md = "| metric | unit | over | definition |\n|---|---|---|---|\n";
  for (const MetricField& f : MetricList()) {
    md += fmt::format("| `{}` | {} | {} | {} |\n", f.name, f.unit,
                      f.scope == MetricScope::kSuccessful ? "successes" : "all",
                      CellText(f.definition));
  }
  return md;
}

}  // namespace dgap::tools
