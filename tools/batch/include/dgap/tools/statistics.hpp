// SPDX-License-Identifier: MIT
#pragma once

// The statistics of summaries and `dgap compare`: median, a seeded percentile bootstrap of the
// mean, the exact McNemar test, the Wilcoxon signed-rank test and Holm's correction. Every
// result is a pure function of its input (the bootstrap's seed included).

#include <cstdint>
#include <span>
#include <vector>

namespace dgap::tools {

/// Median of `values` (mean of the middle two for an even count); NaN when empty.
double Median(std::vector<double> values);

/// Mean of `values`; NaN when empty.
double Mean(std::span<const double> values);

struct MeanInterval {
  double low{0.0};
  double high{0.0};
};

/// The 95 % percentile bootstrap interval of the mean: `resamples` resamples with replacement
/// drawn from sim::Rng(seed), the 2.5 % and 97.5 % quantiles (linear interpolation) of their
/// means. A single value gives [value, value]; NaN bounds when empty.
MeanInterval BootstrapMeanInterval95(std::span<const double> values, std::uint64_t seed,
                                     int resamples = 2000);

/// Exact (binomial) McNemar test, two-sided: `b` and `c` the discordant pairs (A succeeded
/// and B did not, and the reverse). p = min(1, 2·P(X ≤ min(b, c))), X ~ Binomial(b + c, ½);
/// 1 without discordant pairs.
double McNemarExactP(int b, int c);

struct WilcoxonResult {
  int n{0};             ///< non-zero differences (zeros are dropped, Wilcoxon's method)
  double w_plus{0.0};   ///< sum of the ranks of the positive differences
  double p_value{1.0};  ///< two-sided; 1 when n == 0
  bool exact{false};    ///< exact null distribution (n ≤ 50, no ties) or normal approximation
};

/// Wilcoxon signed-rank test of paired differences against a median of 0: ranks of |d| with
/// ties averaged; exact when n ≤ 50 without ties, else the normal approximation with the tie
/// correction of the variance and no continuity correction (scipy.stats.wilcoxon's defaults).
WilcoxonResult WilcoxonSignedRank(std::span<const double> differences);

/// Holm–Bonferroni adjusted p-values, in the order given: the i-th smallest p becomes
/// max over j ≤ i of min(1, (m − j + 1)·p_(j)).
std::vector<double> HolmAdjust(std::span<const double> p_values);

}  // namespace dgap::tools
