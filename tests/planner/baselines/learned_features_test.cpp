// SPDX-License-Identifier: MIT
#include "dgap/baselines/learned_features.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dgap::baselines {
namespace {

TEST(LearnedFeaturesTest, RlcaScalesScansGoalAndVelocity) {
  using L = RlcaLayout;
  std::vector<double> scans(L::kFrames * L::kBeams, 5.0);
  scans[3] = 2.5;
  scans[L::kBeams] = 7.0;  // clipped at range_max
  std::vector<float> out(L::kSize);
  EncodeRlca(scans, 5.0, 20.0, M_PI / 2, {0.5, -1.0}, 1.0, out);
  EXPECT_FLOAT_EQ(out[0], 0.5f);
  EXPECT_FLOAT_EQ(out[3], 0.0f);
  EXPECT_FLOAT_EQ(out[L::kBeams], 0.5f);
  const float* extra = out.data() + L::kFrames * L::kBeams;
  EXPECT_FLOAT_EQ(extra[0], 1.0f);  // 20 m clipped at 10 m
  EXPECT_NEAR(extra[1], 0.0f, 1e-7);
  EXPECT_FLOAT_EQ(extra[2], 1.0f);
  EXPECT_FLOAT_EQ(extra[3], 0.5f);
  EXPECT_FLOAT_EQ(extra[4], -1.0f);
}

TEST(LearnedFeaturesTest, TrailRastersScansAndPedestrians) {
  using L = TrailLayout;
  std::vector<double> scans(L::kFrames * L::kBeams);
  for (int f = 0; f < L::kFrames; ++f) {
    for (int b = 0; b < L::kBeams; ++b) scans[f * L::kBeams + b] = 0.5 * f;
  }
  scans[L::kBeams + 17] = 0.1;  // frame 1, sector 1 (beams 16–31)
  // One pedestrian on the map, one beyond its 4 m half-width.
  const std::vector<double> peds = {1.1, -0.3, 0.4, -0.2, 4.1, 0.0, 1.0, 1.0};
  std::vector<float> out(L::kSize);
  EncodeTrail(scans, 5.0, peds, {2.0, -1.0}, out);
  const int g = L::kGrid;
  EXPECT_FLOAT_EQ(out[0], -1.0f);                     // frame 0 minimum: 0 m
  EXPECT_FLOAT_EQ(out[2 * g + 1], 2 * 0.1f / 5 - 1);  // frame 1, sector 1, minimum
  EXPECT_NEAR(out[3 * g + 1], 2 * ((15 * 0.5 + 0.1) / 16) / 5 - 1, 1e-6);  // its mean
  EXPECT_FLOAT_EQ(out[2 * g + 2], 2 * 0.5f / 5 - 1);                       // frame 1, sector 2
  EXPECT_FLOAT_EQ(out[18 * g + 1], out[2 * g + 1]);                        // rows repeat after 16
  const int cell = 20 * g + 14;  // ⌊5.1/0.25⌋, ⌊3.7/0.25⌋
  EXPECT_FLOAT_EQ(out[g * g + cell], 0.2f);
  EXPECT_FLOAT_EQ(out[2 * g * g + cell], -0.1f);
  float sum = 0.0f;
  for (int i = g * g; i < 3 * g * g; ++i) sum += std::abs(out[i]);
  EXPECT_FLOAT_EQ(sum, 0.3f);  // nothing else on the pedestrian maps
  EXPECT_FLOAT_EQ(out[L::kMapSize], 1.0f);
  EXPECT_FLOAT_EQ(out[L::kMapSize + 1], -0.5f);
}

TEST(LearnedFeaturesTest, PathLookaheadWalksAlongThePath) {
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {1, 0}, {1, 3}};
  const Eigen::Vector2d a = PathLookahead(path, {0.5, 0.2}, 2.0);
  EXPECT_NEAR(a.x(), 1.0, 1e-12);
  EXPECT_NEAR(a.y(), 1.5, 1e-12);
  EXPECT_EQ(PathLookahead(path, {1.2, 2.5}, 2.0), Eigen::Vector2d(1, 3));
  EXPECT_EQ(PathLookahead({}, {4, 5}, 2.0), Eigen::Vector2d(4, 5));
}

}  // namespace
}  // namespace dgap::baselines
