// SPDX-License-Identifier: MIT
// The OSMesa backend (osmesa_context.cpp) through the OffscreenContext interface it implements.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "dgap/render/gl_context.hpp"

namespace dgap::render {
namespace {

TEST(OsmesaContextTest, CreatesAContextOfTheRequestedSize) {
  const auto context = CreateOffscreenContext(64, 32);
  ASSERT_NE(context, nullptr);
  EXPECT_EQ(context->width(), 64);
  EXPECT_EQ(context->height(), 32);
  EXPECT_EQ(context->description().rfind("OSMesa", 0), 0u) << context->description();
  std::vector<std::uint8_t> rgba(64 * 32 * 4, 7);
  context->ReadPixels(rgba.data());  // fills the caller's buffer, row 0 at the top
}

TEST(OsmesaContextTest, TwoContextsTakeTurnsBeingCurrent) {
  const auto a = CreateOffscreenContext(16, 16);
  const auto b = CreateOffscreenContext(32, 16);
  EXPECT_NO_THROW(a->MakeCurrent());
  EXPECT_NO_THROW(b->MakeCurrent());
  EXPECT_NO_THROW(a->MakeCurrent());
  EXPECT_EQ(b->width(), 32);
}

TEST(OsmesaContextTest, RejectsSizesOutsideWhatOsmesaAllows) {
  EXPECT_THROW(CreateOffscreenContext(0, 16), std::invalid_argument);
  EXPECT_THROW(CreateOffscreenContext(16, -1), std::invalid_argument);
  EXPECT_THROW(CreateOffscreenContext(16385, 16), std::invalid_argument);
}

}  // namespace
}  // namespace dgap::render
