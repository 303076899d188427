// SPDX-License-Identifier: MIT
#include "dgap/render/view_transform.hpp"

#include <gtest/gtest.h>

namespace dgap::render {
namespace {

TEST(ViewTransformTest, FitsAWideMapKeepingAspectAndCentring) {
  // 35 × 25 m into 800 × 800 with a 10 px margin: x limits the scale.
  const auto view = ViewTransform::FitExtent({0.0, 0.0}, {35.0, 25.0}, 800, 800, 10);
  EXPECT_DOUBLE_EQ(view.scale(), 780.0 / 35.0);
  const Eigen::Vector2d lower_left = view.WorldToPixel({0.0, 0.0});
  const Eigen::Vector2d upper_right = view.WorldToPixel({35.0, 25.0});
  EXPECT_NEAR(lower_left.x(), 10.0, 1e-9);
  EXPECT_NEAR(upper_right.x(), 790.0, 1e-9);
  // Vertical slack split evenly; image y grows downwards.
  EXPECT_NEAR(upper_right.y(), 800.0 - lower_left.y(), 1e-9);
  EXPECT_LT(upper_right.y(), lower_left.y());
}

TEST(ViewTransformTest, PixelToWorldInvertsWorldToPixel) {
  const auto view = ViewTransform::FitExtent({-3.0, 2.0}, {7.0, 30.0}, 640, 480, 5);
  const Point2 p(1.25, 17.5);
  EXPECT_TRUE(view.PixelToWorld(view.WorldToPixel(p)).isApprox(p, 1e-12));
}

TEST(ViewTransformTest, CentredWindowPutsCentreInTheMiddle) {
  const auto view = ViewTransform::Centred({4.0, -2.0}, 12.0, 800, 600);
  EXPECT_DOUBLE_EQ(view.scale(), 50.0);
  EXPECT_TRUE(view.WorldToPixel({4.0, -2.0}).isApprox(Eigen::Vector2d(400.0, 300.0)));
  EXPECT_EQ(view.WorldToPixelIndex({4.0, -2.0}), Eigen::Vector2i(400, 300));
}

}  // namespace
}  // namespace dgap::render
