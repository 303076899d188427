// SPDX-License-Identifier: MIT
#include "dgap/tools/world_cache.hpp"

#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace dgap::tools {

namespace {

struct Entry {
  sim::StaticMap map;
  std::vector<std::string> contents;  ///< of map.inputs, in order, when loaded
};

/// The bytes of a file; nullopt when it cannot be read (LoadWorld then says why).
std::optional<std::string> Contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool Unchanged(const Entry& e) {
  for (std::size_t i = 0; i < e.map.inputs.size(); ++i) {
    const std::optional<std::string> now = Contents(e.map.inputs[i]);
    if (!now || *now != e.contents[i]) return false;
  }
  return true;
}

}  // namespace

const sim::StaticMap& CachedWorld(const std::string& path) {
  static std::map<std::string, Entry> cache;  // one process's worlds; never iterated
  const auto it = cache.find(path);
  if (it != cache.end() && Unchanged(it->second)) return it->second.map;
  // The bytes are read right after the load (the image path is known only then): an edit
  // landing within the load itself is the one case the comparison cannot see.
  Entry entry;
  entry.map = sim::LoadWorld(path);
  for (const std::string& input : entry.map.inputs) {
    entry.contents.push_back(Contents(input).value_or(std::string()));
  }
  return cache.insert_or_assign(path, std::move(entry)).first->second.map;
}

}  // namespace dgap::tools
