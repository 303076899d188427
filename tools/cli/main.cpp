// SPDX-License-Identifier: MIT
// `dgap`: the simulator, the planner and the benchmark behind one command line.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/version.hpp"

namespace {

/// The message for a command line naming no subcommand: what the user wrote instead.
std::string NoSubcommandMessage(int argc, char** argv, const CLI::ParseError& e) {
  if (argc < 2) return e.what();
  const std::string first = argv[1];
  if (!first.empty() && first[0] == '-') return "unknown option '" + first + "'";
  return "unknown subcommand '" + first + "'";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dgap: dynamic gap crowd navigation, simulated headless"};
  app.require_subcommand(1);
  app.set_version_flag("--version", dgap::tools::VersionText(),
                       "Print the version and git revision");
  dgap::tools::AddAllCommands(app);
  if (const std::string error = dgap::tools::EmptyListItemError(argc, argv); !error.empty()) {
    std::fprintf(stderr, "dgap: error: %s\n", error.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" that succeed; every real one is bad input (exit 2).
    // A validator's message already names the option and the value, worded as InputError's.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    const bool validation = dynamic_cast<const CLI::ValidationError*>(&e) != nullptr;
    const bool no_subcommand =
        dynamic_cast<const CLI::RequiredError*>(&e) != nullptr && app.get_subcommands().empty();
    const std::string what = no_subcommand ? NoSubcommandMessage(argc, argv, e) : e.what();
    std::fprintf(stderr, "dgap: error: %s%s\n", what.c_str(), validation ? "" : " (see --help)");
    return 2;
  } catch (const dgap::sim::InputError& e) {
    std::fprintf(stderr, "dgap: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dgap: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
