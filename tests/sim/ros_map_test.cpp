// SPDX-License-Identifier: MIT
// ROS map_server maps: YAML strictness, PGM/PNG decoding, flatland's wall rule and edge merging.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/static_map.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

InputError CatchInputError(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "none");
}

std::string MapYaml(const std::string& image, const std::string& extra = "") {
  return "image: " + image +
         "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
         "free_thresh: 0.196\n" +
         extra;
}

/// Binary PGM with comment lines in the header, the way map_saver and GIMP write them.
std::string Pgm(int w, int h, const std::vector<std::uint8_t>& px) {
  std::string s = "P5\n# CREATOR: test 0.5 m/pix\n" + std::to_string(w) + "\n# between\n" +
                  std::to_string(h) + "\n255\n";
  s.append(px.begin(), px.end());
  return s;
}

// ---- a minimal PNG writer (stored deflate blocks) so the tests need no image library ----

std::uint32_t Crc32(const std::string& data) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char ch : data) {
    crc ^= ch;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void PutBe32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xff);
}

void PutChunk(std::string& png, const std::string& type, const std::string& body) {
  PutBe32(png, static_cast<std::uint32_t>(body.size()));
  const std::string typed = type + body;
  png += typed;
  PutBe32(png, Crc32(typed));
}

/// `rows` are raw scanlines (without the filter byte) for the given colour type and depth.
std::string Png(int w, int h, int depth, int color, const std::vector<std::string>& rows,
                const std::string& palette = "") {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  PutBe32(ihdr, w);
  PutBe32(ihdr, h);
  ihdr += static_cast<char>(depth);
  ihdr += static_cast<char>(color);
  ihdr += std::string(3, '\0');
  PutChunk(png, "IHDR", ihdr);
  if (!palette.empty()) PutChunk(png, "PLTE", palette);
  std::string raw;
  for (const std::string& row : rows) raw += '\0' + row;
  std::string z = "\x78\x01";  // zlib header, then one stored block
  z += '\x01';
  const auto len = static_cast<std::uint16_t>(raw.size());
  z += static_cast<char>(len & 0xff);
  z += static_cast<char>(len >> 8);
  z += static_cast<char>(~len & 0xff);
  z += static_cast<char>((~len >> 8) & 0xff);
  z += raw;
  std::uint32_t a = 1;
  std::uint32_t b = 0;
  for (unsigned char ch : raw) {
    a = (a + ch) % 65521;
    b = (b + a) % 65521;
  }
  PutBe32(z, (b << 16) | a);
  PutChunk(png, "IDAT", z);
  PutChunk(png, "IEND", "");
  return png;
}

/// Obstacle pattern of a 4 × 2 test image: '#' top-left and bottom-right pixels.
void ExpectCornerPattern(const StaticMap& map) {
  ASSERT_EQ(map.grid.width, 4);
  ASSERT_EQ(map.grid.height, 2);
  // Image row 0 (top) is grid row 1.
  EXPECT_TRUE(map.grid.Occupied(0, 1));
  EXPECT_TRUE(map.grid.Occupied(3, 0));
  EXPECT_FALSE(map.grid.Occupied(1, 1));
  EXPECT_FALSE(map.grid.Occupied(0, 0));
  EXPECT_FALSE(map.grid.Occupied(3, 1));
  EXPECT_EQ(map.walls.size(), 8u);  // two separate pixels, four edges each
}

TEST(RosMapTest, LoadsPgmWithHeaderCommentsAndPlacesPixels) {
  const std::string dir = test::TempDir("ros_pgm");
  // 205 is ROS "unknown": free for the physics. 165 is just below 0.65·255.
  WriteFile(dir + "/map.pgm", Pgm(4, 2, {0, 254, 205, 166, 205, 254, 254, 165}));
  WriteFile(dir + "/map.yaml", MapYaml("map.pgm"));
  const StaticMap map = LoadWorld(dir + "/map.yaml");
  ExpectCornerPattern(map);
  EXPECT_DOUBLE_EQ(map.min.x(), -1.0);
  EXPECT_DOUBLE_EQ(map.min.y(), 2.0);
  EXPECT_DOUBLE_EQ(map.max.x(), 1.0);
  EXPECT_DOUBLE_EQ(map.max.y(), 3.0);
  // The top-left pixel spans x ∈ [-1, -0.5], y ∈ [2.5, 3].
  EXPECT_NEAR(map.WallDistance({-0.75, 2.75}), 0.25, 1e-12);
  EXPECT_NEAR(map.WallDistance({-0.25, 2.75}), 0.25, 1e-12);
  EXPECT_FALSE(map.IsFree({-0.75, 2.75}, 0.0));
  EXPECT_TRUE(map.IsFree({0.25, 2.75}, 0.2));
}

