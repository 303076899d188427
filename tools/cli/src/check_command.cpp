// SPDX-License-Identifier: MIT
// `dgap check`: the CI gate. Re-runs one planner's episodes of the committed benchmark and
// fails when a world's success count dropped by more than the tolerance.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/arena_suite.hpp"
#include "dgap/tools/batch_log.hpp"
#include "dgap/tools/bench.hpp"
#include "dgap/tools/bench_check.hpp"
#include "dgap/tools/bench_launcher.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/bench_summary.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/data_dir.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/override_options.hpp"
#include "dgap/tools/provenance.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct CheckOptions {
  std::string baseline;  ///< "": the data folder's results/results.jsonl
  /// "": the data folder's results/arena/results.jsonl when `baseline` is the default too (an
  /// explicit --baseline checks that file alone); "none": skip the Arena episodes.
  std::string arena_baseline;
  std::string arena_dir;
  std::string interactions_baseline;
  std::string planner{"dgap"};
  std::string out{"check_out"};
  int tolerance{1};
  int jobs{0};  ///< 0: UsableCpus()
  double timeout_wall{600.0};
  bool update{false};
  OverrideOptions overrides;  ///< applied to every re-run episode (to see what a change does)
};

/// The scenario file of record `r` in this checkout: its recorded path below the last
/// `scenarios/` folder (a suite's subfolders, e.g. interactions/corridor/), under this data
/// folder's; WORLD/SCENARIO.yaml when the record names none.
fs::path ScenarioFileOf(const json& r, const std::string& world, const std::string& scenario) {
  fs::path below;
  bool found = false;
  for (const fs::path& part : fs::path(r.value("scenario_file", std::string()))) {
    if (part == "scenarios") {
      found = true;
      below.clear();
    } else if (found) {
      below /= part;
    }
  }
  if (found && !below.empty()) return DataPath("scenarios") / below;
  return DataPath("scenarios") / world / (scenario + ".yaml");
}

/// The baseline's episodes of `planner`, on the scenario files of this checkout.
std::vector<EpisodeSpec> EpisodesOf(const std::vector<json>& baseline, const std::string& planner,
                                    const std::string& baseline_path) {
  std::vector<EpisodeSpec> episodes;
  for (const json& r : baseline) {
    if (r.value("planner", std::string()) != planner) continue;
    EpisodeSpec e;
    e.planner = planner;
    e.world = r.value("world", std::string());
    const fs::path file = ScenarioFileOf(r, e.world, r.value("scenario", std::string()));
    e.scenario = file.stem().string();  // as bench keys it (a suite's names may hold a folder)
    if (!fs::is_regular_file(file)) {
      throw sim::InputError(baseline_path, 0, r.value("episode_key", std::string("episode")),
                            "no scenario file " + file.string() +
                                " in this checkout (check re-runs our own worlds only)");
    }
    e.scenario_file = file.string();
    episodes.push_back(std::move(e));
  }
  if (episodes.empty()) {
    throw sim::InputError(baseline_path, 0, "--planner",
                          "the baseline holds no episodes of planner '" + planner + "'");
  }
  std::sort(episodes.begin(), episodes.end(), [](const EpisodeSpec& a, const EpisodeSpec& b) {
    return EpisodeKeyLess(a.Key(), b.Key());
  });
  return episodes;
}

/// The Arena baseline's episodes of `planner`, on the suite in `arena_dir`.
std::vector<EpisodeSpec> ArenaEpisodesOf(const std::vector<json>& baseline,
                                         const std::string& planner, const std::string& arena_dir) {
  std::vector<EpisodeSpec> episodes;
  for (const json& r : baseline) {
    if (r.value("planner", std::string()) != planner) continue;
    // A record names an Arena scenario "map/N" (as the JSON loader does); the file is N.json.
    const std::string scenario = fs::path(r.value("scenario", std::string())).filename().string();
    episodes.push_back(ArenaEpisode(arena_dir, planner, r.value("world", std::string()), scenario));
  }
  std::sort(episodes.begin(), episodes.end(), [](const EpisodeSpec& a, const EpisodeSpec& b) {
    return EpisodeKeyLess(a.Key(), b.Key());
  });
  return episodes;
}

