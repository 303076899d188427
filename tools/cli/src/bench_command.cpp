// SPDX-License-Identifier: MIT
// `dgap bench`: the batch of (planner, world, scenario) episodes in worker processes, then the
// summary and the plots.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/arena_suite.hpp"
#include "dgap/tools/batch_log.hpp"
#include "dgap/tools/bench.hpp"
#include "dgap/tools/bench_cost.hpp"
#include "dgap/tools/bench_launcher.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/bench_summary.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/cluster.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/data_dir.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/override_options.hpp"
#include "dgap/tools/provenance.hpp"
#include "dgap/tools/results_csv.hpp"
#include "dgap/tools/sweep.hpp"
#include "dgap/viewer/report.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;

namespace {

struct BenchOptions {
  std::vector<std::string> worlds;
  std::vector<std::string> scenarios;
  std::vector<std::string> maps;
  std::vector<std::string> arena_scenarios;
  std::string suite;
  std::string arena_dir;
  std::vector<std::string> planners = ControllerNames();
  int trials{25};
  int jobs{0};  ///< 0: UsableCpus()
  std::string out{"bench_out"};
  bool resume{false};
  std::string shard{"1/1"};
  double timeout_wall{600.0};
  bool summary_only{false};
  int progress_every{10};
  std::string plan;    ///< "": run the batch; else write DIR/manifest.json only
  bool csv{false};     ///< also write DIR/results.csv
  bool viewer{false};  ///< also write DIR/viewer/<key>.viewer per episode
  OverrideOptions overrides;
  std::vector<std::string> sweeps;  ///< --sweep KEY=V1,V2,... (cartesian product)
};

void Summarise(const BenchOptions& o) {
  const std::vector<nlohmann::json> records = SummariseResults(o.out);
  if (!o.csv) return;
  const std::string path = (fs::path(o.out) / "results.csv").string();
  WriteResultsCsv(path, records);
  std::fprintf(stderr, "dgap: table of %zu episodes: %s\n", records.size(), path.c_str());
}

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void OnStopSignal(int sig) { g_stop_signal = sig; }

/// Routes SIGINT/SIGTERM/SIGHUP to a flag while a batch runs (the workers are in their own
/// process groups, so the batch stops them and records nothing half-done).
class StopSignals {
 public:
  StopSignals() {
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &action, &old_[i]);
  }
  ~StopSignals() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &old_[i], nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  static constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> old_{};
};

