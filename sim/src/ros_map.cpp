// SPDX-License-Identifier: MIT
// Reader for ROS map_server maps (YAML + PGM/PNG), with flatland's wall rule: a pixel is an
// obstacle when its brightness/255 (after `negate`) is below occupied_thresh, so the unknown grey
// 205 is free space; walls are edge segments on the pixel boundaries between obstacle and
// non-obstacle pixels, merged into maximal runs per row and per column, with the image padded
// by a one-pixel free border.

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "static_map_loaders.hpp"

namespace dgap::sim {

namespace {

/// Map images larger than this are rejected (5000 × 5000 px, e.g. 250 × 250 m at 5 cm; the
/// Arena maps are far below it): bounded time and memory on hostile files.
constexpr long long kMaxPixels = 25'000'000;
/// Wall edges per map: the Arena maps have at most 3162; a noise image has one per pixel, and
/// the global path's clearance field costs ~600 cell visits per edge.
constexpr std::size_t kMaxWallEdges = 100'000;
/// No image file is read beyond this: a 16-bit P5 at kMaxPixels plus its header. (An ASCII P2
/// or a PNG of that size would be larger or much smaller; neither is a legitimate map.)
constexpr std::uintmax_t kMaxImageBytes = 2 * kMaxPixels + 4096;

/// 8-bit grey image, row 0 at the top.
struct GreyImage {
  int width{0};
  int height{0};
  std::vector<std::uint8_t> pixels;
};

/// Error in the image file itself; turned into an InputError at the YAML's `image` key.
struct ImageError {
  std::string what;
};

// ---- PGM (P5 binary and P2 ASCII; '#' comments anywhere between header tokens) ----

class PgmParser {
 public:
  explicit PgmParser(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}

  GreyImage Parse() {
    if (bytes_.size() < 2 || bytes_[0] != 'P' || (bytes_[1] != '5' && bytes_[1] != '2')) {
      throw ImageError{"not a PGM file (expected magic P5 or P2)"};
    }
    const bool binary = bytes_[1] == '5';
    pos_ = 2;
    GreyImage image;
    image.width = static_cast<int>(Number("width", 1, 1'000'000));
    image.height = static_cast<int>(Number("height", 1, 1'000'000));
    if (static_cast<long long>(image.width) * image.height > kMaxPixels) {
      throw ImageError{"image of " + std::to_string(image.width) + " × " +
                       std::to_string(image.height) + " pixels exceeds the limit of " +
                       std::to_string(kMaxPixels)};
    }
    const long maxval = Number("maxval", 1, 65535);
    const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
    // Before allocating: the file must hold the raster its header declares (P2: at least a
    // digit and a separator per value).
    const std::size_t least = binary ? count * (maxval < 256 ? 1 : 2) : 2 * count - 1;
    if (bytes_.size() - pos_ < least) {
      throw ImageError{"truncated PGM: the header declares " + std::to_string(image.width) + " × " +
                       std::to_string(image.height) + " pixels, the file is too short"};
    }
    image.pixels.resize(count);
    if (binary) {
      // Exactly one whitespace byte separates maxval from the raster.
      if (pos_ >= bytes_.size() || !std::isspace(bytes_[pos_])) {
        throw ImageError{"truncated PGM header"};
      }
      ++pos_;
      const std::size_t bps = maxval < 256 ? 1 : 2;
      if (bytes_.size() - pos_ < count * bps) {
        throw ImageError{"truncated PGM: expected " + std::to_string(count * bps) +
                         " bytes of pixel data, found " + std::to_string(bytes_.size() - pos_)};
      }
      for (std::size_t i = 0; i < count; ++i) {
        const std::uint8_t* p = &bytes_[pos_ + i * bps];
        image.pixels[i] = Scale(bps == 1 ? p[0] : (p[0] << 8) | p[1], maxval);
      }
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        if (!SkipToToken()) {
          throw ImageError{"truncated PGM: expected " + std::to_string(count) + " values, found " +
                           std::to_string(i)};
        }
        image.pixels[i] = Scale(Number("pixel value", 0, 65535), maxval);
      }
    }
    return image;
  }

 private:
  /// Skips whitespace and comments; false at end of file.
  bool SkipToToken() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (std::isspace(bytes_[pos_])) {
        ++pos_;
      } else {
        return true;
      }
    }
    return false;
  }

  long Number(const char* what, long lo, long hi) {
    if (!SkipToToken()) throw ImageError{std::string("truncated PGM header: missing ") + what};
    long value = 0;
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && std::isdigit(bytes_[pos_]) && value <= hi) {
      value = value * 10 + (bytes_[pos_++] - '0');
    }
    if (pos_ == start ||
        (pos_ < bytes_.size() && !std::isspace(bytes_[pos_]) && bytes_[pos_] != '#')) {
      throw ImageError{std::string("corrupt PGM: bad ") + what};
    }
    if (value < lo || value > hi) {
      throw ImageError{std::string("corrupt PGM: ") + what + " " + std::to_string(value) +
                       " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
    }
    return value;
  }

  static std::uint8_t Scale(long v, long maxval) {
    if (v > maxval) throw ImageError{"corrupt PGM: pixel value above maxval"};
    return static_cast<std::uint8_t>(maxval == 255 ? v : (v * 255 + maxval / 2) / maxval);
  }

  const std::vector<std::uint8_t>& bytes_;
  std::size_t pos_{0};
};

