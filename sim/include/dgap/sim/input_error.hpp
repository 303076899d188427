// SPDX-License-Identifier: MIT
#pragma once

// The one exception type for bad user input (tier 2 of STYLE.md): a file, a line and a key
// path the user can act on. `main` turns it into a message and a non-zero exit code.

#include <stdexcept>
#include <string>
#include <vector>

namespace dgap::sim {

/// Bad user input: malformed or unknown keys, wrong types, missing files, impossible geometry.
class InputError : public std::runtime_error {
 public:
  /// @param file the offending file ("" when not from a file)
  /// @param line 1-based line, 0 when unknown
  /// @param key  dotted key path, e.g. "robot.start"; "" when not about one key
  InputError(const std::string& file, int line, const std::string& key, const std::string& what);
  /// Several problems found at once (every violation of a config), one a line; the accessors
  /// below give the first. @pre `each` is not empty.
  explicit InputError(std::vector<InputError> each);

  /// Every problem: `*this` alone unless constructed from several.
  std::vector<InputError> Each() const;

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
  std::vector<InputError> each_;  // empty for a single problem
};

/// The one rule for an input file: `path` must name an existing regular file. A FIFO, device
/// or folder is "not a regular file" (a FIFO would block the reader); `key` names the option
/// or key that gave the path ("" for a positional argument). @throws InputError.
void RequireRegularFile(const std::string& path, const std::string& key = "");

}  // namespace dgap::sim
