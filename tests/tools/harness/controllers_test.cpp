// SPDX-License-Identifier: MIT
// The planner registry: every name builds, overrides sections are checked across planners, and
// the registry agrees with what each planner reads and with the README's planner table.

#include "dgap/tools/controllers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "support/bench_test_support.hpp"
#include "support/input_error_of.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

sim::Scenario WithOverrides(const std::string& yaml) {
  sim::Scenario scenario;
  scenario.source = "scenario.yaml";
  if (!yaml.empty()) scenario.planner_yaml = yaml;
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

TEST(ControllersTest, AnUnknownPlannerNameNamesTheOptionAndTheAvailableOnes) {
  EXPECT_EQ(test::InputErrorOf([] { MakeController("x", WithOverrides(""), sim::SimConfig{}); }),
            "--planner: unknown planner 'x'; available: dgap, pgap, dwa, teb, mpc, path, rlca, "
            "trail");
  EXPECT_EQ(UnknownPlannerMessage("dwa"), "");
}

bool Contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

TEST(ControllersTest, EveryEntryReadsExactlyTheSectionsItLists) {
  // A planner whose adapter reads a section its entry does not list (or the reverse) fails here:
  // an unknown key in a section is an error exactly for the planners that read it.
  const std::vector<std::string> sections = PlannerSections();
  for (const PlannerEntry& entry : Planners()) {
    EXPECT_EQ(entry.check == nullptr, entry.sections.empty()) << entry.name;
    for (const std::string& listed : entry.sections) EXPECT_TRUE(Contains(sections, listed));
    for (const std::string& section : sections) {
      const sim::Scenario s = WithOverrides(section + ": {no_such_key: 1}\n");
      const std::string error = test::InputErrorOf([&] { entry.make(s, sim::SimConfig{}); });
      const bool reads = error.find("planner." + section + ".no_such_key") != std::string::npos;
      EXPECT_EQ(reads, Contains(entry.sections, section)) << entry.name << " / " << section;
      if (entry.check) {
        EXPECT_EQ(test::InputErrorOf([&] { entry.check(s, sim::SimConfig{}); }).empty(), !reads)
            << entry.name << " / " << section;
      }
    }
  }
}

TEST(ControllersTest, CheckPlannerOverridesListsTheProblemsOfEveryPlanner) {
  const std::string error = test::InputErrorOf([] {
    CheckPlannerOverrides(WithOverrides("dgap:\n  robot: {inf_ratio: 0}\ndwa: {sim_time: -1}\n"),
                          sim::SimConfig{});
  });
  EXPECT_EQ(error,
            "scenario.yaml:2: planner.dgap.robot.inf_ratio: must be > 0 (got 0)\n"
            "scenario.yaml:3: planner.dwa.sim_time: must be > 0 (got -1)");
}

/// The README's planner table: its rows "| `name` | description | sections |", by name.
std::vector<std::pair<std::string, std::string>> ReadmePlannerRows() {
  std::istringstream readme(test::ReadText(test::SourcePath("README.md")));
  std::vector<std::pair<std::string, std::string>> rows;
  for (std::string line; std::getline(readme, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t name_end = line.find('`', 3);
    const std::size_t last = line.rfind('|', line.size() - 2);
    rows.emplace_back(line.substr(3, name_end - 3), line.substr(last + 1));
  }
  return rows;
}

TEST(ControllersTest, TheReadmeTableListsEveryPlannerWithItsSections) {
  const auto rows = ReadmePlannerRows();
  for (const PlannerEntry& entry : Planners()) {
    const auto row = std::find_if(rows.begin(), rows.end(),
                                  [&](const auto& r) { return r.first == entry.name; });
    ASSERT_NE(row, rows.end()) << entry.name << " has no row in the README's planner table";
    std::string sections;
    for (const std::string& s : entry.sections)
      sections += (sections.empty() ? "" : ", ") + ("`" + s + "`");
    const std::string cell = row->second;
    const bool same_as_dgap = cell.find("as `dgap`") != std::string::npos &&
                              entry.sections == Planners().front().sections;
    EXPECT_TRUE(same_as_dgap || cell.find(sections.empty() ? "—" : sections) != std::string::npos)
        << entry.name << ": README says" << cell;
  }
}

}  // namespace
}  // namespace dgap::tools
