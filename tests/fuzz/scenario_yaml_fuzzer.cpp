// SPDX-License-Identifier: MIT
// libFuzzer target: our scenario YAML (LoadScenario), against a small committed-style world
// written next to it as w.yaml (the seed corpus names `world: w.yaml`).
#include <cstddef>
#include <cstdint>

#include "dgap/sim/scenario.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr const char* kWorld =
    "name: w\n"
    "bounds: {min: [0.0, 0.0], max: [31.3, 24.05]}\n"
    "walls:\n"
    "  - rect: {min: [0.0, 0.0], max: [31.3, 0.5]}\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string world = dgap::fuzz::WriteFile("w.yaml", kWorld);
  const std::string path = dgap::fuzz::WriteFile("scenario.yaml", data, size);
  dgap::fuzz::ExpectOnlyInputErrors([&] {
    namespace limits = dgap::sim::limits;
    const dgap::sim::Scenario s = dgap::sim::LoadScenario(path);
    dgap::fuzz::ExpectWithin(s.agents.size() <= limits::kMaxAgents &&
                             s.timeout <= limits::kMaxTimeout);
    for (const auto& agent : s.agents) {
      dgap::fuzz::ExpectWithin(agent.waypoints.size() <= limits::kMaxWaypoints);
    }
  });
  return 0;
}
