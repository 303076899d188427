// SPDX-License-Identifier: MIT
#include "dgap/render/view_transform.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dgap::render {

ViewTransform ViewTransform::FitExtent(const Point2& min_W, const Point2& max_W, int width,
                                       int height, int margin) {
  assert(max_W.x() > min_W.x() && max_W.y() > min_W.y());
  const double extent_x = max_W.x() - min_W.x();
  const double extent_y = max_W.y() - min_W.y();
  const double scale =
      std::min((width - 2.0 * margin) / extent_x, (height - 2.0 * margin) / extent_y);
  // Centre the extent: equal slack on both sides of each axis.
  const double left = min_W.x() - (width / scale - extent_x) / 2.0;
  const double top = max_W.y() + (height / scale - extent_y) / 2.0;
  return ViewTransform(left, top, scale, width, height);
}

ViewTransform ViewTransform::Centred(const Point2& centre_W, double window, int width, int height) {
  assert(window > 0.0);
  const double scale = std::min(width, height) / window;
  return ViewTransform(centre_W.x() - width / (2.0 * scale), centre_W.y() + height / (2.0 * scale),
                       scale, width, height);
}

Eigen::Vector2i ViewTransform::WorldToPixelIndex(const Point2& p_W) const {
  const Eigen::Vector2d px = WorldToPixel(p_W);
  return {static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y()))};
}

}  // namespace dgap::render
