// SPDX-License-Identifier: MIT
#include "dgap/tools/bench.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <set>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/controllers.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;

std::string EpisodeSpec::Label() const {
  return variant.empty() ? planner : planner + "[" + variant + "]";
}

std::string EpisodeSpec::Key() const { return Label() + "/" + world + "/" + scenario; }

namespace {

void CheckPlanners(const std::vector<std::string>& planners) {
  if (planners.empty()) throw sim::InputError("", 0, "--planners", "no planner given");
  for (const auto& p : planners) {
    if (const std::string unknown = UnknownPlannerMessage(p); !unknown.empty()) {
      throw sim::InputError("", 0, "--planners", unknown);
    }
  }
}

std::vector<std::string> ScenarioFiles(const ScenarioSource& source) {
  const std::string option = source.map.empty() ? "--scenarios" : "--arena-scenarios";
  if (!fs::is_directory(source.dir)) {
    throw sim::InputError(source.dir, 0, option, "no such folder");
  }
  const std::string extension = source.map.empty() ? ".yaml" : ".json";
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(source.dir)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) {
      files.push_back(entry.path().string());
    }
  }
  if (files.empty()) {
    throw sim::InputError(source.dir, 0, option,
                          "no scenario files (*" + extension + ") in this folder");
  }
  std::sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
    return NaturalLess(fs::path(a).filename().string(), fs::path(b).filename().string());
  });
  return files;
}

/// The name of a folder, also for "dir/" and ".".
std::string FolderLabel(const std::string& dir) {
  return fs::weakly_canonical(fs::absolute(dir)).filename().string();
}

}  // namespace

EpisodeList ListEpisodes(const std::vector<ScenarioSource>& sources,
                         const std::vector<std::string>& planners, int trials) {
  CheckPlanners(planners);
  if (trials < 1)
    throw sim::InputError("", 0, "--trials", "must be >= 1, got " + std::to_string(trials));
  if (sources.empty()) throw sim::InputError("", 0, "--scenarios", "no scenario folder given");
  EpisodeList list;
  std::set<std::string> labels;
  const std::set<std::string> unique_planners(planners.begin(), planners.end());
  for (const auto& source : sources) {
    const std::string label = FolderLabel(source.dir);
    if (!labels.insert(label).second) {
      throw sim::InputError(source.dir, 0, "--scenarios",
                            "two scenario folders are both named '" + label +
                                "' (the folder name is the world label)");
    }
    std::vector<std::string> files = ScenarioFiles(source);
    if (static_cast<int>(files.size()) < trials) {
      list.warnings.push_back(source.dir + " has only " + std::to_string(files.size()) +
                              " scenarios (--trials " + std::to_string(trials) + ")");
    } else {
      files.resize(static_cast<std::size_t>(trials));
    }
    for (const auto& planner : unique_planners) {
      for (const auto& file : files) {
        list.episodes.push_back(
            {planner, label, fs::path(file).stem().string(), file, source.map, "", {}});
      }
    }
  }
  std::sort(
      list.episodes.begin(), list.episodes.end(),
      [](const EpisodeSpec& a, const EpisodeSpec& b) { return EpisodeKeyLess(a.Key(), b.Key()); });
  return list;
}

Shard ParseShard(const std::string& text) {
  const auto bad = [&text]() {
    return sim::InputError("", 0, "--shard",
                           "'" + text + "' is not K/N with whole numbers 1 <= K <= N (e.g. 3/8)");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad();
  Shard shard;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto k = std::from_chars(begin, begin + slash, shard.index);
  const auto n = std::from_chars(begin + slash + 1, end, shard.count);
  if (k.ec != std::errc{} || k.ptr != begin + slash || n.ec != std::errc{} || n.ptr != end) {
    throw bad();
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) throw bad();
  return shard;
}

std::vector<EpisodeSpec> SliceOf(const std::vector<EpisodeSpec>& episodes, const Shard& shard) {
  std::vector<EpisodeSpec> slice;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) == shard.index - 1) {
      slice.push_back(episodes[i]);
    }
  }
  return slice;
}

}  // namespace dgap::tools