TEST(RosMapTest, LoadsAsciiPgmWithComments) {
  const std::string dir = test::TempDir("ros_p2");
  WriteFile(dir + "/map.pgm",
            "P2\n# comment\n4 # width\n2\n# maxval next\n255\n0 254 205 166\n# mid\n205 254 254 "
            "165\n");
  WriteFile(dir + "/map.yaml", MapYaml("map.pgm"));
  ExpectCornerPattern(LoadWorld(dir + "/map.yaml"));
}

TEST(RosMapTest, NegateInvertsBrightness) {
  const std::string dir = test::TempDir("ros_negate");
  WriteFile(dir + "/map.pgm", Pgm(4, 2, {255, 0, 0, 0, 0, 0, 0, 255}));
  WriteFile(dir + "/map.yaml",
            "image: map.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 1\n");
  ExpectCornerPattern(LoadWorld(dir + "/map.yaml"));
}

TEST(RosMapTest, MergesBoundaryRunsRegardlessOfSideAsFlatlandDoes) {
  const std::string dir = test::TempDir("ros_runs");
  // Row 0: a 3-pixel bar; row 2: two diagonal pixels whose shared boundary line is one run.
  WriteFile(dir + "/map.pgm", Pgm(4, 4,
                                  {0, 0, 0, 254,        //
                                   254, 254, 254, 254,  //
                                   0, 254, 254, 254,    //
                                   254, 0, 254, 254}));
  WriteFile(dir + "/map.yaml", MapYaml("map.pgm"));
  const StaticMap map = LoadWorld(dir + "/map.yaml");
  // Bar: 2 horizontal + 2 vertical. Diagonal pair: 3 horizontal + 3 vertical runs.
  EXPECT_EQ(map.walls.size(), 10u);
  double longest = 0.0;
  for (const Segment& s : map.walls) longest = std::max(longest, (s.b - s.a).norm());
  EXPECT_DOUBLE_EQ(longest, 1.5);
}

TEST(RosMapTest, ImageOnTheBorderGetsClosedByThePadding) {
  const std::string dir = test::TempDir("ros_border");
  WriteFile(dir + "/map.pgm", Pgm(2, 2, {0, 0, 0, 0}));
  WriteFile(dir + "/map.yaml", MapYaml("map.pgm"));
  EXPECT_EQ(LoadWorld(dir + "/map.yaml").walls.size(), 4u);
}

TEST(RosMapTest, ResolvesRelativeImagePathAgainstTheYamlFolder) {
  const std::string dir = test::TempDir("ros_relative");
  std::filesystem::create_directories(dir + "/maps/img");
  WriteFile(dir + "/maps/img/a.pgm", Pgm(4, 2, {0, 254, 205, 166, 205, 254, 254, 165}));
  WriteFile(dir + "/maps/room.yaml", MapYaml("img/a.pgm"));
  const StaticMap map = LoadWorld(dir + "/maps/room.yaml");
  ExpectCornerPattern(map);
  EXPECT_EQ(map.name, "room");
}

struct PngCase {
  const char* label;
  int depth;
  int color;
  std::vector<std::string> rows;
  std::string palette;
};

