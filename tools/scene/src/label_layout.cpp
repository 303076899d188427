// SPDX-License-Identifier: MIT
#include "dgap/render/label_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace dgap::render {

std::vector<std::optional<PixelBox>> PlaceLabels(std::span<const LabelRequest> labels, int width,
                                                 int height, std::span<const PixelBox> blocked,
                                                 int gap) {
  std::vector<std::size_t> order(labels.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&labels](std::size_t a, std::size_t b) {
    return labels[a].priority < labels[b].priority;
  });
  std::vector<PixelBox> taken(blocked.begin(), blocked.end());
  std::vector<std::optional<PixelBox>> placed(labels.size());
  for (const std::size_t i : order) {
    const LabelRequest& l = labels[i];
    const int ax = static_cast<int>(std::lround(l.anchor_px.x()));
    const int ay = static_cast<int>(std::lround(l.anchor_px.y()));
    const std::array<PixelBox, 4> spots = {
        PixelBox{ax + gap, ay - gap - l.height, l.width, l.height},
        PixelBox{ax + gap, ay + gap, l.width, l.height},
        PixelBox{ax - gap - l.width, ay - gap - l.height, l.width, l.height},
        PixelBox{ax - gap - l.width, ay + gap, l.width, l.height}};
    for (const PixelBox& spot : spots) {
      const bool inside = spot.x >= 0 && spot.y >= 0 && spot.x + spot.width <= width &&
                          spot.y + spot.height <= height;
      if (!inside || std::any_of(taken.begin(), taken.end(),
                                 [&spot](const PixelBox& b) { return b.Overlaps(spot); })) {
        continue;
      }
      taken.push_back(spot);
      placed[i] = spot;
      break;
    }
  }
  return placed;
}

}  // namespace dgap::render
