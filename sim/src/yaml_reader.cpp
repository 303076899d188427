// SPDX-License-Identifier: MIT
#include "dgap/sim/yaml_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace dgap::sim {

namespace {

std::string Locate(const std::string& file, int line, const std::string& key) {
  std::string where = file.empty() ? "<input>" : file;
  if (line > 0) where += ":" + std::to_string(line);
  if (!key.empty()) where += ": " + key;
  return where;
}

}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& key,
                       const std::string& what)
    : std::runtime_error(Locate(file, line, key) + ": " + what),
      file_(file),
      line_(line),
      key_(key) {}

int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

YAML::Node LoadYamlString(const std::string& text, const std::string& name) {
  try {
    YAML::Node node = YAML::Load(text);
    if (!node || node.IsNull()) throw InputError(name, 0, "", "empty document");
    return node;
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML: " + e.msg);
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return LoadYamlString(text.str(), path);
}

double ReadDouble(const YAML::Node& node, const std::string& file, const std::string& key) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    throw InputError(file, LineOf(node), key, "expected a number");
  }
  if (!std::isfinite(value)) throw InputError(file, LineOf(node), key, "must be finite");
  return value;
}

std::vector<double> ReadDoubles(const YAML::Node& node, const std::string& file,
                                const std::string& key, int n) {
  if (!node.IsSequence()) throw InputError(file, LineOf(node), key, "expected a list of numbers");
  if (n >= 0 && static_cast<int>(node.size()) != n) {
    throw InputError(
        file, LineOf(node), key,
        "expected " + std::to_string(n) + " numbers, got " + std::to_string(node.size()));
  }
  std::vector<double> out;
  out.reserve(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(ReadDouble(node[i], file, key + "[" + std::to_string(i) + "]"));
  }
  return out;
}

Eigen::Vector2d ReadVec2(const YAML::Node& node, const std::string& file, const std::string& key) {
  const std::vector<double> v = ReadDoubles(node, file, key, 2);
  return {v[0], v[1]};
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw InputError(file_, LineOf(node_), path_, "expected a mapping of key: value");
  }
}

bool YamlMap::Has(const std::string& key) const {
  const YAML::Node child = node_[key];
  return child.IsDefined() && !child.IsNull();
}

void YamlMap::Fail(const std::string& key, const std::string& what) const {
  const YAML::Node child = key.empty() ? node_ : node_[key];
  throw InputError(file_, LineOf(child.IsDefined() ? child : node_),
                   key.empty() ? path_ : KeyPath(key), what);
}

void YamlMap::FailAt(const YAML::Node& node, const std::string& key_path,
                     const std::string& what) const {
  throw InputError(file_, LineOf(node), key_path, what);
}

YAML::Node YamlMap::Node(const std::string& key) {
  Touch(key);
  if (!Has(key)) Fail("", "missing required key '" + KeyPath(key) + "'");
  return node_[key];
}

YamlMap YamlMap::Map(const std::string& key) { return YamlMap(Node(key), file_, KeyPath(key)); }

void YamlMap::Finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (read_.count(key) == 0) {
      throw InputError(file_, LineOf(entry.first), KeyPath(key), "unknown key");
    }
  }
}

template <>
double YamlMap::Get<double>(const std::string& key) {
  return ReadDouble(Node(key), file_, KeyPath(key));
}

template <>
int YamlMap::Get<int>(const std::string& key) {
  const YAML::Node node = Node(key);
  int value = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, value)) {
    Fail(key, "expected an integer");
  }
  return value;
}

template <>
std::uint64_t YamlMap::Get<std::uint64_t>(const std::string& key) {
  const YAML::Node node = Node(key);
  std::uint64_t value = 0;
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  if (text.empty() || text[0] == '-' || !YAML::convert<std::uint64_t>::decode(node, value)) {
    Fail(key, "expected a non-negative integer");
  }
  return value;
}

template <>
bool YamlMap::Get<bool>(const std::string& key) {
  const YAML::Node node = Node(key);
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    Fail(key, "expected true or false");
  }
  return value;
}

template <>
std::string YamlMap::Get<std::string>(const std::string& key) {
  const YAML::Node node = Node(key);
  if (!node.IsScalar()) Fail(key, "expected a string");
  return node.Scalar();
}

template <>
Eigen::Vector2d YamlMap::Get<Eigen::Vector2d>(const std::string& key) {
  return ReadVec2(Node(key), file_, KeyPath(key));
}

template <>
std::vector<double> YamlMap::Get<std::vector<double>>(const std::string& key) {
  return ReadDoubles(Node(key), file_, KeyPath(key));
}

}  // namespace dgap::sim
