// SPDX-License-Identifier: MIT
#pragma once

// An 8-bit RGBA raster. Row 0 is the TOP row (image convention, as PNG stores it), x to the right.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dgap::render {

/// One 8-bit RGBA colour.
struct Rgba8 {
  std::uint8_t r{0};    ///< red
  std::uint8_t g{0};    ///< green
  std::uint8_t b{0};    ///< blue
  std::uint8_t a{255};  ///< alpha (255 = opaque)
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

/// A width × height RGBA image, rows top to bottom, 4 bytes per pixel, no padding.
struct Image {
  int width{0};                    ///< pixels
  int height{0};                   ///< pixels
  std::vector<std::uint8_t> rgba;  ///< width*height*4 bytes

  /// Sets the size; reuses the buffer's capacity (no allocation when it does not grow).
  void Resize(int w, int h) {
    width = w;
    height = h;
    rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  }
  /// Byte offset of pixel (x, y). Precondition: inside the image.
  std::size_t Offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
           4;
  }
  /// True when (x, y) lies inside the image.
  bool Contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// Colour of pixel (x, y). Precondition: Contains(x, y).
  Rgba8 At(int x, int y) const {
    const std::size_t o = Offset(x, y);
    return {rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]};
  }
  /// Overwrites pixel (x, y) when it is inside the image; ignores it otherwise.
  void Set(int x, int y, Rgba8 c) {
    if (!Contains(x, y)) return;
    const std::size_t o = Offset(x, y);
    rgba[o] = c.r;
    rgba[o + 1] = c.g;
    rgba[o + 2] = c.b;
    rgba[o + 3] = c.a;
  }
};

}  // namespace dgap::render
