// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_summary.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/data_dir.hpp"
#include "dgap/tools/metrics.hpp"
#include "dgap/tools/statistics.hpp"
#include "dgap/tools/wilson.hpp"

extern char** environ;

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

bool PlannerLess(const std::string& a, const std::string& b) {
  const std::vector<std::string> known = ControllerNames();
  const auto rank = [&known](const std::string& p) {
    return std::find(known.begin(), known.end(), p.substr(0, p.find('['))) - known.begin();
  };
  if (rank(a) != rank(b)) return rank(a) < rank(b);
  return NaturalLess(a, b);
}

namespace {

constexpr const char* kOutcomes[] = {"success", "collision", "timeout", "error"};

json MeanOrNull(double sum, int count) { return count > 0 ? json(sum / count) : json(nullptr); }

double NumberOr(const json& record, const char* key, double fallback) {
  const auto it = record.find(key);
  return it != record.end() && it->is_number() ? it->get<double>() : fallback;
}

/// Call-weighted mean of the per-episode planning-time `stat` ("mean" or "p95") [ms].
json PlanningTimeMs(const std::vector<const json*>& records, const char* stat) {
  double weighted = 0.0;
  double calls = 0.0;
  for (const json* r : records) {
    const auto it = r->find("planner_time");
    if (it == r->end() || !it->is_object()) continue;
    const double count = it->value("count", 0.0);
    weighted += count * it->value(stat, 0.0);
    calls += count;
  }
  return calls > 0.0 ? json(1000.0 * weighted / calls) : json(nullptr);
}

/// A seed for the bootstrap of one cell, from its names (FNV-1a): the same cell always gets the
/// same interval, whatever else the results hold.
std::uint64_t CellSeed(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

/// The values of `field` over the episodes of its scope that have it (numbers only).
std::vector<double> FieldValues(const std::vector<const json*>& records, const MetricField& f) {
  std::vector<double> values;
  for (const json* r : records) {
    const std::string outcome = r->value("outcome", "?");
    if (outcome == "error") continue;
    if (f.scope == MetricScope::kSuccessful && outcome != "success") continue;
    const auto it = r->find(std::string(f.name));
    if (it != r->end() && it->is_number()) values.push_back(it->get<double>());
  }
  return values;
}

/// Per metric of MetricList() that the records hold: n, mean, median and the 95 % bootstrap
/// interval of the mean.
json MetricCells(const std::string& key, const std::vector<const json*>& records) {
  json cells = json::object();
  for (const MetricField& f : MetricList()) {
    const std::vector<double> values = FieldValues(records, f);
    if (values.empty()) continue;
    const MeanInterval ci =
        BootstrapMeanInterval95(values, CellSeed(key + "/" + std::string(f.name)));
    cells[std::string(f.name)] = {{"n", values.size()},
                                  {"mean", Mean(values)},
                                  {"median", Median(values)},
                                  {"ci95", {ci.low, ci.high}}};
  }
  return cells;
}

json PlannerRow(const std::string& planner, const std::vector<const json*>& records,
                const std::string& world) {
  std::map<std::string, int> counts;
  double collisions = 0.0;
  int with_collisions = 0;
  double time_to_goal = 0.0;
  double path_length = 0.0;
  int successes = 0;
  for (const json* r : records) {
    const std::string outcome = r->value("outcome", "?");
    ++counts[outcome];
    if (outcome == "error") continue;
    collisions += NumberOr(*r, "collisions", 0.0);
    ++with_collisions;
    if (outcome != "success") continue;
    time_to_goal += NumberOr(*r, "time_to_goal", 0.0);
    path_length += NumberOr(*r, "path_length", 0.0);
    ++successes;
  }
  const int n = static_cast<int>(records.size());
  json row = {{"planner", planner}, {"episodes", n}};
  for (const char* outcome : kOutcomes) {
    row[outcome] = counts[outcome];
    row[std::string(outcome) + "_percent"] = 100.0 * counts[outcome] / std::max(n, 1);
  }
  const ShareInterval success_ci = WilsonInterval95(counts["success"], n);
  row["success_ci95_percent"] = {100.0 * success_ci.low, 100.0 * success_ci.high};
  row["mean_collisions"] = MeanOrNull(collisions, with_collisions);
  row["mean_time_to_goal"] = MeanOrNull(time_to_goal, successes);
  row["mean_path_length"] = MeanOrNull(path_length, successes);
  row["planning_time_mean_ms"] = PlanningTimeMs(records, "mean");
  row["planning_time_p95_ms"] = PlanningTimeMs(records, "p95");
  row["metrics"] = MetricCells(world + "/" + planner, records);
  return row;
}

std::string Cell(const json& value, int decimals) {
  if (!value.is_number()) return "—";
  return fmt::format("{:.{}f}", value.get<double>(), decimals);
}

/// "low–high" of a [low, high] pair in percent, one decimal; "—" when absent.
std::string IntervalCell(const json& pair) {
  if (!pair.is_array() || pair.size() != 2) return "—";
  return Cell(pair[0], 1) + "–" + Cell(pair[1], 1);
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

/// Runs argv (searched in PATH) and returns its wait status; -1 when it cannot start.
int RunProgram(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

bool Succeeded(int status) { return status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0; }

/// The first python3 that imports matplotlib: the one on PATH, else Debian's (a pyenv or venv
/// python3 on PATH often lacks it); "" when none does.
std::string PythonWithMatplotlib() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    if (Succeeded(RunProgram({python, "-c", "import matplotlib"}, true))) return python;
  }
  return "";
}

}  // namespace

json Summarise(const std::vector<json>& records) {
  std::map<std::string, std::map<std::string, std::vector<const json*>>> groups;
  for (const auto& r : records) {
    groups[r.value("world", "?")][r.value("planner", "?")].push_back(&r);
  }
  json worlds = json::array();
  for (const auto& [world, by_planner] : groups) {
    std::vector<std::string> planners;
    for (const auto& entry : by_planner) planners.push_back(entry.first);
    std::sort(planners.begin(), planners.end(), PlannerLess);
    json rows = json::array();
    for (const auto& p : planners) rows.push_back(PlannerRow(p, by_planner.at(p), world));
    worlds.push_back({{"world", world}, {"planners", rows}});
  }
  json metric_list = json::array();
  for (const MetricField& f : MetricList()) {
    metric_list.push_back({{"name", f.name},
                           {"unit", f.unit},
                           {"over", f.scope == MetricScope::kSuccessful ? "successes" : "all"}});
  }
  return {{"episodes", records.size()},
          {"canonical_hash", CanonicalHash(records)},
          {"metric_list", metric_list},
          {"worlds", worlds}};
}

namespace {

/// "mean (low–high), median" with three significant digits; "—" when absent.
std::string MetricCell(const json& cell) {
  if (!cell.is_object()) return "—";
  const auto g = [](const json& v) {
    return v.is_number() ? fmt::format("{:.3g}", v.get<double>()) : std::string("—");
  };
  return fmt::format("{} ({}–{}), {}", g(cell["mean"]), g(cell["ci95"][0]), g(cell["ci95"][1]),
                     g(cell["median"]));
}

/// A metric table of one world: a row per metric the records hold, a column per planner.
std::string MetricTable(const json& world) {
  const json& rows = world.at("planners");
  std::string md = "\n| metric | unit |";
  std::string rule = "\n|---|---|";
  for (const auto& row : rows) {
    md += " " + row.value("planner", std::string("?")) + " |";
    rule += ":-:|";
  }
  std::string body;
  for (const MetricField& f : MetricList()) {
    const std::string name(f.name);
    bool any = false;
    std::string line = fmt::format("| `{}` | {} |", name, f.unit);
    for (const auto& row : rows) {
      const json& cell = row.contains("metrics") ? row["metrics"].value(name, json()) : json();
      any = any || cell.is_object();
      line += " " + MetricCell(cell) + " |";
    }
    if (any) body += line + "\n";
  }
  return body.empty() ? "" : md + rule + "\n" + body;
}

}  // namespace

std::string SummaryMarkdown(const json& summary) {
  std::string md = fmt::format(
      "# Benchmark summary\n\n{} episodes (canonical hash `{}`). Outcome shares are of all "
      "episodes of a row, with the 95 % Wilson interval of the success share; time to goal and "
      "path length are means over its successful "
      "episodes; planning time is per planner call. Below each world's outcome table, every "
      "metric (docs/metrics.md) as mean (95 % seeded bootstrap interval of the mean), median, "
      "over the episodes its definition covers.\n",
      summary.value("episodes", 0), summary.value("canonical_hash", std::string("?")));
  for (const auto& world : summary.at("worlds")) {
    md += fmt::format(
        "\n## {}\n\n| planner | episodes | success % | success 95 % CI | collision % | timeout % | "
        "error % | "
        "collisions / trial | time to goal [s] | path length [m] | planning mean [ms] | "
        "planning p95 [ms] |\n|---|--:|--:|:-:|--:|--:|--:|--:|--:|--:|--:|--:|\n",
        world.value("world", std::string("?")));
    for (const auto& row : world.at("planners")) {
      md +=
          fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      row.value("planner", std::string("?")), row.value("episodes", 0),
                      Cell(row["success_percent"], 1), IntervalCell(row["success_ci95_percent"]),
                      Cell(row["collision_percent"], 1), Cell(row["timeout_percent"], 1),
                      Cell(row["error_percent"], 1), Cell(row["mean_collisions"], 2),
                      Cell(row["mean_time_to_goal"], 1), Cell(row["mean_path_length"], 1),
                      Cell(row["planning_time_mean_ms"], 2), Cell(row["planning_time_p95_ms"], 2));
    }
    md += MetricTable(world);
  }
  return md;
}

