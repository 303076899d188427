// SPDX-License-Identifier: MIT
// `dgap report RESULTS_DIR [--out DIR]`: the HTML report of a results folder (see
// dgap/viewer/report.hpp).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "dgap/tools/commands.hpp"
#include "dgap/viewer/report.hpp"

namespace dgap::tools {

namespace {

struct ReportOptions {
  std::string results_dir;
  std::string out;      ///< "" : RESULTS_DIR/report
  std::string viewers;  ///< "" : RESULTS_DIR
};

void Report(const ReportOptions& o) {
  const std::string out =
      o.out.empty() ? (std::filesystem::path(o.results_dir) / "report").string() : o.out;
  const viewer::ReportSummary s = viewer::WriteReport(o.results_dir, out, o.viewers);
  std::fprintf(stderr,
               "dgap report: %s/index.html: %d folder%s, %d episodes, %d with a viewer "
               "(report %zu bytes, episode pages %zu bytes)\n",
               out.c_str(), s.sections, s.sections == 1 ? "" : "s", s.episodes, s.viewers,
               s.report_bytes, s.viewer_bytes);
}

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Write an HTML report of a results folder: tables, plots, episode viewers");
  cmd->add_option("results_dir", o->results_dir, "Results folder (results.jsonl, summary.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "Output folder of index.html [default: RESULTS_DIR/report]");
  cmd->add_option("--viewers", o->viewers,
                  "Folder of a `dgap bench --viewer` run holding viewer/ (and arena/viewer/ ...) "
                  "for these results [default: RESULTS_DIR]")
      ->check(CLI::ExistingDirectory);
  cmd->callback([o] { Report(*o); });
}

}  // namespace dgap::tools
