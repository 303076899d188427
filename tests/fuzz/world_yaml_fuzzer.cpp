// SPDX-License-Identifier: MIT
// libFuzzer target: world YAML files (LoadWorld: our format; a ROS map YAML goes to the other
// target, which also writes the image).
#include <cstddef>
#include <cstdint>

#include "dgap/sim/static_map.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = dgap::fuzz::WriteFile("world.yaml", data, size);
  dgap::fuzz::ExpectOnlyInputErrors([&] {
    const dgap::sim::StaticMap map = dgap::sim::LoadWorld(path);
    dgap::fuzz::ExpectWithin(map.walls.size() <= dgap::sim::limits::kMaxWallSegments);
  });
  return 0;
}
