// SPDX-License-Identifier: MIT
// `dgap worker`: runs the episodes of a batch one after another in one process (WorkerPool):
// one JSON array of `dgap run` arguments per input line, one line out per episode — its record,
// or WorkerExitLine(code) after the message on stderr — until the end of the input. Each
// episode is parsed and run exactly as `dgap run` would run it.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/tools/bench_launcher.hpp"
#include "dgap/tools/commands.hpp"

namespace dgap::tools {

namespace {

/// The arguments of one input line, or nullopt (with the reason on stderr) when it is not a
/// JSON array of strings.
std::optional<std::vector<std::string>> ParseArguments(const std::string& line) {
  const nlohmann::json args = nlohmann::json::parse(line, nullptr, false);
  bool strings = args.is_array();
  for (std::size_t i = 0; strings && i < args.size(); ++i) strings = args[i].is_string();
  if (!strings) {
    std::fprintf(stderr, "dgap: error: worker: an input line is not a JSON array of strings\n");
    return std::nullopt;
  }
  return args.get<std::vector<std::string>>();
}

void ServeEpisodes() {
  for (std::string line; std::getline(std::cin, line);) {
    int code = 2;
    if (std::optional<std::vector<std::string>> args = ParseArguments(line)) {
      CLI::App app{"dgap worker episode"};
      AddRunCommand(app);
      args->insert(args->begin(), "run");
      code = RunCommandLine(app, std::move(*args));
    }
    if (code != 0) std::cout << WorkerExitLine(code) << "\n";
    std::cout.flush();
  }
}

}  // namespace

void AddWorkerCommand(CLI::App& app) {
  CLI::App* worker = app.add_subcommand(
      "worker", "Run a batch's episodes from stdin (one JSON argument array per line)");
  worker->group("");  // internal: started by `dgap bench` and `dgap check`
  worker->callback([] { ServeEpisodes(); });
}

}  // namespace dgap::tools
