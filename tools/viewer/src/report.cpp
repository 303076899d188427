// SPDX-License-Identifier: MIT
#include "dgap/viewer/report.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <vector>

#include "dgap/viewer/viewer_page.hpp"

namespace dgap::viewer {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Record keys that are not metrics of the episode (identity, provenance, run bookkeeping).
const std::set<std::string> kNotMetrics = {"seed",        "worker_wall_time", "scenario_file",
                                           "episode_key", "planner",          "world",
                                           "scenario",    "outcome",          "trajectory_hash"};

std::vector<json> ReadRecords(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read '" + file.string() + "'");
  std::vector<json> records;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    json record = json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.is_object()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) +
                               ": not a JSON record");
    }
    records.push_back(std::move(record));
  }
  return records;
}

/// The numeric and boolean top-level keys of the records, in first-seen order.
std::vector<std::string> MetricColumns(const std::vector<json>& records) {
  std::vector<std::string> columns;
  for (const json& r : records) {
    for (const auto& [key, value] : r.items()) {
      if (kNotMetrics.count(key) != 0 || !(value.is_number() || value.is_boolean())) continue;
      if (std::find(columns.begin(), columns.end(), key) == columns.end()) columns.push_back(key);
    }
  }
  return columns;
}

/// A file name for the episode key "planner/world/scenario".
std::string PageName(const std::string& key) {
  std::string name = key;
  std::replace(name.begin(), name.end(), '/', '_');
  return name + ".html";
}

json Section(const fs::path& dir, const std::string& name, const fs::path& out_dir,
             const fs::path& viewers, ReportSummary* summary) {
  const std::vector<json> records = ReadRecords(dir / "results.jsonl");
  const std::vector<std::string> columns = MetricColumns(records);
  json episodes = json::array();
  for (const json& r : records) {
    const std::string key = r.value("episode_key", r.value("planner", std::string("?")) + "/" +
                                                       r.value("world", std::string("?")) + "/" +
                                                       r.value("scenario", std::string("?")));
    json row = {{"key", key}, {"outcome", r.value("outcome", std::string("error"))}};
    for (const std::string& c : columns) row[c] = r.contains(c) ? r[c] : json();
    const std::string data = ViewerDataPath(viewers.string(), key);
    if (fs::exists(data)) {
      const std::string page = (fs::path("episodes") / name / PageName(key)).generic_string();
      const std::string html = ViewerPage({ReadFile(data)}, key);
      WriteFile((out_dir / page).string(), html);
      row["viewer"] = page;
      ++summary->viewers;
      summary->viewer_bytes += html.size();
    }
    episodes.push_back(std::move(row));
  }
  json worlds = json::array();
  if (fs::exists(dir / "summary.json")) {
    const json parsed = json::parse(ReadFile((dir / "summary.json").string()), nullptr, false);
    if (parsed.is_object() && parsed.contains("worlds")) worlds = parsed["worlds"];
  }
  json plots = json::array();
  std::vector<fs::path> pngs;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".png") pngs.push_back(entry.path());
  }
  std::sort(pngs.begin(), pngs.end());
  for (const fs::path& png : pngs) {
    plots.push_back(
        {{"name", png.filename().string()}, {"src", fs::relative(png, out_dir).generic_string()}});
  }
  summary->episodes += static_cast<int>(records.size());
  ++summary->sections;
  return {{"title", name},
          {"worlds", worlds},
          {"plots", plots},
          {"metric_columns", columns},
          {"episodes", episodes}};
}

/// "results" for "results", "results/" and "/x/results/.".
std::string FolderName(const fs::path& dir) {
  fs::path path = fs::absolute(dir).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  return path.filename().string();
}

}  // namespace

std::string ViewerDataPath(const std::string& results_dir, const std::string& episode_key) {
  return (fs::path(results_dir) / "viewer" / (episode_key + ".viewer")).string();
}

ReportSummary WriteReport(const std::string& results_dir, const std::string& out_dir,
                          const std::string& viewers_dir) {
  const fs::path root(results_dir);
  if (!fs::exists(root / "results.jsonl")) {
    throw std::runtime_error("no results.jsonl in '" + results_dir + "'");
  }
  fs::create_directories(out_dir);
  const fs::path out = fs::absolute(out_dir);
  const fs::path viewers = viewers_dir.empty() ? root : fs::path(viewers_dir);
  ReportSummary summary;
  json sections = json::array();
  sections.push_back(Section(fs::absolute(root), FolderName(root), out, viewers, &summary));
  // Every folder below the root that holds a results.jsonl, at any depth ("arena",
  // "diffdrive/arena", "reactive/mix"), named by its path from the root; viewer/ and the
  // report's own folder are not results.
  std::vector<fs::path> subdirs;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    if (!it->is_directory()) continue;
    const std::string name = it->path().filename().string();
    if (name == "viewer" || fs::equivalent(it->path(), out)) {
      it.disable_recursion_pending();
      continue;
    }
    if (fs::exists(it->path() / "results.jsonl")) subdirs.push_back(fs::relative(it->path(), root));
  }
  std::sort(subdirs.begin(), subdirs.end());
  for (const fs::path& sub : subdirs) {
    sections.push_back(
        Section(fs::absolute(root / sub), sub.generic_string(), out, viewers / sub, &summary));
  }
  const json report = {{"title", FolderName(root)},
                       {"subtitle", std::to_string(summary.episodes) + " episodes, " +
                                        std::to_string(summary.viewers) + " with a viewer"},
                       {"sections", sections}};
  const std::string page = ReportPage(report, "dgap report");
  WriteFile((out / "index.html").string(), page);
  summary.report_bytes = page.size();
  return summary;
}

}  // namespace dgap::viewer
