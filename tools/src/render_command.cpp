// SPDX-License-Identifier: MIT
// PLACEHOLDER: replaced by the real implementation.
#include "dgap/tools/commands.hpp"

namespace dgap::tools {

void AddRenderCommand(CLI::App& app) { app.add_subcommand("render", "(not implemented yet)"); }

}  // namespace dgap::tools