std::vector<json> RunEpisodes(const CheckOptions& o, const std::string& out,
                              std::vector<EpisodeSpec> episodes) {
  const Overrides overrides = ResolveOverrides(o.overrides);  // checked before --out is touched
  CheckOverrides(overrides, episodes.front().scenario_file, episodes.front().map, {o.planner});
  std::vector<std::pair<std::string, std::string>> scenario_maps;
  for (const EpisodeSpec& e : episodes) scenario_maps.emplace_back(e.scenario_file, e.map);
  GuardBatchCost(scenario_maps, overrides, o.overrides);
  PrepareOutputFolder(out, "--out");
  const OutputFolderLock lock(out, "--out");
  const fs::path results = fs::path(out) / kResultsFileName;
  fs::remove(results);  // a check is always a fresh run
  BatchSpec spec;
  spec.episodes = std::move(episodes);
  spec.jobs = o.jobs > 0 ? o.jobs : UsableCpus();
  spec.out_dir = out;
  spec.expected_config = RunConfigWith(overrides);
  spec.git_revision = BuildProvenance().value("git_revision", std::string());
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const ProgressCallback show = ProgressPrinter(terminal, "dgap check", 10);
  WorkerPool launcher(SelfWorker(), SelfRunArguments(WorkerOverrideArgs(o.overrides)),
                      o.timeout_wall);
  const BatchReport report = RunBatch(spec, launcher, show);
  if (terminal) std::fprintf(stderr, "\n");
  for (const auto& w : report.warnings) std::fprintf(stderr, "dgap: warning: %s\n", w.c_str());
  std::fprintf(stderr, "dgap check: %d episodes in %.1f s, results in %s\n", report.progress.done,
               report.progress.elapsed, results.c_str());
  std::vector<json> records = ReadResults(results.string()).records;
  const std::string budget_hits = DescribeCpuBudgetHits(records);
  if (!budget_hits.empty()) std::fputs(("dgap: warning: " + budget_hits).c_str(), stderr);
  const std::string errors = DescribeErrorRecords(records);
  if (!errors.empty()) std::fputs(("dgap check: " + errors).c_str(), stderr);
  return records;
}

/// Replaces the planner's records of the baseline by the re-run and rewrites its summary.
void UpdateBaseline(const std::string& baseline_path, const std::vector<json>& baseline,
                    const std::vector<json>& current, const std::string& planner) {
  WriteResultsAtomically(baseline_path, UpdatedBaseline(baseline, current, planner));
  std::fprintf(stderr, "dgap check: replaced the %s episodes of %s\n", planner.c_str(),
               baseline_path.c_str());
  SummariseResults(fs::path(baseline_path).parent_path().string());
}

/// The Arena baseline the options name, or "" when the Arena episodes are not checked.
std::string ArenaBaselinePath(const CheckOptions& o) {
  if (o.arena_baseline == "none") return "";
  if (!o.arena_baseline.empty()) return ResultsPathOf(o.arena_baseline);
  if (!o.baseline.empty()) return "";
  return (DataPath("results") / "arena" / kResultsFileName).string();
}

/// The Arena part of the gate: re-runs the Arena baseline's episodes of the planner when both
/// the baseline and the data folder are there. Returns whether it passed (or was skipped).
bool CheckArena(const CheckOptions& o) {
  const std::string baseline_path = ArenaBaselinePath(o);
  if (baseline_path.empty()) return true;
  if (!fs::is_regular_file(baseline_path)) {
    std::fprintf(stderr, "dgap check: no Arena baseline %s, Arena episodes not checked\n",
                 baseline_path.c_str());
    return true;
  }
  const std::vector<json> baseline = ReadBaseline(baseline_path).records;
  const bool any = std::any_of(baseline.begin(), baseline.end(), [&](const json& r) {
    return r.value("planner", std::string()) == o.planner;
  });
  if (!any) {
    std::fprintf(stderr, "dgap check: %s holds no %s episodes, Arena episodes not checked\n",
                 baseline_path.c_str(), o.planner.c_str());
    return true;
  }
  const std::string dir = ArenaDir(o.arena_dir);
  if (!HasArenaSuite(dir)) {
    std::fprintf(stderr,
                 "dgap check: skipping the Arena episodes: no Arena-Rosnav suite in %s "
                 "(--arena-dir DIR or DGAP_ARENA_DIR)\n",
                 dir.c_str());
    return true;
  }
  const std::vector<json> current = RunEpisodes(o, (fs::path(o.out) / "arena").string(),
                                                ArenaEpisodesOf(baseline, o.planner, dir));
  if (o.update) {
    UpdateBaseline(baseline_path, baseline, current, o.planner);
    return true;
  }
  const CheckReport report = CompareWithBaseline(baseline, current, o.planner, o.tolerance);
  std::fprintf(stdout, "Arena-Rosnav suite (%s):\n", baseline_path.c_str());
  std::fputs(FormatCheckReport(report, o.planner, o.tolerance).c_str(), stdout);
  return report.passed && DescribeErrorRecords(current).empty();
}

/// The interaction suite's baseline the options name, or "" when it is not checked.
std::string InteractionsBaselinePath(const CheckOptions& o) {
  if (o.interactions_baseline == "none") return "";
  if (!o.interactions_baseline.empty()) return ResultsPathOf(o.interactions_baseline);
  if (!o.baseline.empty()) return "";
  return (DataPath("results") / "interactions" / kResultsFileName).string();
}

