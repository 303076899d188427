// SPDX-License-Identifier: MIT
// RunBatch: resume bookkeeping, the start/wait loop over an EpisodeLauncher, progress.
#include <fmt/format.h>

#include <cassert>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/provenance.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

/// What an existing results file contributes to a resumed batch.
struct ResumeState {
  std::set<std::string> done;
  std::map<std::string, int> outcomes;
  std::vector<std::string> warnings;
};

/// The first path where a resumed record's configuration differs from this build's, or "".
std::string ConfigDifference(const json& record, const json& expected) {
  const json actual = record.value("config", json::object());
  for (const char* part : {"sim", "episode", "overrides"}) {
    const json patch = json::diff(expected.value(part, json()), actual.value(part, json()));
    if (!patch.empty()) return std::string(part) + patch[0].value("path", std::string());
  }
  return "";
}

void CheckResumedRecord(const json& record, const std::map<std::string, const EpisodeSpec*>& wanted,
                        const BatchSpec& spec, const std::string& path) {
  const std::string key = record["episode_key"].get<std::string>();
  const auto episode = wanted.find(key);
  if (episode == wanted.end()) {
    throw sim::InputError(path, 0, "--resume",
                          "episode '" + key +
                              "' is not part of this batch: the file was made with other "
                              "--planners/--worlds/--scenarios/--trials/--shard; choose another "
                              "--out or repeat the original options");
  }
  const json expected =
      spec.expected_config_of ? spec.expected_config_of(*episode->second) : spec.expected_config;
  if (expected.is_null() || record.value("outcome", "") == "error") return;
  const std::string difference = ConfigDifference(record, expected);
  if (!difference.empty()) {
    const std::string hash =
        record.value(json::json_pointer("/provenance/config_hash"), std::string("?"));
    throw sim::InputError(path, 0, "--resume",
                          "episode '" + key + "' was run with another configuration (config_hash " +
                              hash + ", differs at " + difference +
                              "): its results cannot be mixed with this build's; choose another "
                              "--out");
  }
}

std::string RevisionOf(const json& record) {
  return record.value(json::json_pointer("/provenance/build/git_revision"), std::string());
}

/// Cleans an existing results file for --resume (partial last line and error records dropped,
/// duplicates removed) and collects the finished episodes.
ResumeState PrepareResume(const BatchSpec& spec, const std::vector<EpisodeSpec>& slice,
                          const std::string& path) {
  ResumeState state;
  const ResultsFile file = ReadResults(path);
  std::map<std::string, const EpisodeSpec*> wanted;
  for (const auto& e : slice) wanted[e.Key()] = &e;
  std::vector<json> kept;
  std::set<std::string> revisions;
  for (const auto& record : file.records) {
    CheckResumedRecord(record, wanted, spec, path);
    if (record.value("outcome", "") == "error") continue;
    if (const std::string r = RevisionOf(record); !r.empty()) revisions.insert(r);
    kept.push_back(record);
  }
  const std::size_t errors = file.records.size() - kept.size();
  kept = MergeRecords({{path, kept}});
  if (file.partial_tail) state.warnings.push_back(path + ": dropped a partial last line");
  if (errors > 0) {
    state.warnings.push_back(
        fmt::format("{}: {} error record(s) dropped, they run again", path, errors));
  }
  for (const auto& r : revisions) {
    if (!spec.git_revision.empty() && r != spec.git_revision) {
      state.warnings.push_back(path + ": has results of git revision " + r + ", this build is " +
                               spec.git_revision);
    }
  }
  if (file.partial_tail || kept.size() != file.records.size()) WriteResultsAtomically(path, kept);
  for (const auto& record : kept) {
    state.done.insert(record["episode_key"].get<std::string>());
    ++state.outcomes[record.value("outcome", "?")];
  }
  return state;
}

ResumeState PrepareResults(const BatchSpec& spec, const std::vector<EpisodeSpec>& slice,
                           const std::string& path) {
  if (spec.resume) return PrepareResume(spec, slice, path);
  std::error_code ec;
  if (fs::exists(path) && fs::file_size(path, ec) > 0) {
    throw sim::InputError(path, 0, "--out",
                          "holds the results of an earlier batch: pass --resume to continue it, "
                          "or choose another --out");
  }
  return {};
}

