// SPDX-License-Identifier: MIT
// PLACEHOLDER: replaced by the real implementation.
#include "dgap/tools/commands.hpp"

namespace dgap::tools {

void AddRunCommand(CLI::App& app) { app.add_subcommand("run", "(not implemented yet)"); }

}  // namespace dgap::tools
