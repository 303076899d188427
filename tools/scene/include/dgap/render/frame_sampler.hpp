// SPDX-License-Identifier: MIT
#pragma once

// Chooses which simulation steps get a rendered frame, from the step index alone (no clocks):
// frame n is drawn at the first step whose time step × dt reaches n / frame_rate.

#include <cstdint>
#include <string>

namespace dgap::render {

/// Deterministic frame selection at a fixed rate of simulated time.
class FrameSampler {
 public:
  /// @param frame_rate frames per simulated second [Hz], > 0 (default use: 10)
  /// @param dt simulation time step [s], > 0
  /// @throws std::invalid_argument if either is not positive and finite.
  FrameSampler(double frame_rate, double dt);

  /// True when step `step` (>= 0) is the first step of a new frame period.
  bool IsFrameStep(std::int64_t step) const;
  /// Index of the frame period containing step `step`: floor(step × dt × frame_rate).
  std::int64_t PeriodIndex(std::int64_t step) const;

  /// Frames per simulated second [Hz].
  double frame_rate() const { return frame_rate_; }
  /// Simulation time step [s].
  double dt() const { return dt_; }

 private:
  double frame_rate_;  // [Hz]
  double dt_;          // [s]
};

/// Name of frame `index` inside a frames directory, e.g. "frame_000042.png" (the pattern
/// EncodeVideo expects).
std::string FrameFileName(std::int64_t index);

}  // namespace dgap::render
