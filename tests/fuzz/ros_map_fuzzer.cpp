// SPDX-License-Identifier: MIT
// libFuzzer target: a ROS map_server YAML with its image. The input is the YAML, one NUL byte,
// then the image bytes (PGM or PNG), written as map.yaml and map.img; the seed corpus names
// `image: map.img`.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "dgap/sim/static_map.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::uint8_t* split = std::find(data, data + size, std::uint8_t{0});
  const std::size_t yaml_size = static_cast<std::size_t>(split - data);
  const std::size_t image_offset = std::min(size, yaml_size + 1);
  dgap::fuzz::WriteFile("map.img", data + image_offset, size - image_offset);
  const std::string path = dgap::fuzz::WriteFile("map.yaml", data, yaml_size);
  dgap::fuzz::ExpectOnlyInputErrors([&] {
    const dgap::sim::StaticMap map = dgap::sim::LoadWorld(path);
    dgap::fuzz::ExpectWithin(map.walls.size() <= dgap::sim::limits::kMaxWallSegments);
  });
  return 0;
}
