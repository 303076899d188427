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
#include "dgap/tools/batch_log.hpp"
#include "dgap/tools/bench.hpp"
#include "dgap/tools/bench_check.hpp"
#include "dgap/tools/bench_launcher.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/bench_summary.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/data_dir.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/provenance.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct CheckOptions {
  std::string baseline;  ///< "" : the data folder's results/results.jsonl
  std::string planner{"dgap"};
  std::string out{"check_out"};
  int tolerance{1};
  int jobs{0};  ///< 0: UsableCpus()
  double timeout_wall{600.0};
  bool update{false};
};

/// The baseline's episodes of `planner`, on the scenario files of this checkout.
std::vector<EpisodeSpec> EpisodesOf(const std::vector<json>& baseline, const std::string& planner,
                                    const std::string& baseline_path) {
  std::vector<EpisodeSpec> episodes;
  for (const json& r : baseline) {
    if (r.value("planner", std::string()) != planner) continue;
    EpisodeSpec e;
    e.planner = planner;
    e.world = r.value("world", std::string());
    e.scenario = r.value("scenario", std::string());
    const fs::path file = DataPath("scenarios") / e.world / (e.scenario + ".yaml");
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

std::vector<json> RunEpisodes(const CheckOptions& o, std::vector<EpisodeSpec> episodes) {
  fs::create_directories(o.out);
  const fs::path results = fs::path(o.out) / kResultsFileName;
  fs::remove(results);  // a check is always a fresh run
  BatchSpec spec;
  spec.episodes = std::move(episodes);
  spec.jobs = o.jobs > 0 ? o.jobs : UsableCpus();
  spec.out_dir = o.out;
  spec.expected_config = DefaultRunConfig();
  spec.git_revision = BuildProvenance().value("git_revision", std::string());
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const ProgressCallback show = ProgressPrinter(terminal, "dgap check", 10);
  ProcessLauncher launcher(SelfRunCommand(), o.timeout_wall);
  const BatchReport report = RunBatch(spec, launcher, show);
  if (terminal) std::fprintf(stderr, "\n");
  for (const auto& w : report.warnings) std::fprintf(stderr, "dgap: warning: %s\n", w.c_str());
  std::fprintf(stderr, "dgap check: %d episodes in %.1f s, results in %s\n", report.progress.done,
               report.progress.elapsed, results.c_str());
  return ReadResults(results.string()).records;
}

void Check(const CheckOptions& o) {
  if (o.jobs < 0) throw sim::InputError("", 0, "-j", "must be at least 1 (0: the usable CPUs)");
  if (o.tolerance < 0) throw sim::InputError("", 0, "--tolerance", "must be >= 0");
  const std::string baseline_path = ResultsPathOf(
      o.baseline.empty() ? (DataPath("results") / kResultsFileName).string() : o.baseline);
  if (!fs::is_regular_file(baseline_path)) {
    throw sim::InputError(baseline_path, 0, "--baseline", "no such results file");
  }
  const std::vector<json> baseline = ReadResults(baseline_path).records;
  const std::vector<json> current = RunEpisodes(o, EpisodesOf(baseline, o.planner, baseline_path));
  if (o.update) {
    WriteResultsAtomically(baseline_path, UpdatedBaseline(baseline, current, o.planner));
    std::fprintf(stderr, "dgap check: replaced the %s episodes of %s\n", o.planner.c_str(),
                 baseline_path.c_str());
    SummariseResults(fs::path(baseline_path).parent_path().string());
    return;
  }
  const CheckReport report = CompareWithBaseline(baseline, current, o.planner, o.tolerance);
  std::fputs(FormatCheckReport(report, o.planner, o.tolerance).c_str(), stdout);
  if (!report.passed) throw std::runtime_error("success rate dropped against " + baseline_path);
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
  check->add_option("--planner", o->planner, "Planner whose episodes are re-run")
      ->capture_default_str();
  check->add_option("--tolerance", o->tolerance, "Successes a world may lose [episodes]")
      ->capture_default_str();
  check->add_option("--out", o->out, "Folder for the re-run's results.jsonl (replaced)")
      ->capture_default_str();
  check->add_option("-j,--jobs", o->jobs,
                    "Concurrent worker processes [default: the CPUs this process may use]");
  check
      ->add_option("--timeout-wall", o->timeout_wall,
                   "Kill a worker after this wall time and record an error [s]")
      ->capture_default_str();
  check->add_flag("--update", o->update,
                  "Deliberately replace the planner's episodes in the baseline by the re-run "
                  "(and rewrite its summary) instead of comparing");
  check->callback([o] { Check(*o); });
}

}  // namespace dgap::tools
