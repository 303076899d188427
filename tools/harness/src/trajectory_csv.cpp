// SPDX-License-Identifier: MIT
#include "dgap/tools/trajectory_csv.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/world.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;

namespace {

std::string_view StatusName(PlanOutcome status) {
  switch (status) {
    case PlanOutcome::kOk:
      return "ok";
    case PlanOutcome::kNoTrajectory:
      return "no_trajectory";
    case PlanOutcome::kFallback:
      return "fallback";
  }
  return "?";
}

}  // namespace

PlanOutcome CommandTap::Plan(const Observation& obs) {
  const PlanOutcome status = inner_.Plan(obs);
  status_ = StatusName(status);
  return status;
}

sim::VelocityCommand CommandTap::Control(const Observation& obs) {
  command_ = inner_.Control(obs);
  return command_;
}

TrajectoryCsv::TrajectoryCsv(const std::string& path) : path_(path), temporary_(path + ".tmp") {
  std::error_code error;
  if (fs::exists(path, error) && !fs::is_regular_file(path, error)) {
    throw sim::InputError(
        path, 0, "--trajectory",
        fs::is_directory(path, error) ? "is a folder, not a file" : "not a regular file");
  }
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw sim::InputError(path, 0, "--trajectory", "cannot create this file");
  out_ << kTrajectoryCsvHeader << '\n';
}

TrajectoryCsv::~TrajectoryCsv() {
  if (finished_) return;
  out_.close();
  std::error_code ignored;  // a failed run: the partial rows are not worth keeping
  fs::remove(temporary_, ignored);
}

StepObserver TrajectoryCsv::Observer(const CommandTap& tap) {
  return [this, &tap](const sim::World& world, const Observation&) {
    const sim::RobotState& robot = world.robot();
    const std::string nearest =
        world.pedestrians().empty() ? "" : fmt::format("{:.4f}", world.NearestPedestrianDistance());
    out_ << fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{}\n", world.time(),
                        robot.p_W.x(), robot.p_W.y(), robot.yaw, robot.v_W.norm(),
                        tap.last_command().v_W.norm(), nearest, tap.last_status());
  };
}

void TrajectoryCsv::Finish() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + temporary_);
  fs::rename(temporary_, path_);
  finished_ = true;
}

std::string PedestrianTracksPath(const std::string& trajectory_path) {
  fs::path path(trajectory_path);
  const std::string stem = path.stem().string() + "_pedestrians.csv";
  return (path.parent_path() / stem).string();
}

void WritePedestrianTracksCsv(const std::string& path, const EpisodeResult& result) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw sim::InputError(path, 0, "--trajectory", "cannot create this file");
  out << kPedestrianTracksCsvHeader << '\n';
  const std::size_t n =
      result.samples.empty() ? 0 : result.pedestrian_tracks.size() / result.samples.size();
  for (std::size_t k = 0; k < result.samples.size(); ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const sim::PedestrianState& p = result.pedestrian_tracks[k * n + i];
      out << fmt::format("{:.3f},{},{:.4f},{:.4f},{:.4f},{:.4f}\n", result.samples[k].time, i,
                         p.p_W.x(), p.p_W.y(), p.v_W.x(), p.v_W.y());
    }
  }
  if (!out.flush()) throw sim::InputError(path, 0, "--trajectory", "cannot write this file");
}

}  // namespace dgap::tools
