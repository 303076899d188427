// SPDX-License-Identifier: MIT
// libFuzzer target: world YAML files (LoadWorld: our format; a ROS map YAML goes to the other
// target, which also writes the image).
#include <cstddef>
#include <cstdint>

#include "dgap/sim/static_map.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = dgap::fuzz::WriteFile("world.yaml", data, size);
  dgap::fuzz::ExpectOnlyInputErrors([&] { dgap::sim::LoadWorld(path); });
  return 0;
}
