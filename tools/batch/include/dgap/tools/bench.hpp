// SPDX-License-Identifier: MIT
#pragma once

// The batch runner behind `dgap bench`: a deterministic list of (planner, world, scenario)
// episodes, run by an EpisodeLauncher (worker processes in production, a fake in tests), each
// finished episode appended at once to DIR/results.jsonl so that a kill at any moment loses at
// most the episodes still running, and `--resume` finishes exactly the missing ones.

#include <cstddef>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace dgap::tools {

/// One episode of a batch, known before it runs.
struct EpisodeSpec {
  std::string planner;        ///< a name of ControllerNames()
  std::string world;          ///< label: the name of the scenario's folder
  std::string scenario;       ///< the scenario file's stem
  std::string scenario_file;  ///< path of the scenario file
  std::string map{};          ///< ROS map YAML for an Arena-Rosnav JSON scenario, "" for ours
  std::string variant{};      ///< sweep cell label ("inf_ratio=1.5"), "" outside a sweep
  /// The sweep cell's overrides, "key=value" each, for the worker's --set.
  std::vector<std::string> sets{};

  /// The planner column of its records: "dgap", or "dgap[inf_ratio=1.5]" in a sweep.
  std::string Label() const;
  /// "label/world/scenario": identifies the episode in result files (resume, merge).
  std::string Key() const;
};

/// A folder of scenario files: ours (*.yaml, `map` empty) or Arena-Rosnav (*.json with `map`).
struct ScenarioSource {
  std::string dir;
  std::string map;
};

struct EpisodeList {
  std::vector<EpisodeSpec> episodes;  ///< sorted by (planner, world, scenario)
  std::vector<std::string> warnings;  ///< e.g. a folder with fewer scenarios than `trials`
};

/// Every (planner, folder, first `trials` scenario files in natural file-name order) episode.
/// The world label of a folder is its name. @throws InputError for an unknown planner, a
/// missing or empty folder, two folders with the same name, trials < 1.
EpisodeList ListEpisodes(const std::vector<ScenarioSource>& sources,
                         const std::vector<std::string>& planners, int trials);

/// "a2" < "a10": digit runs compare by value, the rest byte-wise.
bool NaturalLess(const std::string& a, const std::string& b);

/// The deterministic slice K of N (1-based): the episodes whose list index % N == K - 1.
struct Shard {
  int index{1};  ///< K, 1-based
  int count{1};  ///< N
};
/// Parses "K/N" with 1 ≤ K ≤ N. @throws InputError (key "--shard") otherwise.
Shard ParseShard(const std::string& text);
std::vector<EpisodeSpec> SliceOf(const std::vector<EpisodeSpec>& episodes, const Shard& shard);

/// How one episode ended, as the launcher saw it: the worker's record, or why there is none.
struct FinishedEpisode {
  std::size_t id{0};                     ///< as passed to EpisodeLauncher::Start
  std::optional<nlohmann::json> record;  ///< the episode record when the worker succeeded
  std::string error;                     ///< the reason when it did not
  double wall_time{0.0};                 ///< worker wall time [s]
};

/// Runs episodes concurrently. Start never blocks; WaitAny blocks until one started episode
/// has finished.
class EpisodeLauncher {
 public:
  virtual ~EpisodeLauncher() = default;
  virtual void Start(std::size_t id, const EpisodeSpec& episode) = 0;
  /// The next finished episode, or nullopt when the batch was interrupted (then the running
  /// episodes are abandoned; the launcher stops them).
  virtual std::optional<FinishedEpisode> WaitAny() = 0;
};

struct BatchSpec {
  std::vector<EpisodeSpec> episodes;  ///< the whole batch (all shards), from ListEpisodes
  Shard shard;
  int jobs{1};          ///< concurrent episodes
  std::string out_dir;  ///< results.jsonl goes here
  bool resume{false};
  /// {"sim": ..., "episode": ...} as MakeEpisodeRecord writes under "config": a resumed file
  /// made with another configuration is refused. Null: no check (tests).
  nlohmann::json expected_config;
  /// When set, the expected config of each episode instead (sweeps over sim or episode keys).
  std::function<nlohmann::json(const EpisodeSpec&)> expected_config_of;
  std::string git_revision;  ///< resumed records of another revision give a warning
};

/// Where a batch stands; passed to the progress callback after every finished episode.
struct BatchProgress {
  int total{0};                         ///< episodes of this shard
  int done{0};                          ///< recorded, including resumed ones
  int resumed{0};                       ///< found finished in the results file at start
  double elapsed{0.0};                  ///< wall time since the start of this run [s]
  std::map<std::string, int> outcomes;  ///< count per outcome, resumed ones included
};

struct BatchReport {
  BatchProgress progress;
  bool interrupted{false};
  std::vector<std::string> warnings;
};

using ProgressCallback = std::function<void(const BatchProgress&)>;

/// Runs the missing episodes of `spec`'s shard and appends their records to
/// out_dir/results.jsonl. With `resume`, an existing file is first cleaned (a partial last line
/// and error records are dropped: those episodes run again) and its finished episodes skipped;
/// without it an existing non-empty file is refused.
/// @throws InputError on bad input (existing file without --resume, a resumed file from
/// another batch or configuration).
BatchReport RunBatch(const BatchSpec& spec, EpisodeLauncher& launcher,
                     const ProgressCallback& progress = {});

/// The record written for `finished`: the worker's record or an "error" record, plus
/// `episode_key`, the batch's `world` label and `worker_wall_time`.
nlohmann::json MakeBatchRecord(const EpisodeSpec& episode, const FinishedEpisode& finished);

/// "12/75 16% | 0.8 ep/min | ETA 1m05s | success 8, collision 3" (one terminal line).
std::string FormatProgress(const BatchProgress& progress);

}  // namespace dgap::tools