void WriteSummary(const std::string& dir, const std::vector<json>& records) {
  const json summary = Summarise(records);
  WriteText((fs::path(dir) / "summary.json").string(), summary.dump(2) + "\n");
  WriteText((fs::path(dir) / "summary.md").string(), SummaryMarkdown(summary));
}

std::string RenderPlots(const std::string& results_path, const std::string& dir) {
  std::string script;
  try {
    script = DataPath("tools/plots/bench_plots.py").string();
  } catch (const sim::InputError& e) {
    return std::string("plots skipped: ") + e.what();
  }
  if (!fs::exists(script)) return "plots skipped: " + script + " not found";
  const std::string python = PythonWithMatplotlib();
  if (python.empty()) {
    return "plots skipped: python3 with matplotlib not found (Debian: apt install "
           "python3-matplotlib); then run: python3 " +
           script + " " + results_path + " " + dir;
  }
  if (!Succeeded(RunProgram({python, script, results_path, dir}, false))) {
    throw std::runtime_error("plots failed (see the message above); retry with: " + python + " " +
                             script + " " + results_path + " " + dir);
  }
  return "plots written to " + dir +
         " (benchmark.png, outcomes.png, collisions.png, "
         "planning_time.png, pareto.png, metrics.png)";
}

std::vector<json> SummariseResults(const std::string& dir) {
  const std::string path = (fs::path(dir) / kResultsFileName).string();
  if (!fs::is_regular_file(path))
    throw sim::InputError(path, 0, "", "no results file to summarise");
  const ResultsFile file = ReadResults(path);
  if (file.partial_tail)
    std::fprintf(stderr, "dgap: %s: ignored a partial last line\n", path.c_str());
  std::vector<json> records = MergeRecords({{path, file.records}});
  WriteSummary(dir, records);
  std::fprintf(stderr, "dgap: summary: %s/summary.md, summary.json\n", dir.c_str());
  std::fprintf(stderr, "dgap: %s\n", RenderPlots(path, dir).c_str());
  return records;
}

}  // namespace dgap::tools
