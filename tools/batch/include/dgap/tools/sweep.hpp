// SPDX-License-Identifier: MIT
#pragma once

// Parameter sweeps of `dgap bench --sweep KEY=V1,V2,...`: the cartesian product of the axes,
// each cell a set of `--set KEY=V` overrides and a label ("inf_ratio=1.5") that names the cell
// in the planner column ("dgap[inf_ratio=1.5]") of records, summaries, tables and plots.

#include <string>
#include <vector>

#include "dgap/tools/bench.hpp"

namespace dgap::tools {

struct SweepAxis {
  std::string path;                 ///< full key path, "dgap.robot.inf_ratio"
  std::vector<std::string> values;  ///< YAML value texts, "1.5", "[1, 2]"
};

/// Parses "KEY=V1,V2,...": commas inside [], {} or quotes belong to one value.
/// @throws InputError (key "--sweep") for a malformed key, an empty or repeated value, or a
/// value with '/' (it would split the episode key).
SweepAxis ParseSweep(const std::string& text);

/// One cell of the grid.
struct SweepCell {
  std::string label;              ///< "inf_ratio=1.5,react_to_robot=true"
  std::vector<std::string> sets;  ///< "dgap.robot.inf_ratio=1.5", ... (for --set)
};

/// The cartesian product of the axes, the first axis varying slowest; one cell without a label
/// when there are no axes. A label names each key by its last part, or by its full path when
/// two axes share the last part. @throws InputError when two axes have the same key.
std::vector<SweepCell> SweepGrid(const std::vector<SweepAxis>& axes);

/// Every episode once per cell (variant = the cell's label), sorted by episode key.
std::vector<EpisodeSpec> ExpandSweep(const std::vector<EpisodeSpec>& episodes,
                                     const std::vector<SweepCell>& cells);

}  // namespace dgap::tools