std::vector<std::string> KnownWorlds(const fs::path& root) {
  std::vector<std::string> names;
  if (!fs::is_directory(root)) return names;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

ScenarioSource WorldSource(const std::string& name) {
  const fs::path root = DataPath("scenarios");
  const fs::path dir = root / name;
  if (!name.empty() && name.find('/') == std::string::npos && fs::is_directory(dir)) {
    return {dir.string(), ""};
  }
  std::string known;
  for (const auto& n : KnownWorlds(root)) known += (known.empty() ? "" : ", ") + n;
  throw sim::InputError("", 0, "--worlds",
                        "unknown world '" + name + "': no folder " + dir.string() +
                            (known.empty() ? " (no worlds there yet)" : " (known: " + known + ")"));
}

/// The interaction suite: every folder of DATA/scenarios/interactions, labelled by its world.
std::vector<ScenarioSource> InteractionSuiteSources() {
  const fs::path root = DataPath("scenarios") / "interactions";
  std::vector<ScenarioSource> sources;
  for (const std::string& name : KnownWorlds(root)) sources.push_back({(root / name).string(), ""});
  if (sources.empty()) {
    throw sim::InputError("", 0, "--suite", "no interaction scenarios in " + root.string());
  }
  return sources;
}

std::vector<ScenarioSource> Sources(const BenchOptions& o) {
  const int kinds =
      !o.worlds.empty() + !o.scenarios.empty() + !o.arena_scenarios.empty() + !o.suite.empty();
  if (kinds > 1) {
    throw sim::InputError("", 0, "--worlds",
                          "give only one of --worlds, --scenarios, --arena-scenarios, --suite");
  }
  if (!o.arena_dir.empty() && o.suite.empty()) {
    throw sim::InputError("", 0, "--arena-dir", "only with --suite arena");
  }
  if (!o.suite.empty()) {
    if (o.suite == "interactions") {
      if (!o.arena_dir.empty())
        throw sim::InputError("", 0, "--arena-dir", "only with --suite arena");
      return InteractionSuiteSources();
    }
    if (o.suite != "arena") {
      throw sim::InputError("", 0, "--suite",
                            "unknown suite '" + o.suite + "' (known: arena, interactions)");
    }
    return ArenaSuiteSources(ArenaDir(o.arena_dir));
  }
  if (o.maps.size() != o.arena_scenarios.size()) {
    throw sim::InputError("", 0, "--map",
                          "give one --map per --arena-scenarios folder (paired in order)");
  }
  std::vector<ScenarioSource> sources;
  for (const auto& dir : o.scenarios) sources.push_back({dir, ""});
  for (std::size_t i = 0; i < o.arena_scenarios.size(); ++i) {
    if (!fs::is_regular_file(o.maps[i]))
      throw sim::InputError(o.maps[i], 0, "--map", "no such file");
    sources.push_back({o.arena_scenarios[i], o.maps[i]});
  }
  if (kinds == 0) {
    for (const char* name : {"empty", "factory", "hospital"}) sources.push_back(WorldSource(name));
  }
  for (const auto& name : o.worlds) sources.push_back(WorldSource(name));
  return sources;
}

void CheckNumbers(const BenchOptions& o) {
  if (o.jobs < 0)
    throw sim::InputError("", 0, "-j",
                          "must be >= 0 (0: the usable CPUs), got " + std::to_string(o.jobs));
  if (o.progress_every < 1) throw sim::InputError("", 0, "--progress-every", "must be >= 1");
  if (!(o.timeout_wall > 0.0)) throw sim::InputError("", 0, "--timeout-wall", "must be > 0 s");
}

std::string OutcomeCounts(const BatchProgress& p) {
  std::string counts;
  for (const auto& [outcome, n] : p.outcomes) {
    counts += (counts.empty() ? "" : ", ") + outcome + " " + std::to_string(n);
  }
  return counts.empty() ? "none" : counts;
}

void PrintReport(const BatchReport& report, const Shard& shard) {
  const BatchProgress& p = report.progress;
  std::fprintf(stderr,
               "dgap bench: %d/%d episodes of shard %d/%d (%d resumed, %d run in %.1f s): %s\n",
               p.done, p.total, shard.index, shard.count, p.resumed, p.done - p.resumed, p.elapsed,
               OutcomeCounts(p).c_str());
}

/// After an interrupt: say how to continue, then die by the same signal, as the shell expects.
[[noreturn]] void StopBySignal(const BatchReport& report, const BenchOptions& o, int sig) {
  std::fprintf(stderr,
               "\ndgap bench: interrupted; %d of %d episodes are in %s/results.jsonl, "
               "continue with --resume\n",
               report.progress.done, report.progress.total, o.out.c_str());
  std::signal(sig, SIG_DFL);
  std::raise(sig);
  std::_Exit(128 + sig);
}

std::vector<nlohmann::json> RecordsOfBatch(const std::string& out) {
  return ReadResults((fs::path(out) / kResultsFileName).string()).records;
}

/// Worker seconds per planner of every record in the folder; with the wall time of the
/// episodes this run ran when `wall_seconds` > 0.
void PrintCost(const std::vector<nlohmann::json>& records, double wall_seconds, int jobs) {
  std::fputs(
      ("dgap bench: cost per planner\n" + CostTable(CostByPlanner(records), wall_seconds, jobs))
          .c_str(),
      stderr);
}

/// `arguments` with `--viewer-data OUT/viewer/KEY.viewer` appended for each episode.
RunArguments WithViewerData(RunArguments arguments, const std::string& out) {
  return [arguments = std::move(arguments), out](const EpisodeSpec& e) {
    std::vector<std::string> argv = arguments(e);
    argv.push_back("--viewer-data");
    argv.push_back(viewer::ViewerDataPath(out, e.Key()));
    return argv;
  };
}

void Bench(const BenchOptions& o) {
  if (o.summary_only) {
    Summarise(o);
    PrintCost(RecordsOfBatch(o.out), 0.0, 0);
    return;
  }
  CheckNumbers(o);
  EpisodeList list = ListEpisodes(Sources(o), o.planners, o.trials);
  for (const auto& w : list.warnings) std::fprintf(stderr, "dgap: warning: %s\n", w.c_str());
  const Overrides overrides = ResolveOverrides(o.overrides);
  std::vector<SweepAxis> axes;
  for (const auto& text : o.sweeps) axes.push_back(ParseSweep(text));
  const std::vector<SweepCell> cells = SweepGrid(axes);
  std::map<std::string, nlohmann::json> cell_configs;  // by cell label
  for (const SweepCell& cell : cells) {
    Overrides cell_overrides = overrides;
    for (const auto& set : cell.sets) cell_overrides.Set(set);
    CheckOverrides(cell_overrides, list.episodes.front().scenario_file, list.episodes.front().map,
                   o.planners);
    cell_configs[cell.label] = RunConfigWith(cell_overrides);
  }
  {
    std::vector<std::pair<std::string, std::string>> scenario_maps;
    for (const EpisodeSpec& e : list.episodes) scenario_maps.emplace_back(e.scenario_file, e.map);
    for (const SweepCell& cell : cells) {
      Overrides cell_overrides = overrides;
      for (const auto& set : cell.sets) cell_overrides.Set(set);
      GuardBatchCost(scenario_maps, cell_overrides, o.overrides);
    }
  }
  if (!axes.empty()) list.episodes = ExpandSweep(list.episodes, cells);
  if (!o.plan.empty()) {
    const std::string path = WriteManifest(o.plan, MakeManifest(list.episodes));
    std::fprintf(stderr, "dgap bench: manifest of %zu episodes in %s\n", list.episodes.size(),
                 path.c_str());
    return;
  }
  const Shard shard = ResolveShard(o.shard, [](const char* name) { return std::getenv(name); });

  BatchSpec spec;
  spec.episodes = std::move(list.episodes);
  spec.shard = shard;
  spec.jobs = o.jobs > 0 ? o.jobs : UsableCpus();
  PrepareOutputFolder(o.out, "--out");  // after every option is known good: nothing half-written
  const OutputFolderLock lock(o.out, "--out");
  spec.out_dir = o.out;
  spec.resume = o.resume;
  spec.expected_config = DefaultRunConfig();
  spec.expected_config_of = [&cell_configs](const EpisodeSpec& e) {
    return cell_configs.at(e.variant);
  };
  spec.git_revision = BuildProvenance().value("git_revision", std::string());

  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const ProgressCallback show = ProgressPrinter(terminal, "dgap bench", o.progress_every);
  BatchReport report;
  {
    const StopSignals stop_signals;
    g_stop_signal = 0;
    RunArguments arguments = SelfRunArguments(WorkerOverrideArgs(o.overrides));
    if (o.viewer) arguments = WithViewerData(std::move(arguments), o.out);
    WorkerPool launcher(SelfWorker(), std::move(arguments), o.timeout_wall,
                        [] { return g_stop_signal != 0; });
    report = RunBatch(spec, launcher, show);
  }
  if (terminal) std::fprintf(stderr, "\n");
  for (const auto& w : report.warnings) std::fprintf(stderr, "dgap: warning: %s\n", w.c_str());
  if (report.interrupted) StopBySignal(report, o, g_stop_signal);
  PrintReport(report, shard);
  Summarise(o);
  const std::vector<nlohmann::json> records = RecordsOfBatch(o.out);
  PrintCost(records, report.progress.elapsed, spec.jobs);
  const std::string budget_hits = DescribeCpuBudgetHits(records);
  if (!budget_hits.empty()) std::fputs(("dgap: warning: " + budget_hits).c_str(), stderr);
  const std::string errors = DescribeErrorRecords(records);
  if (!errors.empty()) {
    std::fputs(("dgap bench: " + errors).c_str(), stderr);
    throw std::runtime_error("the batch has error records in " + o.out +
                             "/results.jsonl (re-run them with --resume)");
  }
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* bench = app.add_subcommand(
      "bench", "Run a batch of (planner, world, scenario) episodes in worker processes");
  bench
      ->add_option(
          "--worlds", o->worlds,
          "Worlds: DATA/scenarios/NAME/*.yaml (DATA: share/dgap or $DGAP_DATA_DIR; default: "
          "empty,factory,hospital)")
      ->delimiter(',');
  bench
      ->add_option("--scenarios", o->scenarios,
                   "Folders of our scenario files (*.yaml); the folder name is the world label")
      ->delimiter(',');
  bench->add_option("--arena-scenarios", o->arena_scenarios,
                    "Folders of Arena-Rosnav scenario files (*.json), one --map each");
  bench->add_option("--map", o->maps, "ROS map_server YAML of the matching --arena-scenarios");
  bench->add_option("--suite", o->suite,
                    "A whole benchmark suite: 'arena' = Arena-Rosnav's 3 maps x 25 scenarios, the "
                    "world labelled by the map; 'interactions' = DATA/scenarios/interactions, "
                    "the world labelled by its folder");
  bench->add_option("--arena-dir", o->arena_dir,
                    "Arena-Rosnav data folder for --suite arena (default: $DGAP_ARENA_DIR, else "
                    "../shared/arena beside the source tree)");
  bench->add_option("--planners", o->planners, PlannersOptionHelp("Planners, comma-separated"))
      ->delimiter(',')
      ->capture_default_str();
  bench->add_option("--trials", o->trials, "The first N scenarios of each folder (by file name)")
      ->check(IntegerValue(1))
      ->capture_default_str();
  bench
      ->add_option("-j,--jobs", o->jobs,
                   "Concurrent worker processes [default: the CPUs this process may use: "
                   "SLURM_CPUS_PER_TASK, else its affinity mask]")
      ->check(IntegerValue(0));
  bench
      ->add_option("--progress-every", o->progress_every,
                   "Without a terminal: a progress line per N episodes (and per 30 s)")
      ->check(IntegerValue(1))
      ->capture_default_str();
  bench->add_option("--out", o->out, "Output folder (results.jsonl, summary, plots)")
      ->capture_default_str();
  bench->add_flag("--resume", o->resume,
                  "Continue the batch in --out: skip finished episodes, re-run error records");
  bench
      ->add_option("--shard", o->shard,
                   "Run slice K of N (1-based): episodes with index % N == K-1; auto: "
                   "the Slurm array task's (SLURM_ARRAY_TASK_ID/_COUNT/_MIN)")
      ->capture_default_str();
  bench
      ->add_option("--timeout-wall", o->timeout_wall,
                   "Kill a worker after this wall time and record an error [s]")
      ->check(PositiveValue())
      ->capture_default_str();
  bench->add_option("--plan", o->plan,
                    "Write DIR/manifest.json (every episode key of the batch, all shards) and "
                    "run nothing; check the shards with dgap merge --expect");
  bench->add_flag("--viewer", o->viewer,
                  "Also record each episode for the HTML viewer: --out/viewer/KEY.viewer (about "
                  "0.2-1 MB per 100 s), opened by dgap view and dgap report");
  bench->add_flag("--csv", o->csv,
                  "Also write --out/results.csv: one row per episode, one column per metric");
  AddOverrideOptions(bench, &o->overrides);
  bench
      ->add_option("--sweep", o->sweeps,
                   "Run the batch once per value: KEY=V1,V2,... (a --set key; several --sweep: "
                   "every combination); the planner column reads dgap[inf_ratio=1.5]")
      ->allow_extra_args(false);
  bench->add_flag("--summary-only", o->summary_only,
                  "Only rewrite the summary and plots of --out from its results.jsonl");
  bench->callback([o] { Bench(*o); });
}

}  // namespace dgap::tools
