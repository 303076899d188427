// SPDX-License-Identifier: MIT
#include "dgap/tools/config_section.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "support/input_error_of.hpp"

namespace dgap::tools {
namespace {

struct Section {
  double speed{1.0};
  int samples{4};
};

template <class Config, class Visitor>
void VisitFields(Config& c, Visitor&& visit) {
  visit("speed", c.speed);
  visit("samples", c.samples);
}

using test::InputErrorOf;

TEST(ConfigSectionTest, ReadsTheSectionAndKeepsDefaultsOfUnsetKeys) {
  Section s;
  ReadPlannerSection(sim::LoadYamlString("mine: {speed: 2.5}\nother: {x: 1}\n", "o.yaml"), "o.yaml",
                     "mine", &s);
  EXPECT_EQ(s.speed, 2.5);
  EXPECT_EQ(s.samples, 4);
}

TEST(ConfigSectionTest, AnAbsentSectionOrEmptyTreeChangesNothing) {
  Section s;
  ReadPlannerSection(sim::LoadYamlString("other: {speed: 9}\n", "o.yaml"), "o.yaml", "mine", &s);
  ReadPlannerSection(YAML::Node(), "o.yaml", "mine", &s);
  EXPECT_EQ(s.speed, 1.0);
  EXPECT_EQ(s.samples, 4);
}

TEST(ConfigSectionTest, UnknownKeyNamesFileLineAndFullKeyPath) {
  Section s;
  const std::string what = InputErrorOf([&] {
    ReadPlannerSection(sim::LoadYamlString("mine:\n  speed: 2\n  sampels: 3\n", "o.yaml"), "o.yaml",
                       "mine", &s);
  });
  EXPECT_NE(what.find("o.yaml:3"), std::string::npos) << what;
  EXPECT_NE(what.find("planner.mine.sampels"), std::string::npos) << what;
}

TEST(ConfigSectionTest, WrongTypeNamesTheKeysLine) {
  Section s;
  const std::string what = InputErrorOf([&] {
    ReadPlannerSection(sim::LoadYamlString("mine:\n  samples: many\n", "o.yaml"), "o.yaml", "mine",
                       &s);
  });
  EXPECT_NE(what.find("o.yaml:2"), std::string::npos) << what;
  EXPECT_NE(what.find("planner.mine.samples"), std::string::npos) << what;
}

TEST(ConfigSectionTest, FieldsCanBeListedByAnyVisitor) {
  // A section whose fields come from two structs, as DWA's planner + adapter section does.
  Section a;
  int extra = 0;
  sim::YamlMap root(sim::LoadYamlString("both: {speed: 3, extra: 7}\n", "o.yaml"), "o.yaml",
                    "planner");
  ReadSectionFields(root, "both", [&](auto&& visit) {
    VisitFields(a, visit);
    visit("extra", extra);
  });
  EXPECT_EQ(a.speed, 3.0);
  EXPECT_EQ(extra, 7);
}

}  // namespace
}  // namespace dgap::tools
