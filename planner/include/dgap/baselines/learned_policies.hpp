// SPDX-License-Identifier: MIT
#pragma once

// The forward passes of the learned baselines' policy networks (the deterministic action, the
// Gaussian's mean), from the tensors python/train/export.py writes. The architectures are the
// ones python/train/rlca.py and python/train/trail.py train; planner/weights/README.md lists them.
// After construction Act never allocates.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "dgap/baselines/learned_features.hpp"
#include "dgap/baselines/nn_layers.hpp"

namespace dgap::baselines {

/// RLCA's actor: conv1d 3→32 k5 s2 and 32→32 k3 s2 (circular), FC 4096→256, concat the 5
/// extras, FC 261→128, FC 128→2, tanh.
class RlcaPolicy {
 public:
  /// @throws nn::WeightsError on a missing, misshapen or foreign tensor.
  explicit RlcaPolicy(const nn::TensorSet& weights);
  /// The mean command in [−1, 1]² (× max speed: robot-frame v_x, v_y) for RlcaLayout features.
  Eigen::Vector2f Act(std::span<const float> features);

 private:
  nn::Conv1dCircular conv1_, conv2_;
  nn::Linear fc1_, fc2_, mu_;
  std::vector<float> h1_, h2_, h3_, h4_;
};

/// trail's actor: stem conv3×3 s2 3→16, bottlenecks 16→8→32, 32→16→64 (s2), 64→32→128 (s2)
/// with 1×1 projection skips, a 1×1 conv 128→32 (ReLU) whose 4×4 map is flattened (channel-major,
/// as torch's flatten) so that the FC sees where things are, concat sub-goal, FC 514→256, FC
/// 256→256 tanh, FC 256→2 tanh.
class TrailPolicy {
 public:
  /// @throws nn::WeightsError on a missing, misshapen or foreign tensor.
  explicit TrailPolicy(const nn::TensorSet& weights);
  /// The mean command in [−1, 1]² for TrailLayout features.
  Eigen::Vector2f Act(std::span<const float> features);

 private:
  struct Bottleneck {
    nn::Conv2d a, b, c, skip;
    /// x → y (y holds c's output + skip, ReLU); t1, t2 are scratch.
    void Apply(const float* x, float* y, float* t1, float* t2, float* t3) const;
  };
  nn::Conv2d stem_;
  Bottleneck l1_, l2_, l3_;
  nn::Conv2d head_;
  nn::Linear fc_, pi1_, pi2_;
  std::vector<float> s0_, s1_, s2_, s3_, t1_, t2_, t3_, flat_, f_, p_;
};

}  // namespace dgap::baselines
