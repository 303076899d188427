// SPDX-License-Identifier: MIT
// libFuzzer target: Arena-Rosnav scenario JSON (ImportArenaScenario; the map file only has to
// exist, its contents are read when the world is loaded).
#include <cstddef>
#include <cstdint>

#include "dgap/sim/scenario.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string map = dgap::fuzz::WriteFile("map.yaml", "image: map.pgm\n");
  const std::string path = dgap::fuzz::WriteFile("scenario.json", data, size);
  dgap::fuzz::ExpectOnlyInputErrors([&] {
    const dgap::sim::Scenario s = dgap::sim::ImportArenaScenario(path, map);
    dgap::fuzz::ExpectWithin(s.agents.size() <= dgap::sim::limits::kMaxAgents);
  });
  return 0;
}
