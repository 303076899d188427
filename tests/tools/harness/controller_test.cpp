// SPDX-License-Identifier: MIT
#include "dgap/tools/controller.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/violation_messages.hpp"

namespace dgap::tools {
namespace {

TEST(ControllerTest, StepsPerPeriodIsAWholeNumberOrZero) {
  EXPECT_EQ(StepsPerPeriod(25.0, 0.005), 8);
  EXPECT_EQ(StepsPerPeriod(5.0, 0.005), 40);
  EXPECT_EQ(StepsPerPeriod(200.0, 0.005), 1);
  EXPECT_EQ(StepsPerPeriod(30.0, 0.005), 0);   // 6.67 steps
  EXPECT_EQ(StepsPerPeriod(400.0, 0.005), 0);  // faster than the physics step
  EXPECT_EQ(StepsPerPeriod(0.0, 0.005), 0);
  EXPECT_EQ(StepsPerPeriod(-5.0, 0.005), 0);
  EXPECT_EQ(StepsPerPeriod(5.0, 0.0), 0);
}

TEST(ControllerTest, DefaultRatesAreValidAtTheDefaultStep) {
  EXPECT_TRUE(Validate(ControllerRates{}, 0.005).empty());
}

TEST(ControllerTest, ValidateNamesEveryRateThatIsNotWholeSteps) {
  const std::vector<std::string> errors =
      test::Messages(Validate(ControllerRates{30.0, 0.0, 7.0}, 0.005));
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].rfind("scan_rate: must be > 0", 0), 0u) << errors[0];
  EXPECT_EQ(errors[1].rfind("plan_rate: ", 0), 0u) << errors[1];
  EXPECT_EQ(errors[2].rfind("control_rate: ", 0), 0u) << errors[2];
}

}  // namespace
}  // namespace dgap::tools
