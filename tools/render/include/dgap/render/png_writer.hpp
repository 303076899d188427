// SPDX-License-Identifier: MIT
#pragma once

// PNG files through libpng. Writing uses fast settings (zlib level 1 with Z_RLE, the fixed "up"
// row filter, RGB without the alpha channel when the image is opaque): about 6-7 ms and ~60 KB
// for a busy 800×800 frame.

#include <string>

#include "dgap/render/image.hpp"

namespace dgap::render {

/// Writes `image` to `path` as an 8-bit PNG (RGB when every pixel is opaque, RGBA otherwise).
/// @throws std::runtime_error naming `path` when the file cannot be opened or written.
void WritePng(const std::string& path, const Image& image);

/// Reads an 8-bit PNG of any colour type into RGBA.
/// @throws std::runtime_error naming `path` when it cannot be read or decoded.
Image ReadPng(const std::string& path);

}  // namespace dgap::render
