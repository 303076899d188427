// SPDX-License-Identifier: MIT
#pragma once

// Text labels that never overlap: placed in priority order at the first free spot around their
// anchor, dropped when there is none. Pixel coordinates as in ViewTransform (y down).

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

namespace dgap::render {

/// An axis-aligned pixel rectangle: [x, x + width) × [y, y + height).
struct PixelBox {
  int x{0};
  int y{0};
  int width{0};
  int height{0};

  bool Overlaps(const PixelBox& other) const {
    return x < other.x + other.width && other.x < x + width && y < other.y + other.height &&
           other.y < y + height;
  }
};

/// One label to place.
struct LabelRequest {
  Eigen::Vector2d anchor_px{0.0, 0.0};  ///< the point the label describes [px]
  int width{0};                         ///< text width [px]
  int height{0};                        ///< text height [px]
  double priority{0.0};                 ///< lower is placed first
};

/// Places `labels` in increasing priority (ties: input order), each at the first of four spots
/// beside its anchor (right-above, right-below, left-above, left-below, `gap` pixels away) that
/// lies inside the width × height image and overlaps neither a placed label nor a `blocked`
/// box. Returns one entry per label in input order: its box, or nullopt when it was dropped.
std::vector<std::optional<PixelBox>> PlaceLabels(std::span<const LabelRequest> labels, int width,
                                                 int height, std::span<const PixelBox> blocked,
                                                 int gap = 4);

}  // namespace dgap::render
