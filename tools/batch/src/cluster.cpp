// SPDX-License-Identifier: MIT
#include "dgap/tools/cluster.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

#include "dgap/sim/input_error.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kManifestFileName = "manifest.json";
constexpr const char* kManifestKind = "dgap-bench-manifest";

std::optional<long> WholeNumber(const char* text) {
  if (text == nullptr || *text == '\0') return std::nullopt;
  const std::string_view s(text);
  long value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return value;
}

long SlurmNumber(const EnvLookup& env, const char* name) {
  const char* text = env(name);
  if (text == nullptr || *text == '\0') {
    throw sim::InputError(
        "", 0, "--shard",
        std::string("auto needs ") + name + " (run it inside an sbatch --array job, or give K/N)");
  }
  const std::optional<long> value = WholeNumber(text);
  if (!value || *value < 0) {
    throw sim::InputError("", 0, name, std::string("'") + text + "' is not a whole number >= 0");
  }
  return *value;
}

std::string ManifestPathOf(const std::string& file_or_dir) {
  std::error_code error;
  if (fs::is_directory(file_or_dir, error)) {
    return (fs::path(file_or_dir) / kManifestFileName).string();
  }
  return file_or_dir;
}

}  // namespace

Shard ResolveShard(const std::string& text, const EnvLookup& env) {
  if (text != "auto") return ParseShard(text);
  const long id = SlurmNumber(env, "SLURM_ARRAY_TASK_ID");
  const long count = SlurmNumber(env, "SLURM_ARRAY_TASK_COUNT");
  const long min = SlurmNumber(env, "SLURM_ARRAY_TASK_MIN");
  if (count < 1) throw sim::InputError("", 0, "SLURM_ARRAY_TASK_COUNT", "must be at least 1");
  if (const char* max_text = env("SLURM_ARRAY_TASK_MAX"); max_text != nullptr) {
    const std::optional<long> max = WholeNumber(max_text);
    if (!max || *max - min + 1 != count) {
      throw sim::InputError("", 0, "--shard",
                            "auto needs a contiguous array (--array=0-" +
                                std::to_string(count - 1) + " or 1-" + std::to_string(count) +
                                "); SLURM_ARRAY_TASK_MIN/MAX/COUNT are " + std::to_string(min) +
                                "/" + max_text + "/" + std::to_string(count));
    }
  }
  if (id < min || id - min >= count) {
    throw sim::InputError("", 0, "SLURM_ARRAY_TASK_ID",
                          std::to_string(id) + " is outside the array " + std::to_string(min) +
                              ".." + std::to_string(min + count - 1));
  }
  return {static_cast<int>(id - min + 1), static_cast<int>(count)};
}

json MakeManifest(const std::vector<EpisodeSpec>& episodes) {
  json keys = json::array();
  for (const auto& e : episodes) keys.push_back(e.Key());
  return {{"kind", kManifestKind}, {"episodes", episodes.size()}, {"episode_keys", keys}};
}

std::string WriteManifest(const std::string& dir, const json& manifest) {
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error)) {
    throw sim::InputError(dir, 0, "--plan", "exists and is not a folder");
  }
  fs::create_directories(dir, error);
  if (error)
    throw sim::InputError(dir, 0, "--plan", "cannot create the folder: " + error.message());
  const fs::path path = fs::path(dir) / kManifestFileName;
  const fs::path temporary = fs::path(dir) / (std::string(kManifestFileName) + ".tmp");
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << manifest.dump(2) << "\n";
    if (!out.flush()) throw sim::InputError(temporary.string(), 0, "--plan", "cannot write");
  }
  fs::rename(temporary, path, error);
  if (error) throw sim::InputError(path.string(), 0, "--plan", "cannot write: " + error.message());
  return path.string();
}

std::vector<std::string> ReadManifestKeys(const std::string& file_or_dir) {
  const std::string path = ManifestPathOf(file_or_dir);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError(path, 0, "--expect", "no such manifest file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const json manifest = json::parse(text, nullptr, false);
  if (manifest.is_discarded() || !manifest.is_object() ||
      manifest.value("kind", std::string()) != kManifestKind) {
    throw sim::InputError(path, 0, "--expect",
                          "not a manifest of dgap bench --plan (no \"kind\": \"" +
                              std::string(kManifestKind) + "\")");
  }
  const json keys = manifest.value("episode_keys", json());
  if (!keys.is_array()) throw sim::InputError(path, 0, "episode_keys", "must be a list");
  std::vector<std::string> result;
  for (const auto& key : keys) {
    if (!key.is_string()) {
      throw sim::InputError(path, 0, "episode_keys", "every item must be a string");
    }
    result.push_back(key.get<std::string>());
  }
  if (manifest.value("episodes", -1) != static_cast<long>(result.size())) {
    throw sim::InputError(path, 0, "episodes", "does not match the number of episode_keys");
  }
  return result;
}

std::vector<std::string> UnfinishedEpisodes(const std::vector<std::string>& expected,
                                            const std::vector<json>& records) {
  std::map<std::string, const json*> by_key;
  for (const auto& r : records) by_key[r.value("episode_key", std::string())] = &r;
  std::vector<std::string> unfinished;
  for (const auto& key : expected) {
    const auto it = by_key.find(key);
    if (it == by_key.end()) {
      unfinished.push_back(key + " (missing)");
    } else if (it->second->value("outcome", std::string()) == "error") {
      unfinished.push_back(key + " (error: " + it->second->value("error", std::string("?")) + ")");
    }
  }
  return unfinished;
}

}  // namespace dgap::tools
