// SPDX-License-Identifier: MIT
#pragma once

// Private to the harness: one factory per metric file, listed in order by metric_list.cpp.

#include <memory>

#include "dgap/tools/episode.hpp"
#include "dgap/tools/metrics.hpp"

namespace dgap::tools::metrics {

// Efficiency.
std::unique_ptr<Metric> MakeTimeToGoal();
std::unique_ptr<Metric> MakePathLength();
std::unique_ptr<Metric> MakeSpl();
std::unique_ptr<Metric> MakeBarnScore();
std::unique_ptr<Metric> MakeStalledTime(const MetricsConfig& config);
std::unique_ptr<Metric> MakeProgressFailures(const MetricsConfig& config);
// Smoothness.
std::unique_ptr<Metric> MakeAccelerationJerk(double sample_rate);
std::unique_ptr<Metric> MakeHeadingChange(const MetricsConfig& config);
std::unique_ptr<Metric> MakeCurvature(const MetricsConfig& config);
std::unique_ptr<Metric> MakeDirectionReversals();
// Safety.
std::unique_ptr<Metric> MakeCollisionSplit();
std::unique_ptr<Metric> MakePedestrianDistance(double personal_space);
std::unique_ptr<Metric> MakeMinTtc(const MetricsConfig& config);
std::unique_ptr<Metric> MakeWallClearance();
// Proxemics.
std::unique_ptr<Metric> MakeHallZones(const MetricsConfig& config);
std::unique_ptr<Metric> MakeSpaceCompliance(const MetricsConfig& config);
// Effect on people.
std::unique_ptr<Metric> MakeSocialImpulse();

/// Steps of `dt` in `period` seconds (≥ 1).
int StepsIn(double period, double dt);

/// value / total, null when total is 0.
nlohmann::json ShareOrNull(double value, double total);

}  // namespace dgap::tools::metrics
