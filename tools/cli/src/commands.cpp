// SPDX-License-Identifier: MIT
#include "dgap/tools/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "dgap/sim/input_error.hpp"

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
  AddWorkerCommand(app);
}

int RunCommandLine(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes the vector last word first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that succeed; every real one is bad input (exit 2).
    // A validator's message already names the option and the value, worded as InputError's.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    const bool validation = dynamic_cast<const CLI::ValidationError*>(&e) != nullptr;
    std::fprintf(stderr, "dgap: error: %s%s\n", e.what(), validation ? "" : " (see --help)");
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
