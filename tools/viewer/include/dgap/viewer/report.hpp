// SPDX-License-Identifier: MIT
#pragma once

// `dgap report RESULTS_DIR`: one HTML page over a results folder (the folder and each of its
// subfolders holding a results.jsonl, e.g. results/ and results/arena/): the summary tables of
// summary.json, the plots (*.png, linked), one row per episode of results.jsonl; a row opens its
// viewer page when the batch recorded viewer data (`dgap bench --viewer`).

#include <cstddef>
#include <string>

namespace dgap::viewer {

/// Where `dgap bench --viewer` puts the viewer data of the episode `episode_key`
/// ("planner/world/scenario") of the batch in `results_dir`.
std::string ViewerDataPath(const std::string& results_dir, const std::string& episode_key);

struct ReportSummary {
  int sections{0};              ///< results folders in the report
  int episodes{0};              ///< rows
  int viewers{0};               ///< episode pages written
  std::size_t report_bytes{0};  ///< size of index.html [bytes]
  std::size_t viewer_bytes{0};  ///< size of all episode pages together [bytes]
};

/// Writes `out_dir`/index.html and `out_dir`/episodes/<section>/<key>.html. The viewer data is
/// looked up under `viewers_dir` (a `dgap bench --viewer` output folder laid out like
/// `results_dir`: its subfolder `arena/` for `results_dir`/arena), "" meaning `results_dir`.
/// @throws std::runtime_error naming the file when `results_dir` holds no results.jsonl or a file
///         cannot be read or written.
ReportSummary WriteReport(const std::string& results_dir, const std::string& out_dir,
                          const std::string& viewers_dir = "");

}  // namespace dgap::viewer