TEST(RosMapTest, DecodesPngColourTypesAndBitDepths) {
  const std::string dir = test::TempDir("ros_png");
  const std::string g16 = std::string("\x00\x00\xff\xff\xcd\x00\xff\xff", 8);
  const std::vector<PngCase> cases = {
      {"grey8", 8, 0, {std::string("\x00\xfe\xcd\xa6", 4), std::string("\xcd\xfe\xfe\xa5", 4)}, ""},
      {"grey1", 1, 0, {std::string("\x70", 1), std::string("\xe0", 1)}, ""},
      {"grey16", 16, 0, {g16, std::string("\xff\xff\xff\xff\xff\xff\x00\x10", 8)}, ""},
      {"palette4",
       4,
       3,
       {std::string("\x01\x11", 2), std::string("\x11\x10", 2)},
       std::string("\xff\xff\xff\x00\x00\x00", 6)},
      {"rgb8",
       8,
       2,
       {std::string("\x00\x00\x00\xff\xff\xff\xff\xff\xff\xff\xff\xff", 12),
        std::string("\xff\xff\xff\xff\xff\xff\xff\xff\xff\x10\x20\x30", 12)},
       ""},
      {"rgba8",
       8,
       6,
       {std::string("\x00\x00\x00\xff\xff\xff\xff\x00\xff\xff\xff\x80\xff\xff\xff\xff", 16),
        std::string("\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\x00\x00\x00\x00", 16)},
       ""},
  };
  for (const PngCase& c : cases) {
    SCOPED_TRACE(c.label);
    const std::string name = std::string(c.label) + ".png";
    WriteFile(dir + "/" + name, Png(4, 2, c.depth, c.color, c.rows, c.palette));
    WriteFile(dir + "/" + c.label + ".yaml", MapYaml(name));
    const StaticMap map = LoadWorld(dir + "/" + c.label + ".yaml");
    if (std::string(c.label) == "palette4") {
      // Indices row 0: 0,1,1,1 → white, black, black, black; row 1: 1,1,1,0.
      EXPECT_FALSE(map.grid.Occupied(0, 1));
      EXPECT_TRUE(map.grid.Occupied(1, 1));
      EXPECT_TRUE(map.grid.Occupied(0, 0));
      EXPECT_FALSE(map.grid.Occupied(3, 0));
    } else if (std::string(c.label) == "grey1") {
      // Bits row 0: 0111 → black then white; row 1: 1110.
      EXPECT_TRUE(map.grid.Occupied(0, 1));
      EXPECT_FALSE(map.grid.Occupied(1, 1));
      EXPECT_TRUE(map.grid.Occupied(3, 0));
      EXPECT_FALSE(map.grid.Occupied(2, 0));
    } else {
      ExpectCornerPattern(map);
    }
  }
}

TEST(RosMapTest, RejectsBadYaml) {
  const std::string dir = test::TempDir("ros_bad_yaml");
  WriteFile(dir + "/map.pgm", Pgm(4, 2, std::vector<std::uint8_t>(8, 254)));
  struct Case {
    const char* label;
    std::string yaml;
    int line;
    const char* key;
    const char* says;
  };
  const std::vector<Case> cases = {
      {"unknown key", MapYaml("map.pgm", "colour: red\n"), 7, "colour", "unknown key"},
      {"wrong type", "image: map.pgm\nresolution: fine\norigin: [0, 0, 0]\n", 2, "resolution",
       "expected a number"},
      {"nan", "image: map.pgm\nresolution: .nan\norigin: [0, 0, 0]\n", 2, "resolution", "finite"},
      {"origin size", "image: map.pgm\nresolution: 0.1\norigin: [0, 0]\n", 3, "origin",
       "expected 3 numbers"},
      {"yaw", "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0.5]\n", 3, "origin", "yaw"},
      {"negate", "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 2\n", 4, "negate",
       "0 or 1"},
      {"thresholds", "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: 0.7\n", 4,
       "free_thresh", "occupied_thresh"},
      {"zero resolution", "image: map.pgm\nresolution: 0\norigin: [0, 0, 0]\n", 2, "resolution",
       "must be in [0.001, 1000]"},
      {"denormal resolution", "image: map.pgm\nresolution: 1e-320\norigin: [0, 0, 0]\n", 2,
       "resolution", "must be in [0.001, 1000]"},
      {"missing image", "image: nothere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n", 1, "image",
       "cannot open image"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.label);
    const std::string path = dir + "/bad.yaml";
    WriteFile(path, c.yaml);
    const InputError e = CatchInputError([&] { LoadWorld(path); });
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), c.line);
    EXPECT_EQ(e.key(), c.key);
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path + ":" + std::to_string(c.line) + ": " + c.key),
              std::string::npos)
        << e.what();
  }
}

