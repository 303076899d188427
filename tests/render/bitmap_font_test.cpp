// SPDX-License-Identifier: MIT
#include "dgap/render/bitmap_font.hpp"

#include <gtest/gtest.h>

namespace dgap::render {
namespace {

int CountColour(const Image& image, Rgba8 c) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += image.At(x, y) == c;
  }
  return n;
}

Image Blank(int w, int h) {
  Image image;
  image.Resize(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) image.Set(x, y, {255, 255, 255, 255});
  }
  return image;
}

TEST(BitmapFontTest, EveryPrintableGlyphButSpaceHasPixels) {
  for (int c = 33; c <= 126; ++c) {
    const unsigned char* rows = GlyphRows(static_cast<char>(c));
    int bits = 0;
    for (int r = 0; r < kGlyphHeight; ++r) {
      EXPECT_EQ(rows[r] & ~0x1F, 0) << "glyph " << c << " wider than 5 columns";
      bits += rows[r] != 0;
    }
    EXPECT_GT(bits, 0) << "glyph " << static_cast<char>(c) << " is empty";
  }
}

TEST(BitmapFontTest, DrawsScaledGlyphsInsideTheirCell) {
  Image image = Blank(40, 20);
  const Rgba8 ink{0, 0, 0, 255};
  DrawText(&image, 2, 3, "I", ink, 2);
  // 'I' has 3 + 1*5 + 3 = 11 set bits; each is a 2×2 block.
  EXPECT_EQ(CountColour(image, ink), 11 * 4);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.At(x, y) != ink) continue;
      EXPECT_GE(x, 2);
      EXPECT_LT(x, 2 + kGlyphWidth * 2);
      EXPECT_GE(y, 3);
      EXPECT_LT(y, 3 + kGlyphHeight * 2);
    }
  }
}

TEST(BitmapFontTest, ClipsAtTheImageBorder) {
  Image image = Blank(8, 8);
  DrawText(&image, -3, -4, "WW", {0, 0, 0, 255}, 3);
  EXPECT_GT(CountColour(image, {0, 0, 0, 255}), 0);
}

TEST(BitmapFontTest, TextWidthCountsAdvanceWithoutTrailingSpace) {
  EXPECT_EQ(TextWidth("", 2), 0);
  EXPECT_EQ(TextWidth("a", 1), kGlyphWidth);
  EXPECT_EQ(TextWidth("abc", 2), (3 * kGlyphAdvance - 1) * 2);
}

TEST(BitmapFontTest, UnknownCharactersDrawAsQuestionMark) {
  EXPECT_EQ(GlyphRows('\n'), GlyphRows('?'));
}

}  // namespace
}  // namespace dgap::render
