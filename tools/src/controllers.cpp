// SPDX-License-Identifier: MIT
#include "dgap/tools/controllers.hpp"

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/dgap_controller.hpp"
#include "dgap/tools/mpc_local_controller.hpp"
#include "dgap/tools/path_follower.hpp"
#include "dgap/tools/teb_controller.hpp"

namespace dgap::tools {

std::vector<std::string> ControllerNames() { return {"path", "dgap", "mpc", "teb"}; }

std::unique_ptr<Controller> MakeController(const std::string& name, const sim::Scenario& scenario,
                                           const sim::SimConfig& sim_config) {
  if (name == "path") {
    PathFollowerConfig config;
    config.speed = sim_config.robot.max_speed;
    return std::make_unique<PathFollower>(config);
  }
  if (name == "dgap") {
    DgapControllerConfig config = DefaultDgapConfig(sim_config);
    ApplyOverrides(scenario.planner, scenario.source, &config);
    if (const auto errors = Validate(config); !errors.empty()) {
      std::string all;
      for (const auto& e : errors) all += (all.empty() ? "" : "; ") + e;
      throw sim::InputError(scenario.source, 0, "planner", all);
    }
    return std::make_unique<DgapController>(config);
  }
  if (name == "mpc") {
    baselines::MpcLocalConfig config = DefaultMpcLocalConfig(sim_config);
    ApplyMpcLocalOverrides(scenario.planner, scenario.source, &config);
    if (const auto errors = baselines::Validate(config); !errors.empty()) {
      std::string all;
      for (const auto& e : errors) all += (all.empty() ? "" : "; ") + e;
      throw sim::InputError(scenario.source, 0, "planner.mpc_local", all);
    }
    return std::make_unique<MpcLocalController>(config, sim_config.laser.beams);
  }
  if (name == "teb") {
    baselines::TebConfig config = DefaultTebConfig(sim_config);
    ApplyTebOverrides(scenario.planner, scenario.source, &config);
    if (const auto errors = baselines::Validate(config); !errors.empty()) {
      std::string all;
      for (const auto& e : errors) all += (all.empty() ? "" : "; ") + e;
      throw sim::InputError(scenario.source, 0, "planner.teb", all);
    }
    return std::make_unique<TebController>(config, sim_config.laser.beams);
  }
  std::string known;
  for (const auto& n : ControllerNames()) known += (known.empty() ? "" : ", ") + n;
  throw sim::InputError(scenario.source, 0, "--planner",
                        "unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace dgap::tools
