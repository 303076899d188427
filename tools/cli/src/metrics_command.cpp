// SPDX-License-Identifier: MIT
// `dgap metrics`: the per-episode metrics of a record as a Markdown table (the README's).
#include <cstdio>

#include "dgap/tools/commands.hpp"
#include "dgap/tools/metrics.hpp"

namespace dgap::tools {

void AddMetricsCommand(CLI::App& app) {
  CLI::App* metrics = app.add_subcommand(
      "metrics", "Print the per-episode metrics (name, unit, episodes, definition) as Markdown");
  metrics->callback([] { std::fputs(MetricTableMarkdown().c_str(), stdout); });
}

}  // namespace dgap::tools
