// SPDX-License-Identifier: MIT
// Overrides (--set, --config): parsing, the merge into the scenario's tree, errors located at
// their origin by the planners' own strict readers, and the record's provenance.
#include "dgap/tools/overrides.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>

#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/adapters/dgap_controller.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode_record.hpp"
#include "support/input_error_of.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

sim::Scenario ScenarioWith(const std::string& planner_yaml) {
  sim::Scenario scenario;
  scenario.source = "scenario.yaml";
  if (!planner_yaml.empty()) scenario.planner_yaml = planner_yaml;
  return scenario;
}

using test::InputErrorOf;

/// Applies `overrides` to a fresh scenario with `planner_yaml` and builds `planner`, as
/// `dgap run` does.
std::string RunError(const Overrides& overrides, const std::string& planner = "dgap",
                     const std::string& planner_yaml = "") {
  return InputErrorOf([&] {
    sim::Scenario scenario = ScenarioWith(planner_yaml);
    sim::SimConfig sim_config;
    EpisodeConfig config;
    overrides.Apply(&scenario, &sim_config, &config);
    overrides.Guard([&] {
      CheckPlannerOverrides(scenario, sim_config);
      MakeController(planner, scenario, sim_config);
    });
  });
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = test::TempDir("overrides") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(OverridesTest, ValuesParseAsYamlScalarsListsAndMaps) {
  Overrides o;
  o.Set("dgap.robot.inf_ratio=1.5");
  o.Set("sim.pedestrians.react_to_robot=true");
  o.Set("sim.laser.beams=256");
  o.Set("dwa.note=[1, 2.5]");
  o.Set("teb.flow={a: 1}");
  o.Set("mpc_local.name=\"1.5\"");
  const nlohmann::json j = o.ToJson();
  EXPECT_EQ(j["dgap"]["robot"]["inf_ratio"], 1.5);
  EXPECT_EQ(j["sim"]["pedestrians"]["react_to_robot"], true);
  EXPECT_EQ(j["sim"]["laser"]["beams"], 256);
  EXPECT_EQ(j["dwa"]["note"], nlohmann::json::array({1, 2.5}));
  EXPECT_EQ(j["teb"]["flow"]["a"], 1);
  EXPECT_EQ(j["mpc_local"]["name"], "1.5");  // quoted: a string, as YAML says
}

TEST(OverridesTest, LaterEntriesWinAndSiblingsAreKept) {
  Overrides o;
  o.Set("dgap.robot.inf_ratio=1.5");
  o.Set("dgap.robot.max_vel_x=0.8");
  o.Set("dgap.robot.inf_ratio=2");
  const nlohmann::json j = o.ToJson();
  EXPECT_EQ(j["dgap"]["robot"]["inf_ratio"], 2);
  EXPECT_EQ(j["dgap"]["robot"]["max_vel_x"], 0.8);
  EXPECT_EQ(o.Origins().size(), 3u);
}

TEST(OverridesTest, ApplyMergesIntoTheScenarioTreeAndReadsSimAndEpisode) {
  Overrides o;
  o.Set("dgap.robot.inf_ratio=1.5");
  o.Set("sim.pedestrians.react_to_robot=true");
  o.Set("sim.pedestrians.body=legs");
  o.Set("sim.pedestrians.behavior=mix");
  o.Set("episode.goal_radius=0.5");
  sim::Scenario scenario = ScenarioWith("dgap: {robot: {max_vel_x: 0.7}}\nmpc: {q_position: 2}\n");
  const std::string original = scenario.planner_yaml;
  sim::SimConfig sim_config;
  EpisodeConfig config;
  o.Apply(&scenario, &sim_config, &config);
  EXPECT_TRUE(sim_config.pedestrians.react_to_robot);
  EXPECT_EQ(sim_config.pedestrians.body, sim::PedestrianBody::kLegs);
  EXPECT_EQ(sim_config.pedestrians.behavior, sim::CrowdBehavior::kMix);
  EXPECT_EQ(config.goal_radius, 0.5);
  EXPECT_EQ(sim_config.laser.beams, sim::SimConfig{}.laser.beams);
  DgapControllerConfig dgap = DefaultDgapConfig(sim_config);
  ApplyOverrides(PlannerOverrides(scenario), scenario.source, &dgap);
  EXPECT_EQ(dgap.planner.robot.inf_ratio, 1.5);
  EXPECT_EQ(dgap.planner.robot.max_vel_x, 0.7);  // the scenario's own keys stay
  EXPECT_EQ(dgap.mpc.q_position, 2.0);
  // The scenario file's layer itself is kept; the overrides are a layer of their own.
  EXPECT_EQ(scenario.planner_yaml, original);
  EXPECT_EQ(scenario.planner_overrides.size(), 1u);
  EXPECT_FALSE(sim::LoadYamlString(original, "s")["dgap"]["robot"]["inf_ratio"].IsDefined());
}

TEST(OverridesTest, EveryFieldTheRecordShowsIsAnOverridableKeyAndBack) {
  // The record's "config.sim" and the accepted `--set sim.…` keys come from one list.
  const nlohmann::json recorded = ToJson(sim::SimConfig{});
  int leaves = 0;
  // Every leaf, however deep (sim.pedestrians.behaviors.surprised.range).
  const std::function<void(const std::string&, const nlohmann::json&)> set =
      [&](const std::string& key, const nlohmann::json& v) {
        if (v.is_object()) {
          for (const auto& [name, child] : v.items()) set(key + "." + name, child);
          return;
        }
        Overrides o;
        o.Set("sim." + key + "=" + (v.is_string() ? v.get<std::string>() : v.dump()));
        sim::Scenario scenario = ScenarioWith("");
        sim::SimConfig sim_config;
        EpisodeConfig config;
        EXPECT_NO_THROW(o.Apply(&scenario, &sim_config, &config)) << key;
        EXPECT_EQ(ToJson(sim_config), recorded) << key;
        ++leaves;
      };
  for (const auto& [group, value] : recorded.items()) set(group, value);
  EXPECT_GE(leaves, 55);
  EXPECT_TRUE(recorded["pedestrians"]["behaviors"]["surprised"]["range"].is_number());
  Overrides o;
  o.Set("sim.pedestrians.leg_offset=0.07");
  sim::Scenario scenario = ScenarioWith("");
  sim::SimConfig sim_config;
  EpisodeConfig config;
  o.Apply(&scenario, &sim_config, &config);
  EXPECT_EQ(ToJson(sim_config)["pedestrians"]["leg_offset"], 0.07);
}

TEST(OverridesTest, NestedPedestrianKeysAreReadAndUnknownOnesNamed) {
  Overrides o;
  o.Set("sim.pedestrians.behaviors.surprised.range=6.5");
  o.Set("sim.pedestrians.along_wall_factor=0");
  sim::Scenario scenario = ScenarioWith("");
  sim::SimConfig sim_config;
  EpisodeConfig config;
  o.Apply(&scenario, &sim_config, &config);
  EXPECT_EQ(sim_config.pedestrians.behaviors.surprised_range, 6.5);
  EXPECT_EQ(sim_config.pedestrians.along_wall_factor, 0.0);
  Overrides bad;
  bad.Set("sim.pedestrians.behaviors.surprised.rnage=6.5");
  try {
    bad.Apply(&scenario, &sim_config, &config);
    ADD_FAILURE() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rnage"), std::string::npos) << e.what();
  }
}

TEST(OverridesTest, NoOverridesLeaveEverythingAsItWas) {
  const Overrides o;
  sim::Scenario scenario = ScenarioWith("dgap: {robot: {max_vel_x: 0.7}}\n");
  const std::string before = scenario.planner_yaml;
  sim::SimConfig sim_config;
  EpisodeConfig config;
  o.Apply(&scenario, &sim_config, &config);
  EXPECT_EQ(scenario.planner_yaml, before);
  EXPECT_TRUE(scenario.planner_overrides.empty());
  EXPECT_EQ(RunConfigWith(o), DefaultRunConfig());
}

TEST(OverridesTest, BadValuesAreRejectedByThePlannersReadersNamingTheSetOption) {
  const struct {
    std::string set;
    std::string planner;
    std::string message;
  } cases[] = {
      {"dgap.robot.inf_ratio=abc", "dgap",
       "--set dgap.robot.inf_ratio=abc: dgap.robot.inf_ratio: expected a number"},
      {"dgap.robot.inf_ration=2", "path",
       "--set dgap.robot.inf_ration=2: dgap.robot.inf_ration: unknown key"},
      {"dgapp.robot.inf_ratio=2", "dgap", "--set dgapp.robot.inf_ratio=2: dgapp: unknown key"},
      {"projection.r_zero=-1", "dgap", "--set projection.r_zero=-1: projection.r_zero: must be"},
      {"dwa.sim_time=[1, 2]", "dwa", "--set dwa.sim_time=[1, 2]: dwa.sim_time: expected a number"},
      {"teb.nope=1", "teb", "--set teb.nope=1: teb.nope: unknown key"},
      {"mpc_local.max_vel_x=x", "mpc", "--set mpc_local.max_vel_x=x: mpc_local.max_vel_x"},
      {"sim.pedestrians.react_to_robot=3", "path",
       "--set sim.pedestrians.react_to_robot=3: sim.pedestrians.react_to_robot: expected true or "
       "false"},
      {"sim.pedestrians.body=tripod", "path",
       "--set sim.pedestrians.body=tripod: sim.pedestrians.body: expected disc or legs"},
      {"sim.pedestrians.behavior=shy", "path",
       "--set sim.pedestrians.behavior=shy: sim.pedestrians.behavior: expected impassive, "
       "regular, surprised, curious, scared, threatening or mix (got 'shy')"},
      {"sim.robot.model=tank", "path",
       "--set sim.robot.model=tank: sim.robot.model: expected holonomic or diff_drive (got "
       "'tank')"},
      {"sim.robots.radius=1", "path", "--set sim.robots.radius=1: sim.robots: unknown key"},
      {"episode.goal=1", "path", "--set episode.goal=1: episode.goal: unknown key"},
      {"episode.metrics.ttc_cap=soon", "path",
       "--set episode.metrics.ttc_cap=soon: episode.metrics.ttc_cap: expected a number"},
      {"episode.metrics.ttc=1", "path",
       "--set episode.metrics.ttc=1: episode.metrics.ttc: unknown key"},
  };
  for (const auto& c : cases) {
    Overrides o;
    o.Set(c.set);
    EXPECT_THAT(RunError(o, c.planner), StartsWith(c.message)) << c.set;
  }
}

TEST(OverridesTest, ScenarioKeysKeepTheirLinesBesideSetOptions) {
  // A bad key of the scenario file and a bad --set in one run: both listed, each at its origin.
  Overrides o;
  o.Set("dgap.robot.max_vel_x=-2");
  const std::string error = RunError(o, "dgap", "dgap:\n  robot:\n    inf_ratio: -1\n");
  EXPECT_THAT(error, HasSubstr("scenario.yaml:3: planner.dgap.robot.inf_ratio: must be > 0"));
  EXPECT_THAT(error, HasSubstr("--set dgap.robot.max_vel_x=-2: dgap.robot.max_vel_x: must be"));
}

TEST(OverridesTest, MalformedSetOptionsNameTheOption) {
  for (const std::string bad : {"dgap.robot.inf_ratio", "dgap..x=1", "=1", "dgap.x=", "a b=1",
                                "dgap.x=[1, 2", "dgap.x=*a"}) {
    Overrides o;
    EXPECT_THAT(InputErrorOf([&] { o.Set(bad); }), StartsWith("--set " + bad)) << bad;
  }
}

TEST(OverridesTest, ConfigFileErrorsNameTheFileAndLine) {
  const std::string path =
      WriteFile("overrides.yaml", "dgap:\n  robot:\n    inf_ratio: 1.5\n    inf_ration: 2\n");
  Overrides o;
  o.AddFile(path);
  EXPECT_THAT(RunError(o), StartsWith(path + ":4: dgap.robot.inf_ration: unknown key"));

  const std::string typed = WriteFile("typed.yaml", "sim:\n  laser:\n    beams: many\n");
  Overrides t;
  t.AddFile(typed);
  EXPECT_THAT(RunError(t, "path"), StartsWith(typed + ":3: sim.laser.beams: expected an integer"));

  const std::string list = WriteFile("list.yaml", "- 1\n- 2\n");
  Overrides l;
  EXPECT_THAT(InputErrorOf([&] { l.AddFile(list); }), StartsWith(list + ":1: expected a mapping"));
  Overrides missing;
  EXPECT_THAT(InputErrorOf([&] { missing.AddFile(path + ".nope"); }),
              HasSubstr("cannot open file"));
}

TEST(OverridesTest, ErrorsAboutTheScenariosOwnKeysStayOnTheScenario) {
  Overrides o;
  o.Set("dgap.robot.inf_ratio=1.5");
  EXPECT_THAT(RunError(o, "dgap", "dgap:\n  robot: {max_vel_x: fast}\n"),
              StartsWith("scenario.yaml:2: planner.dgap.robot.max_vel_x: expected a number"));
}

TEST(OverridesTest, SimulatorValidationIsLocatedAtTheOverride) {
  Overrides o;
  o.Set("sim.laser.beams=0");
  const std::string scenario = test::SourcePath("scenarios/empty/empty_00.yaml");
  EXPECT_THAT(InputErrorOf([&] { CheckOverrides(o, scenario, "", {"path"}); }),
              StartsWith("--set sim.laser.beams=0: sim.laser.beams: must be > 0 (got 0)"));
  Overrides e;
  e.Set("episode.goal_radius=0");
  EXPECT_THAT(InputErrorOf([&] { CheckOverrides(e, scenario, "", {"path"}); }),
              StartsWith("--set episode.goal_radius=0: episode.goal_radius: must be > 0 (got 0)"));
  Overrides m;
  m.Set("episode.metrics.ttc_cap=-1");
  EXPECT_THAT(InputErrorOf([&] { CheckOverrides(m, scenario, "", {"path"}); }),
              StartsWith("--set episode.metrics.ttc_cap=-1: episode.metrics.ttc_cap: must be > 0 "
                         "(got -1)"));
  Overrides good;
  good.Set("dgap.robot.inf_ratio=1.5");
  EXPECT_NO_THROW(CheckOverrides(good, scenario, "", {"dgap", "path"}));
}

TEST(OverridesTest, EveryViolationIsListedAtItsOwnOverride) {
  // The examples: two bad keys, two lines, each at its --set with its full key path.
  Overrides sim;
  sim.Set("sim.robot.radius=-1");
  sim.Set("sim.physics_dt=0");
  EXPECT_EQ(RunError(sim, "path"),
            "--set sim.physics_dt=0: sim.physics_dt: must be > 0 (got 0)\n"
            "--set sim.robot.radius=-1: sim.robot.radius: must be > 0 (got -1)");
  Overrides planner;
  planner.Set("dgap.robot.inf_ratio=-1");
  planner.Set("mpc.inflation_margin=-1");
  EXPECT_EQ(RunError(planner, "dgap"),
            "--set dgap.robot.inf_ratio=-1: dgap.robot.inf_ratio: must be > 0 (got -1)\n"
            "--set mpc.inflation_margin=-1: mpc.inflation_margin: must be >= 0 (got -1)");
  Overrides episode;
  episode.Set("episode.goal_radius=0");
  episode.Set("episode.personal_space=-2");
  EXPECT_EQ(RunError(episode, "path"),
            "--set episode.goal_radius=0: episode.goal_radius: must be > 0 (got 0)\n"
            "--set episode.personal_space=-2: episode.personal_space: must be > 0 (got -2)");
}

TEST(OverridesTest, ViolationsOfTheScenariosOwnKeysStayAtTheirLinesBesideTheOverrides) {
  Overrides o;
  o.Set("dwa.sim_time=-1");
  EXPECT_EQ(RunError(o, "path", "dgap:\n  robot:\n    inf_ratio: 0\n"),
            "scenario.yaml:3: planner.dgap.robot.inf_ratio: must be > 0 (got 0)\n"
            "--set dwa.sim_time=-1: dwa.sim_time: must be > 0 (got -1)");
}

TEST(OverridesTest, TheRecordShowsTheOverridesAndItsConfigHashChanges) {
  const sim::Scenario scenario = ScenarioWith("");
  const sim::SimConfig sim_config;
  const EpisodeConfig config;
  EpisodeResult result;
  const nlohmann::json plain = MakeEpisodeRecord(scenario, "dgap", sim_config, config, result);
  EXPECT_EQ(MakeEpisodeRecord(scenario, "dgap", sim_config, config, result, Overrides()).dump(),
            plain.dump());
  EXPECT_FALSE(plain["provenance"].contains("overrides"));
  EXPECT_FALSE(plain["config"].contains("overrides"));

  Overrides o;
  o.Set("dgap.robot.inf_ratio=1.5");
  const nlohmann::json with = MakeEpisodeRecord(scenario, "dgap", sim_config, config, result, o);
  EXPECT_EQ(with["provenance"]["overrides"],
            nlohmann::json::array({"--set dgap.robot.inf_ratio=1.5"}));
  EXPECT_EQ(with["config"]["overrides"]["dgap"]["robot"]["inf_ratio"], 1.5);
  EXPECT_NE(with["provenance"]["config_hash"], plain["provenance"]["config_hash"]);
  Overrides other;
  other.Set("dgap.robot.inf_ratio=2.0");
  EXPECT_NE(MakeEpisodeRecord(scenario, "dgap", sim_config, config, result,
                              other)["provenance"]["config_hash"],
            with["provenance"]["config_hash"]);
}

}  // namespace
}  // namespace dgap::tools