json ErrorRecord(const EpisodeSpec& episode, const std::string& reason) {
  json record = {
      {"planner", episode.planner},
      {"world", episode.world},
      {"scenario", episode.scenario},
      {"scenario_file", episode.scenario_file},
      {"seed", nullptr},
      {"outcome", "error"},
      {"error", reason.empty() ? "the worker failed without a reason" : reason},
      {"reached_goal", false},
      {"collisions", nullptr},
      {"time_to_goal", nullptr},
      {"provenance",
       {{"scenario_hash", FileHash(episode.scenario_file)}, {"build", BuildProvenance()}}},
  };
  if (!episode.map.empty()) record["map"] = episode.map;
  return record;
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string FormatDuration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}

}  // namespace

json MakeBatchRecord(const EpisodeSpec& episode, const FinishedEpisode& finished) {
  json record = finished.record && finished.record->is_object()
                    ? *finished.record
                    : ErrorRecord(episode, finished.error);
  record["episode_key"] = episode.Key();
  record["world"] = episode.world;
  if (!episode.variant.empty()) {
    record["planner"] = episode.Label();
    json& sweep = record["sweep"] = json::object();
    for (const std::string& set : episode.sets) {
      const std::size_t eq = set.find('=');
      sweep[set.substr(0, eq)] = set.substr(eq + 1);
    }
  }
  record["worker_wall_time"] = finished.wall_time;
  return record;
}

std::string FormatProgress(const BatchProgress& p) {
  const int total = std::max(p.total, 1);
  std::string line = fmt::format("{}/{} {:.0f}%", p.done, p.total, 100.0 * p.done / total);
  const int run = p.done - p.resumed;
  if (run > 0 && p.elapsed > 0.0) {
    const double rate = run / p.elapsed;
    line += fmt::format(" | {:.1f} ep/min | ETA {}", 60.0 * rate,
                        FormatDuration((p.total - p.done) / rate));
  } else {
    line += " | ETA --";
  }
  std::string counts;
  for (const auto& [outcome, n] : p.outcomes) {
    counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", outcome, n);
  }
  if (!counts.empty()) line += " | " + counts;
  return line;
}

BatchReport RunBatch(const BatchSpec& spec, EpisodeLauncher& launcher,
                     const ProgressCallback& progress) {
  const std::vector<EpisodeSpec> slice = SliceOf(spec.episodes, spec.shard);
  fs::create_directories(spec.out_dir);
  const std::string path = (fs::path(spec.out_dir) / kResultsFileName).string();
  ResumeState state = PrepareResults(spec, slice, path);

  BatchReport report;
  report.warnings = std::move(state.warnings);
  BatchProgress& p = report.progress;
  p.total = static_cast<int>(slice.size());
  p.done = p.resumed = static_cast<int>(state.done.size());
  p.outcomes = std::move(state.outcomes);

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < slice.size(); ++i) {
    if (state.done.count(slice[i].Key()) == 0) pending.push_back(i);
  }
  ResultsWriter writer(path);
  const Clock::time_point start = Clock::now();
  const std::size_t jobs = static_cast<std::size_t>(std::max(spec.jobs, 1));
  std::size_t next = 0;
  std::size_t running = 0;
  if (progress) progress(p);
  while (next < pending.size() || running > 0) {
    for (; running < jobs && next < pending.size(); ++next, ++running) {
      launcher.Start(pending[next], slice[pending[next]]);
    }
    const std::optional<FinishedEpisode> finished = launcher.WaitAny();
    if (!finished) {
      report.interrupted = true;
      break;
    }
    assert(finished->id < slice.size());
    --running;
    const json record = MakeBatchRecord(slice[finished->id], *finished);
    writer.Append(record);
    ++p.done;
    ++p.outcomes[record.value("outcome", "?")];
    p.elapsed = SecondsSince(start);
    if (progress) progress(p);
  }
  p.elapsed = SecondsSince(start);
  return report;
}

}  // namespace dgap::tools
