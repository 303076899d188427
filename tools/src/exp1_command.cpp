// SPDX-License-Identifier: MIT
// PLACEHOLDER: replaced by the real implementation.
#include "dgap/tools/commands.hpp"

namespace dgap::tools {

void AddExp1Command(CLI::App& app) { app.add_subcommand("exp1", "(not implemented yet)"); }

}  // namespace dgap::tools
