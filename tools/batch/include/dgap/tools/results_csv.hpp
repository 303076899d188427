// SPDX-License-Identifier: MIT
#pragma once

// `dgap bench --csv`: the episode records as one flat table (a row per episode, a column per
// metric), for pandas.read_csv and spreadsheets.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dgap::tools {

/// The table: a header line, then one line per record in the given order. Missing or null
/// values are empty cells; text with a comma, quote or newline is quoted (RFC 4180).
std::string ResultsCsv(const std::vector<nlohmann::json>& records);

/// Writes ResultsCsv(records) to `path` atomically (temporary file, then rename).
void WriteResultsCsv(const std::string& path, const std::vector<nlohmann::json>& records);

}  // namespace dgap::tools
