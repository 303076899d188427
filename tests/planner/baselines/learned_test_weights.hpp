// SPDX-License-Identifier: MIT
#pragma once

// Tensor sets with the shapes of the learned baselines' networks and deterministic pseudo-random
// values, for tests that need a network but not trained weights.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dgap/baselines/nn_layers.hpp"

namespace dgap::test {

inline baselines::nn::TensorSet ShapedTensors(
    const std::vector<std::pair<std::string, std::vector<int>>>& layers) {
  baselines::nn::TensorSet set;
  std::uint32_t state = 12345u;
  for (const auto& [prefix, shape] : layers) {
    std::size_t fan_in = 1, count = 1;
    for (std::size_t i = 0; i < shape.size(); ++i) {
      count *= static_cast<std::size_t>(shape[i]);
      if (i > 0) fan_in *= static_cast<std::size_t>(shape[i]);
    }
    const float scale = 1.0f / static_cast<float>(fan_in);
    for (const bool bias : {false, true}) {
      baselines::nn::Tensor t{
          prefix + (bias ? ".bias" : ".weight"), bias ? std::vector<int>{shape[0]} : shape, {}};
      t.data.resize(bias ? static_cast<std::size_t>(shape[0]) : count);
      for (float& v : t.data) {
        state = state * 1664525u + 1013904223u;
        v = scale * (static_cast<float>(state >> 8) / 16777216.0f - 0.5f) * 4.0f;
      }
      set.push_back(std::move(t));
    }
  }
  return set;
}

inline baselines::nn::TensorSet RlcaTestTensors() {
  return ShapedTensors({{"trunk.conv1", {32, 3, 5}},
                        {"trunk.conv2", {32, 32, 3}},
                        {"trunk.fc1", {256, 4096}},
                        {"trunk.fc2", {128, 261}},
                        {"mu", {2, 128}}});
}

inline baselines::nn::TensorSet TrailTestTensors() {
  return ShapedTensors({{"stem", {16, 3, 3, 3}},
                        {"l1.a", {8, 16, 1, 1}},
                        {"l1.b", {8, 8, 3, 3}},
                        {"l1.c", {32, 8, 1, 1}},
                        {"l1.skip", {32, 16, 1, 1}},
                        {"l2.a", {16, 32, 1, 1}},
                        {"l2.b", {16, 16, 3, 3}},
                        {"l2.c", {64, 16, 1, 1}},
                        {"l2.skip", {64, 32, 1, 1}},
                        {"l3.a", {32, 64, 1, 1}},
                        {"l3.b", {32, 32, 3, 3}},
                        {"l3.c", {128, 32, 1, 1}},
                        {"l3.skip", {128, 64, 1, 1}},
                        {"head", {32, 128, 1, 1}},
                        {"fc", {256, 514}},
                        {"pi1", {256, 256}},
                        {"pi2", {2, 256}}});
}

}  // namespace dgap::test
