// SPDX-License-Identifier: MIT
#pragma once

// Registration of the `dgap` subcommands. Each Add*Command attaches one subcommand to the
// application; its callback does the work and throws InputError on bad input.

#include <CLI/CLI.hpp>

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

/// Registers every subcommand above.
void AddAllCommands(CLI::App& app);

}  // namespace dgap::tools
