// SPDX-License-Identifier: MIT
#pragma once

// Shared by the bench tests: a fake episode (a deterministic record from the episode's key,
// with timing fields that change on every call) and an in-process launcher that runs it.

#include <algorithm>
#include <deque>
#include <fstream>
#include <iterator>
#include <string>

#include "dgap/tools/bench.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/provenance.hpp"

namespace dgap::test {

/// A record that depends only on the episode (like a real one), except for its timing.
inline nlohmann::json FakeRecord(const tools::EpisodeSpec& e, double timing) {
  const std::string key = e.Key();
  const unsigned h =
      static_cast<unsigned>(std::stoul(tools::TextHash(key).substr(0, 6), nullptr, 16));
  const char* outcomes[] = {"success", "success", "collision", "timeout"};
  return {{"planner", e.planner},
          {"world", e.world},
          {"scenario", e.scenario},
          {"seed", h},
          {"outcome", outcomes[h % 4]},
          {"collisions", h % 4 == 2 ? 1 + static_cast<int>(h % 3) : 0},
          {"time_to_goal", h % 4 == 3 ? nlohmann::json(nullptr) : nlohmann::json(20.0 + h % 17)},
          {"path_length", 25.0 + h % 11},
          {"planner_time",
           {{"mean", timing}, {"p95", 2 * timing}, {"max", 3 * timing}, {"count", 100}}},
          {"config", {{"sim", {{"physics_dt", 0.005}}}, {"episode", {{"plan_rate", 5.0}}}}}};
}

/// Runs FakeRecord in-process. Finishes episodes newest-first when `lifo` (an order -j N can
/// produce); returns nullopt (an interrupt) once `stop_after` episodes have finished.
class FakeLauncher final : public tools::EpisodeLauncher {
 public:
  explicit FakeLauncher(bool lifo = false, int stop_after = -1)
      : lifo_(lifo), stop_after_(stop_after) {}

  void Start(std::size_t id, const tools::EpisodeSpec& episode) override {
    running_.push_back({id, episode});
    max_running_ = std::max(max_running_, static_cast<int>(running_.size()));
  }

  std::optional<tools::FinishedEpisode> WaitAny() override {
    if (finished_ == stop_after_) return std::nullopt;
    const auto [id, episode] = lifo_ ? running_.back() : running_.front();
    if (lifo_) {
      running_.pop_back();
    } else {
      running_.pop_front();
    }
    ++finished_;
    tools::FinishedEpisode f;
    f.id = id;
    f.wall_time = 0.001 * finished_;
    if (episode.scenario == "crash") {
      f.error = "killed by signal 11 (Segmentation fault)";
    } else {
      f.record = FakeRecord(episode, 0.0001 * finished_ * (lifo_ ? 3 : 1));
    }
    return f;
  }

  int max_running() const { return max_running_; }
  int finished() const { return finished_; }

 private:
  bool lifo_;
  int stop_after_;
  int finished_{0};
  int max_running_{0};
  std::deque<std::pair<std::size_t, tools::EpisodeSpec>> running_;
};

/// A batch of planners × worlds × scenarios without files (the fake needs none).
inline std::vector<tools::EpisodeSpec> FakeEpisodes(int planners, int worlds, int scenarios) {
  std::vector<tools::EpisodeSpec> episodes;
  for (int p = 0; p < planners; ++p) {
    for (int w = 0; w < worlds; ++w) {
      for (int s = 0; s < scenarios; ++s) {
        const std::string name = "s" + std::to_string(s);
        episodes.push_back({"p" + std::to_string(p), "w" + std::to_string(w), name,
                            "/nonexistent/" + name + ".yaml", ""});
      }
    }
  }
  std::sort(episodes.begin(), episodes.end(),
            [](const auto& a, const auto& b) { return tools::EpisodeKeyLess(a.Key(), b.Key()); });
  return episodes;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::vector<nlohmann::json> RecordsIn(const std::string& dir) {
  return tools::ReadResults(dir + "/" + tools::kResultsFileName).records;
}

}  // namespace dgap::test
