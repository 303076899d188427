// SPDX-License-Identifier: MIT
// OSMesa backend of OffscreenContext: the only file of the project that includes GL/osmesa.h.
// OSMesa renders into its own resources and copies into the caller's buffer on glFinish, so
// ReadPixels finishes first. OSMESA_Y_UP = 0 makes that copy top-row-first, ready for PNG.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "dgap/render/gl_context.hpp"

namespace dgap::render {
namespace {

constexpr int kMaxSide = 16384;  // OSMesa's usual OSMESA_MAX_WIDTH/HEIGHT

class OsmesaContext final : public OffscreenContext {
 public:
  OsmesaContext(int width, int height)
      : width_(width),
        height_(height),
        buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    // No depth, stencil or accumulation buffer: the renderer draws in painter's order.
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error(
          "cannot create an OSMesa off-screen GL context (OSMesaCreateContextExt returned null; "
          "is libosmesa6 with the llvmpipe driver installed? GALLIUM_DRIVER may override it)");
    }
    MakeCurrent();
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }

  ~OsmesaContext() override { OSMesaDestroyContext(context_); }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void MakeCurrent() override {
    if (OSMesaGetCurrentContext() == context_) return;
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
      throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                               std::to_string(height_) + " RGBA buffer");
    }
  }

  void ReadPixels(std::uint8_t* rgba) override {
    glFinish();
    std::memcpy(rgba, buffer_.data(), buffer_.size());
  }

  int width() const override { return width_; }
  int height() const override { return height_; }

  std::string description() const override {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string("OSMesa: ") + (renderer ? renderer : "?") + ", " + (version ? version : "?");
  }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;  // colour buffer bound to the context
  OSMesaContext context_{nullptr};
};

}  // namespace

std::unique_ptr<OffscreenContext> CreateOffscreenContext(int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    throw std::invalid_argument("off-screen context size must be in [1, " +
                                std::to_string(kMaxSide) + "] per side (got " +
                                std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace dgap::render
