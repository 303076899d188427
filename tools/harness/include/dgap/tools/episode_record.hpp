// SPDX-License-Identifier: MIT
#pragma once

// The self-describing JSON record of one episode: what ran (scenario, world, seed, planner,
// effective configuration, input hashes, build) and what happened (outcome and metrics).

#include <nlohmann/json.hpp>
#include <string>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

nlohmann::json ToJson(const sim::SimConfig& config);
nlohmann::json ToJson(const EpisodeConfig& config, const ControllerRates& rates);

/// {"sim": ..., "episode": ...} of the defaults `dgap run` uses, as MakeEpisodeRecord writes it
/// under "config".
nlohmann::json DefaultRunConfig();

/// Scenario, world and planner identity plus provenance, merged with the result's metrics.
nlohmann::json MakeEpisodeRecord(const sim::Scenario& scenario, const std::string& planner,
                                 const sim::SimConfig& sim_config, const EpisodeConfig& config,
                                 const EpisodeResult& result);

class Overrides;
/// As above for an episode run with command-line overrides: the record's `config.overrides`
/// holds their tree (so `provenance.config_hash` changes with them) and
/// `provenance.overrides` their origins ("--set k=v", "overrides.yaml"). Without overrides
/// the record is the one above, byte for byte.
nlohmann::json MakeEpisodeRecord(const sim::Scenario& scenario, const std::string& planner,
                                 const sim::SimConfig& sim_config, const EpisodeConfig& config,
                                 const EpisodeResult& result, const Overrides& overrides);

}  // namespace dgap::tools
