// SPDX-License-Identifier: MIT
#include "dgap/tools/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace dgap::tools {
namespace {

TEST(Statistics, MedianAndMean) {
  EXPECT_DOUBLE_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_TRUE(std::isnan(Median({})));
  const std::vector<double> v{1.0, 2.0, 6.0};
  EXPECT_DOUBLE_EQ(Mean(v), 3.0);
}

TEST(Statistics, BootstrapIsSeededAndBracketsTheMean) {
  std::vector<double> v;
  for (int i = 1; i <= 10; ++i) v.push_back(i);
  const MeanInterval a = BootstrapMeanInterval95(v, 7);
  const MeanInterval b = BootstrapMeanInterval95(v, 7);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LT(a.low, 5.5);
  EXPECT_GT(a.high, 5.5);
  // The standard error of the mean is 2.87/√10 ≈ 0.91: the interval is about ±1.8 wide.
  EXPECT_NEAR(a.high - a.low, 2.0 * 1.96 * 0.908, 0.6);
  const std::vector<double> one{4.0};
  EXPECT_DOUBLE_EQ(BootstrapMeanInterval95(one, 1).low, 4.0);
  EXPECT_DOUBLE_EQ(BootstrapMeanInterval95(one, 1).high, 4.0);
}

TEST(Statistics, ExactMcNemarIsTheTwoSidedBinomialTestOfTheDiscordantPairs) {
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 5), 2.0 / 32.0);
  EXPECT_NEAR(McNemarExactP(1, 9), 22.0 / 1024.0, 1e-12);  // 2·(1 + 10)/2¹⁰
  EXPECT_NEAR(McNemarExactP(9, 1), 22.0 / 1024.0, 1e-12);
  EXPECT_DOUBLE_EQ(McNemarExactP(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 0), 1.0);
}

TEST(Statistics, WilcoxonExactForSmallSamplesWithoutTies) {
  const std::vector<double> all_up{1, 2, 3, 4, 5};
  const WilcoxonResult a = WilcoxonSignedRank(all_up);
  EXPECT_EQ(a.n, 5);
  EXPECT_DOUBLE_EQ(a.w_plus, 15.0);
  EXPECT_TRUE(a.exact);
  EXPECT_DOUBLE_EQ(a.p_value, 2.0 / 32.0);
  // W+ = 13: the subsets of {1..5} with a sum ≥ 13 are the complements of {}, {1}, {2}.
  const std::vector<double> one_down{1, -2, 3, 4, 5, 0};  // the zero is dropped
  const WilcoxonResult b = WilcoxonSignedRank(one_down);
  EXPECT_EQ(b.n, 5);
  EXPECT_DOUBLE_EQ(b.w_plus, 13.0);
  EXPECT_DOUBLE_EQ(b.p_value, 6.0 / 32.0);
  EXPECT_DOUBLE_EQ(WilcoxonSignedRank(std::vector<double>{0.0, 0.0}).p_value, 1.0);
}

TEST(Statistics, WilcoxonNormalApproximationWithTies) {
  // |d| ranks 1.5, 1.5, 3.5, 3.5, 5; all positive: W+ = 15, E = 7.5,
  // Var = 5·6·11/24 − (6 + 6)/48 = 13.5.
  const std::vector<double> d{1, 1, 2, 2, 3};
  const WilcoxonResult w = WilcoxonSignedRank(d);
  EXPECT_FALSE(w.exact);
  EXPECT_DOUBLE_EQ(w.w_plus, 15.0);
  EXPECT_NEAR(w.p_value, std::erfc(7.5 / std::sqrt(13.5) / std::sqrt(2.0)), 1e-12);
}

TEST(Statistics, HolmMultipliesTheSortedPValuesAndKeepsThemMonotone) {
  const std::vector<double> p{0.01, 0.04, 0.03};
  const std::vector<double> adjusted = HolmAdjust(p);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.03);  // 3 · 0.01
  EXPECT_DOUBLE_EQ(adjusted[2], 0.06);  // 2 · 0.03
  EXPECT_DOUBLE_EQ(adjusted[1], 0.06);  // 1 · 0.04, raised to the previous 0.06
  EXPECT_DOUBLE_EQ(HolmAdjust(std::vector<double>{0.6, 0.9})[0], 1.0);
}

/// scipy.stats.wilcoxon's two-sided p-value of `d` from the first python3 (on PATH, else
/// Debian's) that imports scipy; "" when none does.
std::string ScipyWilcoxon(const std::string& d) {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    const std::string command = std::string(python) +
                                " -c \"import scipy.stats as s; print(repr(s.wilcoxon(" + d +
                                ").pvalue))\" 2>/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) continue;
    char buffer[64] = {};
    const bool read = std::fgets(buffer, sizeof buffer, pipe) != nullptr;
    if (pclose(pipe) == 0 && read) return buffer;
  }
  return "";
}

TEST(Statistics, WilcoxonAgreesWithScipy) {
  // Exact (8 differences) and the normal approximation (60 differences, beyond the exact
  // range); neither has ties or zeros, where scipy versions differ in their choice.
  std::vector<double> many;
  for (int k = 0; k < 60; ++k) many.push_back((k + 1) * 0.37 * (k % 3 == 0 ? -1.0 : 1.0));
  const struct {
    std::string python;
    std::vector<double> d;
  } cases[] = {
      {"[1.5, -0.2, 3.1, 4.7, 0.9, -2.2, 5.3, 6.1]", {1.5, -0.2, 3.1, 4.7, 0.9, -2.2, 5.3, 6.1}},
      {"[(k + 1) * 0.37 * (-1.0 if k % 3 == 0 else 1.0) for k in range(60)]", many},
  };
  for (const auto& c : cases) {
    const std::string expected = ScipyWilcoxon(c.python);
    if (expected.empty())
      GTEST_SKIP() << "python3 with scipy not found (apt install python3-scipy)";
    EXPECT_NEAR(WilcoxonSignedRank(c.d).p_value, std::stod(expected), 1e-9) << c.python;
  }
}

}  // namespace
}  // namespace dgap::tools
