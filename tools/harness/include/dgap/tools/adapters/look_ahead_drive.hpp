// SPDX-License-Identifier: MIT
#pragma once

// A holonomic controller on a differential-drive robot: its world-frame velocity command is
// taken as the velocity of the look-ahead point l ahead of the axle and turned into (v, ω) by
// feedback linearisation (dgap/look_ahead.hpp). The registry wraps the planners without a
// non-holonomic form of their own in it (PlannerEntry::DiffDrive::kLookAhead); everything else
// (scan, plan, report) passes through unchanged.

#include <memory>

#include "dgap/look_ahead.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/controller.hpp"

namespace dgap::tools {

class LookAheadDrive final : public Controller {
 public:
  /// Drives `inner`'s commands through the point at `look_ahead` [m] ahead of the axle, within
  /// the robot's limits. @pre look_ahead > 0.
  LookAheadDrive(std::unique_ptr<Controller> inner, const sim::RobotConfig& robot,
                 double look_ahead);

  ControllerRates rates() const override { return inner_->rates(); }
  void OnScan(const Observation& obs) override { inner_->OnScan(obs); }
  PlanOutcome Plan(const Observation& obs) override { return inner_->Plan(obs); }
  sim::VelocityCommand Control(const Observation& obs) override;
  /// The inner controller's report plus look_ahead_drive.turn_in_place (commands behind a
  /// forward-only robot, turned in place).
  void Report(EpisodeResult* result) const override;
  std::string_view name() const override { return inner_->name(); }
  const dgap::PlanResult* last_plan() const override { return inner_->last_plan(); }
  std::span<const Eigen::Vector2d> mpc_prediction_W() const override {
    return inner_->mpc_prediction_W();
  }

 private:
  std::unique_ptr<Controller> inner_;
  UnicycleLimits limits_;
  double look_ahead_;
  int turn_in_place_{0};
};

}  // namespace dgap::tools
