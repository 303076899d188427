// SPDX-License-Identifier: MIT
// Robot presets and how the registry builds each planner for a differential-drive robot.
#include "dgap/tools/robot_presets.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/adapters/dgap_controller.hpp"
#include "dgap/tools/adapters/teb_controller.hpp"
#include "dgap/tools/controllers.hpp"

namespace dgap::tools {
namespace {

TEST(RobotPresetsTest, EveryPresetIsAValidRobotNamingEveryField) {
  for (const RobotPreset& p : RobotPresets()) {
    const sim::SimConfig c = PresetSimConfig(p.name, "--robot");
    EXPECT_TRUE(sim::Validate(c).empty()) << p.name;
    EXPECT_EQ(p.values.size(), 8u) << p.name;  // every RobotConfig field
    EXPECT_FALSE(p.source.empty()) << p.name;
  }
  // rto is the simulator's default robot.
  const sim::SimConfig rto = PresetSimConfig("rto", "--robot");
  EXPECT_EQ(rto.robot.model, sim::RobotModel::kHolonomic);
  EXPECT_EQ(rto.robot.radius, sim::RobotConfig{}.radius);
  EXPECT_EQ(rto.robot.max_speed, sim::RobotConfig{}.max_speed);
}

TEST(RobotPresetsTest, TurtleBot2IsDynamicGapsHardwareBlock) {
  const sim::RobotConfig r = PresetSimConfig("turtlebot2", "--robot").robot;
  EXPECT_EQ(r.model, sim::RobotModel::kDiffDrive);
  EXPECT_EQ(r.radius, 0.15);
  EXPECT_EQ(r.max_speed, 0.4);
  EXPECT_EQ(r.max_yaw_rate, 0.8);
  EXPECT_EQ(r.min_speed, 0.0);
}

TEST(RobotPresetsTest, AnUnknownPresetNamesTheOptionAndTheChoices) {
  try {
    PresetSimConfig("roomba", "--robot");
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.key(), "--robot");
    EXPECT_NE(std::string(e.what()).find("rto, turtlebot2, jackal"), std::string::npos);
  }
}

TEST(RobotPresetsTest, EveryPlannerEitherDrivesADiffDriveRobotOrRefusesByKey) {
  const sim::SimConfig turtlebot = PresetSimConfig("turtlebot2", "--robot");
  sim::Scenario scenario;
  scenario.source = "scenario.yaml";
  for (const PlannerEntry& p : Planners()) {
    if (p.diff_drive == PlannerEntry::DiffDrive::kRefused) {
      try {
        MakeController(p.name, scenario, turtlebot);
        FAIL() << p.name << " built for a diff-drive robot";
      } catch (const sim::InputError& e) {
        EXPECT_EQ(e.key(), "sim.robot.model") << p.name;
      }
    } else {
      const auto controller = MakeController(p.name, scenario, turtlebot);
      ASSERT_NE(controller, nullptr);
      EXPECT_EQ(controller->name(), p.name);
    }
  }
}

TEST(RobotPresetsTest, DgapOnADiffDriveRobotUsesTheLookAheadMode) {
  const sim::SimConfig turtlebot = PresetSimConfig("turtlebot2", "--robot");
  const DgapControllerConfig c = DefaultDgapConfig(turtlebot);
  EXPECT_EQ(c.planner.robot.max_vel_theta, 0.8);
  EXPECT_EQ(c.planner.robot.inf_ratio, 1.25);
  EXPECT_EQ(c.planner.association.assoc_thresh, 1.0);
  EXPECT_EQ(c.planner.robot.max_vel_x, 0.4);
  // The holonomic default is untouched.
  const DgapControllerConfig holonomic = DefaultDgapConfig(sim::SimConfig{});
  EXPECT_EQ(holonomic.planner.robot.max_vel_theta, 0.0);
  EXPECT_EQ(holonomic.planner.robot.inf_ratio, PlannerConfig{}.robot.inf_ratio);
}

TEST(RobotPresetsTest, TebOnADiffDriveRobotIsItsNonHolonomicFormWithinTheRobotsLimits) {
  EXPECT_EQ(TebPlannerEntry().diff_drive, PlannerEntry::DiffDrive::kNative);
  const baselines::TebConfig c = DefaultTebConfig(PresetSimConfig("turtlebot2", "--robot"));
  EXPECT_EQ(c.robot_model, "diff_drive");
  EXPECT_EQ(c.solver, "ceres");
  EXPECT_EQ(c.max_vel_x, 0.4);
  EXPECT_EQ(c.max_vel_x_backwards, 0.0);  // forward only
  EXPECT_EQ(c.max_vel_theta, 0.8);
  EXPECT_EQ(c.acc_lim_x, 0.5);      // the preset's max_accel
  EXPECT_EQ(c.acc_lim_theta, 1.0);  // its max_yaw_accel
  EXPECT_EQ(c.min_turning_radius, 0.0);
  EXPECT_EQ(c.weight_kinematics_forward_drive, 1000.0);
  // The Jackal reverses: the forward-drive term keeps teb_local_planner's soft default.
  const baselines::TebConfig jackal = DefaultTebConfig(PresetSimConfig("jackal", "--robot"));
  EXPECT_EQ(jackal.max_vel_x_backwards, 2.0);
  EXPECT_EQ(jackal.weight_kinematics_forward_drive,
            baselines::TebConfig{}.weight_kinematics_forward_drive);
  // The holonomic default is untouched.
  const baselines::TebConfig holonomic = DefaultTebConfig(sim::SimConfig{});
  EXPECT_EQ(holonomic.robot_model, "holonomic");
  EXPECT_EQ(holonomic.solver, baselines::TebConfig{}.solver);
}

TEST(RobotPresetsTest, ABandedTebForADiffDriveRobotIsAnErrorNamingTheKey) {
  sim::Scenario scenario;
  scenario.source = "scenario.yaml";
  scenario.planner_overrides = {"teb:\n  solver: banded\n"};
  try {
    MakeController("teb", scenario, PresetSimConfig("turtlebot2", "--robot"));
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("teb.solver"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dgap::tools
