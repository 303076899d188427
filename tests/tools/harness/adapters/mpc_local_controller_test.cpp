// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/mpc_local_controller.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "support/classic_controller_scenes.hpp"

namespace dgap::tools {
namespace {

using test::EpisodeRun;

TEST(MpcLocalControllerTest, ReachesTheGoalInAnEmptyRoomAndPassesABlockInACorridor) {
  test::ExpectReachesTheGoalAndPassesTheBlock("mpc");
}

TEST(MpcLocalControllerTest, ReportsStatusCountsSolvesTimingsAndConfig) {
  const EpisodeResult r = test::ReportedEpisode("mpc", "mpc_local", "mpc_local_solve");
  // The exact active set settles every QP of an empty room: Ipopt is never called.
  EXPECT_EQ(r.counters.at("mpc_local_ipopt_solves"), 0);
}

// A solver that cannot succeed: the controller reports the status and brakes; the episode runs
// to its end without an exception or a non-finite command. Only the MPC planner (on Ipopt alone,
// `active_set_changes: 0`) has an iteration budget that can fail; TEB's only failing budget is
// CPU time, which would make the test depend on the machine's speed, so TEB's braking fallback
// is tested at the planner level.
TEST(MpcLocalControllerTest, SolverFailureIsCountedAndBrakes) {
  sim::Scenario s = test::EmptyRoomScenario();
  s.timeout = 3.0;
  s.planner_yaml = "mpc_local: {max_iter: 0, active_set_changes: 0}\n";
  const EpisodeRun run = test::RunController("mpc", sim::LoadWorld(s.world), s);
  EXPECT_EQ(run.result.counters.at("mpc_local_status.max_iter"), run.result.plan_calls);
  EXPECT_EQ(run.result.plan_fallbacks, run.result.plan_calls);
  EXPECT_EQ(run.nonfinite, 0);
  EXPECT_LT(run.result.path_length, 0.01);  // never got going
}

TEST(MpcLocalControllerTest, OwnSectionIsStrictOthersAreIgnored) {
  const YAML::Node node = sim::LoadYamlString(
      "mpc_local: {grid_size_ref: 12, min_obstacle_dist: 0.4}\n"
      "teb: {dt_ref: 0.25}\n",
      "overrides");
  baselines::MpcLocalConfig mpc = DefaultMpcLocalConfig(sim::SimConfig{});
  ApplyMpcLocalOverrides(node, "overrides", &mpc);
  EXPECT_EQ(mpc.grid_size_ref, 12);
  EXPECT_EQ(mpc.min_obstacle_dist, 0.4);
  try {
    ApplyMpcLocalOverrides(sim::LoadYamlString("mpc_local: {grid_size: 12}\n", "bad.yaml"),
                           "bad.yaml", &mpc);
    FAIL() << "unknown key accepted";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner.mpc_local.grid_size"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dgap::tools
