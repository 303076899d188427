// SPDX-License-Identifier: MIT
#include "dgap/sim/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cassert>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "dgap/sim/input_limits.hpp"

namespace dgap::sim {

namespace {

std::string Locate(const std::string& file, int line, const std::string& key) {
  // A command-line option has no file: the message starts with the option.
  std::string where = file;
  if (!where.empty() && line > 0) where += ":" + std::to_string(line);
  if (!key.empty()) where += (where.empty() ? "" : ": ") + key;
  return where.empty() ? "<input>" : where;
}

/// Our YAML files are kilobytes; a scenario at every size limit is a few MiB.
using limits::kMaxYamlBytes;

/// Deeper nesting than any of our files has is hostile (yaml-cpp recurses per level).
constexpr std::size_t kMaxDepth = limits::kMaxNesting;

/// Walks the parser's events before a node is built and rejects what yaml-cpp would accept
/// silently: duplicate keys (the first would win), aliases (an alias bomb expands
/// exponentially; none of our formats needs them), nesting deeper than kMaxDepth and more
/// nodes than limits::kMaxYamlNodes.
class StrictEvents final : public YAML::EventHandler {
 public:
  explicit StrictEvents(const std::string& file) : file_(file) {}

  int document_line() const { return document_line_; }

  void OnDocumentStart(const YAML::Mark& mark) override { document_line_ = mark.line + 1; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override {
    Element(mark, nullptr);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override {
    Element(mark, nullptr);
    throw InputError(file_, mark.line + 1, ChildPath(), "YAML aliases are not supported");
  }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                const std::string& value) override {
    Element(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/,
                       YAML::anchor_t /*anchor*/, YAML::EmitterStyle::value /*style*/) override {
    Open(mark, false);
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {
    Open(mark, true);
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Frame {
    bool map{false};
    bool key_next{true};  ///< maps: the next element is a key
    std::set<std::string> keys;
    std::string path;  ///< dotted key path of this collection
    std::string key;   ///< maps: the current key
    int index{-1};     ///< sequences: the current element
  };

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  std::string ChildPath() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    return f.map ? Join(f.path, f.key) : f.path + "[" + std::to_string(f.index) + "]";
  }

  /// Any node starting inside the current collection: a key or a value in a map, an element
  /// in a sequence.
  void Element(const YAML::Mark& mark, const std::string* scalar) {
    if (++nodes_ > limits::kMaxYamlNodes) {
      throw InputError(file_, mark.line + 1, ChildPath(),
                       "more than " + std::to_string(limits::kMaxYamlNodes) +
                           " YAML nodes (the reader's memory grows with them)");
    }
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (!f.map) {
      ++f.index;
      return;
    }
    if (f.key_next) {
      f.key = scalar != nullptr ? *scalar : "?";
      if (scalar != nullptr && !f.keys.insert(*scalar).second) {
        throw InputError(file_, mark.line + 1, Join(f.path, f.key), "duplicate key");
      }
    }
    f.key_next = !f.key_next;
  }

  void Open(const YAML::Mark& mark, bool map) {
    Element(mark, nullptr);
    if (stack_.size() >= kMaxDepth) {
      throw InputError(file_, mark.line + 1, ChildPath(),
                       "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    Frame frame;
    frame.map = map;
    frame.path = ChildPath();
    stack_.push_back(std::move(frame));
  }

  const std::string& file_;
  std::vector<Frame> stack_;
  int document_line_{0};
  std::size_t nodes_{0};
};

/// A plain (unquoted, untagged) scalar: only those are numbers or booleans, so `"300"` and
/// `!!str 5` are strings, as YAML says.
bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& key,
                       const std::string& what)
    : std::runtime_error(Locate(file, line, key) + ": " + what),
      file_(file),
      line_(line),
      key_(key),
      message_(what) {}

namespace {

std::string Lines(const std::vector<InputError>& each) {
  assert(!each.empty());
  std::string all;
  for (const InputError& e : each) all += (all.empty() ? "" : "\n") + std::string(e.what());
  return all;
}

}  // namespace

InputError::InputError(std::vector<InputError> each)
    : std::runtime_error(Lines(each)),
      file_(each.front().file()),
      line_(each.front().line()),
      key_(each.front().key()),
      message_(each.front().message()),
      each_(each.size() > 1 ? std::move(each) : std::vector<InputError>{}) {}

std::vector<InputError> InputError::Each() const {
  return each_.empty() ? std::vector<InputError>{*this} : each_;
}

void RequireRegularFile(const std::string& path, const std::string& key) {
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) return;
  if (std::filesystem::exists(path, error)) {
    throw InputError(path, 0, key,
                     std::filesystem::is_directory(path, error)
                         ? "cannot open file: a folder, not a regular file"
                         : "cannot open file: not a regular file (a FIFO or device)");
  }
  throw InputError(path, 0, key, "cannot open file");
}

YAML::Node Merged(const YAML::Node& base, const YAML::Node& patch) {
  if (!base || !base.IsMap() || !patch.IsMap()) return patch;
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& item : base) {
    const std::string key = item.first.Scalar();
    if (patch[key].IsDefined()) continue;
    out.force_insert(item.first, item.second);
  }
  for (const auto& item : patch) {
    const std::string key = item.first.Scalar();
    const YAML::Node original = base[key];
    out[key] = original.IsDefined() ? Merged(original, item.second) : item.second;
  }
  return out;
}

int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

int LineOfKey(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return 0;
  for (const auto& entry : map) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return LineOf(entry.first);
  }
  return 0;
}

YAML::Node LoadYamlString(const std::string& text, const std::string& name) {
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    StrictEvents events(name);
    if (parser.HandleNextDocument(events) && parser.HandleNextDocument(events)) {
      throw InputError(name, events.document_line(), "",
                       "more than one YAML document (only the first would be read)");
    }
    YAML::Node node = YAML::Load(text);
    if (!node || node.IsNull()) throw InputError(name, 0, "", "empty document");
    return node;
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML: " + e.msg);
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  return LoadYamlString(ReadYamlText(path), path);
}

std::string ReadYamlText(const std::string& path) {
  std::error_code error;
  RequireRegularFile(path);
  if (std::filesystem::file_size(path, error) > kMaxYamlBytes) {
    throw InputError(path, 0, "",
                     "file larger than " + std::to_string(kMaxYamlBytes >> 20) + " MiB");
  }
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool ParseUint64(const std::string& text, std::uint64_t* value) {
  if (text.empty() || text.size() > 20) return false;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
  }
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return error == std::errc() && end == text.data() + text.size();
}

double ReadDouble(const YAML::Node& node, const std::string& file, const std::string& key) {
  double value = 0.0;
  if (!IsPlainScalar(node) || !YAML::convert<double>::decode(node, value)) {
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

int YamlMap::LineOfKey(const std::string& key) const {
  const int line = key.empty() ? 0 : sim::LineOfKey(node_, key);
  return line > 0 ? line : LineOf(node_);
}

void YamlMap::Fail(const std::string& key, const std::string& what) const {
  throw InputError(file_, LineOfKey(key), key.empty() ? path_ : KeyPath(key), what);
}

YAML::Node YamlMap::Node(const std::string& key) {
  Touch(key);
  if (!Has(key)) Fail("", "missing required key '" + KeyPath(key) + "'");
  return node_[key];
}

YamlMap YamlMap::Map(const std::string& key) { return YamlMap(Node(key), file_, KeyPath(key)); }

void YamlMap::Finish() const {
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      throw InputError(file_, LineOf(entry.first), path_, "a key must be a plain name");
    }
    const std::string key = entry.first.Scalar();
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
  if (!IsPlainScalar(node) || !YAML::convert<int>::decode(node, value)) {
    Fail(key, "expected an integer");
  }
  return value;
}

template <>
std::uint64_t YamlMap::Get<std::uint64_t>(const std::string& key) {
  const YAML::Node node = Node(key);
  std::uint64_t value = 0;
  if (!IsPlainScalar(node) || !ParseUint64(node.Scalar(), &value)) {
    Fail(key, "expected a non-negative integer (decimal digits, at most 2^64 - 1)");
  }
  return value;
}

template <>
bool YamlMap::Get<bool>(const std::string& key) {
  const YAML::Node node = Node(key);
  bool value = false;
  if (!IsPlainScalar(node) || !YAML::convert<bool>::decode(node, value)) {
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
