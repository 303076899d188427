// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/learned_controller.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/baselines/learned_policies.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;

struct Vectors {
  int inputs{0}, outputs{0};
  std::vector<std::vector<float>> x, y;
};

/// tests/planner/data/NAME_vectors.txt, written by python/train/export.py from torch.
Vectors ReadVectors(const std::string& name) {
  std::ifstream in(test::SourcePath("tests/planner/data/" + name + "_vectors.txt"));
  EXPECT_TRUE(in) << name;
  std::string comment;
  std::getline(in, comment);
  Vectors v;
  int cases = 0;
  in >> cases >> v.inputs >> v.outputs;
  for (int c = 0; c < cases; ++c) {
    std::vector<float> x(static_cast<std::size_t>(v.inputs)),
        y(static_cast<std::size_t>(v.outputs));
    for (float& f : x) in >> f;
    for (float& f : y) in >> f;
    v.x.push_back(std::move(x));
    v.y.push_back(std::move(y));
  }
  EXPECT_TRUE(in) << name << ": truncated vector file";
  return v;
}

fs::path Weights(const std::string& name) {
  return test::SourcePath("planner/weights/" + name + ".json");
}

template <class Policy>
void ExpectForwardMatchesTorch(const std::string& name) {
  const WeightFile w = LoadWeightFile(Weights(name), name);
  Policy policy(w.tensors);
  const Vectors v = ReadVectors(name);
  ASSERT_GE(v.x.size(), 4u);
  for (std::size_t c = 0; c < v.x.size(); ++c) {
    const Eigen::Vector2f a = policy.Act(v.x[c]);
    EXPECT_NEAR(a.x(), v.y[c][0], 1e-5) << name << " case " << c;
    EXPECT_NEAR(a.y(), v.y[c][1], 1e-5) << name << " case " << c;
  }
}

TEST(LearnedControllerTest, RlcaForwardPassEqualsTorch) {
  ExpectForwardMatchesTorch<baselines::RlcaPolicy>("rlca");
}

TEST(LearnedControllerTest, TrailForwardPassEqualsTorch) {
  ExpectForwardMatchesTorch<baselines::TrailPolicy>("trail");
}

TEST(LearnedControllerTest, CommittedWeightsAreSmallAndCarryTheirProvenance) {
  for (const std::string name : {"rlca", "trail"}) {
    const WeightFile w = LoadWeightFile(Weights(name), name);
    EXPECT_LE(fs::file_size(test::SourcePath("planner/weights/" + name + ".bin")), 5u << 20);
    const nlohmann::json& p = w.header.at("provenance");
    for (const char* key : {"seed", "steps", "git_revision", "final_mean_return"}) {
      EXPECT_TRUE(p.contains(key)) << name << ": " << key;
    }
    EXPECT_GT(p.at("steps").get<long>(), 0) << name;
  }
}

/// A copy of the committed rlca weights in a temporary folder, with `edit` applied to the header.
fs::path EditedCopy(const std::string& tag, const std::function<void(nlohmann::json&)>& edit) {
  const fs::path dir = test::TempDir("learned_" + tag);
  fs::copy_file(test::SourcePath("planner/weights/rlca.bin"), dir / "rlca.bin");
  nlohmann::json header;
  std::ifstream(Weights("rlca")) >> header;
  edit(header);
  std::ofstream(dir / "rlca.json") << header.dump(1);
  return dir / "rlca.json";
}

/// The key of the InputError LoadWeightFile (and the network) raise for `path`; "" if none.
std::string ErrorKey(const fs::path& path) {
  try {
    const WeightFile w = LoadWeightFile(path, "rlca");
    LearnedController c(LearnedPolicy::kRlca, w, sim::SimConfig{}, 0);
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    return e.key();
  }
  return "";
}

TEST(LearnedControllerTest, BadWeightFilesAreRejectedNamingTheField) {
  EXPECT_EQ(ErrorKey(EditedCopy("ok", [](nlohmann::json&) {})), "");
  EXPECT_EQ(ErrorKey(EditedCopy("arch", [](nlohmann::json& h) { h["architecture"] = "trail"; })),
            "architecture");
  EXPECT_EQ(ErrorKey(EditedCopy("dtype", [](nlohmann::json& h) { h["dtype"] = "float64"; })),
            "dtype");
  EXPECT_EQ(ErrorKey(EditedCopy(
                "bytes", [](nlohmann::json& h) { h["bytes"] = h["bytes"].get<long>() - 4; })),
            "bytes");
  EXPECT_EQ(
      ErrorKey(EditedCopy("offset", [](nlohmann::json& h) { h["tensors"][1]["offset"] = 8; })),
      "tensors[1].offset");
  EXPECT_EQ(ErrorKey(EditedCopy("nofield", [](nlohmann::json& h) { h.erase("tensors"); })),
            "tensors");
  // Same number of values, transposed: the file is consistent, the network refuses it.
  EXPECT_EQ(ErrorKey(EditedCopy("shape",
                                [](nlohmann::json& h) {
                                  for (auto& t : h["tensors"]) {
                                    if (t["name"] == "trunk.fc1.weight") t["shape"] = {4096, 256};
                                  }
                                })),
            "tensors.trunk.fc1.weight");
  const fs::path garbage = test::TempDir("learned_garbage") + "/rlca.json";
  std::ofstream(garbage) << "{ not json";
  EXPECT_EQ(ErrorKey(garbage), "");  // whole-file error: no key, but an InputError
  EXPECT_THROW(LoadWeightFile(garbage, "rlca"), sim::InputError);
  EXPECT_THROW(LoadWeightFile(test::TempDir("learned_none") + "/rlca.json", "rlca"),
               sim::InputError);
}

