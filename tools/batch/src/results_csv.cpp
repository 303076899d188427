// SPDX-License-Identifier: MIT
#include "dgap/tools/results_csv.hpp"

#include <fmt/format.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Column {
  std::string_view name;     ///< header
  std::string_view pointer;  ///< JSON pointer into the record
};

constexpr std::array kColumns{
    Column{"episode_key", "/episode_key"},
    Column{"planner", "/planner"},
    Column{"world", "/world"},
    Column{"scenario", "/scenario"},
    Column{"seed", "/seed"},
    Column{"outcome", "/outcome"},
    Column{"reached_goal", "/reached_goal"},
    Column{"time_to_goal", "/time_to_goal"},
    Column{"duration", "/duration"},
    Column{"collisions", "/collisions"},
    Column{"path_length", "/path_length"},
    Column{"mean_speed", "/mean_speed"},
    Column{"min_pedestrian_distance", "/min_pedestrian_distance"},
    Column{"time_near_pedestrians", "/time_near_pedestrians"},
    Column{"mean_jerk", "/mean_jerk"},
    Column{"planner_time_mean", "/planner_time/mean"},
    Column{"planner_time_p95", "/planner_time/p95"},
    Column{"control_time_mean", "/control_time/mean"},
    Column{"control_time_p95", "/control_time/p95"},
    Column{"worker_wall_time", "/worker_wall_time"},
    Column{"trajectory_hash", "/trajectory_hash"},
    Column{"git_revision", "/provenance/build/git_revision"},
    Column{"error", "/error"},
};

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
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    csv += (i == 0 ? "" : ",") + std::string(kColumns[i].name);
  }
  csv += '\n';
  for (const auto& record : records) {
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
      if (i > 0) csv += ',';
      csv += CellOf(record, kColumns[i].pointer);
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
