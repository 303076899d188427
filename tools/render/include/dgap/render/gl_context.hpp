// SPDX-License-Identifier: MIT
#pragma once

// An off-screen OpenGL context with its own RGBA colour buffer, no display needed. The only
// implementation today is OSMesa (osmesa_context.cpp, the one file that includes GL/osmesa.h);
// Mesa >= 25.1 dropped OSMesa, so an EGL-surfaceless backend may be added behind this interface.
// A context is current on one thread at a time; it is not thread-safe.

#include <cstdint>
#include <memory>
#include <string>

namespace dgap::render {

/// A compatibility-profile GL context (fixed-function GL 1.x/2.1 available) rendering off-screen.
class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;

  /// Makes this context current on the calling thread, bound to its own colour buffer.
  /// @throws std::runtime_error if the backend refuses.
  virtual void MakeCurrent() = 0;

  /// Finishes all GL work and copies the colour buffer into `rgba` (width*height*4 bytes, row 0 =
  /// top). Precondition: the context is current.
  virtual void ReadPixels(std::uint8_t* rgba) = 0;

  /// Buffer width [px].
  virtual int width() const = 0;
  /// Buffer height [px].
  virtual int height() const = 0;
  /// Human-readable backend description, e.g. "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), 4.5".
  virtual std::string description() const = 0;
};

/// Creates an off-screen context of width × height pixels and makes it current.
/// @throws std::invalid_argument for a non-positive or too large size.
/// @throws std::runtime_error with the backend's reason when no context can be created.
std::unique_ptr<OffscreenContext> CreateOffscreenContext(int width, int height);

}  // namespace dgap::render
