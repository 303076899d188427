// SPDX-License-Identifier: MIT
#include "dgap/render/render_config.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace dgap::render {
namespace {

/// The message of the std::invalid_argument Validate throws ("" when valid).
std::string ViolationsOf(const RenderConfig& config) {
  try {
    Validate(config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RenderConfigTest, DefaultsAreValid) { EXPECT_EQ(ViolationsOf(RenderConfig{}), ""); }

TEST(RenderConfigTest, RejectsBadConfigNamingEveryField) {
  RenderConfig config;
  config.width = 0;
  config.text_scale = 0;
  const std::string what = ViolationsOf(config);
  EXPECT_NE(what.find("render.width must be in [16, 8192] (got 0)"), std::string::npos) << what;
  EXPECT_NE(what.find("render.text_scale"), std::string::npos) << what;
}

TEST(RenderConfigTest, TheMarginMustLeaveRoomForThePicture) {
  RenderConfig config;
  config.width = 100;
  config.height = 40;
  config.margin = 20;  // 2 × 20 = the whole height
  EXPECT_NE(ViolationsOf(config).find("render.margin"), std::string::npos);
  config.margin = 19;
  EXPECT_EQ(ViolationsOf(config), "");
}

TEST(RenderConfigTest, NonFiniteLengthsAndLineWidthsOutOfRangeAreViolations) {
  RenderConfig config;
  config.follow_window = std::numeric_limits<double>::infinity();
  config.velocity_arrow_time = std::numeric_limits<double>::quiet_NaN();
  config.wall_width = 0.5;
  config.selected_width = 21.0;
  const std::string what = ViolationsOf(config);
  for (const char* key : {"follow_window", "velocity_arrow_time", "wall_width", "selected_width"}) {
    EXPECT_NE(what.find(std::string("render.") + key), std::string::npos) << key << ": " << what;
  }
  EXPECT_EQ(what.find("render.laser_point_size"), std::string::npos) << what;
}

}  // namespace
}  // namespace dgap::render
