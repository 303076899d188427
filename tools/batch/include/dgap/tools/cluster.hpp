// SPDX-License-Identifier: MIT
#pragma once

// Batches on a cluster: the shard of a Slurm array task, and the manifest that lets
// `dgap merge --expect` prove that every shard finished.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/tools/bench.hpp"

namespace dgap::tools {

/// Looks up an environment variable: nullptr when unset.
using EnvLookup = std::function<const char*(const char*)>;

/// "K/N" as ParseShard, or "auto": the shard of this Slurm array task from
/// SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT and SLURM_ARRAY_TASK_MIN (0- or 1-based arrays:
/// K = ID - MIN + 1; the array must be contiguous, MAX - MIN + 1 = COUNT, when MAX is set).
/// @throws InputError (key "--shard" or the variable) when a variable is missing or bad.
Shard ResolveShard(const std::string& text, const EnvLookup& env);

/// The manifest of a batch: every episode key of all shards, in batch order.
nlohmann::json MakeManifest(const std::vector<EpisodeSpec>& episodes);
/// Writes `manifest` to DIR/manifest.json atomically (creating DIR); returns the path.
std::string WriteManifest(const std::string& dir, const nlohmann::json& manifest);
/// The episode keys of a manifest file (or of DIR/manifest.json).
/// @throws InputError naming the file for anything but a manifest written by WriteManifest.
std::vector<std::string> ReadManifestKeys(const std::string& file_or_dir);

/// The manifest's episodes that have no record, or only an "error" record, in `records`,
/// each as "key (missing)" or "key (error: reason)", in manifest order.
std::vector<std::string> UnfinishedEpisodes(const std::vector<std::string>& expected,
                                            const std::vector<nlohmann::json>& records);

}  // namespace dgap::tools
