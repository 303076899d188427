// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "dgap/tools/bench.hpp"

namespace dgap::tools {
namespace {

TEST(NaturalLess, OrdersDigitRunsByValue) {
  EXPECT_TRUE(NaturalLess("2", "10"));
  EXPECT_FALSE(NaturalLess("10", "2"));
  EXPECT_TRUE(NaturalLess("hospital_09", "hospital_10"));
  EXPECT_TRUE(NaturalLess("a", "b"));
  EXPECT_TRUE(NaturalLess("a", "a1"));
  EXPECT_FALSE(NaturalLess("a1", "a1"));
}

TEST(NaturalLess, IsAStrictWeakOrderThatSortsNumberedNamesByNumber) {
  std::vector<std::string> names = {"x10", "x9", "y1", "x100", "x09b", "x", "x9a"};
  std::sort(names.begin(), names.end(), NaturalLess);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "x9", "x9a", "x09b", "x10", "x100", "y1"}));
  for (const auto& a : names) EXPECT_FALSE(NaturalLess(a, a)) << a;
}

}  // namespace
}  // namespace dgap::tools
