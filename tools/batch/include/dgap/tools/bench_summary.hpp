// SPDX-License-Identifier: MIT
#pragma once

// The summary of a batch: per world and planner, outcome shares, collisions, time to goal,
// path length and planning time, as summary.json, a Markdown table per world (summary.md) and
// the matplotlib figures of tools/plots/bench_plots.py.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dgap::tools {

/// Registry order first (the order users know; a sweep's "dgap[inf_ratio=1.5]" by its planner),
/// then other names and the cells of a sweep in natural order.
bool PlannerLess(const std::string& a, const std::string& b);

/// Per world (alphabetical) and planner (registry order, then unknown names alphabetically):
/// episodes, outcome counts and rates, mean collisions per trial, mean time to goal and path
/// length of the successful episodes, call-weighted mean and p95 planning time [ms]; plus the
/// CanonicalHash of the records.
nlohmann::json Summarise(const std::vector<nlohmann::json>& records);

/// A Markdown table per world of a Summarise() result.
std::string SummaryMarkdown(const nlohmann::json& summary);

/// Writes `dir`/summary.json and `dir`/summary.md.
void WriteSummary(const std::string& dir, const std::vector<nlohmann::json>& records);

/// Runs `python3 tools/plots/bench_plots.py RESULTS DIR` when python3 with matplotlib is
/// available. Returns a one-line message for the user (what was written, or why it was
/// skipped). Plots are part of the output: @throws std::runtime_error when the script fails
/// (its one-line reason is on stderr), so the command exits 1.
std::string RenderPlots(const std::string& results_path, const std::string& dir);

/// Reads DIR/results.jsonl (deduplicated), writes the summary and the plots; returns the
/// records. Used by `dgap bench` at its end, `--summary-only` and `dgap merge`.
/// @throws InputError when DIR holds no results file; std::runtime_error when the summary
/// or the plots cannot be written.
std::vector<nlohmann::json> SummariseResults(const std::string& dir);

}  // namespace dgap::tools
