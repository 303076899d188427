// SPDX-License-Identifier: MIT
#include "dgap/tools/commands.hpp"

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
}

}  // namespace dgap::tools
