// SPDX-License-Identifier: MIT
#pragma once

// Strict reading of YAML mappings: every key must be known, every value of the right type and
// finite. Errors are InputError naming the file, the line and the dotted key path.
// Usage: YamlMap m(node, file); x = m.Get<double>("x", 1.0); ...; m.Finish();

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "dgap/sim/input_error.hpp"

namespace dgap::sim {

/// Parses a YAML file; throws InputError when it is missing or malformed.
YAML::Node LoadYamlFile(const std::string& path);

/// The text of a YAML file, checked as LoadYamlFile checks it (a regular file within the size
/// limit); throws InputError.
std::string ReadYamlText(const std::string& path);

/// Parses YAML text (for inline test fixtures); `name` stands in for the file name.
YAML::Node LoadYamlString(const std::string& text, const std::string& name);

/// A view of one YAML mapping that records which keys were read, so Finish() can reject the rest.
class YamlMap {
 public:
  /// @throws InputError when `node` is not a mapping.
  YamlMap(const YAML::Node& node, std::string file, std::string path = "");

  bool Has(const std::string& key) const;

  /// Required value. @throws InputError when missing or of the wrong type.
  template <class T>
  T Get(const std::string& key);

  /// Optional value with a default.
  template <class T>
  T Get(const std::string& key, const T& fallback) {
    return Has(key) ? Get<T>(key) : (Touch(key), fallback);
  }

  /// A nested mapping (required).
  YamlMap Map(const std::string& key);
  /// The raw node of a key (required), marked as read; for sequences of mappings.
  YAML::Node Node(const std::string& key);

  /// @throws InputError naming every key that was never read.
  void Finish() const;

  /// The line of the key `key` itself (not of its value, which for a block sequence or mapping
  /// starts on a later line); the mapping's line when the key is absent.
  int LineOfKey(const std::string& key) const;

  /// Error at this mapping's key `key` (or at the mapping itself when key is empty).
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;

  const std::string& file() const { return file_; }
  std::string KeyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

 private:
  void Touch(const std::string& key) { read_.insert(key); }

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

/// `base` with `patch` merged in: mappings merge key by key, anything else is replaced. Nodes
/// of `base` outside the patched keys are shared, so they keep their source lines.
YAML::Node Merged(const YAML::Node& base, const YAML::Node& patch);

/// Converts one scalar/sequence node; `what` is the key path for messages.
double ReadDouble(const YAML::Node& node, const std::string& file, const std::string& key);
Eigen::Vector2d ReadVec2(const YAML::Node& node, const std::string& file, const std::string& key);
/// A sequence of exactly `n` finite numbers.
std::vector<double> ReadDoubles(const YAML::Node& node, const std::string& file,
                                const std::string& key, int n = -1);
int LineOf(const YAML::Node& node);
/// The line of the key `key` in the mapping `map`; 0 when `map` is not a mapping or has no such
/// key. Errors about a key's value are reported here, not at the value's first line.
int LineOfKey(const YAML::Node& map, const std::string& key);
/// Decimal digits only, at most 2^64 - 1 (no sign, no hex, no spaces): the seed format.
bool ParseUint64(const std::string& text, std::uint64_t* value);

template <>
double YamlMap::Get<double>(const std::string& key);
template <>
int YamlMap::Get<int>(const std::string& key);
template <>
bool YamlMap::Get<bool>(const std::string& key);
template <>
std::string YamlMap::Get<std::string>(const std::string& key);
template <>
Eigen::Vector2d YamlMap::Get<Eigen::Vector2d>(const std::string& key);
template <>
std::vector<double> YamlMap::Get<std::vector<double>>(const std::string& key);
template <>
std::uint64_t YamlMap::Get<std::uint64_t>(const std::string& key);

}  // namespace dgap::sim
