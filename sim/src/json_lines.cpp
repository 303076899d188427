// SPDX-License-Identifier: MIT
#include "dgap/sim/json_lines.hpp"

#include <algorithm>
#include <cstring>
#include <set>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/input_limits.hpp"

namespace dgap::sim {

namespace {

constexpr int kMaxJsonDepth = limits::kMaxNesting;

struct Level {
  bool object{false};
  bool expect_key{true};  ///< objects: the next string is a key
  int index{-1};          ///< arrays: the current element
  std::string key;        ///< objects: the current key
  std::string path;
  std::set<std::string> keys;
};

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

/// The key as the parser reads it (escapes decoded: "\u0072obots" is "robots"), so duplicates
/// are compared as the parser would store them; `raw` itself when it is not a valid string
/// (the parse then fails anyway).
std::string Unescape(const std::string& raw) {
  if (raw.find('\\') == std::string::npos) return raw;
  try {
    return nlohmann::json::parse("\"" + raw + "\"").get<std::string>();
  } catch (const nlohmann::json::exception&) {
    return raw;
  }
}

/// 1-based line of the 1-based byte position `byte`.
int LineAtByte(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(text.size(), byte > 0 ? byte - 1 : 0);
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

}  // namespace

int JsonLines::Line(std::string path) const {
  while (true) {
    const auto it = lines.find(path);
    if (it != lines.end()) return it->second;
    if (path.empty()) return 0;
    const std::size_t cut = path.find_last_of(".[");
    path = cut == std::string::npos ? "" : path.substr(0, cut);
  }
}

JsonLines IndexJsonLines(const std::string& text) {
  JsonLines out;
  std::vector<Level> stack;
  int line = 1;
  const auto value_path = [&]() -> std::string {
    if (stack.empty()) return "";
    const Level& l = stack.back();
    return l.object ? Join(l.path, l.key) : l.path + "[" + std::to_string(l.index) + "]";
  };
  const auto begin_value = [&]() {
    if (!stack.empty() && !stack.back().object) ++stack.back().index;
    std::string path = value_path();
    out.lines.emplace(path, line);
    out.last_value = path;
    return path;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == ',') {
      if (!stack.empty() && stack.back().object) stack.back().expect_key = true;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == ':') {
      continue;
    } else if (c == '"') {
      std::string s;
      std::size_t j = i + 1;
      for (; j < text.size() && text[j] != '"'; ++j) {
        if (text[j] == '\\' && j + 1 < text.size()) s += text[j++];
        if (text[j] == '\n') ++line;
        s += text[j];
      }
      if (!stack.empty() && stack.back().object && stack.back().expect_key) {
        Level& l = stack.back();
        s = Unescape(s);
        l.key = s;
        l.expect_key = false;
        if (!l.keys.insert(s).second && out.duplicate.empty()) {
          out.duplicate = Join(l.path, s);
          out.duplicate_line = line;
        }
      } else {
        begin_value();
      }
      i = j;
    } else if (c == '{' || c == '[') {
      Level level;
      level.path = begin_value();
      level.object = c == '{';
      stack.push_back(std::move(level));
      out.max_depth = std::max(out.max_depth, static_cast<int>(stack.size()));
      if (out.max_depth > kMaxJsonDepth) return out;  // rejected anyway; paths grow with depth
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    } else {
      begin_value();  // a number, true, false or null
      while (i + 1 < text.size() && std::strchr(",]}: \t\r\n\"", text[i + 1]) == nullptr) ++i;
    }
  }
  return out;
}

nlohmann::json ParseStrictJson(const std::string& text, const std::string& file, int first_line,
                               JsonLines* lines) {
  JsonLines index = IndexJsonLines(text);
  const int offset = first_line - 1;
  if (index.max_depth > kMaxJsonDepth) {
    throw InputError(file, first_line, "",
                     "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, offset + LineAtByte(text, e.byte), "",
                     std::string("malformed JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // Number overflow (out_of_range.406) names the offending text: find its line.
    const std::string what = e.what();
    const std::size_t open = what.find('\'');
    const std::size_t close = what.find('\'', open + 1);
    int line = first_line;
    std::string key;
    if (open != std::string::npos && close != std::string::npos) {
      const std::size_t at = text.find(what.substr(open + 1, close - open - 1));
      if (at != std::string::npos) {
        line = offset + LineAtByte(text, at + 1);
        key = IndexJsonLines(text.substr(0, at + close - open - 1)).last_value;
      }
    }
    throw InputError(file, line, key, "bad JSON number: " + what);
  }
  if (!index.duplicate.empty()) {
    throw InputError(file, offset + index.duplicate_line, index.duplicate,
                     "duplicate key (the second value would silently win)");
  }
  if (lines != nullptr) {
    for (auto& [path, l] : index.lines) l += offset;
    *lines = std::move(index);
  }
  return value;
}

}  // namespace dgap::sim
