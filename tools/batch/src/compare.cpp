// SPDX-License-Identifier: MIT
#include "dgap/tools/compare.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/metrics.hpp"
#include "dgap/tools/statistics.hpp"

namespace dgap::tools {

using nlohmann::json;

namespace {

/// "world/scenario" → record of `planner` (error records left out).
std::map<std::string, const json*> ByScenario(const std::vector<json>& records,
                                              const std::string& planner) {
  std::map<std::string, const json*> out;
  for (const json& r : records) {
    if (r.value("planner", std::string()) != planner) continue;
    if (r.value("outcome", std::string("error")) == "error") continue;
    out[r.value("world", std::string()) + "/" + r.value("scenario", std::string())] = &r;
  }
  return out;
}

bool Succeeded(const json& r) { return r.value("outcome", std::string()) == "success"; }
bool ReachedGoal(const json& r) { return r.value("reached_goal", false); }

json SuccessTest(const std::vector<std::pair<const json*, const json*>>& pairs) {
  int a = 0, b = 0, a_only = 0, b_only = 0;
  for (const auto& [x, y] : pairs) {
    a += Succeeded(*x);
    b += Succeeded(*y);
    a_only += Succeeded(*x) && !Succeeded(*y);
    b_only += !Succeeded(*x) && Succeeded(*y);
  }
  return {{"a_successes", a},
          {"b_successes", b},
          {"a_only", a_only},
          {"b_only", b_only},
          {"test", "exact McNemar (two-sided)"},
          {"p_value", McNemarExactP(a_only, b_only)}};
}

/// One metric's paired test over the pairs that both reached the goal and both hold a number.
json MetricTest(const MetricField& f,
                const std::vector<std::pair<const json*, const json*>>& pairs) {
  const std::string name(f.name);
  std::vector<double> a, b, differences;
  for (const auto& [x, y] : pairs) {
    if (!ReachedGoal(*x) || !ReachedGoal(*y)) continue;
    const auto ix = x->find(name);
    const auto iy = y->find(name);
    if (ix == x->end() || iy == y->end() || !ix->is_number() || !iy->is_number()) continue;
    a.push_back(ix->get<double>());
    b.push_back(iy->get<double>());
    differences.push_back(b.back() - a.back());
  }
  if (differences.empty()) return nullptr;
  const WilcoxonResult w = WilcoxonSignedRank(differences);
  return {{"metric", name},
          {"unit", f.unit},
          {"pairs", differences.size()},
          {"mean_a", Mean(a)},
          {"mean_b", Mean(b)},
          {"median_difference", Median(differences)},
          {"nonzero_differences", w.n},
          {"w_plus", w.w_plus},
          {"exact", w.exact},
          {"p_value", w.p_value}};
}

std::string Number(const json& v) {
  return v.is_number() ? fmt::format("{:.4g}", v.get<double>()) : std::string("—");
}

std::string PValue(const json& v) {
  if (!v.is_number()) return "—";
  const double p = v.get<double>();
  return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.4f}", p);
}

}  // namespace

json ComparePlanners(const std::vector<json>& a_records, const std::string& a,
                     const std::vector<json>& b_records, const std::string& b) {
  const auto left = ByScenario(a_records, a);
  const auto right = ByScenario(b_records, b);
  std::vector<std::pair<const json*, const json*>> pairs;
  for (const auto& [key, record] : left) {
    const auto it = right.find(key);
    if (it != right.end()) pairs.push_back({record, it->second});
  }
  if (pairs.empty()) {
    throw sim::InputError("", 0, "--planners",
                          fmt::format("'{}' ({} episodes) and '{}' ({} episodes) share no "
                                      "world/scenario to pair",
                                      a, left.size(), b, right.size()));
  }
  json metrics = json::array();
  std::vector<double> p_values;  // of the metrics with a difference: the family Holm corrects
  for (const MetricField& f : MetricList()) {
    json test = MetricTest(f, pairs);
    if (test.is_null()) continue;
    if (test["nonzero_differences"].get<int>() > 0) p_values.push_back(test["p_value"]);
    metrics.push_back(std::move(test));
  }
  const std::vector<double> holm = HolmAdjust(p_values);
  std::size_t next = 0;
  for (json& m : metrics) {
    m["p_holm"] = m["nonzero_differences"].get<int>() > 0 ? holm[next++] : 1.0;
  }
  return {{"a", a},
          {"b", b},
          {"pairs", pairs.size()},
          {"success", SuccessTest(pairs)},
          {"metric_test",
           "Wilcoxon signed-rank (two-sided) of b − a over the pairs where both "
           "reached the goal; Holm-corrected across the metrics that differ in some pair"},
          {"metrics", metrics}};
}

std::string CompareTable(const json& c) {
  const json& s = c.at("success");
  std::string out = fmt::format(
      "{} vs {}: {} paired episodes\nsuccess: {} {} / {} {}; only {} {}, only {} {}; exact "
      "McNemar p = {}\n\n",
      c["a"].get<std::string>(), c["b"].get<std::string>(), c["pairs"].get<int>(),
      c["a"].get<std::string>(), s["a_successes"].get<int>(), c["b"].get<std::string>(),
      s["b_successes"].get<int>(), c["a"].get<std::string>(), s["a_only"].get<int>(),
      c["b"].get<std::string>(), s["b_only"].get<int>(), PValue(s["p_value"]));
  out +=
      fmt::format("{:<38} {:>6} {:>11} {:>11} {:>12} {:>10} {:>10}\n", "metric (both reached goal)",
                  "pairs", "mean " + c["a"].get<std::string>().substr(0, 6),
                  "mean " + c["b"].get<std::string>().substr(0, 6), "median b−a", "p", "p (Holm)");
  for (const json& m : c.at("metrics")) {
    out += fmt::format("{:<38} {:>6} {:>11} {:>11} {:>12} {:>10} {:>10}\n",
                       m["metric"].get<std::string>() + " [" + m["unit"].get<std::string>() + "]",
                       m["pairs"].get<int>(), Number(m["mean_a"]), Number(m["mean_b"]),
                       Number(m["median_difference"]), PValue(m["p_value"]), PValue(m["p_holm"]));
  }
  return out;
}

std::string CompareMarkdown(const json& c) {
  const std::string a = c["a"].get<std::string>();
  const std::string b = c["b"].get<std::string>();
  const json& s = c.at("success");
  std::string md = fmt::format(
      "# {} vs {}\n\n{} episodes paired by world/scenario. Success: {} {}, {} {}; {} only {}, "
      "{} only {}; exact McNemar p = {}.\n\nMetrics: {}.\n\n| metric | unit | pairs | mean {} "
      "| mean {} | median {} − {} | p | p (Holm) |\n|---|---|--:|--:|--:|--:|--:|--:|\n",
      a, b, c["pairs"].get<int>(), a, s["a_successes"].get<int>(), b, s["b_successes"].get<int>(),
      s["a_only"].get<int>(), a, s["b_only"].get<int>(), b, PValue(s["p_value"]),
      c["metric_test"].get<std::string>(), a, b, b, a);
  for (const json& m : c.at("metrics")) {
    md += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} | {} |\n",
                      m["metric"].get<std::string>(), m["unit"].get<std::string>(),
                      m["pairs"].get<int>(), Number(m["mean_a"]), Number(m["mean_b"]),
                      Number(m["median_difference"]), PValue(m["p_value"]), PValue(m["p_holm"]));
  }
  return md;
}

}  // namespace dgap::tools
