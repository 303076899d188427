// SPDX-License-Identifier: MIT
#pragma once

// Gap detection and simplification (spec §1, notes §1.2–1.3, paper version). Gaps come out in
// counter-clockwise order; on a full-circle scan the scan is walked from an obstacle beam so a
// free run through index 0 is one gap (right index > left index). Neither function allocates:
// output lists are filled up to their capacity and the rest is dropped (returns false).

#include <span>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/types.hpp"

namespace dgap {

/// Raw gaps: radial gaps at range jumps > radial_jump_factor·r between consecutive returns,
/// swept gaps over runs of free rays kept if their chord > swept_chord_factor·r or their span
/// > large_swept_span. An all-free scan is one gap from beam 0 to beam N−1.
/// @return false if `gaps` ran out of capacity.
bool DetectGaps(const PlannerConfig& config, const ScanData& scan, std::vector<Gap>* gaps);

/// Merges raw gaps into the simplified set used for planning (notes §1.3).
/// @return false if `simplified` ran out of capacity.
bool SimplifyGaps(const PlannerConfig& config, const ScanData& scan, std::span<const Gap> raw,
                  std::vector<Gap>* simplified);

}  // namespace dgap
