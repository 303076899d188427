// SPDX-License-Identifier: MIT
// The planner registry: every name builds, overrides sections are checked across planners.

#include "dgap/tools/controllers.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"

namespace dgap::tools {
namespace {

sim::Scenario WithOverrides(const std::string& yaml) {
  sim::Scenario scenario;
  scenario.source = "scenario.yaml";
  if (!yaml.empty()) scenario.planner = sim::LoadYamlString(yaml, "scenario.yaml");
  return scenario;
}

TEST(ControllersTest, EveryListedNameBuildsAControllerOfThatName) {
  const sim::SimConfig sim_config;
  for (const std::string& name : ControllerNames()) {
    const auto controller = MakeController(name, WithOverrides(""), sim_config);
    ASSERT_NE(controller, nullptr) << name;
    EXPECT_EQ(controller->name(), name);
  }
}

TEST(ControllersTest, AScenarioMayTuneSeveralPlanners) {
  const std::string yaml = "mpc: {q_position: 2.5}\ndwa: {sim_time: 1.2}\n";
  EXPECT_NO_THROW(MakeController("dgap", WithOverrides(yaml), sim::SimConfig{}));
  EXPECT_NO_THROW(MakeController("dwa", WithOverrides(yaml), sim::SimConfig{}));
}

TEST(ControllersTest, AnUnknownSectionIsAnErrorForEveryPlanner) {
  for (const std::string& name : ControllerNames()) {
    try {
      MakeController(name, WithOverrides("mpcc: {q_position: 2.5}\n"), sim::SimConfig{});
      ADD_FAILURE() << name << " accepted a misspelt section";
    } catch (const sim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("mpcc"), std::string::npos) << e.what();
    }
  }
}

TEST(ControllersTest, AnUnknownPlannerNameListsTheKnownOnes) {
  try {
    MakeController("rrt", WithOverrides(""), sim::SimConfig{});
    FAIL();
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dgap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dgap::tools
