// SPDX-License-Identifier: MIT
#pragma once

// The world → pixel mapping of one picture. Pixel coordinates are continuous: x to the right,
// y DOWN from the top edge; pixel (i, j) covers [i, i+1) × [j, j+1), so its centre is
// (i + 0.5, j + 0.5). One scale for both axes (aspect kept).

#include "dgap/render/frame_record.hpp"

namespace dgap::render {

/// A uniform-scale axis-aligned map from world metres to image pixels.
class ViewTransform {
 public:
  /// Fits the box [min_W, max_W] into width × height minus `margin` pixels on each side, keeping
  /// the aspect ratio and centring the box. Preconditions: max_W > min_W component-wise.
  static ViewTransform FitExtent(const Point2& min_W, const Point2& max_W, int width, int height,
                                 int margin);
  /// A window centred on `centre_W` whose smaller image side spans `window` metres.
  static ViewTransform Centred(const Point2& centre_W, double window, int width, int height);

  /// Continuous pixel position of a world point.
  Eigen::Vector2d WorldToPixel(const Point2& p_W) const {
    return {(p_W.x() - left_) * scale_, (top_ - p_W.y()) * scale_};
  }
  /// World point of a continuous pixel position.
  Point2 PixelToWorld(const Eigen::Vector2d& px) const {
    return {left_ + px.x() / scale_, top_ - px.y() / scale_};
  }
  /// Integer pixel (column, row) containing a world point.
  Eigen::Vector2i WorldToPixelIndex(const Point2& p_W) const;

  /// Pixels per metre [px/m].
  double scale() const { return scale_; }
  /// World x of the image's left edge [m].
  double left() const { return left_; }
  /// World y of the image's top edge [m].
  double top() const { return top_; }
  /// World x of the image's right edge [m].
  double right() const { return left_ + width_ / scale_; }
  /// World y of the image's bottom edge [m].
  double bottom() const { return top_ - height_ / scale_; }

 private:
  ViewTransform(double left, double top, double scale, int width, int height)
      : left_(left), top_(top), scale_(scale), width_(width), height_(height) {}

  double left_;   // world x at pixel x = 0 [m]
  double top_;    // world y at pixel y = 0 [m]
  double scale_;  // [px/m]
  int width_;     // image width [px]
  int height_;    // image height [px]
};

}  // namespace dgap::render
