// SPDX-License-Identifier: MIT
#include "dgap/tools/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/cli_checks.hpp"

namespace dgap::tools {

void AddAllCommands(CLI::App& app) {
  AddRunCommand(app);
  AddScenariosCommand(app);
  AddExp1Command(app);
  AddRenderCommand(app);
  AddBenchCommand(app);
  AddMergeCommand(app);
  AddCheckCommand(app);
  AddCompareCommand(app);
  AddMetricsCommand(app);
  AddWorldsCommand(app);
  AddViewCommand(app);
  AddReportCommand(app);
  AddWorkerCommand(app);
}

namespace {

/// The message for a command line naming no subcommand: what the user wrote instead.
std::string NoSubcommandMessage(const std::vector<std::string>& args, const CLI::ParseError& e) {
  if (args.empty()) return e.what();
  const std::string& first = args.front();
  if (!first.empty() && first[0] == '-') return "unknown option '" + first + "'";
  return "unknown subcommand '" + first + "'";
}

}  // namespace

int RunCommandLine(CLI::App& app, std::vector<std::string> args) {
  if (const std::string error = EmptyListItemError(args); !error.empty()) {
    std::fprintf(stderr, "dgap: error: %s\n", error.c_str());
    return 2;
  }
  const std::vector<std::string> words = args;
  std::reverse(args.begin(), args.end());  // CLI11 takes the vector last word first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that succeed; every real one is bad input (exit 2).
    // A validator's message already names the option and the value, worded as InputError's.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    const bool validation = dynamic_cast<const CLI::ValidationError*>(&e) != nullptr;
    const bool no_subcommand =
        dynamic_cast<const CLI::RequiredError*>(&e) != nullptr && app.get_subcommands().empty();
    const std::string what = no_subcommand ? NoSubcommandMessage(words, e) : e.what();
    std::fprintf(stderr, "dgap: error: %s%s\n", what.c_str(), validation ? "" : " (see --help)");
    return 2;
  } catch (const sim::InputError& e) {
    std::fprintf(stderr, "dgap: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dgap: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace dgap::tools
