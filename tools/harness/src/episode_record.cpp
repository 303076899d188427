// SPDX-License-Identifier: MIT
#include "dgap/tools/episode_record.hpp"

#include <filesystem>

#include "dgap/tools/overrides.hpp"
#include "dgap/tools/provenance.hpp"

namespace dgap::tools {

nlohmann::json ToJson(const sim::SimConfig& c) {
  const auto& r = c.robot;
  const auto& l = c.laser;
  const auto& p = c.pedestrians;
  return {
      {"physics_dt", c.physics_dt},
      {"robot",
       {{"radius", r.radius},
        {"max_speed", r.max_speed},
        {"max_yaw_rate", r.max_yaw_rate},
        {"velocity_gain", r.velocity_gain},
        {"max_accel", r.max_accel},
        {"max_yaw_accel", r.max_yaw_accel}}},
      {"laser",
       {{"beams", l.beams},
        {"range_max", l.range_max},
        {"range_min", l.range_min},
        {"noise_stddev", l.noise_stddev}}},
      {"pedestrians",
       {{"v0", p.v0},
        {"run_factor", p.run_factor},
        {"run_toggle_probability", p.run_toggle_probability},
        {"run_toggle_period", p.run_toggle_period},
        {"tau", p.tau},
        {"arrival_radius", p.arrival_radius},
        {"radius", p.radius},
        {"body", p.body == sim::PedestrianBody::kDisc ? "disc" : "legs"},
        {"leg_radius", p.leg_radius},
        {"social_factor", p.social_factor},
        {"obstacle_factor", p.obstacle_factor},
        {"random_factor", p.random_factor},
        {"neighbour_range", p.neighbour_range},
        {"react_to_robot", p.react_to_robot},
        {"plan_around_walls", p.plan_around_walls},
        {"stuck_period", p.stuck_period},
        {"stuck_window", p.stuck_window},
        {"stuck_mean_speed_sq", p.stuck_mean_speed_sq},
        {"stuck_backoff", p.stuck_backoff}}},
  };
}

nlohmann::json ToJson(const EpisodeConfig& c, const ControllerRates& rates) {
  return {{"scan_rate", rates.scan},
          {"plan_rate", rates.plan},
          {"control_rate", rates.control},
          {"goal_radius", c.goal_radius},
          {"personal_space", c.personal_space},
          {"sample_rate", c.sample_rate}};
}

nlohmann::json DefaultRunConfig() {
  return {{"sim", ToJson(sim::SimConfig{})},
          {"episode", ToJson(EpisodeConfig{}, ControllerRates{})}};
}

nlohmann::json MakeEpisodeRecord(const sim::Scenario& scenario, const std::string& planner,
                                 const sim::SimConfig& sim_config, const EpisodeConfig& config,
                                 const EpisodeResult& result) {
  return MakeEpisodeRecord(scenario, planner, sim_config, config, result, Overrides());
}

nlohmann::json MakeEpisodeRecord(const sim::Scenario& scenario, const std::string& planner,
                                 const sim::SimConfig& sim_config, const EpisodeConfig& config,
                                 const EpisodeResult& result, const Overrides& overrides) {
  nlohmann::json effective = {{"sim", ToJson(sim_config)},
                              {"episode", ToJson(config, result.rates)}};
  if (!overrides.empty()) effective["overrides"] = overrides.ToJson();
  if (scenario.planner && !scenario.planner.IsNull()) {
    effective["planner_overrides"] = YAML::Dump(scenario.planner);
  }
  if (!result.controller_config.is_null()) effective["controller"] = result.controller_config;
  nlohmann::json record = {
      {"scenario", scenario.name},
      {"scenario_file", scenario.source},
      {"world", std::filesystem::path(scenario.world).stem().string()},
      {"planner", planner},
      {"seed", scenario.seed},
      {"provenance",
       {{"scenario_hash", FileHash(scenario.source)},
        {"world_hash", FileHash(scenario.world)},
        {"config_hash", TextHash(effective.dump())},
        {"build", BuildProvenance()}}},
      {"config", effective},
  };
  if (!overrides.empty()) record["provenance"]["overrides"] = overrides.Origins();
  record.update(ToJson(result));
  return record;
}

}  // namespace dgap::tools
