// SPDX-License-Identifier: MIT
#pragma once

// Private to the harness: the one list of the simulator's and the episode loop's config
// fields, with their keys. Overrides (`--set sim.…`, `--config`) read through it and episode
// records write "config.sim" / "config.episode" through it, so the two cannot drift apart.

#include <string>
#include <type_traits>

#include "dgap/sim/world.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

/// Calls visit(key, field) for every field of a (const or mutable) sim::SimConfig; keys are
/// "group.name" as in the record's "config.sim".
template <class Config, class Visitor>
void VisitSimFields(Config& c, Visitor&& visit) {
  static_assert(std::is_same_v<std::remove_const_t<Config>, sim::SimConfig>);
  visit("physics_dt", c.physics_dt);
  visit("robot.radius", c.robot.radius);
  visit("robot.max_speed", c.robot.max_speed);
  visit("robot.max_yaw_rate", c.robot.max_yaw_rate);
  visit("robot.velocity_gain", c.robot.velocity_gain);
  visit("robot.max_accel", c.robot.max_accel);
  visit("robot.max_yaw_accel", c.robot.max_yaw_accel);
  visit("laser.beams", c.laser.beams);
  visit("laser.range_max", c.laser.range_max);
  visit("laser.range_min", c.laser.range_min);
  visit("laser.noise_stddev", c.laser.noise_stddev);
  visit("pedestrians.v0", c.pedestrians.v0);
  visit("pedestrians.run_factor", c.pedestrians.run_factor);
  visit("pedestrians.run_toggle_probability", c.pedestrians.run_toggle_probability);
  visit("pedestrians.run_toggle_period", c.pedestrians.run_toggle_period);
  visit("pedestrians.tau", c.pedestrians.tau);
  visit("pedestrians.arrival_radius", c.pedestrians.arrival_radius);
  visit("pedestrians.radius", c.pedestrians.radius);
  visit("pedestrians.body", c.pedestrians.body);
  visit("pedestrians.leg_radius", c.pedestrians.leg_radius);
  visit("pedestrians.leg_offset", c.pedestrians.leg_offset);
  visit("pedestrians.social_factor", c.pedestrians.social_factor);
  visit("pedestrians.obstacle_factor", c.pedestrians.obstacle_factor);
  visit("pedestrians.random_factor", c.pedestrians.random_factor);
  visit("pedestrians.neighbour_range", c.pedestrians.neighbour_range);
  visit("pedestrians.react_to_robot", c.pedestrians.react_to_robot);
  visit("pedestrians.plan_around_walls", c.pedestrians.plan_around_walls);
  visit("pedestrians.stuck_period", c.pedestrians.stuck_period);
  visit("pedestrians.stuck_window", c.pedestrians.stuck_window);
  visit("pedestrians.stuck_mean_speed_sq", c.pedestrians.stuck_mean_speed_sq);
  visit("pedestrians.stuck_backoff", c.pedestrians.stuck_backoff);
}

template <class Config, class Visitor>
void VisitEpisodeFields(Config& c, Visitor&& visit) {
  static_assert(std::is_same_v<std::remove_const_t<Config>, EpisodeConfig>);
  visit("goal_radius", c.goal_radius);
  visit("personal_space", c.personal_space);
  visit("sample_rate", c.sample_rate);
  VisitMetricsFields(c.metrics, [&visit](const char* name, auto& field) {
    visit((std::string("metrics.") + name).c_str(), field);
  });
}

}  // namespace dgap::tools