/// Re-runs the planner's episodes of one baseline of our scenario files into `out` and compares
/// (or, with --update, replaces them). Returns whether it passed; `current` gets the re-run.
bool CheckOurs(const CheckOptions& o, const std::string& baseline_path, const std::string& out,
               std::vector<json>* current) {
  const std::vector<json> baseline = ReadBaseline(baseline_path).records;
  *current = RunEpisodes(o, out, EpisodesOf(baseline, o.planner, baseline_path));
  if (o.update) {
    UpdateBaseline(baseline_path, baseline, *current, o.planner);
    return true;
  }
  const CheckReport report = CompareWithBaseline(baseline, *current, o.planner, o.tolerance);
  std::fputs(FormatCheckReport(report, o.planner, o.tolerance).c_str(), stdout);
  return report.passed;
}

/// The interaction suite's part of the gate, when its baseline holds the planner's episodes.
bool CheckInteractions(const CheckOptions& o) {
  const std::string baseline_path = InteractionsBaselinePath(o);
  if (baseline_path.empty()) return true;
  if (!fs::is_regular_file(baseline_path)) {
    std::fprintf(stderr, "dgap check: no interaction-suite baseline %s, not checked\n",
                 baseline_path.c_str());
    return true;
  }
  const std::vector<json> baseline = ReadBaseline(baseline_path).records;
  if (std::none_of(baseline.begin(), baseline.end(),
                   [&](const json& r) { return r.value("planner", std::string()) == o.planner; })) {
    std::fprintf(stderr, "dgap check: %s holds no %s episodes, interaction suite not checked\n",
                 baseline_path.c_str(), o.planner.c_str());
    return true;
  }
  if (!o.update) std::fprintf(stdout, "Interaction suite (%s):\n", baseline_path.c_str());
  std::vector<json> current;
  const bool passed =
      CheckOurs(o, baseline_path, (fs::path(o.out) / "interactions").string(), &current);
  return passed && DescribeErrorRecords(current).empty();
}

void Check(const CheckOptions& o) {
  if (o.jobs < 0)
    throw sim::InputError("", 0, "-j",
                          "must be >= 0 (0: the usable CPUs), got " + std::to_string(o.jobs));
  if (o.tolerance < 0) throw sim::InputError("", 0, "--tolerance", "must be >= 0");
  const std::string baseline_path = ResultsPathOf(
      o.baseline.empty() ? (DataPath("results") / kResultsFileName).string() : o.baseline);
  if (!fs::is_regular_file(baseline_path)) {
    throw sim::InputError(baseline_path, 0, "--baseline", "no such results file");
  }
  std::vector<json> current;
  const bool passed = CheckOurs(o, baseline_path, o.out, &current);
  const bool arena_passed = CheckArena(o);
  const bool interactions_passed = CheckInteractions(o);
  if (!DescribeErrorRecords(current).empty()) {
    throw std::runtime_error("episodes of the re-run ended in an error");
  }
  if (!passed) throw std::runtime_error("success rate dropped against " + baseline_path);
  if (!arena_passed) {
    throw std::runtime_error("success rate dropped against " + ArenaBaselinePath(o));
  }
  if (!interactions_passed) {
    throw std::runtime_error("success rate dropped against " + InteractionsBaselinePath(o));
  }
}

}  // namespace

void AddCheckCommand(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* check = app.add_subcommand(
      "check",
      "Re-run a planner's episodes of the committed benchmark; fail (exit 1) when a world's "
      "success count drops by more than --tolerance");
  check->add_option("--baseline", o->baseline,
                    "Baseline results file (or its folder) [default: DATA/results/results.jsonl]");
  check->add_option("--arena-baseline", o->arena_baseline,
                    "Baseline of the Arena-Rosnav suite, re-run too when the data folder is there "
                    "[default: DATA/results/arena/results.jsonl unless --baseline is given; "
                    "'none' skips it]");
  check->add_option("--arena-dir", o->arena_dir,
                    "Arena-Rosnav data folder (default: $DGAP_ARENA_DIR, else ../shared/arena "
                    "beside the source tree)");
  check->add_option("--interactions-baseline", o->interactions_baseline,
                    "Baseline of the interaction suite (scenarios/interactions/), re-run too "
                    "[default: DATA/results/interactions/results.jsonl unless --baseline is "
                    "given; 'none' skips it]");
  check->add_option("--planner", o->planner, "Planner whose episodes are re-run")
      ->capture_default_str();
  check->add_option("--tolerance", o->tolerance, "Successes a world may lose [episodes]")
      ->check(IntegerValue(0))
      ->capture_default_str();
  check->add_option("--out", o->out, "Folder for the re-run's results.jsonl (replaced)")
      ->capture_default_str();
  check
      ->add_option("-j,--jobs", o->jobs,
                   "Concurrent worker processes [default: the CPUs this process may use]")
      ->check(IntegerValue(0));
  check
      ->add_option("--timeout-wall", o->timeout_wall,
                   "Kill a worker after this wall time and record an error [s]")
      ->check(PositiveValue())
      ->capture_default_str();
  check->add_flag("--update", o->update,
                  "Deliberately replace the planner's episodes in the baseline by the re-run "
                  "(and rewrite its summary) instead of comparing");
  AddOverrideOptions(check, &o->overrides);
  check->callback([o] { Check(*o); });
}

}  // namespace dgap::tools
