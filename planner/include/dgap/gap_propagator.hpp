// SPDX-License-Identifier: MIT
#pragma once

// Gap lifespans (spec §4), checked every propagation.check_step: both ends move at their constant
// gap-only velocity with the robot frozen; the gap is "closed" when its ends cross in front of the
// robot (lifespan rewound to the last instant it was open and wider than 2·r_infl) and "overlapped"
// when it widens through the back; otherwise it lives the whole horizon.

#include <span>

#include "dgap/config.hpp"
#include "dgap/types.hpp"

namespace dgap {

enum class GapEnd { kTimedOut, kClosed, kOverlapped };

struct GapLifespan {
  double lifespan{0.0};  ///< [s]
  GapEnd end{GapEnd::kTimedOut};
};

/// Positions of a gap's ends at one predicted time (robot frame of the scan).
struct PredictedGap {
  double time{0.0};  ///< since the scan [s]
  Eigen::Vector2d p_left{0.0, 0.0};
  Eigen::Vector2d p_right{0.0, 0.0};
};

/// Propagates `gap` over the horizon of `config` and returns its lifespan. If `track` is
/// non-empty it receives the predicted ends at t = k·dt, k = 0 … track.size() − 1.
GapLifespan PropagateGap(const PlannerConfig& config, const Gap& gap,
                         std::span<PredictedGap> track = {});

}  // namespace dgap