// ---- PNG via libpng: any colour type and bit depth, converted to 8-bit grey ----

struct PngSource {
  const std::vector<std::uint8_t>* bytes{nullptr};
  std::size_t pos{0};
  char error[256]{};
};

void PngFail(png_structp png, png_const_charp message) {
  auto* source = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(source->error, sizeof source->error, "%s", message);
  png_longjmp(png, 1);
}

void PngIgnoreWarning(png_structp /*png*/, png_const_charp /*message*/) {}

void PngRead(png_structp png, png_bytep out, png_size_t length) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (source->bytes->size() - source->pos < length) png_error(png, "truncated file");
  std::memcpy(out, source->bytes->data() + source->pos, length);
  source->pos += length;
}

/// Decoded rows before grey conversion. Lives in the caller's frame, so a longjmp out of libpng
/// never skips a destructor.
struct PngRaster {
  png_uint_32 width{0};
  png_uint_32 height{0};
  int channels{0};
  std::vector<png_byte> data;
  std::vector<png_bytep> rows;
};

/// C-style decode: returns false with source->error set on any libpng error.
bool DecodePng(PngSource* source, PngRaster* raster) {
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, source, PngFail, PngIgnoreWarning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, source, PngRead);
  png_read_info(png, info);
  const int color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (depth == 16) png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  raster->width = png_get_image_width(png, info);
  raster->height = png_get_image_height(png, info);
  raster->channels = png_get_channels(png, info);
  if (static_cast<long long>(raster->width) * raster->height > kMaxPixels) {
    png_error(png, "image too large");
  }
  const std::size_t stride = png_get_rowbytes(png, info);
  raster->data.resize(stride * raster->height);
  raster->rows.resize(raster->height);
  for (png_uint_32 r = 0; r < raster->height; ++r) raster->rows[r] = &raster->data[r * stride];
  png_read_image(png, raster->rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

GreyImage ParsePng(const std::vector<std::uint8_t>& bytes) {
  PngSource source;
  source.bytes = &bytes;
  PngRaster raster;
  if (!DecodePng(&source, &raster)) throw ImageError{std::string("corrupt PNG: ") + source.error};
  GreyImage image;
  image.width = static_cast<int>(raster.width);
  image.height = static_cast<int>(raster.height);
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  const int ch = raster.channels;
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      const png_byte* p = raster.rows[r] + static_cast<std::size_t>(c) * ch;
      // Colour to grey with OpenCV's fixed-point BT.601 weights (what flatland's imread used).
      const int grey = ch >= 3 ? (p[0] * 4899 + p[1] * 9617 + p[2] * 1868 + 8192) >> 14 : p[0];
      image.pixels[static_cast<std::size_t>(r) * image.width + c] = static_cast<std::uint8_t>(grey);
    }
  }
  return image;
}

GreyImage ReadImage(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw ImageError{std::filesystem::exists(file, error) ? "not a regular file"
                                                          : "cannot open image: no such file"};
  }
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (error) throw ImageError{"cannot read the image's size: " + error.message()};
  if (size > kMaxImageBytes) {
    throw ImageError{"image file of " + std::to_string(size) + " bytes exceeds the limit of " +
                     std::to_string(kMaxImageBytes)};
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ImageError{"cannot open image"};
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  static constexpr std::uint8_t kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 8 && std::equal(kPngMagic, kPngMagic + 8, bytes.begin())) {
    return ParsePng(bytes);
  }
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2')) {
    return PgmParser(bytes).Parse();
  }
  throw ImageError{"unsupported image format (expected PGM P5/P2 or PNG)"};
}

// ---- walls on pixel boundaries ----

/// obstacle(r, c) for r in [-1, height], c in [-1, width]: outside the image is free.
class PaddedMask {
 public:
  PaddedMask(const std::vector<std::uint8_t>& mask, int width, int height)
      : mask_(mask), width_(width), height_(height) {}
  bool operator()(int r, int c) const {
    return r >= 0 && c >= 0 && r < height_ && c < width_ &&
           mask_[static_cast<std::size_t>(r) * width_ + c] != 0;
  }

 private:
  const std::vector<std::uint8_t>& mask_;
  int width_;
  int height_;
};

/// Appends runs of boundary edges. `along` is the run length, `across` the number of boundary
/// lines; edge(line, k) says whether unit edge k of boundary line `line` separates obstacle
/// from free; emit(line, k0, k1) receives each maximal run [k0, k1).
template <class EdgeFn, class EmitFn>
void MergeRuns(int across, int along, EdgeFn&& edge, EmitFn&& emit) {
  for (int line = 0; line < across; ++line) {
    int start = -1;
    for (int k = 0; k <= along; ++k) {
      const bool on = k < along && edge(line, k);
      if (on && start < 0) start = k;
      if (!on && start >= 0) {
        emit(line, start, k);
        start = -1;
      }
    }
  }
}

