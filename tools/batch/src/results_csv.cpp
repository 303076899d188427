// SPDX-License-Identifier: MIT
#include "dgap/tools/results_csv.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "dgap/tools/metrics.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Column {
  std::string name;     ///< header
  std::string pointer;  ///< JSON pointer into the record
};

/// The identity and outcome columns, then one per MetricList() field, then timing and
/// provenance.
const std::vector<Column>& Columns() {
  static const std::vector<Column> columns = [] {
    std::vector<Column> c;
    for (const char* key : {"episode_key", "planner", "world", "scenario", "seed", "outcome",
                            "reached_goal", "duration", "collisions"}) {
      c.push_back({key, std::string("/") + key});
    }
    for (const MetricField& f : MetricList()) {
      c.push_back({std::string(f.name), "/" + std::string(f.name)});
    }
    const std::pair<const char*, const char*> rest[] = {
        {"planner_time_mean", "/planner_time/mean"},
        {"planner_time_p95", "/planner_time/p95"},
        {"control_time_mean", "/control_time/mean"},
        {"control_time_p95", "/control_time/p95"},
        {"worker_wall_time", "/worker_wall_time"},
        {"trajectory_hash", "/trajectory_hash"},
        {"git_revision", "/provenance/build/git_revision"},
        {"error", "/error"},
    };
    for (const auto& [name, pointer] : rest) c.push_back({name, pointer});
    return c;
  }();
  return columns;
}

std::string Quoted(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string CellOf(const json& record, std::string_view pointer) {
  const json::json_pointer at{std::string(pointer)};
  if (!record.contains(at)) return "";
  const json& value = record.at(at);
  if (value.is_null()) return "";
  if (value.is_string()) return Quoted(value.get<std::string>());
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number_float()) return fmt::format("{}", value.get<double>());
  if (value.is_number()) return value.dump();
  return Quoted(value.dump());
}

}  // namespace

std::string ResultsCsv(const std::vector<json>& records) {
  std::string csv;
  const std::vector<Column>& columns = Columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    csv += (i == 0 ? "" : ",") + columns[i].name;
  }
  csv += '\n';
  for (const auto& record : records) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i > 0) csv += ',';
      csv += CellOf(record, columns[i].pointer);
    }
    csv += '\n';
  }
  return csv;
}

void WriteResultsCsv(const std::string& path, const std::vector<json>& records) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << ResultsCsv(records);
    if (!out.flush()) throw std::runtime_error("cannot write " + temporary);
  }
  fs::rename(temporary, path);
}

}  // namespace dgap::tools
