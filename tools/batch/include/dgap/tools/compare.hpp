// SPDX-License-Identifier: MIT
#pragma once

// `dgap compare`: two planners paired over the same scenarios (world/scenario keys). Success
// by the exact McNemar test; every metric of MetricList() the records hold by the Wilcoxon
// signed-rank test over the pairs in which both reached the goal; Holm's correction across
// those metrics. A table for the terminal, compare.md and compare.json.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dgap::tools {

/// The paired comparison of planner `a` (records `a_records`) with `b` (`b_records`): the
/// records of other planners are ignored, error records too. @throws InputError (key
/// "--planners") when the two share no scenario.
nlohmann::json ComparePlanners(const std::vector<nlohmann::json>& a_records, const std::string& a,
                               const std::vector<nlohmann::json>& b_records, const std::string& b);

/// The comparison as a fixed-width table for the terminal.
std::string CompareTable(const nlohmann::json& comparison);

/// The comparison as Markdown (compare.md).
std::string CompareMarkdown(const nlohmann::json& comparison);

}  // namespace dgap::tools
