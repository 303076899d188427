// SPDX-License-Identifier: MIT
#pragma once

// A built-in 5×7 bitmap font for printable ASCII (32..126), blitted straight into an Image.
// Each glyph sits in a 6×8 cell (one column and one row of spacing), scaled by an integer factor.
// Characters outside 32..126 are drawn as '?'.

#include <string_view>

#include "dgap/render/image.hpp"

namespace dgap::render {

/// Glyph width [px] at scale 1, without spacing.
inline constexpr int kGlyphWidth = 5;
/// Glyph height [px] at scale 1.
inline constexpr int kGlyphHeight = 7;
/// Horizontal advance per character [px] at scale 1.
inline constexpr int kGlyphAdvance = 6;
/// Line height [px] at scale 1.
inline constexpr int kLineHeight = 8;

/// Width of `text` on one line at `scale` [px] (0 for empty text).
int TextWidth(std::string_view text, int scale);

/// Draws `text` with its top-left corner at pixel (x, y), opaque `colour`, each font pixel as a
/// scale × scale block. Pixels outside the image are clipped. Does not allocate.
void DrawText(Image* image, int x, int y, std::string_view text, Rgba8 colour, int scale);

/// Row bits of glyph `c` (7 rows, top first; bit 4 = leftmost column). '?' for unknown `c`.
const unsigned char* GlyphRows(char c);

}  // namespace dgap::render
