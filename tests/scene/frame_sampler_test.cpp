// SPDX-License-Identifier: MIT
#include "dgap/render/frame_sampler.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace dgap::render {
namespace {

std::vector<std::int64_t> FrameSteps(const FrameSampler& sampler, std::int64_t steps) {
  std::vector<std::int64_t> out;
  for (std::int64_t k = 0; k < steps; ++k) {
    if (sampler.IsFrameStep(k)) out.push_back(k);
  }
  return out;
}

TEST(FrameSamplerTest, OneFramePerPeriodOverTenSecondsAtFiveMilliseconds) {
  const FrameSampler sampler(10.0, 0.005);
  const auto frames = FrameSteps(sampler, 2000);  // t in [0, 10) s
  ASSERT_EQ(frames.size(), 100u);
  for (std::size_t n = 0; n < frames.size(); ++n)
    EXPECT_EQ(frames[n], 20 * static_cast<std::int64_t>(n));
}

TEST(FrameSamplerTest, OneFramePerPeriodWhenThePeriodIsNotAMultipleOfDt) {
  const FrameSampler sampler(10.0, 0.03);        // 3.33 steps per frame
  const auto frames = FrameSteps(sampler, 334);  // steps 0..333: t = 0 .. 9.99 s
  ASSERT_EQ(frames.size(), 100u);                // frames for t = 0, 0.1, ..., 9.9
  for (std::size_t n = 1; n < frames.size(); ++n) {
    const std::int64_t gap = frames[n] - frames[n - 1];
    EXPECT_TRUE(gap == 3 || gap == 4) << "gap " << gap << " at frame " << n;
    // Frame n is the first step with time >= n / rate.
    EXPECT_GE(frames[n] * 0.03, n * 0.1 - 1e-9);
    EXPECT_LT((frames[n] - 1) * 0.03, n * 0.1 - 1e-9);
  }
}

TEST(FrameSamplerTest, PeriodIndexCountsSimulatedTime) {
  const FrameSampler sampler(10.0, 0.005);
  EXPECT_EQ(sampler.PeriodIndex(0), 0);
  EXPECT_EQ(sampler.PeriodIndex(19), 0);
  EXPECT_EQ(sampler.PeriodIndex(20), 1);
  EXPECT_EQ(sampler.PeriodIndex(200000), 10000);
}

TEST(FrameSamplerTest, RejectsNonPositiveRateOrStep) {
  EXPECT_THROW(FrameSampler(0.0, 0.01), std::invalid_argument);
  EXPECT_THROW(FrameSampler(10.0, -0.01), std::invalid_argument);
}

TEST(FrameSamplerTest, FrameFileNamesAreZeroPaddedForFfmpeg) {
  EXPECT_EQ(FrameFileName(0), "frame_000000.png");
  EXPECT_EQ(FrameFileName(42), "frame_000042.png");
}

}  // namespace
}  // namespace dgap::render
