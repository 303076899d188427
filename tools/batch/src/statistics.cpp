// SPDX-License-Identifier: MIT
#include "dgap/tools/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "dgap/sim/random.hpp"

namespace dgap::tools {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Quantile q of sorted values, linear interpolation between order statistics.
double Quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(at));
  const std::size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (at - static_cast<double>(i)) * (sorted[j] - sorted[i]);
}

/// P(W+ ≤ w) and P(W+ ≥ w) under the null for ranks 1..n, by counting subsets per sum.
double ExactTwoSidedP(int n, double w_plus) {
  const int max_sum = n * (n + 1) / 2;
  std::vector<double> count(static_cast<std::size_t>(max_sum) + 1, 0.0);
  count[0] = 1.0;
  for (int rank = 1; rank <= n; ++rank) {
    for (int s = max_sum; s >= rank; --s) count[s] += count[s - rank];
  }
  const double total = std::ldexp(1.0, n);
  const int w = static_cast<int>(std::lround(w_plus));
  double below = 0.0;
  for (int s = 0; s <= w; ++s) below += count[s];
  double above = 0.0;
  for (int s = w; s <= max_sum; ++s) above += count[s];
  return std::min(1.0, 2.0 * std::min(below, above) / total);
}

double NormalTwoSidedP(double z) { return std::erfc(std::abs(z) / std::sqrt(2.0)); }

}  // namespace

double Median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

double Mean(std::span<const double> values) {
  if (values.empty()) return kNaN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

MeanInterval BootstrapMeanInterval95(std::span<const double> values, std::uint64_t seed,
                                     int resamples) {
  if (values.empty()) return {kNaN, kNaN};
  sim::Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& mean : means) {
    double sum = 0.0;
    for (std::size_t k = 0; k < values.size(); ++k) sum += values[rng.Index(values.size())];
    mean = sum / static_cast<double>(values.size());
  }
  std::sort(means.begin(), means.end());
  return {Quantile(means, 0.025), Quantile(means, 0.975)};
}

double McNemarExactP(int b, int c) {
  const int n = b + c;
  if (n == 0) return 1.0;
  const int k = std::min(b, c);
  // P(X ≤ k) for X ~ Binomial(n, ½), through log-binomial coefficients (n may be large).
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     n * std::log(2.0));
  }
  return std::min(1.0, 2.0 * tail);
}

WilcoxonResult WilcoxonSignedRank(std::span<const double> differences) {
  std::vector<double> d;
  for (const double x : differences) {
    if (x != 0.0) d.push_back(x);
  }
  WilcoxonResult result;
  result.n = static_cast<int>(d.size());
  if (d.empty()) return result;
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&d](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  std::vector<double> rank(d.size());
  double tie_term = 0.0;  // Σ (t³ − t) over groups of tied |d|
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    const double average = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = average;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0.0) result.w_plus += rank[i];
  }
  const double n = static_cast<double>(result.n);
  result.exact = result.n <= 50 && tie_term == 0.0;
  if (result.exact) {
    result.p_value = ExactTwoSidedP(result.n, result.w_plus);
    return result;
  }
  const double mean = n * (n + 1.0) / 4.0;
  const double variance = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0;
  result.p_value =
      variance > 0.0 ? NormalTwoSidedP((result.w_plus - mean) / std::sqrt(variance)) : 1.0;
  return result;
}

std::vector<double> HolmAdjust(std::span<const double> p_values) {
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    const double scaled = std::min(1.0, static_cast<double>(m - j) * p_values[order[j]]);
    running = std::max(running, scaled);
    adjusted[order[j]] = running;
  }
  return adjusted;
}

}  // namespace dgap::tools
