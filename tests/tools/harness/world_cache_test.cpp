// SPDX-License-Identifier: MIT
// The per-process world cache: a second load of an unchanged world is served from memory, an
// edited world file or ROS map image is loaded again.
#include "dgap/tools/world_cache.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "dgap/sim/global_path.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

void WriteRoom(const std::string& path, double inner_wall_x) {
  std::ofstream(path) << "name: room\n"
                         "bounds: {min: [0.0, 0.0], max: [10.0, 10.0]}\n"
                         "resolution: 0.1\n"
                         "walls:\n"
                         "  - rect: {min: [0.0, 0.0], max: [10.0, 0.5]}\n"
                         "  - rect: {min: ["
                      << inner_wall_x << ", 0.5], max: [" << inner_wall_x + 0.5 << ", 6.0]}\n";
}

TEST(WorldCache, AnUnchangedWorldIsServedAgainAndAnEditedOneIsReloaded) {
  const std::string path = test::TempDir("world_cache") + "/room.yaml";
  WriteRoom(path, 4.0);
  const sim::StaticMap* first = &CachedWorld(path);
  ASSERT_EQ(first->inputs, std::vector<std::string>{path});
  const double x_before = first->walls.back().a.x();
  EXPECT_EQ(&CachedWorld(path), first);  // the same object: not parsed again
  EXPECT_EQ(CachedWorld(path).walls.back().a.x(), x_before);

  WriteRoom(path, 6.0);  // same size on disk, other bytes
  const sim::StaticMap& edited = CachedWorld(path);
  const sim::StaticMap fresh = sim::LoadWorld(path);
  ASSERT_EQ(edited.walls.size(), fresh.walls.size());
  for (std::size_t i = 0; i < fresh.walls.size(); ++i) {
    EXPECT_EQ(edited.walls[i].a, fresh.walls[i].a);
    EXPECT_EQ(edited.walls[i].b, fresh.walls[i].b);
  }
  EXPECT_EQ(edited.grid.cells, fresh.grid.cells);
}

TEST(WorldCache, ARosMapIsReloadedWhenItsImageChanges) {
  const std::string dir = test::TempDir("world_cache_ros");
  const auto write_image = [&](int occupied_column) {
    std::ofstream image(dir + "/map.pgm", std::ios::binary);
    image << "P5\n8 8\n255\n";
    for (int r = 0; r < 8; ++r) {
      for (int c = 0; c < 8; ++c) image.put(static_cast<char>(c == occupied_column ? 0 : 254));
    }
  };
  write_image(2);
  std::ofstream(dir + "/map.yaml") << "image: map.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\n"
                                      "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const std::vector<std::uint8_t> before = CachedWorld(dir + "/map.yaml").grid.cells;
  ASSERT_EQ(CachedWorld(dir + "/map.yaml").inputs.size(), 2u);
  write_image(5);
  const std::vector<std::uint8_t> after = CachedWorld(dir + "/map.yaml").grid.cells;
  EXPECT_NE(before, after);
  EXPECT_EQ(after, sim::LoadWorld(dir + "/map.yaml").grid.cells);
}

TEST(GlobalPathMemo, APathOnAnEditedMapIsPlannedOnTheEditedGeometry) {
  // The cost field is memoised per geometry: planning on a map, then on a copy with a wall
  // added, must see the wall (and planning on the first again must not).
  const std::string path = test::TempDir("world_cache_path") + "/room.yaml";
  WriteRoom(path, 4.0);
  const sim::StaticMap open = sim::LoadWorld(path);
  sim::StaticMap blocked = open;
  blocked.walls.push_back({{4.0, 6.0}, {4.0, 10.0}});  // closes the gap above the inner wall
  blocked.BuildIndex();
  const Eigen::Vector2d start(1.0, 3.0);
  const Eigen::Vector2d goal(8.0, 3.0);
  const std::vector<Eigen::Vector2d> a = sim::PlanGlobalPath(open, start, goal, 0.2);
  const std::vector<Eigen::Vector2d> b = sim::PlanGlobalPath(blocked, start, goal, 0.2);
  const std::vector<Eigen::Vector2d> c = sim::PlanGlobalPath(open, start, goal, 0.2);
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, c);
  EXPECT_NE(a, b);
}

}  // namespace
}  // namespace dgap::tools
