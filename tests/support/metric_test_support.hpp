// SPDX-License-Identifier: MIT
#pragma once

// Hand-built trajectories for the metric tests: a list of instants (robot state, pedestrians,
// wall distance, contacts) fed to one metric of MakeMetrics as the episode loop would feed it.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dgap/tools/episode.hpp"
#include "dgap/tools/metrics.hpp"

namespace dgap::tools::test {

/// One instant of a hand-built trajectory.
struct Instant {
  sim::RobotState robot{};
  std::vector<sim::PedestrianState> pedestrians{};
  std::vector<sim::ContactEvent> contacts{};
};

/// A trajectory: instant 0 is the initial state (Begin), every further one a physics step.
struct Trajectory {
  double dt{0.1};       ///< physics step [s]
  int sample_every{1};  ///< steps per recorded sample
  double robot_radius{0.2};
  double social_factor{5.0};
  double neighbour_range{10.0};
  Eigen::Vector2d goal{0.0, 0.0};
  sim::StaticMap map{};  ///< no walls unless a test adds some
  std::vector<Instant> instants;

  /// Appends an instant with the robot at p moving at v.
  Instant& Add(const Eigen::Vector2d& p, const Eigen::Vector2d& v = {0.0, 0.0}) {
    Instant i;
    i.robot.p_W = p;
    i.robot.v_W = v;
    instants.push_back(i);
    return instants.back();
  }
};

inline sim::PedestrianState Pedestrian(const Eigen::Vector2d& p,
                                       const Eigen::Vector2d& v = {0.0, 0.0}) {
  sim::PedestrianState s;
  s.p_W = p;
  s.v_W = v;
  return s;
}

/// The metric of MakeMetrics(config) whose first field is `name`.
inline std::unique_ptr<Metric> MetricNamed(const std::string& name, const EpisodeConfig& config) {
  for (auto& m : MakeMetrics(config)) {
    if (m->fields()[0].name == name) return std::move(m);
  }
  ADD_FAILURE() << "no metric " << name;
  return nullptr;
}

/// Feeds `trajectory` to the metric named `name` and returns what it writes.
inline nlohmann::json RunMetric(const std::string& name, const Trajectory& t,
                                const EpisodeEnd& end = {}, EpisodeConfig config = {}) {
  config.sample_rate = 1.0 / (t.dt * t.sample_every);
  std::unique_ptr<Metric> metric = MetricNamed(name, config);
  nlohmann::json out = nlohmann::json::object();
  if (!metric) return out;
  for (std::size_t k = 0; k < t.instants.size(); ++k) {
    const Instant& i = t.instants[k];
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : i.pedestrians) nearest = std::min(nearest, (p.p_W - i.robot.p_W).norm());
    const StepState s{.time = static_cast<double>(k) * t.dt,
                      .dt = t.dt,
                      .robot = &i.robot,
                      .pedestrians = i.pedestrians,
                      .nearest_pedestrian = nearest,
                      .nearest_pedestrian_surface =
                          NearestSurfaceDistance(i.robot.p_W, t.robot_radius, i.pedestrians),
                      .robot_radius = t.robot_radius,
                      .map = &t.map,
                      .contacts = i.contacts,
                      .goal = t.goal,
                      .sample = k % static_cast<std::size_t>(t.sample_every) == 0,
                      .social_factor = t.social_factor,
                      .neighbour_range = t.neighbour_range};
    if (k == 0) {
      metric->Begin(s);
    } else {
      metric->AfterStep(s);
    }
  }
  // The episode loop's own sum: Σ |Δp| over the steps.
  EpisodeEnd with_length = end;
  with_length.path_length = 0.0;
  for (std::size_t k = 1; k < t.instants.size(); ++k) {
    with_length.path_length += (t.instants[k].robot.p_W - t.instants[k - 1].robot.p_W).norm();
  }
  metric->Finish(with_length);
  metric->Write(&out);
  return out;
}

}  // namespace dgap::tools::test
