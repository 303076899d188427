// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "dgap/tools/bench_results.hpp"

namespace dgap::tools {

using nlohmann::json;

namespace {

std::string Outcome(const json& record) { return record.value("outcome", std::string("error")); }
std::string Hash(const json& record) {
  return record.value("trajectory_hash", std::string("none"));
}

/// "world/scenario" → record, for the records of one planner.
std::map<std::string, const json*> ByEpisode(const std::vector<json>& records,
                                             const std::string& planner) {
  std::map<std::string, const json*> out;
  for (const json& r : records) {
    if (r.value("planner", std::string()) != planner) continue;
    out[r.value("world", std::string()) + "/" + r.value("scenario", std::string())] = &r;
  }
  return out;
}

}  // namespace

CheckReport CompareWithBaseline(const std::vector<json>& baseline, const std::vector<json>& current,
                                const std::string& planner, int tolerance) {
  const auto before = ByEpisode(baseline, planner);
  const auto after = ByEpisode(current, planner);
  std::map<std::string, WorldCheck> worlds;
  CheckReport report;
  for (const auto& [key, record] : before) {
    const std::string world = record->value("world", std::string());
    WorldCheck& w = worlds[world];
    w.world = world;
    ++w.episodes;
    const std::string was = Outcome(*record);
    const auto it = after.find(key);
    const std::string now = it == after.end() ? "missing" : Outcome(*it->second);
    w.baseline_successes += was == "success";
    w.current_successes += now == "success";
    if (was != now) report.changes.push_back(fmt::format("{}: {} → {}", key, was, now));
    const std::string hash_was = Hash(*record);
    const std::string hash_now = it == after.end() ? "missing" : Hash(*it->second);
    if (hash_was == hash_now) {
      ++w.same_hashes;
    } else {
      report.hash_changes.push_back(fmt::format("{}: {} → {}", key, hash_was, hash_now));
    }
  }
  for (auto& [name, w] : worlds) {
    w.passed = w.current_successes >= w.baseline_successes - tolerance;
    report.passed = report.passed && w.passed;
    report.worlds.push_back(w);
  }
  return report;
}

std::string FormatCheckReport(const CheckReport& report, const std::string& planner,
                              int tolerance) {
  std::string out = fmt::format("{:<20} {:>8} {:>9} {:>8} {:>11} {:>6}\n", "world", "episodes",
                                "baseline", "now", "same hash", "");
  for (const WorldCheck& w : report.worlds) {
    out += fmt::format("{:<20} {:>8} {:>9} {:>8} {:>11} {:>6}\n", w.world, w.episodes,
                       w.baseline_successes, w.current_successes, w.same_hashes,
                       w.passed ? "ok" : "FAIL");
  }
  if (report.changes.empty()) {
    out += "no episode changed its outcome\n";
  } else {
    out += fmt::format("{} episodes changed their outcome:\n", report.changes.size());
    for (const auto& c : report.changes) out += "  " + c + "\n";
  }
  if (report.hash_changes.empty()) {
    out += "every trajectory_hash equals the baseline's\n";
  } else {
    out += fmt::format("{} episodes changed their trajectory_hash:\n", report.hash_changes.size());
    for (const auto& c : report.hash_changes) out += "  " + c + "\n";
  }
  out += report.passed ? fmt::format("check passed: no world lost more than {} {} successes\n",
                                     tolerance, planner)
                       : fmt::format("check FAILED: a world lost more than {} {} successes\n",
                                     tolerance, planner);
  return out;
}

std::vector<json> UpdatedBaseline(const std::vector<json>& baseline,
                                  const std::vector<json>& current, const std::string& planner) {
  std::vector<json> out;
  for (const json& r : baseline) {
    if (r.value("planner", std::string()) != planner) out.push_back(r);
  }
  for (const json& r : current) {
    if (r.value("planner", std::string()) == planner) out.push_back(r);
  }
  std::stable_sort(out.begin(), out.end(), [](const json& a, const json& b) {
    return EpisodeKeyLess(a.value("episode_key", std::string()),
                          b.value("episode_key", std::string()));
  });
  return out;
}

}  // namespace dgap::tools
