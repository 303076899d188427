// SPDX-License-Identifier: MIT
// `dgap merge OUT_DIR IN...`: the result files of several shards (or runs) as one batch.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/bench_summary.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/cluster.hpp"
#include "dgap/tools/commands.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct MergeOptions {
  std::string out;
  std::vector<std::string> inputs;
  std::string expect;  ///< manifest of dgap bench --plan; "" : no check
};

constexpr std::size_t kListedUnfinished = 20;

/// Throws (nothing written yet) when an episode of the manifest is missing or an error record.
void CheckExpected(const std::string& manifest, const std::vector<std::string>& keys,
                   const std::vector<json>& records) {
  const std::vector<std::string> unfinished = UnfinishedEpisodes(keys, records);
  if (unfinished.empty()) {
    std::fprintf(stderr, "dgap merge: all %zu episodes of %s are there\n", keys.size(),
                 manifest.c_str());
    return;
  }
  std::string list;
  for (std::size_t i = 0; i < unfinished.size() && i < kListedUnfinished; ++i) {
    list += (i == 0 ? "" : ", ") + unfinished[i];
  }
  if (unfinished.size() > kListedUnfinished) {
    list += ", and " + std::to_string(unfinished.size() - kListedUnfinished) + " more";
  }
  throw std::runtime_error(std::to_string(unfinished.size()) + " of " +
                           std::to_string(keys.size()) + " episodes of " + manifest +
                           " are not finished (rerun their shards with --resume): " + list);
}

/// Inputs that mix builds, or run one planner with several configurations, merge, but the
/// user should know. Planners differ in their episode rates (a learned policy at 10 Hz), so
/// configurations are compared per planner.
void WarnOnMixedProvenance(const std::vector<json>& records) {
  std::set<std::string> revisions;
  std::map<std::string, std::set<std::string>> configs;  // planner → its configurations
  for (const auto& r : records) {
    if (r.value("outcome", "") == "error") continue;
    revisions.insert(r.value(json::json_pointer("/provenance/build/git_revision"), std::string()));
    const json config = r.value("config", json::object());
    configs[r.value("planner", std::string())].insert(config.value("sim", json()).dump() +
                                                      config.value("episode", json()).dump());
  }
  if (revisions.size() > 1) {
    std::fprintf(stderr, "dgap: warning: the inputs come from %zu git revisions\n",
                 revisions.size());
  }
  for (const auto& [planner, set] : configs) {
    if (set.size() > 1) {
      std::fprintf(stderr, "dgap: warning: the inputs ran %s with %zu configurations\n",
                   planner.c_str(), set.size());
    }
  }
}

std::vector<RecordSource> ReadInputs(const MergeOptions& o, const std::string& out_path) {
  std::vector<RecordSource> sources;
  bool out_is_input = false;
  for (const auto& input : o.inputs) {
    const std::string path = ResultsPathOf(input);
    if (!fs::is_regular_file(path)) throw sim::InputError(path, 0, "merge", "no such results file");
    if (fs::exists(out_path) && fs::equivalent(path, out_path)) out_is_input = true;
    ResultsFile file = ReadResults(path);
    if (file.partial_tail) {
      std::fprintf(stderr, "dgap: warning: %s: ignored a partial last line\n", path.c_str());
    }
    sources.push_back({path, std::move(file.records)});
  }
  if (fs::exists(out_path) && !out_is_input) {
    throw sim::InputError(out_path, 0, "merge",
                          "exists and is not one of the inputs: merge writes into a fresh folder "
                          "(or list this file among the inputs)");
  }
  return sources;
}

void Merge(const MergeOptions& o) {
  const std::string out_path = (fs::path(o.out) / kResultsFileName).string();
  // The manifest first: a bad --expect is reported before any input is read.
  const std::vector<std::string> expected =
      o.expect.empty() ? std::vector<std::string>{} : ReadManifestKeys(o.expect);
  const std::vector<RecordSource> sources = ReadInputs(o, out_path);
  const std::vector<json> records = MergeRecords(sources);
  if (!o.expect.empty()) CheckExpected(o.expect, expected, records);
  if (records.empty()) throw sim::InputError("", 0, "merge", "the inputs hold no records");
  WarnOnMixedProvenance(records);
  PrepareOutputFolder(o.out, "out_dir");
  WriteResultsAtomically(out_path, records);
  std::fprintf(stderr, "dgap merge: %zu episodes from %zu files into %s\n", records.size(),
               sources.size(), out_path.c_str());
  SummariseResults(o.out);
}

}  // namespace

void AddMergeCommand(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* merge = app.add_subcommand(
      "merge", "Combine dgap bench result files (shards) into one, with its summary and plots");
  merge->add_option("out_dir", o->out, "Output folder")->required();
  merge->add_option("inputs", o->inputs, "results.jsonl files or folders holding one")->required();
  merge->add_option("--expect", o->expect,
                    "Manifest of dgap bench --plan (or its folder): fail, writing nothing, "
                    "when an episode is missing or ended in an error");
  merge->callback([o] { Merge(*o); });
}

}  // namespace dgap::tools
