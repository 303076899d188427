// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <vector>

#include "dgap/types.hpp"
#include "support/scan_fixtures.hpp"

namespace dgap {
namespace {

TEST(ScanDataTest, NeighbourWrapsOnlyOnAFullCircle) {
  const std::vector<double> ranges(8, 1.0);
  ScanData scan = test::MakeScanData(ranges);
  EXPECT_EQ(scan.Neighbour(3, 2), 5);
  EXPECT_EQ(scan.Neighbour(7, 1), 0);
  EXPECT_EQ(scan.Neighbour(0, -1), 7);
  EXPECT_EQ(scan.Neighbour(1, -10), 7);
  scan.full_circle = false;
  EXPECT_EQ(scan.Neighbour(3, -3), 0);
  EXPECT_EQ(scan.Neighbour(7, 1), -1);
  EXPECT_EQ(scan.Neighbour(0, -1), -1);
}

}  // namespace
}  // namespace dgap
