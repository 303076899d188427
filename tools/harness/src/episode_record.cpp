// SPDX-License-Identifier: MIT
#include "dgap/tools/episode_record.hpp"

#include <filesystem>
#include <string>
#include <type_traits>

#include "dgap/tools/controllers.hpp"
#include "dgap/tools/overrides.hpp"
#include "dgap/tools/provenance.hpp"

namespace dgap::tools {

namespace {

/// Writes visit(key, field) as json[group][name] (json[name] for a plain key, one level per
/// dot for deeper keys).
struct JsonWriter {
  nlohmann::json* out;
  template <class T>
  void operator()(const std::string& key, const T& value) const {
    nlohmann::json* node = out;
    std::size_t begin = 0;
    for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', begin)) {
      node = &(*node)[key.substr(begin, dot - begin)];
      begin = dot + 1;
    }
    nlohmann::json& slot = (*node)[key.substr(begin)];
    if constexpr (std::is_enum_v<T>) {
      slot = sim::NameOf(value);
    } else {
      slot = value;
    }
  }
};

}  // namespace

nlohmann::json ToJson(const sim::SimConfig& c) {
  nlohmann::json out = nlohmann::json::object();
  VisitFields(c, JsonWriter{&out});
  return out;
}

nlohmann::json ToJson(const EpisodeConfig& c, const ControllerRates& rates) {
  nlohmann::json out = {
      {"scan_rate", rates.scan}, {"plan_rate", rates.plan}, {"control_rate", rates.control}};
  VisitFields(c, JsonWriter{&out});
  return out;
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
  if (!scenario.planner_yaml.empty() || !scenario.planner_overrides.empty()) {
    effective["planner_overrides"] = YAML::Dump(PlannerOverrides(scenario));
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
