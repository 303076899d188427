// SPDX-License-Identifier: MIT
#include "dgap/render/label_layout.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace dgap::render {
namespace {

TEST(PlaceLabels, PlacesAlone) {
  const std::vector<LabelRequest> labels = {{{50.0, 50.0}, 20, 10, 0.0}};
  const auto placed = PlaceLabels(labels, 100, 100, {});
  ASSERT_TRUE(placed[0].has_value());
  EXPECT_EQ(placed[0]->x, 54);  // right of the anchor, above it
  EXPECT_EQ(placed[0]->y, 36);
}

TEST(PlaceLabels, NoTwoPlacedLabelsOverlap) {
  // Nine labels on nearly the same anchor: at most four spots exist, none may overlap.
  std::vector<LabelRequest> labels;
  for (int i = 0; i < 9; ++i) labels.push_back({{50.0 + i, 50.0}, 30, 12, static_cast<double>(i)});
  const auto placed = PlaceLabels(labels, 200, 200, {});
  std::vector<PixelBox> boxes;
  for (const auto& p : placed) {
    if (p) boxes.push_back(*p);
  }
  EXPECT_GE(boxes.size(), 2u);
  EXPECT_LT(boxes.size(), labels.size());
  for (std::size_t a = 0; a < boxes.size(); ++a) {
    for (std::size_t b = a + 1; b < boxes.size(); ++b) EXPECT_FALSE(boxes[a].Overlaps(boxes[b]));
  }
}

TEST(PlaceLabels, HigherPriorityWins) {
  // Two labels competing for the only free spot: the lower priority value keeps it.
  const std::vector<LabelRequest> labels = {{{5.0, 5.0}, 20, 10, 2.0}, {{5.0, 5.0}, 20, 10, 1.0}};
  const auto placed = PlaceLabels(labels, 40, 30, {});
  EXPECT_FALSE(placed[0].has_value());
  EXPECT_TRUE(placed[1].has_value());
}

TEST(PlaceLabels, AvoidsBlockedBoxesAndTheBorder) {
  const std::vector<PixelBox> blocked = {{0, 0, 100, 40}};
  const std::vector<LabelRequest> labels = {{{50.0, 45.0}, 20, 10, 0.0},
                                            {{98.0, 90.0}, 20, 10, 0.0}};
  const auto placed = PlaceLabels(labels, 100, 100, blocked);
  ASSERT_TRUE(placed[0].has_value());
  EXPECT_FALSE(placed[0]->Overlaps(blocked[0]));
  ASSERT_TRUE(placed[1].has_value());
  EXPECT_LE(placed[1]->x + placed[1]->width, 100);  // moved to the anchor's left
}

}  // namespace
}  // namespace dgap::render
