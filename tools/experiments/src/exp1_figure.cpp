// SPDX-License-Identifier: MIT
#include "dgap/tools/exp1_figure.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include "dgap/sim/input_error.hpp"

#ifdef DGAP_HAVE_RENDER
#include "dgap/render/png_writer.hpp"
#endif

namespace dgap::tools {

void CheckExp1FigureSupported() {
#ifndef DGAP_HAVE_RENDER
  throw sim::InputError("", 0, "--figure",
                        "this dgap was built without the renderer (configure with "
                        "-DDGAP_BUILD_RENDER=ON to draw figures)");
#endif
}

#ifdef DGAP_HAVE_RENDER

namespace {

constexpr int kHistorySnapshots = 8;  ///< gap snapshots per panel, the last one current
constexpr int kPerClass = 2;          ///< trials kept per outcome class

/// The instant a panel shows: the pass, else the trajectory's end, else the gap's lifespan.
double ShownTime(const Exp1Options& o, const Exp1Trial& t) {
  if (t.pass_time >= 0.0) return t.pass_time;
  if (!t.trajectory.empty()) return t.trajectory.back().time;
  return std::clamp(t.life.lifespan, 0.5, o.horizon);
}

/// Robot path up to `time`, ending exactly at the position then.
render::Polyline PathUntil(const std::vector<TrajectoryPose>& traj, double time) {
  render::Polyline path;
  for (std::size_t i = 0; i < traj.size(); ++i) {
    if (traj[i].time <= time) {
      path.push_back(traj[i].p);
      continue;
    }
    if (i > 0) {
      const double span = traj[i].time - traj[i - 1].time;
      const double f = span > 0.0 ? (time - traj[i - 1].time) / span : 1.0;
      path.push_back(traj[i - 1].p + f * (traj[i].p - traj[i - 1].p));
    }
    break;
  }
  return path;
}

render::Exp1PanelRecord Panel(const Exp1Options& o, const Exp1Trial& t, std::uint64_t index) {
  render::Exp1PanelRecord panel;
  const double shown = ShownTime(o, t);
  panel.title = std::string(Exp1OutcomeName(t.outcome));
  panel.caption = fmt::format("trial {}  t = {:.2f} s", index, shown);
  for (int k = 0; k < kHistorySnapshots; ++k) {
    const double time = shown * k / (kHistorySnapshots - 1);
    panel.gap_history.push_back(
        {t.gap.left.p_R + time * t.gap.left.v_R, t.gap.right.p_R + time * t.gap.right.v_R});
  }
  if (t.inflated.reject == RejectReason::kNone) {
    panel.inflated = render::GapSides{t.inflated.p_left + shown * t.inflated.v_left,
                                      t.inflated.p_right + shown * t.inflated.v_right};
  }
  panel.trajectory = PathUntil(t.trajectory, shown);
  panel.robot = panel.trajectory.empty() ? render::Point2::Zero() : panel.trajectory.back();
  panel.robot_radius = o.robot_radius;
  return panel;
}

}  // namespace

render::Exp1FigureRecord MakeExp1Figure(const Exp1Options& options, int max_panels) {
  const PlannerConfig config = Exp1PlannerConfig(options);
  ValidateOrThrow(config);
  std::array<std::vector<std::uint64_t>, kExp1OutcomeCount> found;
  auto complete = [&] {
    return std::all_of(found.begin(), found.end(),
                       [](const auto& f) { return static_cast<int>(f.size()) >= kPerClass; });
  };
  for (int i = 0; i < options.trials && !complete(); ++i) {
    const auto index = static_cast<std::uint64_t>(i);
    auto& slot = found[static_cast<std::size_t>(RunExp1Trial(options, config, index).outcome)];
    if (static_cast<int>(slot.size()) < kPerClass) slot.push_back(index);
  }
  render::Exp1FigureRecord figure;
  figure.title = fmt::format("Experiment 1: seed {}, speed {:.2f} m/s, radius {:.2f} m",
                             options.seed, options.robot_speed, options.robot_radius);
  for (int rank = 0; rank < kPerClass; ++rank) {
    for (const auto& indices : found) {
      if (rank >= static_cast<int>(indices.size())) continue;
      if (static_cast<int>(figure.panels.size()) >= max_panels) return figure;
      const std::uint64_t index = indices[static_cast<std::size_t>(rank)];
      figure.panels.push_back(Panel(options, RunExp1Trial(options, config, index), index));
    }
  }
  return figure;
}

#endif  // DGAP_HAVE_RENDER

void WriteExp1Figure(const Exp1Options& options, const std::string& path) {
  CheckExp1FigureSupported();
#ifdef DGAP_HAVE_RENDER
  const render::Exp1FigureRecord figure = MakeExp1Figure(options);
  render::Image image;
  render::DrawExp1Figure(figure, render::Exp1FigureStyle{}, &image);
  try {
    render::WritePng(path, image);
  } catch (const std::runtime_error& e) {
    throw sim::InputError(path, 0, "--figure", e.what());
  }
#else
  static_cast<void>(options);
  static_cast<void>(path);
#endif
}

}  // namespace dgap::tools
