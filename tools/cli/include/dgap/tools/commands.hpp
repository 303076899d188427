// SPDX-License-Identifier: MIT
#pragma once

// Registration of the `dgap` subcommands. Each Add*Command attaches one subcommand to the
// application; its callback does the work and throws InputError on bad input.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace dgap::tools {

void AddRunCommand(CLI::App& app);
void AddScenariosCommand(CLI::App& app);
void AddExp1Command(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddMergeCommand(CLI::App& app);
void AddCheckCommand(CLI::App& app);
void AddCompareCommand(CLI::App& app);
void AddMetricsCommand(CLI::App& app);
void AddWorldsCommand(CLI::App& app);
void AddViewCommand(CLI::App& app);
void AddReportCommand(CLI::App& app);
/// `dgap worker` (hidden): the batch's long-lived episode runner, see WorkerPool.
void AddWorkerCommand(CLI::App& app);

/// Registers every subcommand above.
void AddAllCommands(CLI::App& app);

/// Parses `args` (the words after the program name) with `app` and runs the chosen subcommand,
/// as `main` does: 0 on success (and after --help or --version), 2 on bad input, 1 on any
/// other failure, with the message on stderr ("dgap: error: …", "dgap: failed: …").
int RunCommandLine(CLI::App& app, std::vector<std::string> args);

}  // namespace dgap::tools
