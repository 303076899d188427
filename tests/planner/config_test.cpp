// SPDX-License-Identifier: MIT
// PlannerConfig: one field list, every violation reported with its key, the rule and the value.

#include "dgap/config.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "support/violation_messages.hpp"
#include "support/config_checks.hpp"

namespace dgap {
namespace {

TEST(ConfigTest, DefaultsAreValidAndKeysAreUniqueSectionDotName) {
  const PlannerConfig config;
  EXPECT_TRUE(Validate(config).empty());
  std::set<std::string> keys;
  int fields = 0;
  VisitFields(config, [&](const char* key, const auto&) {
    const std::string k = key;
    EXPECT_NE(k.find('.'), std::string::npos) << k;
    keys.insert(k);
    ++fields;
  });
  EXPECT_EQ(static_cast<int>(keys.size()), fields);
  EXPECT_TRUE(keys.count("robot.robot_radius"));
  EXPECT_TRUE(keys.count("propagation.integrate_stept"));
}

TEST(ConfigTest, VisitFieldsWritesThroughToTheStruct) {
  PlannerConfig config;
  VisitFields(config, [](const char* key, auto& value) {
    if (std::string(key) == "robot.inf_ratio") value = 1.5;
  });
  EXPECT_EQ(config.robot.inf_ratio, 1.5);
}

TEST(ConfigTest, EveryViolationIsListedWithKeyRuleAndValue) {
  PlannerConfig config;
  config.robot.robot_radius = -1.0;
  config.propagation.check_step = 2.0 * config.propagation.integrate_stept;
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "robot.robot_radius: must be > 0 (got -1)");
  EXPECT_NE(errors[1].find("propagation.check_step: must be <="), std::string::npos) << errors[1];
  EXPECT_THROW(ValidateOrThrow(config), std::invalid_argument);
}

TEST(PlannerConfigTest, EveryVisitedKeyIsValidatedAndEachBadKeyIsOneViolation) {
  dgap::test::ExpectEveryFieldValidated(PlannerConfig{}, [](const PlannerConfig& c) { return Validate(c); });
}

}  // namespace
}  // namespace dgap
