// SPDX-License-Identifier: MIT
#pragma once

// `dgap run --trajectory FILE.csv`: the robot's state at every physics step, as Arena-Rosnav's
// recorder writes it, and the pedestrians' tracks at every recorded sample
// (FILE_pedestrians.csv), for analysis in pandas or a spreadsheet.

#include <fstream>
#include <memory>
#include <string>
#include <string_view>

#include "dgap/tools/controller.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

/// The CSV header: t, x, y, yaw, v (speed), v_cmd (commanded speed), the nearest pedestrian's
/// centre distance (empty without pedestrians) and the last planning call's status.
inline constexpr std::string_view kTrajectoryCsvHeader =
    "t,x,y,yaw,v,v_cmd,nearest_pedestrian,plan_status";

/// A Controller that forwards every call to `inner` and remembers the last command and plan
/// status; the episode it drives is the same as with `inner` alone (same calls, same order).
class CommandTap final : public Controller {
 public:
  explicit CommandTap(Controller& inner) : inner_(inner) {}
  ControllerRates rates() const override { return inner_.rates(); }
  void OnScan(const Observation& obs) override { inner_.OnScan(obs); }
  PlanOutcome Plan(const Observation& obs) override;
  sim::VelocityCommand Control(const Observation& obs) override;
  void Report(EpisodeResult* result) const override { inner_.Report(result); }
  std::string_view name() const override { return inner_.name(); }
  const dgap::PlanResult* last_plan() const override { return inner_.last_plan(); }
  std::span<const Eigen::Vector2d> mpc_prediction_W() const override {
    return inner_.mpc_prediction_W();
  }

  const sim::VelocityCommand& last_command() const { return command_; }
  /// "none" before the first Plan call, then "ok", "no_trajectory" or "fallback".
  std::string_view last_status() const { return status_; }

 private:
  Controller& inner_;
  sim::VelocityCommand command_{};
  std::string_view status_{"none"};
};

/// Writes the trajectory CSV of one episode to `path`: rows go to `path`.tmp while the episode
/// runs; Finish() renames it into place, so a failed run leaves no half-written file.
class TrajectoryCsv {
 public:
  /// @throws InputError (key "--trajectory") when the file cannot be created.
  explicit TrajectoryCsv(const std::string& path);
  ~TrajectoryCsv();
  TrajectoryCsv(const TrajectoryCsv&) = delete;
  TrajectoryCsv& operator=(const TrajectoryCsv&) = delete;

  /// The observer for RunEpisode; `tap` must drive the same episode.
  StepObserver Observer(const CommandTap& tap);
  /// @throws std::runtime_error when the file could not be written.
  void Finish();

 private:
  std::string path_;
  std::string temporary_;
  std::ofstream out_;
  bool finished_{false};
};

/// The header of the pedestrian tracks: one row per pedestrian per recorded sample
/// (sample_rate), its index, position and velocity in the world frame.
inline constexpr std::string_view kPedestrianTracksCsvHeader = "t,pedestrian,x,y,vx,vy";

/// Where `dgap run --trajectory FILE.csv` writes the pedestrian tracks: FILE_pedestrians.csv.
std::string PedestrianTracksPath(const std::string& trajectory_path);

/// Writes the pedestrian tracks of `result` (its samples and pedestrian_tracks) to `path`.
/// @throws InputError (key "--trajectory") when the file cannot be written.
void WritePedestrianTracksCsv(const std::string& path, const EpisodeResult& result);

}  // namespace dgap::tools
