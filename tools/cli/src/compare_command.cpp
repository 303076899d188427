// SPDX-License-Identifier: MIT
// `dgap compare RESULTS [RESULTS2] --planners A,B`: two planners paired over the same
// scenarios, with the exact McNemar test on success and Wilcoxon signed-rank tests on the
// metrics (Holm-corrected).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <stdexcept>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench_results.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/compare.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct CompareOptions {
  std::vector<std::string> inputs;    ///< one or two results files or folders
  std::vector<std::string> planners;  ///< A,B; may be left out with two one-planner inputs
  std::string out;                    ///< folder for compare.md and compare.json; "" : none
};

std::vector<json> ReadInput(const std::string& input) {
  const std::string path = ResultsPathOf(input);
  if (!fs::is_regular_file(path)) throw sim::InputError(path, 0, "compare", "no such results file");
  ResultsFile file = ReadResults(path);
  if (file.partial_tail) {
    std::fprintf(stderr, "dgap: warning: %s: ignored a partial last line\n", path.c_str());
  }
  return MergeRecords({{path, std::move(file.records)}});
}

/// The only planner of `records`. @throws InputError when there are several.
std::string OnlyPlanner(const std::vector<json>& records, const std::string& input) {
  std::set<std::string> planners;
  for (const json& r : records) planners.insert(r.value("planner", std::string()));
  if (planners.size() != 1) {
    throw sim::InputError(input, 0, "--planners",
                          fmt::format("holds {} planners: name the two to compare "
                                      "(--planners A,B)",
                                      planners.size()));
  }
  return *planners.begin();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
}

void Compare(const CompareOptions& o) {
  const std::vector<json> first = ReadInput(o.inputs[0]);
  const std::vector<json> second = o.inputs.size() > 1 ? ReadInput(o.inputs[1]) : first;
  std::string a, b;
  if (!o.planners.empty()) {
    if (o.planners.size() != 2) {
      throw sim::InputError("", 0, "--planners", "expected two planners, A,B");
    }
    a = o.planners[0];
    b = o.planners[1];
  } else if (o.inputs.size() == 2) {
    a = OnlyPlanner(first, o.inputs[0]);
    b = OnlyPlanner(second, o.inputs[1]);
  } else {
    throw sim::InputError("", 0, "--planners", "name the two planners to compare (A,B)");
  }
  const json comparison = ComparePlanners(first, a, second, b);
  std::fputs(CompareTable(comparison).c_str(), stdout);
  if (o.out.empty()) return;
  PrepareOutputFolder(o.out, "--out");
  WriteText((fs::path(o.out) / "compare.md").string(), CompareMarkdown(comparison));
  WriteText((fs::path(o.out) / "compare.json").string(), comparison.dump(2) + "\n");
  std::fprintf(stderr, "dgap compare: %s/compare.md, compare.json\n", o.out.c_str());
}

}  // namespace

void AddCompareCommand(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* compare = app.add_subcommand(
      "compare", "Compare two planners paired over the same scenarios (McNemar, Wilcoxon, Holm)");
  compare
      ->add_option("results", o->inputs,
                   "results.jsonl file or folder; a second one to take planner B from it")
      ->required()
      ->expected(1, 2);
  compare
      ->add_option("--planners", o->planners,
                   "The two planners A,B (A from the first results, B from the last)")
      ->delimiter(',');
  compare->add_option("--out", o->out, "Also write compare.md and compare.json into this folder");
  compare->callback([o] { Compare(*o); });
}

}  // namespace dgap::tools
