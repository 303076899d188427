// SPDX-License-Identifier: MIT
// `dgap`: the simulator, the planner and the benchmark behind one command line.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dgap/tools/commands.hpp"
#include "dgap/tools/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dgap: dynamic gap crowd navigation, simulated headless"};
  app.require_subcommand(1);
  app.set_version_flag("--version", dgap::tools::VersionText(),
                       "Print the version and git revision");
  dgap::tools::AddAllCommands(app);
  return dgap::tools::RunCommandLine(app, std::vector<std::string>(argv + 1, argv + argc));
}
