// SPDX-License-Identifier: MIT
// PLACEHOLDER: replaced by the real implementation.
#include "dgap/tools/commands.hpp"

namespace dgap::tools {

void AddScenariosCommand(CLI::App& app) { app.add_subcommand("scenarios", "(not implemented yet)"); }

}  // namespace dgap::tools
