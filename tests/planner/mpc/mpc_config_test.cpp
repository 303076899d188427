// SPDX-License-Identifier: MIT
#include "dgap/mpc/mpc_config.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>
#include <vector>

#include "support/violation_messages.hpp"
#include "support/config_checks.hpp"

namespace dgap::mpc {
namespace {

TEST(MpcConfigTest, DefaultsAreValid) { EXPECT_TRUE(Validate(MpcConfig{}).empty()); }

TEST(MpcConfigTest, ValidateReportsEveryViolation) {
  MpcConfig config;
  config.horizon_steps = 0;
  config.dt = -0.5;
  config.barrier_gamma = 1.5;
  config.r_acceleration = 0.0;
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0], "horizon_steps: must be in [1, 200] (got 0)");
  EXPECT_EQ(errors[1].rfind("dt: must be > 0", 0), 0u) << errors[1];
  EXPECT_EQ(errors[2].rfind("r_acceleration: must be > 0", 0), 0u) << errors[2];
  EXPECT_EQ(errors[3].rfind("barrier_gamma: must be in (0, 1]", 0), 0u) << errors[3];
}

TEST(MpcConfigTest, NonFiniteValuesAreViolations) {
  MpcConfig config;
  config.v_max = std::numeric_limits<double>::infinity();
  config.tol = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].rfind("v_max: ", 0), 0u) << errors[0];
  EXPECT_EQ(errors[1].rfind("tol: ", 0), 0u) << errors[1];
}

TEST(MpcConfigTest, VisitFieldsListsEveryFieldOnceAndReachesIt) {
  MpcConfig config;
  std::set<std::string> keys;
  int fields = 0;
  VisitFields(config, [&](const char* key, auto& field) {
    keys.insert(key);
    ++fields;
    field = 0;  // every field is reachable through the visitor
  });
  EXPECT_EQ(fields, 15);
  EXPECT_EQ(keys.size(), 15u);
  EXPECT_TRUE(keys.count("horizon_steps") && keys.count("active_set_changes"));
  EXPECT_EQ(config.horizon_steps, 0);
  EXPECT_EQ(config.tol, 0.0);
  EXPECT_FALSE(Validate(config).empty());
}

TEST(MpcConfigTest, EveryVisitedKeyIsValidatedAndEachBadKeyIsOneViolation) {
  dgap::test::ExpectEveryFieldValidated(MpcConfig{}, [](const MpcConfig& c) { return Validate(c); });
}

}  // namespace
}  // namespace dgap::mpc
