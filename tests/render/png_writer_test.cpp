// SPDX-License-Identifier: MIT
#include "dgap/render/png_writer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/test_paths.hpp"

namespace dgap::render {
namespace {

Image Pattern(std::uint8_t alpha_of_odd) {
  Image image;
  image.Resize(37, 21);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      image.Set(x, y,
                {static_cast<std::uint8_t>(7 * x), static_cast<std::uint8_t>(11 * y),
                 static_cast<std::uint8_t>(x ^ y),
                 static_cast<std::uint8_t>((x + y) % 2 ? alpha_of_odd : 255)});
    }
  }
  return image;
}

TEST(PngWriterTest, OpaqueRoundTripKeepsEveryPixel) {
  const std::string path = test::TempDir("png_opaque") + "/a.png";
  const Image image = Pattern(255);
  WritePng(path, image);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST(PngWriterTest, TranslucentRoundTripKeepsAlpha) {
  const std::string path = test::TempDir("png_alpha") + "/a.png";
  const Image image = Pattern(100);
  WritePng(path, image);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.rgba, image.rgba);
  EXPECT_EQ(back.At(1, 0).a, 100);
}

TEST(PngWriterTest, UnwritablePathThrowsNamingIt) {
  const std::string path = "/nonexistent_dir_for_dgap/frame.png";
  try {
    WritePng(path, Pattern(255));
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(PngWriterTest, ReadingANonPngThrowsNamingIt) {
  const std::string path = test::TempDir("png_bad") + "/not.png";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("this is not a png file", f);
    std::fclose(f);
  }
  try {
    ReadPng(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dgap::render