TEST(RosMapTest, RejectsMissingYamlFile) {
  const std::string path = test::TempDir("ros_missing") + "/none.yaml";
  const InputError e = CatchInputError([&] { LoadWorld(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
}

TEST(RosMapTest, RejectsCorruptImages) {
  const std::string dir = test::TempDir("ros_corrupt");
  const std::string good_png =
      Png(4, 2, 8, 0, {std::string("\x00\xfe\xcd\xa6", 4), std::string("\xcd\xfe\xfe\xa5", 4)});
  std::string bad_crc = good_png;
  bad_crc[40] ^= 0x55;  // inside IDAT
  const std::vector<std::pair<std::string, std::string>> images = {
      {"truncated P5", Pgm(4, 2, {0, 254, 205})},
      {"truncated P2", "P2\n4 2\n255\n0 1 2\n"},
      {"bad header", "P5\n4 x\n255\n"},
      {"above maxval", "P2\n2 1\n100\n50 200\n"},
      {"zero width", "P5\n0 2\n255\n"},
      {"no header", "P5"},
      {"truncated png", good_png.substr(0, good_png.size() - 30)},
      {"png bad crc", bad_crc},
      {"not an image", "GIF89a...."},
  };
  for (const auto& [label, bytes] : images) {
    SCOPED_TRACE(label);
    WriteFile(dir + "/img.bin", bytes);
    WriteFile(dir + "/map.yaml", "resolution: 0.1\nimage: img.bin\norigin: [0, 0, 0]\n");
    const InputError e = CatchInputError([&] { LoadWorld(dir + "/map.yaml"); });
    EXPECT_EQ(e.file(), dir + "/map.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "image");
    EXPECT_NE(std::string(e.what()).find("img.bin"), std::string::npos) << e.what();
  }
}

TEST(RosMapTest, RejectsFileThatIsNeitherFormat) {
  const std::string dir = test::TempDir("ros_neither");
  WriteFile(dir + "/x.yaml", "resolution: 0.1\n");
  const InputError e = CatchInputError([&] { LoadWorld(dir + "/x.yaml"); });
  EXPECT_NE(std::string(e.what()).find("walls"), std::string::npos);
}

struct ArenaMap {
  const char* yaml;
  std::size_t expected_segments;
  std::array<double, 4> image_extent;      // min x, min y, max x, max y of the image [m]
  std::array<double, 4> structure_extent;  // bounding box of the walls (notes §1.1) [m]
};

TEST(RosMapTest, ArenaMapsMatchFlatlandSegmentCountsAndExtents) {
  const std::vector<ArenaMap> maps = {
      {"maps/map_empty/map.yaml", 12, {0.0, 0.0, 31.3, 24.05}, {0.0, 0.0, 31.3, 24.05}},
      {"maps/factory/map.yaml", 790, {-30, -30, 30, 30}, {-9.0, -9.5, 29.7, 9.9}},
      {"maps/arena_hospital_large/map.yaml", 3162, {-25, -25, 25, 25}, {-17.3, -12.3, 17.3, 12.3}},
  };
  for (const ArenaMap& m : maps) {
    SCOPED_TRACE(m.yaml);
    const std::string path = test::ArenaPath(m.yaml);
    if (path.empty()) GTEST_SKIP() << "Arena data not available (../shared/arena)";
    const StaticMap map = LoadWorld(path);
    std::printf("[ arena    ] %s: %zu wall segments\n", m.yaml, map.walls.size());
    EXPECT_NEAR(static_cast<double>(map.walls.size()), static_cast<double>(m.expected_segments),
                0.02 * m.expected_segments + 2);
    EXPECT_NEAR(map.min.x(), m.image_extent[0], 1e-9);
    EXPECT_NEAR(map.min.y(), m.image_extent[1], 1e-9);
    EXPECT_NEAR(map.max.x(), m.image_extent[2], 1e-9);
    EXPECT_NEAR(map.max.y(), m.image_extent[3], 1e-9);
    Eigen::Vector2d lo = map.walls.front().a;
    Eigen::Vector2d hi = lo;
    for (const Segment& s : map.walls) {
      lo = lo.cwiseMin(s.a).cwiseMin(s.b);
      hi = hi.cwiseMax(s.a).cwiseMax(s.b);
    }
    EXPECT_NEAR(lo.x(), m.structure_extent[0], 0.25);
    EXPECT_NEAR(lo.y(), m.structure_extent[1], 0.25);
    EXPECT_NEAR(hi.x(), m.structure_extent[2], 0.25);
    EXPECT_NEAR(hi.y(), m.structure_extent[3], 0.25);
  }
}

}  // namespace
}  // namespace dgap::sim