void BuildPixelWalls(const std::vector<std::uint8_t>& mask, int w, int h, double res,
                     const Eigen::Vector2d& origin, std::vector<Segment>& walls) {
  const PaddedMask obstacle(mask, w, h);
  // Image row r spans world y in [origin.y + (h-1-r)·res, origin.y + (h-r)·res]; horizontal
  // boundary line `line` (0..h) lies between image rows line-1 and line, at y = origin.y + (h -
  // line)·res. Column boundary `line` (0..w) lies at x = origin.x + line·res.
  MergeRuns(
      h + 1, w, [&](int line, int c) { return obstacle(line - 1, c) != obstacle(line, c); },
      [&](int line, int c0, int c1) {
        const double y = origin.y() + (h - line) * res;
        walls.push_back({{origin.x() + c0 * res, y}, {origin.x() + c1 * res, y}});
      });
  MergeRuns(
      w + 1, h, [&](int line, int r) { return obstacle(r, line - 1) != obstacle(r, line); },
      [&](int line, int r0, int r1) {
        const double x = origin.x() + line * res;
        walls.push_back({{x, origin.y() + (h - r0) * res}, {x, origin.y() + (h - r1) * res}});
      });
}

bool ReadNegate(YamlMap& m) {
  if (!m.Has("negate")) return m.Get<bool>("negate", false);
  const YAML::Node node = m.Node("negate");
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text == "0" || text == "false") return false;
  if (text == "1" || text == "true") return true;
  m.Fail("negate", "expected 0 or 1");
}

}  // namespace

StaticMap LoadRosMap(const YAML::Node& root, const std::string& path) {
  YamlMap m(root, path);
  const std::string image_name = m.Get<std::string>("image");
  const double res = m.Get<double>("resolution");
  const std::vector<double> origin = ReadDoubles(m.Node("origin"), path, "origin", 3);
  const bool negate = ReadNegate(m);
  const double occupied = m.Get<double>("occupied_thresh", 0.65);
  const double free = m.Get<double>("free_thresh", 0.196);
  const std::string mode = m.Get<std::string>("mode", "trinary");
  m.Get<std::string>("type", "");  // Arena's label ("indoor"); not used
  m.Finish();
  if (!(res > 0.0)) m.Fail("resolution", "must be > 0 [m/pixel]");
  if (res > 1000.0) m.Fail("resolution", "must be at most 1000 [m/pixel]");
  if (std::abs(origin[0]) > 1e6 || std::abs(origin[1]) > 1e6) {
    m.Fail("origin", "must be within ±1e6 m");
  }
  if (!(occupied > 0.0 && occupied <= 1.0)) m.Fail("occupied_thresh", "must be in (0, 1]");
  if (!(free >= 0.0 && free < occupied)) m.Fail("free_thresh", "must be in [0, occupied_thresh)");
  if (mode != "trinary" && mode != "scale" && mode != "raw") {
    m.Fail("mode", "expected trinary, scale or raw");
  }
  if (origin[2] != 0.0) {
    m.Fail("origin", "rotated maps are not supported: origin yaw must be 0, got " +
                         std::to_string(origin[2]) + " rad");
  }

  std::filesystem::path image_path(image_name);
  if (image_path.is_relative()) image_path = std::filesystem::path(path).parent_path() / image_path;
  GreyImage image;
  try {
    image = ReadImage(image_path);
  } catch (const ImageError& e) {
    m.Fail("image", image_path.string() + ": " + e.what);
  }

  StaticMap map;
  const std::filesystem::path yaml_path(path);
  map.name = yaml_path.stem() == "map" && yaml_path.has_parent_path()
                 ? yaml_path.parent_path().filename().string()
                 : yaml_path.stem().string();
  const int w = image.width;
  const int h = image.height;
  map.min = {origin[0], origin[1]};
  map.max = map.min + res * Eigen::Vector2d(w, h);

  // Obstacle mask in image order (row 0 on top), then the grid in world order (row 0 at the
  // bottom).
  std::vector<std::uint8_t> mask(image.pixels.size());
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const double v = image.pixels[i] / 255.0;
    mask[i] = (negate ? 1.0 - v : v) < occupied ? 1 : 0;
  }
  OccupancyGrid& g = map.grid;
  g.resolution = res;
  g.origin = map.min;
  g.width = w;
  g.height = h;
  g.cells.resize(mask.size());
  for (int r = 0; r < h; ++r) {
    std::copy_n(&mask[static_cast<std::size_t>(r) * w], w,
                &g.cells[static_cast<std::size_t>(h - 1 - r) * w]);
  }
  BuildPixelWalls(mask, w, h, res, map.min, map.walls);
  if (map.walls.size() > kMaxWallEdges) {
    m.Fail("image", image_path.string() + ": " + std::to_string(map.walls.size()) +
                        " wall edges exceed the limit of " + std::to_string(kMaxWallEdges) +
                        " (a noisy image? the global path costs grow with edges)");
  }
  map.inputs.push_back(image_path.string());
  map.BuildIndex();
  return map;
}

}  // namespace dgap::sim
