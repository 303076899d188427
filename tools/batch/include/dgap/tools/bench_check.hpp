// SPDX-License-Identifier: MIT
#pragma once

// `dgap check`: re-run one planner's episodes of a committed benchmark and compare the success
// count of every world with that baseline. A world fails when it lost more than `tolerance`
// successes; what changed is listed episode by episode. Trajectory hashes are compared too: a
// changed hash (the closed loop behaves differently) is counted and listed, without failing.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dgap::tools {

struct WorldCheck {
  std::string world;
  int episodes{0};  ///< episodes of the baseline in this world
  int baseline_successes{0};
  int current_successes{0};  ///< a missing or error record counts as no success
  int same_hashes{0};        ///< episodes whose trajectory_hash equals the baseline's
  bool passed{true};         ///< current ≥ baseline − tolerance
};

struct CheckReport {
  std::vector<WorldCheck> worlds;    ///< alphabetical
  std::vector<std::string> changes;  ///< "hospital/hospital_03: success → collision"
  /// "hospital/hospital_03: 0123456789abcdef → fedcba9876543210"
  std::vector<std::string> hash_changes;
  bool passed{true};  ///< every world passed
};

/// Compares the records of `planner` in `current` with those in `baseline`, keyed by world and
/// scenario. Episodes that are only in `current` are ignored.
CheckReport CompareWithBaseline(const std::vector<nlohmann::json>& baseline,
                                const std::vector<nlohmann::json>& current,
                                const std::string& planner, int tolerance);

/// A table of the worlds and the list of changes, for the terminal.
std::string FormatCheckReport(const CheckReport& report, const std::string& planner, int tolerance);

/// `baseline` with the records of `planner` replaced by those in `current`, sorted by key: what
/// `dgap check --update` writes.
std::vector<nlohmann::json> UpdatedBaseline(const std::vector<nlohmann::json>& baseline,
                                            const std::vector<nlohmann::json>& current,
                                            const std::string& planner);

}  // namespace dgap::tools
