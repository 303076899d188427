// SPDX-License-Identifier: MIT
#pragma once

// nlohmann::json keeps no positions and lets a repeated key overwrite the first. This scans a
// JSON text once (iteratively, no recursion) for the line of every value by its key path
// ("robots[0].start[1]"), the first duplicate key and the nesting depth, so that JSON loaders
// report `file:line: key: message` like the YAML ones.

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace dgap::sim {

struct JsonLines {
  std::map<std::string, int> lines;  ///< key path -> 1-based line of its value ("" = root)
  std::string duplicate;             ///< key path of the first repeated key ("" when none)
  int duplicate_line{0};
  int max_depth{0};  ///< deepest nesting of objects and arrays
  /// Key path of the last value the scan began: for a text cut after a value, that value's.
  std::string last_value;

  /// The line of `path`, else of its closest enclosing value that has one; 0 when none.
  int Line(std::string path) const;
};

/// Scans `text`, which should be valid JSON (for invalid text the result is partial).
JsonLines IndexJsonLines(const std::string& text);

/// Parses one JSON document strictly: syntax errors, number overflow, duplicate keys and
/// nesting deeper than 64 levels are InputErrors naming `file` and the line (`first_line` is
/// the line of the text's first character, for one line of a JSONL file).
/// @param lines receives the line index when not null
nlohmann::json ParseStrictJson(const std::string& text, const std::string& file, int first_line = 1,
                               JsonLines* lines = nullptr);

}  // namespace dgap::sim
