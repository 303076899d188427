// SPDX-License-Identifier: MIT
#pragma once

// The JSON-lines results file of `dgap bench`: one episode record per line, appended with one
// write() each, so a kill leaves complete lines plus at most one partial last line.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dgap::tools {

/// The file name of a batch's results inside its output folder.
inline constexpr const char* kResultsFileName = "results.jsonl";

struct ResultsFile {
  std::vector<nlohmann::json> records;  ///< the complete lines, in file order
  std::vector<int> lines;               ///< 1-based line of each record
  bool partial_tail{false};             ///< a last line without its newline was ignored
  int partial_line{0};                  ///< its line number when partial_tail
};

/// Reads a results file (a missing file reads as empty). A last line without its newline is an
/// interrupted write and ignored. @throws InputError (file, line) for a complete line that is
/// not a JSON object with an `episode_key`.
ResultsFile ReadResults(const std::string& path);

/// Reads a results file that serves as a reference (`dgap check`'s baselines): like ReadResults,
/// but a torn last line and a record without `planner`, `world`, `scenario`, `outcome` or (but
/// for error records) `trajectory_hash` are InputErrors naming the file and line, as nothing
/// can be compared against them. A missing file is an InputError too.
ResultsFile ReadBaseline(const std::string& path);

/// `path` itself when it is a file, else `path`/results.jsonl.
std::string ResultsPathOf(const std::string& file_or_dir);

/// Appends records to a results file: each as one line in a single write() on an O_APPEND
/// descriptor, then fdatasync, so the line is on disk before the next episode is reported.
class ResultsWriter {
 public:
  /// @throws InputError when the file cannot be opened.
  explicit ResultsWriter(const std::string& path);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  /// @throws std::runtime_error when the write fails (disk full).
  void Append(const nlohmann::json& record);

 private:
  std::string path_;
  int fd_{-1};
};

/// Replaces `path` by `records` (one line each) atomically: a temporary file, fsync, rename.
void WriteResultsAtomically(const std::string& path, const std::vector<nlohmann::json>& records);

/// `record` without what depends on the machine's speed (planner and control timing,
/// worker wall time, any timing statistics): equal for two runs of the same episode.
nlohmann::json CanonicalRecord(const nlohmann::json& record);

/// Orders episode keys "planner/world/scenario" by planner, world, then scenario in
/// natural order ("7" < "10").
bool EpisodeKeyLess(const std::string& a, const std::string& b);

/// The records from several sources, one per episode_key, sorted by (planner, world, scenario).
/// Duplicates with equal canonical records are kept once. @throws InputError naming both
/// sources when two records of one key differ.
struct RecordSource {
  std::string name;  ///< file name, for messages
  std::vector<nlohmann::json> records;
};
std::vector<nlohmann::json> MergeRecords(const std::vector<RecordSource>& sources);

/// A fingerprint of a set of records that ignores line order and timing: equal for every -j,
/// for a resumed batch and for merged shards of the same batch.
std::string CanonicalHash(const std::vector<nlohmann::json>& records);

}  // namespace dgap::tools
