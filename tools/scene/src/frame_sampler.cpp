// SPDX-License-Identifier: MIT
#include "dgap/render/frame_sampler.hpp"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dgap::render {
namespace {

// Slack on the period index so that e.g. step 20 × 0.005 s × 10 Hz = 0.99999999... still counts
// as period 1. Far smaller than one step's share of a period in any sensible setting.
constexpr double kPeriodSlack = 1e-9;

}  // namespace

FrameSampler::FrameSampler(double frame_rate, double dt) : frame_rate_(frame_rate), dt_(dt) {
  if (!(std::isfinite(frame_rate) && frame_rate > 0.0)) {
    throw std::invalid_argument("frame rate must be > 0 [Hz] (got " + std::to_string(frame_rate) +
                                ")");
  }
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw std::invalid_argument("time step must be > 0 [s] (got " + std::to_string(dt) + ")");
  }
}

std::int64_t FrameSampler::PeriodIndex(std::int64_t step) const {
  assert(step >= 0);
  return static_cast<std::int64_t>(
      std::floor(static_cast<double>(step) * dt_ * frame_rate_ + kPeriodSlack));
}

bool FrameSampler::IsFrameStep(std::int64_t step) const {
  return step == 0 || PeriodIndex(step) != PeriodIndex(step - 1);
}

std::string FrameFileName(std::int64_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06lld.png", static_cast<long long>(index));
  return name;
}

}  // namespace dgap::render
