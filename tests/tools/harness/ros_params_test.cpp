// SPDX-License-Identifier: MIT
// DynamicGap ROS parameter files mapped onto our keys, with one warning per unknown name.
#include "dgap/tools/ros_params.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "dgap/tools/adapters/dgap_controller.hpp"
#include "dgap/tools/controllers.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

std::string WriteFile(const std::string& text) {
  const std::string path = test::TempDir("ros_params") + "/dynamic_gap.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(RosParamsTest, EveryMappedNameReachesOurConfigAndUnknownNamesWarnOnce) {
  const std::string path = WriteFile(
      "DynamicGapPlanner:\n"
      "  robot_radius: 0.3\n"
      "  inf_ratio: 1.5\n"
      "  max_vel_x: 0.8\n"
      "  r_unity: 0.4\n"
      "  integrate_maxt: 4.0\n"
      "  holonomic: true\n"
      "  gap_colour: red\n"
      "  estimation:\n"
      "    Q: 0.5\n"
      "    R: 0.05\n"
      "other_namespace:\n"
      "  gap_colour: blue\n");
  Overrides o;
  std::vector<std::string> warnings;
  o.AddRosParams(path, &warnings);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0], StartsWith(path + ":7: DynamicGapPlanner/holonomic: "));
  EXPECT_THAT(warnings[1], HasSubstr("DynamicGapPlanner/gap_colour: unknown DynamicGap parameter"));

  sim::Scenario scenario;
  sim::SimConfig sim_config;
  EpisodeConfig config;
  o.Apply(&scenario, &sim_config, &config);
  DgapControllerConfig c = DefaultDgapConfig(sim_config);
  ApplyOverrides(PlannerOverrides(scenario), "", &c);
  EXPECT_EQ(c.planner.robot.robot_radius, 0.3);
  EXPECT_EQ(c.planner.robot.inf_ratio, 1.5);
  EXPECT_EQ(c.planner.robot.max_vel_x, 0.8);
  EXPECT_EQ(c.mpc.v_max, 0.8);
  EXPECT_EQ(c.projection.v_max, 0.8);
  EXPECT_EQ(c.projection.r_unity, 0.4);
  EXPECT_EQ(c.planner.propagation.integrate_maxt, 4.0);
  EXPECT_EQ(c.planner.estimation.Q, 0.5);
  EXPECT_EQ(c.planner.estimation.R, 0.05);
}

TEST(RosParamsTest, EveryMappedKeyIsOneOfOurs) {
  // Each mapped key, set to its own default, must pass the strict readers.
  for (const RosParam& p : RosParamTable()) {
    for (const char* key : p.keys) {
      Overrides o;
      o.Set(std::string(key) + "=0.5");
      sim::Scenario scenario;
      sim::SimConfig sim_config;
      EpisodeConfig config;
      o.Apply(&scenario, &sim_config, &config);
      try {
        MakeController("path", scenario, sim_config);
      } catch (const sim::InputError& e) {
        EXPECT_THAT(e.what(), Not(HasSubstr("unknown key"))) << key;
      }
    }
    EXPECT_EQ(p.keys.empty(), std::string(p.note) != "") << p.name;
  }
}

TEST(RosParamsTest, BadValuesNameTheFileAndLine) {
  const std::string path = WriteFile("inf_ratio: 1.5\nr_zero: near\n");
  Overrides o;
  std::vector<std::string> warnings;
  o.AddRosParams(path, &warnings);
  sim::Scenario scenario;
  sim::SimConfig sim_config;
  EpisodeConfig config;
  o.Apply(&scenario, &sim_config, &config);
  try {
    o.Guard([&] { MakeController("dgap", scenario, sim_config); });
    ADD_FAILURE() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_THAT(e.what(), StartsWith(path + ":2: projection.r_zero: expected a number"));
  }
}

}  // namespace
}  // namespace dgap::tools