TEST(LearnedControllerTest, BothControllersDriveAnEpisode) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/empty/empty_00.yaml"));
  s.timeout = 10.0;
  const sim::StaticMap map = sim::LoadWorld(s.world);
  for (const std::string name : {"rlca", "trail"}) {
    const auto controller = MakeController(name, s, sim::SimConfig{});
    EXPECT_EQ(controller->name(), name);
    const EpisodeResult r = RunEpisode(map, s, sim::SimConfig{}, EpisodeConfig{}, *controller);
    EXPECT_GE(r.counters.at(name + ".calls"), 90) << name;  // 10 Hz for up to 10 s
    EXPECT_GT(r.path_length, 1.0) << name;
    // The encoding and forward pass run in Plan, so planner_time holds them, once per command.
    EXPECT_EQ(r.plan_calls, r.counters.at(name + ".calls")) << name;
    EXPECT_EQ(r.planner_time.count, r.plan_calls) << name;
    EXPECT_GT(r.planner_time.mean, 0.0) << name;
    EXPECT_GE(r.planner_time.max, r.planner_time.mean) << name;
    // The record carries the weight file's provenance.
    std::ifstream header(test::SourcePath("planner/weights/" + name + ".json"));
    const nlohmann::json h = nlohmann::json::parse(header);
    EXPECT_EQ(r.controller_config.at(name).at("provenance"), h.at("provenance")) << name;
  }
}

int Calls(const LearnedController& controller) {
  EpisodeResult r;
  controller.Report(&r);
  return r.counters.at(std::string(controller.name()) + ".calls");
}

TEST(LearnedControllerTest, PlanThenControlCommandsWhatControlAloneDoes) {
  const sim::SimConfig sim_config;
  sim::LaserScan scan;
  scan.range_max = sim_config.laser.range_max;
  scan.ranges.assign(512, 5.0);
  for (std::size_t i = 200; i < 260; ++i) scan.ranges[i] = 1.2;
  sim::RobotState robot;
  robot.p_W = {2.0, 3.0};
  robot.yaw = 0.3;
  robot.v_W = {0.4, 0.1};
  std::vector<sim::PedestrianState> peds(3);
  for (std::size_t k = 0; k < peds.size(); ++k) {
    peds[k].p_W = {3.0 + 0.5 * static_cast<double>(k), 3.5 - 0.4 * static_cast<double>(k)};
    peds[k].v_W = {-0.5, 0.2};
  }
  const std::vector<Eigen::Vector2d> path = {{2.0, 3.0}, {10.0, 3.0}, {10.0, 12.0}};
  Observation obs{.time = 0.0,
                  .robot = &robot,
                  .scan = &scan,
                  .global_path = path,
                  .goal = {10.0, 12.0},
                  .pedestrians = peds};
  for (const LearnedPolicy policy : {LearnedPolicy::kRlca, LearnedPolicy::kTrail}) {
    const std::string name = ToString(policy);
    const WeightFile w = LoadWeightFile(Weights(name), name);
    LearnedController planned(policy, w, sim_config, peds.size());
    LearnedController alone(policy, w, sim_config, peds.size());
    for (int step = 0; step < 3; ++step) {
      robot.p_W.x() += 0.1;
      scan.ranges[static_cast<std::size_t>(300 + step)] = 0.8;
      planned.OnScan(obs);
      alone.OnScan(obs);
      // The network runs in Plan (the call the episode loop times as planner_time), once.
      EXPECT_EQ(planned.Plan(obs), PlanOutcome::kOk);
      EXPECT_EQ(Calls(planned), 2 * step + 1) << name;
      const sim::VelocityCommand a = planned.Control(obs);
      EXPECT_EQ(Calls(planned), 2 * step + 1) << name;
      const sim::VelocityCommand b = alone.Control(obs);
      EXPECT_EQ(a.v_W, b.v_W) << name << " step " << step;
      EXPECT_EQ(a.yaw_rate, b.yaw_rate) << name << " step " << step;
      // Without a new Plan call, Control runs the network on what it is given.
      robot.v_W.y() += 0.2;
      const sim::VelocityCommand c = planned.Control(obs);
      EXPECT_EQ(Calls(planned), 2 * step + 2) << name;
      const sim::VelocityCommand d = alone.Control(obs);
      EXPECT_EQ(c.v_W, d.v_W) << name << " step " << step;
    }
  }
}

}  // namespace
}  // namespace dgap::tools
