// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_results.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/json_lines.hpp"
#include "dgap/tools/bench.hpp"
#include "dgap/tools/provenance.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// One record as one line. Invalid UTF-8 (e.g. a cut stderr tail) is replaced, never fatal.
std::string Line(const json& record) {
  return record.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

std::runtime_error SystemError(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

void WriteAll(int fd, const std::string& bytes, const std::string& path) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw SystemError("cannot write", path);
    written += static_cast<std::size_t>(n);
  }
}

/// TimingStats as ToJson writes them: {mean, p95, max, count}.
bool IsTimingStats(const json& value) {
  // TimingStats as written by ToJson(TimingStats): mean, median, p95, max, count.
  if (!value.is_object() || !value.contains("mean") || !value.contains("p95") ||
      !value.contains("max") || !value.contains("count")) {
    return false;
  }
  return value.size() == (value.contains("median") ? 5u : 4u);
}

void EraseTiming(json& value) {
  if (!value.is_object()) return;
  for (auto it = value.begin(); it != value.end();) {
    if (it.key() == "worker_wall_time" || it.key() == "stage_seconds" ||
        IsTimingStats(it.value())) {
      it = value.erase(it);
    } else {
      EraseTiming(it.value());
      ++it;
    }
  }
}

struct KeyOrder {
  bool operator()(const std::string& a, const std::string& b) const { return EpisodeKeyLess(a, b); }
};

/// "planner/world/scenario" → its three parts (the scenario may hold further slashes).
std::array<std::string, 3> SplitKey(const std::string& key) {
  const std::size_t a = key.find('/');
  const std::size_t b = a == std::string::npos ? a : key.find('/', a + 1);
  if (b == std::string::npos) return {key, "", ""};
  return {key.substr(0, a), key.substr(a + 1, b - a - 1), key.substr(b + 1)};
}

}  // namespace

namespace {

/// The fields every reader of a record relies on have their type (`outcome` one of the four).
void CheckRecordFields(const json& record, const std::string& path, int line) {
  for (const char* key : {"planner", "world", "scenario", "outcome", "trajectory_hash"}) {
    const auto it = record.find(key);
    if (it != record.end() && !it->is_string()) {
      throw sim::InputError(path, line, key, "expected a string");
    }
  }
  for (const char* key : {"collisions", "seed", "duration", "path_length"}) {
    const auto it = record.find(key);
    if (it != record.end() && !it->is_number() && !it->is_null()) {  // null in error records
      throw sim::InputError(path, line, key, "expected a number or null");
    }
  }
  const auto outcome = record.find("outcome");
  if (outcome != record.end()) {
    const std::string text = outcome->get<std::string>();
    if (text != "success" && text != "collision" && text != "timeout" && text != "error") {
      throw sim::InputError(path, line, "outcome",
                            "'" + text + "' is not success, collision, timeout or error");
    }
  }
}

}  // namespace

ResultsFile ReadResults(const std::string& path) {
  ResultsFile file;
  if (!fs::exists(path)) return file;
  sim::RequireRegularFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError(path, 0, "", "cannot read the results file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t begin = 0;
  int line = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      file.partial_tail = true;
      file.partial_line = line + 1;
      break;
    }
    ++line;
    const std::string_view content(text.data() + begin, end - begin);
    begin = end + 1;
    if (content.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    json record = sim::ParseStrictJson(std::string(content), path, line);
    if (!record.is_object() || !record.contains("episode_key") ||
        !record["episode_key"].is_string()) {
      throw sim::InputError(path, line, "",
                            "not an episode record of dgap bench (a JSON object with "
                            "episode_key)");
    }
    CheckRecordFields(record, path, line);
    file.records.push_back(std::move(record));
    file.lines.push_back(line);
  }
  return file;
}

ResultsFile ReadBaseline(const std::string& path) {
  sim::RequireRegularFile(path);
  ResultsFile file = ReadResults(path);
  if (file.partial_tail) {
    throw sim::InputError(path, file.partial_line, "",
                          "torn last line (no newline): the baseline is damaged; restore it "
                          "(git checkout) or remove the line");
  }
  for (std::size_t i = 0; i < file.records.size(); ++i) {
    const json& record = file.records[i];
    for (const char* key : {"planner", "world", "scenario", "outcome", "trajectory_hash"}) {
      if (record.contains(key)) continue;
      if (std::string(key) == "trajectory_hash" && record.value("outcome", "") == "error") continue;
      throw sim::InputError(path, file.lines[i], key,
                            "missing required key: the baseline record cannot be compared");
    }
  }
  return file;
}

std::string ResultsPathOf(const std::string& file_or_dir) {
  if (fs::is_directory(file_or_dir)) return (fs::path(file_or_dir) / kResultsFileName).string();
  return file_or_dir;
}

ResultsWriter::ResultsWriter(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw sim::InputError(path, 0, "--out",
                          std::string("cannot open for appending: ") + std::strerror(errno));
  }
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::Append(const json& record) {
  WriteAll(fd_, Line(record), path_);
  if (::fdatasync(fd_) != 0 && errno != EINVAL) throw SystemError("cannot sync", path_);
}

void WriteResultsAtomically(const std::string& path, const std::vector<json>& records) {
  const std::string temporary = path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw SystemError("cannot create", temporary);
  std::string text;
  for (const auto& record : records) text += Line(record);
  try {
    WriteAll(fd, text, temporary);
  } catch (...) {
    ::close(fd);
    throw;
  }
  const bool synced = ::fsync(fd) == 0 || errno == EINVAL;
  ::close(fd);
  if (!synced) throw SystemError("cannot sync", temporary);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) throw SystemError("cannot replace", path);
}

json CanonicalRecord(const json& record) {
  json canonical = record;
  EraseTiming(canonical);
  return canonical;
}

bool EpisodeKeyLess(const std::string& a, const std::string& b) {
  const auto x = SplitKey(a);
  const auto y = SplitKey(b);
  if (x[0] != y[0]) return NaturalLess(x[0], y[0]);  // "dgap[r=2]" < "dgap[r=10]" in sweeps
  if (x[1] != y[1]) return x[1] < y[1];
  return NaturalLess(x[2], y[2]);
}

std::vector<json> MergeRecords(const std::vector<RecordSource>& sources) {
  struct Entry {
    const json* record;
    const std::string* source;
  };
  std::map<std::string, Entry, KeyOrder> by_key;
  for (const auto& source : sources) {
    for (const auto& record : source.records) {
      const std::string key = record.at("episode_key").get<std::string>();
      const auto [it, inserted] = by_key.emplace(key, Entry{&record, &source.name});
      if (inserted) continue;
      const json patch = json::diff(CanonicalRecord(*it->second.record), CanonicalRecord(record));
      if (patch.empty()) continue;
      throw sim::InputError(source.name, 0, "episode_key",
                            "episode '" + key + "' is also in " + *it->second.source +
                                " with a different result (differs at " +
                                patch[0].value("path", std::string("?")) + ")");
    }
  }
  std::vector<json> merged;
  merged.reserve(by_key.size());
  for (const auto& [key, entry] : by_key) merged.push_back(*entry.record);
  return merged;
}

std::string CanonicalHash(const std::vector<json>& records) {
  std::vector<std::string> lines;
  lines.reserve(records.size());
  for (const auto& record : records) lines.push_back(Line(CanonicalRecord(record)));
  std::sort(lines.begin(), lines.end());
  std::string all;
  for (const auto& line : lines) all += line;
  return TextHash(all);
}

}  // namespace dgap::tools
