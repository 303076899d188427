// SPDX-License-Identifier: MIT
#include "dgap/baselines/teb_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "../require_field.hpp"
#include "dgap/angles.hpp"
#include "dgap/baselines/local_geometry.hpp"
#include "teb_band.hpp"
#include "teb_homotopy.hpp"

namespace dgap::baselines {
namespace {

using detail::Require;

constexpr auto Positive = detail::PositiveFinite;
constexpr auto NonNegative = detail::NonNegativeFinite;

Eigen::Vector2d ClipBox(const Eigen::Vector2d& v, double limit) {
  return v.cwiseMax(-limit).cwiseMin(limit);
}

const TebConfig& Validated(const TebConfig& config) {
  ThrowIfInvalid("TEB", Validate(config));
  return config;
}

/// Poses searched for the one nearest the new start when pruning (teb_local_planner's
/// updateAndPruneTEB looks at a bounded prefix too).
constexpr int kPruneLookahead = 10;
/// Below this distance to the local goal the robot is there: no band, zero command [m].
constexpr double kArrived = 1e-3;
/// Scan points within obstacle_cutoff_dist of a pose considered for its association (a
/// 512-beam scan has at most 512).
constexpr std::size_t kMaxAssociationCandidates = 2048;
/// Resize passes per outer iteration (each pass splits or merges each interval at most once).
constexpr int kResizePasses = 3;

}  // namespace

Violations Validate(const TebConfig& c) {
  Violations e;
  const bool diff_drive = c.robot_model == "diff_drive";
  Require(c.robot_model == "holonomic" || diff_drive, "robot_model", "holonomic or diff_drive",
          c.robot_model, &e);
  Require(Positive(c.dt_ref), "dt_ref", "> 0", c.dt_ref, &e);
  Require(NonNegative(c.dt_hysteresis) && c.dt_hysteresis < c.dt_ref, "dt_hysteresis",
          "in [0, dt_ref)", c.dt_hysteresis, &e);
  Require(c.min_samples >= 3, "min_samples", ">= 3", c.min_samples, &e);
  Require(c.max_samples >= c.min_samples && c.max_samples <= 500, "max_samples",
          "in [min_samples, 500]", c.max_samples, &e);
  Require(Positive(c.max_global_plan_lookahead_dist), "max_global_plan_lookahead_dist", "> 0",
          c.max_global_plan_lookahead_dist, &e);
  Require(Positive(c.force_reinit_new_goal_dist), "force_reinit_new_goal_dist", "> 0",
          c.force_reinit_new_goal_dist, &e);
  Require(Positive(c.max_vel_x), "max_vel_x", "> 0", c.max_vel_x, &e);
  Require(Positive(c.acc_lim_x), "acc_lim_x", "> 0", c.acc_lim_x, &e);
  Require(NonNegative(c.max_vel_x_backwards), "max_vel_x_backwards", ">= 0", c.max_vel_x_backwards,
          &e);
  Require(Positive(c.max_vel_theta), "max_vel_theta", "> 0", c.max_vel_theta, &e);
  Require(Positive(c.acc_lim_theta), "acc_lim_theta", "> 0", c.acc_lim_theta, &e);
  Require(c.min_turning_radius == 0.0, "min_turning_radius",
          "0 (a differential drive; the car-like edge is not implemented)", c.min_turning_radius,
          &e);
  Require(NonNegative(c.robot_radius), "robot_radius", ">= 0", c.robot_radius, &e);
  Require(NonNegative(c.min_obstacle_dist), "min_obstacle_dist", ">= 0", c.min_obstacle_dist, &e);
  Require(NonNegative(c.penalty_epsilon) && c.penalty_epsilon < c.acc_lim_x, "penalty_epsilon",
          "in [0, acc_lim_x)", c.penalty_epsilon, &e);
  Require(c.obstacles_per_pose >= 0 && c.obstacles_per_pose <= 32, "obstacles_per_pose",
          "in [0, 32]", c.obstacles_per_pose, &e);
  Require(NonNegative(c.obstacle_spacing), "obstacle_spacing", ">= 0", c.obstacle_spacing, &e);
  Require(NonNegative(c.obstacle_cutoff_dist), "obstacle_cutoff_dist", ">= 0",
          c.obstacle_cutoff_dist, &e);
  Require(Positive(c.weight_optimaltime), "weight_optimaltime", "> 0", c.weight_optimaltime, &e);
  Require(NonNegative(c.weight_max_vel_x), "weight_max_vel_x", ">= 0", c.weight_max_vel_x, &e);
  Require(NonNegative(c.weight_shortest_path), "weight_shortest_path", ">= 0",
          c.weight_shortest_path, &e);
  Require(NonNegative(c.weight_acc_lim_x), "weight_acc_lim_x", ">= 0", c.weight_acc_lim_x, &e);
  Require(NonNegative(c.weight_max_vel_theta), "weight_max_vel_theta", ">= 0",
          c.weight_max_vel_theta, &e);
  Require(NonNegative(c.weight_acc_lim_theta), "weight_acc_lim_theta", ">= 0",
          c.weight_acc_lim_theta, &e);
  Require(NonNegative(c.weight_kinematics_nh), "weight_kinematics_nh", ">= 0",
          c.weight_kinematics_nh, &e);
  Require(NonNegative(c.weight_kinematics_forward_drive), "weight_kinematics_forward_drive", ">= 0",
          c.weight_kinematics_forward_drive, &e);
  Require(NonNegative(c.weight_obstacle), "weight_obstacle", ">= 0", c.weight_obstacle, &e);
  Require(NonNegative(c.inflation_dist), "inflation_dist", ">= 0", c.inflation_dist, &e);
  Require(NonNegative(c.weight_inflation), "weight_inflation", ">= 0", c.weight_inflation, &e);
  Require(std::isfinite(c.weight_adapt_factor) && c.weight_adapt_factor >= 1.0 &&
              c.weight_adapt_factor <= 100.0,
          "weight_adapt_factor", "in [1, 100]", c.weight_adapt_factor, &e);
  Require(c.no_outer_iterations >= 1 && c.no_outer_iterations <= 100, "no_outer_iterations",
          "in [1, 100]", c.no_outer_iterations, &e);
  Require(c.no_inner_iterations >= 1 && c.no_inner_iterations <= 1000, "no_inner_iterations",
          "in [1, 1000]", c.no_inner_iterations, &e);
  Require(c.solver == "banded" || c.solver == "ceres", "solver", "banded or ceres", c.solver, &e);
  Require(!diff_drive || c.solver == "ceres", "solver",
          "ceres for robot_model diff_drive (the banded backend is holonomic only)", c.solver, &e);
  Require(c.max_number_classes >= 1 && c.max_number_classes <= 16, "max_number_classes",
          "in [1, 16]", c.max_number_classes, &e);
  Require(Positive(c.selection_cost_hysteresis), "selection_cost_hysteresis", "> 0",
          c.selection_cost_hysteresis, &e);
  Require(Positive(c.selection_prefer_initial_plan), "selection_prefer_initial_plan", "> 0",
          c.selection_prefer_initial_plan, &e);
  Require(NonNegative(c.selection_obst_cost_scale), "selection_obst_cost_scale", ">= 0",
          c.selection_obst_cost_scale, &e);
  Require(c.roadmap_graph_no_samples >= 0 && c.roadmap_graph_no_samples <= TebRoadmap::kMaxSamples,
          "roadmap_graph_no_samples", "in [0, 62]", c.roadmap_graph_no_samples, &e);
  Require(Positive(c.roadmap_graph_area_width), "roadmap_graph_area_width", "> 0",
          c.roadmap_graph_area_width, &e);
  Require(Positive(c.roadmap_graph_area_length_scale), "roadmap_graph_area_length_scale", "> 0",
          c.roadmap_graph_area_length_scale, &e);
  Require(std::isfinite(c.obstacle_heading_threshold) && c.obstacle_heading_threshold >= -1.0 &&
              c.obstacle_heading_threshold < 1.0,
          "obstacle_heading_threshold", "in [-1, 1)", c.obstacle_heading_threshold, &e);
  Require(std::isfinite(c.max_ratio_detours_duration_best_duration) &&
              c.max_ratio_detours_duration_best_duration >= 1.0,
          "max_ratio_detours_duration_best_duration", ">= 1",
          c.max_ratio_detours_duration_best_duration, &e);
  return e;
}

TebRobotModel RobotModelOf(const TebConfig& config) {
  return config.robot_model == "diff_drive" ? TebRobotModel::kDiffDrive : TebRobotModel::kHolonomic;
}

UnicycleCommand TebResult::UnicycleAt(double elapsed, const TebConfig& config) const {
  double t = 0.0;
  for (std::size_t i = 0; i < time_diffs.size() && i + 1 < yaws.size(); ++i) {
    t += time_diffs[i];
    if (elapsed < t && time_diffs[i] > 0.0) {
      const Eigen::Vector2d d = poses[i + 1] - poses[i];
      const double along = d.dot(Eigen::Vector2d(std::cos(yaws[i]), std::sin(yaws[i])));
      const double v = (along < 0.0 ? -1.0 : along > 0.0 ? 1.0 : 0.0) * d.norm() / time_diffs[i];
      const double w = WrapAngle(yaws[i + 1] - yaws[i]) / time_diffs[i];
      return {std::clamp(v, -config.max_vel_x_backwards, config.max_vel_x),
              std::clamp(w, -config.max_vel_theta, config.max_vel_theta)};
    }
  }
  return {};
}

Eigen::Vector2d TebResult::VelocityAt(double elapsed, double max_vel) const {
  double t = 0.0;
  for (std::size_t i = 0; i < time_diffs.size(); ++i) {
    t += time_diffs[i];
    if (elapsed < t && time_diffs[i] > 0.0) {
      return ClipBox((poses[i + 1] - poses[i]) / time_diffs[i], max_vel);
    }
  }
  return Eigen::Vector2d::Zero();
}

void TebPointGrid::Build(std::span<const Eigen::Vector2d> points, double cutoff) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector2d& q : points) {
    if (!q.allFinite()) continue;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if (!(lo.x() <= hi.x())) {  // no finite point
    nx_ = ny_ = 0;
    start_.assign(1, 0);
    index_.clear();
    return;
  }
  const double extent = (hi - lo).maxCoeff();
  cell_ = std::max({0.5 * cutoff, extent / kMaxCellsPerAxis, 1e-9});
  reach_ = cell_ >= cutoff ? 1 : 2;
  origin_ = lo;
  nx_ = std::min(kMaxCellsPerAxis, static_cast<int>((hi.x() - lo.x()) / cell_) + 1);
  ny_ = std::min(kMaxCellsPerAxis, static_cast<int>((hi.y() - lo.y()) / cell_) + 1);
  auto cell_of = [&](const Eigen::Vector2d& q) {
    const int cx = std::min(nx_ - 1, static_cast<int>((q.x() - origin_.x()) / cell_));
    const int cy = std::min(ny_ - 1, static_cast<int>((q.y() - origin_.y()) / cell_));
    return cy * nx_ + cx;
  };
  // Counting sort by cell: stable, so the indices stay ascending within each cell.
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  int count = 0;
  for (const Eigen::Vector2d& q : points) {
    if (!q.allFinite()) continue;
    ++start_[cell_of(q) + 1];
    ++count;
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  index_.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (!points[i].allFinite()) continue;
    index_[start_[cell_of(points[i])]++] = i;
  }
  for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

void TebPointGrid::Near(const Eigen::Vector2d& p, std::vector<int>* out) const {
  if (nx_ == 0 || !p.allFinite()) return;
  const double fx = std::floor((p.x() - origin_.x()) / cell_);
  const double fy = std::floor((p.y() - origin_.y()) / cell_);
  const double reach = reach_;
  if (fx < -reach || fy < -reach || fx > nx_ - 1 + reach || fy > ny_ - 1 + reach) return;
  const int cx = static_cast<int>(fx);
  const int cy = static_cast<int>(fy);
  for (int y = std::max(0, cy - reach_); y <= std::min(ny_ - 1, cy + reach_); ++y) {
    const int row = y * nx_;
    const int x0 = std::max(0, cx - reach_);
    const int x1 = std::min(nx_ - 1, cx + reach_);
    if (x0 > x1) continue;
    // The cells of one row are contiguous in index_.
    out->insert(out->end(), index_.begin() + start_[row + x0],
                index_.begin() + start_[row + x1 + 1]);
  }
}

void TebBand::SelectNearest(int i, const TebConfig& config,
                            const std::vector<Eigen::Vector2d>& scratch) {
  const int k = config.obstacles_per_pose;
  const double spacing2 = config.obstacle_spacing * config.obstacle_spacing;
  const Eigen::Vector2d p = poses[i];
  Eigen::Vector2d* chosen = obstacles.data() + static_cast<std::size_t>(i) * k;
  int count = 0;
  double previous = -1.0;
  while (count < k) {
    double best = std::numeric_limits<double>::infinity();
    int pick = -1;
    for (int c = 0; c < static_cast<int>(scratch.size()); ++c) {
      const Eigen::Vector2d& q = scratch[c];
      const double d2 = (q - p).squaredNorm();
      if (d2 < previous || d2 >= best) continue;
      bool crowded = false;
      for (int j = 0; j < count; ++j) {
        if ((chosen[j] - q).squaredNorm() < spacing2 || chosen[j] == q) {
          crowded = true;
          break;
        }
      }
      if (crowded) continue;
      best = d2;
      pick = c;
    }
    if (pick < 0) break;
    chosen[count++] = scratch[pick];
    previous = best;
  }
  obstacle_count[i] = count;
}

void TebBand::Associate(std::span<const Eigen::Vector2d> points, const TebConfig& config,
                        std::vector<Eigen::Vector2d>* scratch) {
  // Per pose: one pass collecting the points within the cutoff (squared distances), then the
  // nearest `k` of those at least obstacle_spacing apart, as SelectNearestPoints chooses them.
  const double cutoff2 = config.obstacle_cutoff_dist * config.obstacle_cutoff_dist;
  std::fill(obstacle_count.begin(), obstacle_count.end(), 0);
  if (config.obstacles_per_pose == 0) return;
  for (int i = 1; i + 1 < static_cast<int>(poses.size()); ++i) {
    const Eigen::Vector2d p = poses[i];
    scratch->clear();
    for (const Eigen::Vector2d& q : points) {
      if (!((q - p).squaredNorm() <= cutoff2)) continue;  // also skips non-finite points
      if (scratch->size() == scratch->capacity()) break;  // never grows
      scratch->push_back(q);
    }
    SelectNearest(i, config, *scratch);
  }
}

void TebBand::Associate(std::span<const Eigen::Vector2d> points, const TebPointGrid& grid,
                        const TebConfig& config, std::vector<int>* indices,
                        std::vector<std::pair<double, int>>* candidates) {
  // As the scan of every point above, with ties in distance broken by the point's index
  // explicitly rather than by the scan order, so the grid's cell order does not matter.
  const int k = config.obstacles_per_pose;
  const double cutoff2 = config.obstacle_cutoff_dist * config.obstacle_cutoff_dist;
  const double spacing2 = config.obstacle_spacing * config.obstacle_spacing;
  std::fill(obstacle_count.begin(), obstacle_count.end(), 0);
  if (k == 0) return;
  for (int i = 1; i + 1 < static_cast<int>(poses.size()); ++i) {
    const Eigen::Vector2d p = poses[i];
    indices->clear();
    grid.Near(p, indices);
    candidates->clear();
    // The nearest candidate (the first pick: nothing is chosen yet to crowd it) on the way.
    std::pair<double, int> nearest{std::numeric_limits<double>::infinity(), 0};
    for (const int c : *indices) {
      const double d2 = (points[c] - p).squaredNorm();
      if (!(d2 <= cutoff2)) continue;
      if (candidates->size() == candidates->capacity()) break;  // never grows
      candidates->emplace_back(d2, c);
      if (d2 < nearest.first || (d2 == nearest.first && c < nearest.second)) nearest = {d2, c};
    }
    Eigen::Vector2d* chosen = obstacles.data() + static_cast<std::size_t>(i) * k;
    int count = 0;
    std::pair<double, int> previous{-1.0, -1};
    while (count < k) {
      std::pair<double, int> best{std::numeric_limits<double>::infinity(), 0};
      if (count == 0) {
        best = nearest;
      } else {
        for (const std::pair<double, int>& c : *candidates) {
          // (d², index) lexicographically above `previous` and below `best`; the distances alone
          // settle almost every comparison.
          if (c.first < previous.first || c.first > best.first) continue;
          if (c.first == previous.first && c.second <= previous.second) continue;
          if (c.first == best.first && c.second >= best.second) continue;
          const Eigen::Vector2d& q = points[c.second];
          bool crowded = false;
          for (int j = 0; j < count; ++j) {
            if ((chosen[j] - q).squaredNorm() < spacing2 || chosen[j] == q) {
              crowded = true;
              break;
            }
          }
          if (!crowded) best = c;
        }
      }
      if (!(best.first < std::numeric_limits<double>::infinity())) break;
      chosen[count++] = points[best.second];
      previous = best;
    }
    obstacle_count[i] = count;
  }
}

namespace {

std::unique_ptr<TebSolver::Backend> MakeBackend(const TebConfig& config, TebBand* band) {
  if (RobotModelOf(config) == TebRobotModel::kDiffDrive) {
    return MakeDiffDriveTebBackend(config, band);
  }
  return config.solver == "ceres" ? MakeCeresTebBackend(config, band)
                                  : MakeBandedTebBackend(config, band);
}

}  // namespace

TebSolver::TebSolver(const TebConfig& config, TebBand* band)
    : backend_(MakeBackend(config, band)) {}
TebSolver::~TebSolver() = default;

TebPlanner::TebPlanner(const TebConfig& config)
    : config_(Validated(config)),
      model_(RobotModelOf(config_)),
      roadmap_(std::make_unique<TebRoadmap>(config_)),
      grid_(std::make_unique<TebPointGrid>()) {
  const int slots = config_.max_number_classes + 1;  // one scratch slot for a candidate
  for (int i = 0; i < slots; ++i) {
    bands_.push_back(std::make_unique<TebBand>(config_));
    solvers_.push_back(std::make_unique<TebSolver>(config_, bands_.back().get()));
  }
  costs_.assign(static_cast<std::size_t>(slots), 0.0);
  optimised_.assign(static_cast<std::size_t>(slots), false);
  clusters_.reserve(static_cast<std::size_t>(kTebMaxClusters));
  polyline_.reserve(1024);
  scratch_.reserve(kMaxAssociationCandidates);
  indices_.reserve(kMaxAssociationCandidates);
  candidates_.reserve(kMaxAssociationCandidates);
  const auto n = static_cast<std::size_t>(config_.max_samples);
  result_.poses.reserve(n);
  result_.time_diffs.reserve(n);
  result_.yaws.reserve(n);
  Reset();
}

TebPlanner::~TebPlanner() = default;

void TebPlanner::Reset() noexcept {
  for (auto& b : bands_) b->active = false;
  selected_ = -1;
  path_segment_ = 0;
  roadmap_->Reset();
}

bool TebPlanner::InputsAreValid(const TebInputs& in) const {
  if (!in.p.allFinite() || !in.v.allFinite() || in.path.empty()) return false;
  if (model_ == TebRobotModel::kDiffDrive && !(std::isfinite(in.yaw) && std::isfinite(in.yaw_rate)))
    return false;
  return std::all_of(in.path.begin(), in.path.end(),
                     [](const Eigen::Vector2d& q) { return q.allFinite(); });
}

int TebPlanner::FreeSlot() const {
  for (int i = 0; i < static_cast<int>(bands_.size()); ++i) {
    if (!bands_[i]->active) return i;
  }
  return -1;
}

void TebPlanner::Sign(int slot) {
  TebBand& b = *bands_[slot];
  b.signature_size = static_cast<int>(clusters_.size());
  WindingAngles(b.poses, clusters_, b.signature);
}

bool TebPlanner::ClassTaken(int slot) const {
  const TebBand& b = *bands_[slot];
  for (int i = 0; i < static_cast<int>(bands_.size()); ++i) {
    const TebBand& o = *bands_[i];
    if (i == slot || !o.active) continue;
    if (SameClass(b.signature, o.signature, b.signature_size)) return true;
  }
  return false;
}

const TebResult& TebPlanner::Plan(const TebInputs& in) noexcept {
  result_.iterations = 0;
  result_.reinitialised = false;
  result_.objective = 0.0;
  result_.classes = 0;
  result_.switched = false;
  if (!InputsAreValid(in)) {
    Reset();
    FillFallback(in, SolveStatus::kInvalidInput);
    return result_;
  }
  const double s_robot = ProjectOntoPath(in.path, in.p, &path_segment_);
  const double length = PathLength(in.path);
  const double s_goal = std::min(s_robot + config_.max_global_plan_lookahead_dist, length);
  const Eigen::Vector2d goal = PointAtArcLength(in.path, s_goal);
  const bool final_goal = s_goal >= length - 1e-9;
  const Eigen::Vector2d v_start = ClipBox(in.v, config_.max_vel_x);
  const bool diff_drive = model_ == TebRobotModel::kDiffDrive;
  Eigen::Vector2d vw_start = Eigen::Vector2d::Zero();
  if (diff_drive) {
    const double forward = in.v.dot(Eigen::Vector2d(std::cos(in.yaw), std::sin(in.yaw)));
    vw_start = {std::clamp(forward, -config_.max_vel_x_backwards, config_.max_vel_x),
                std::clamp(in.yaw_rate, -config_.max_vel_theta, config_.max_vel_theta)};
    start_yaw_ = WrapAngle(in.yaw);
    // The local goal's heading: the path's direction there (teb_local_planner's
    // global_plan_overwrite_orientation), toward the goal from the robot on a short path.
    const Eigen::Vector2d before = PointAtArcLength(in.path, std::max(s_goal - 0.5, 0.0));
    const Eigen::Vector2d along = (goal - before).norm() > 1e-6 ? goal - before : goal - in.p;
    goal_yaw_ = along.norm() > 1e-9 ? std::atan2(along.y(), along.x()) : start_yaw_;
  }

  if ((goal - in.p).norm() < kArrived) {
    for (auto& b : bands_) b->active = false;
    selected_ = -1;
    result_.status = SolveStatus::kSolved;
    result_.poses.assign({in.p, goal});
    result_.time_diffs.assign({config_.dt_ref});
    if (diff_drive) result_.yaws.assign({start_yaw_, start_yaw_});
    return result_;
  }
  const int slots = static_cast<int>(bands_.size());
  const bool any =
      std::any_of(bands_.begin(), bands_.end(), [](const auto& b) { return b->active; });
  if (!any || (goal - goal_).norm() > config_.force_reinit_new_goal_dist) {
    for (auto& b : bands_) b->active = false;
    selected_ = -1;
    result_.reinitialised = true;
  }
  goal_ = goal;
  std::fill(optimised_.begin(), optimised_.end(), false);
  if (config_.obstacles_per_pose > 0) grid_->Build(in.obstacles, config_.obstacle_cutoff_dist);
  for (int i = 0; i < slots; ++i) {
    if (!bands_[i]->active) continue;
    UpdateBand(i, in, goal);
    bands_[i]->final_goal = final_goal;
    bands_[i]->v_start = v_start;
    bands_[i]->vw_start = vw_start;
  }
  auto prepare = [&](int slot) {
    TebBand& b = *bands_[slot];
    b.active = true;
    b.initial_plan = false;
    b.final_goal = final_goal;
    b.v_start = v_start;
    b.vw_start = vw_start;
  };

  if (config_.enable_homotopy_class_planning) {
    ClusterObstacles(in.obstacles, 2.0 * config_.robot_radius, in.p, goal,
                     config_.roadmap_graph_area_width, kTebMaxClusters, &clusters_);
    // Re-sign the kept bands; of two in one class keep the one followed, else the first.
    for (int i = 0; i < slots; ++i) {
      if (bands_[i]->active) Sign(i);
    }
    for (int i = 0; i < slots; ++i) {
      if (bands_[i]->active && i != selected_ && ClassTaken(i)) bands_[i]->active = false;
    }
    int count = static_cast<int>(
        std::count_if(bands_.begin(), bands_.end(), [](const auto& b) { return b->active; }));
    // The band along the global path, if its class is new.
    if (count < config_.max_number_classes) {
      const int slot = FreeSlot();
      InitBandAlongPath(slot, in, s_robot, s_goal);
      prepare(slot);
      bands_[slot]->initial_plan = true;
      // Its class once optimised: the global path may run through an obstacle the scan sees
      // and the band leaves it on either side.
      Optimise(slot, in);
      Sign(slot);
      if (ClassTaken(slot)) {
        bands_[slot]->active = false;
      } else {
        ++count;
      }
    }
    // Candidates from the roadmap, one per new class.
    if (count < config_.max_number_classes) {
      roadmap_->Build(in.p, goal, in.obstacles);
      roadmap_->Search([&](std::span<const Eigen::Vector2d> path) {
        // The class of the straight-line path is that of the band subdivided from it.
        const int slot = FreeSlot();
        TebBand& b = *bands_[slot];
        b.signature_size = static_cast<int>(clusters_.size());
        WindingAngles(path, clusters_, b.signature);
        if (ClassTaken(slot)) return true;
        polyline_.assign(path.begin(), path.end());
        InitBandAlongPolyline(slot);
        prepare(slot);
        optimised_[slot] = false;
        ++count;
        return count < config_.max_number_classes;
      });
    }
  } else if (!bands_[0]->active) {
    InitBandAlongPath(0, in, s_robot, s_goal);
    prepare(0);
    bands_[0]->initial_plan = true;
  }

  // Optimise every band not yet optimised in this call.
  for (int i = 0; i < slots; ++i) {
    if (bands_[i]->active && !optimised_[i]) Optimise(i, in);
  }
  // Optimisation may carry a band into another's class: keep one per class, the one followed
  // or else the cheaper.
  if (config_.enable_homotopy_class_planning) {
    for (int i = 0; i < slots; ++i) {
      if (bands_[i]->active) Sign(i);
    }
    for (int i = 0; i < slots; ++i) {
      for (int j = i + 1; j < slots && bands_[i]->active; ++j) {
        TebBand& a = *bands_[i];
        TebBand& c = *bands_[j];
        if (!c.active || !SameClass(a.signature, c.signature, a.signature_size)) continue;
        const bool keep_a = i == selected_ || (j != selected_ && a.cost <= c.cost);
        (keep_a ? c : a).active = false;
      }
    }
  }

  // Drop detours, then select the cheapest with hysteresis.
  double best_duration = std::numeric_limits<double>::infinity();
  for (const auto& b : bands_) {
    if (b->active) best_duration = std::min(best_duration, b->Duration());
  }
  int best = -1;
  for (int i = 0; i < slots; ++i) {
    TebBand& b = *bands_[i];
    if (!b.active) continue;
    if (b.Duration() > config_.max_ratio_detours_duration_best_duration * best_duration) {
      b.active = false;
      continue;
    }
    ++result_.classes;
    // The solver's cost, obstacle terms × selection_obst_cost_scale.
    double cost = b.cost + (config_.selection_obst_cost_scale - 1.0) * b.obstacle_cost;
    if (config_.selection_alternative_time_cost) {
      double time2 = 0.0, path2 = 0.0, band_length = 0.0;
      for (int k = 0; k < b.segments(); ++k) {
        time2 += b.time_diffs[k] * b.time_diffs[k];
        path2 += (b.poses[k + 1] - b.poses[k]).squaredNorm();
        band_length += (b.poses[k + 1] - b.poses[k]).norm();
      }
      cost += config_.weight_optimaltime * (b.Duration() - time2) +
              config_.weight_shortest_path * (band_length - path2);
    }
    if (i == selected_) cost *= config_.selection_cost_hysteresis;
    if (b.initial_plan) cost *= config_.selection_prefer_initial_plan;
    costs_[i] = cost;
    if (best < 0 || cost < costs_[best]) best = i;
  }
  if (best < 0) {
    selected_ = -1;
    FillFallback(in, SolveStatus::kFailed);
    return result_;
  }
  result_.switched = selected_ >= 0 && best != selected_;
  selected_ = best;
  const TebBand& b = *bands_[best];
  result_.status = b.status;
  result_.objective = b.cost;
  result_.poses.assign(b.poses.begin(), b.poses.end());
  result_.time_diffs.assign(b.time_diffs.begin(), b.time_diffs.end());
  result_.yaws.assign(b.yaws.begin(), b.yaws.end());
  return result_;
}

void TebPlanner::Optimise(int slot, const TebInputs& in) {
  TebBand& b = *bands_[slot];
  b.status = SolveStatus::kSolved;
  b.iterations = 0;
  b.obstacle_weight_scale = 1.0;
  for (int outer = 0; outer < config_.no_outer_iterations; ++outer) {
    if (outer > 0) b.obstacle_weight_scale *= config_.weight_adapt_factor;
    ResizeBand(slot);
    b.Associate(in.obstacles, *grid_, config_, &indices_, &candidates_);
    const TebSolveOutcome outcome = solvers_[slot]->Solve();
    b.iterations += outcome.iterations;
    // Like g2o's fixed iteration count in the original, a used-up inner budget still leaves
    // a usable band.
    if (outcome.status != SolveStatus::kSolved) b.status = outcome.status;
    if (!TebBandUsable(b.status)) break;
  }
  result_.iterations += b.iterations;
  optimised_[slot] = true;
  if (!TebBandUsable(b.status)) b.active = false;  // dropped; rebuilt if still wanted
}

void TebPlanner::InitBandAlongPath(int slot, const TebInputs& in, double s_robot, double s_goal) {
  // The robot, the path's corner points strictly between its projection and the goal, the goal.
  polyline_.clear();
  polyline_.push_back(in.p);
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < in.path.size(); ++i) {
    s += (in.path[i + 1] - in.path[i]).norm();
    if (s > s_robot + 1e-6 && s < s_goal - 1e-6) polyline_.push_back(in.path[i + 1]);
  }
  polyline_.push_back(PointAtArcLength(in.path, s_goal));
  InitBandAlongPolyline(slot);
}

void TebPlanner::InitBandAlongPolyline(int slot) {
  TebBand& b = *bands_[slot];
  // Straight pieces subdivided so that each takes about dt_ref at full speed (at most
  // max_samples poses).
  const double step_ref = config_.max_vel_x * config_.dt_ref;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < polyline_.size(); ++i) {
    total += (polyline_[i + 1] - polyline_[i]).norm();
  }
  const int corners = static_cast<int>(polyline_.size()) - 2;
  const double step = std::max(step_ref, total / std::max(1, config_.max_samples - 2 - corners));
  b.poses.clear();
  b.time_diffs.clear();
  b.poses.push_back(polyline_.front());
  for (std::size_t i = 1; i < polyline_.size(); ++i) {
    const Eigen::Vector2d from = b.poses.back();
    const Eigen::Vector2d target = polyline_[i];
    const double d = (target - from).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(d / step)));
    const bool last = i + 1 == polyline_.size();
    for (int k = 1; k <= pieces; ++k) {
      const bool end = last && k == pieces;
      if (!end && static_cast<int>(b.poses.size()) >= config_.max_samples - 1) continue;
      b.poses.push_back(from + (static_cast<double>(k) / pieces) * (target - from));
    }
  }
  while (static_cast<int>(b.poses.size()) < config_.min_samples) {
    b.poses.insert(b.poses.end() - 1, 0.5 * (b.poses[b.poses.size() - 2] + b.poses.back()));
  }
  if (model_ == TebRobotModel::kDiffDrive) {
    InitHeadings(slot);
    return;
  }
  for (std::size_t i = 0; i + 1 < b.poses.size(); ++i) {
    const double d = (b.poses[i + 1] - b.poses[i]).cwiseAbs().maxCoeff();
    b.time_diffs.push_back(std::max(d / config_.max_vel_x, TebBand::kMinTimeDiff * 2.0));
  }
}

namespace {

/// teb_local_planner's initial interval of a diff-drive segment: the longer of driving it at
/// max_vel_x and turning it at max_vel_theta.
double DiffDriveInterval(const TebConfig& config, const Eigen::Vector2d& p1,
                         const Eigen::Vector2d& p2, double yaw1, double yaw2) {
  return std::max((p2 - p1).norm() / config.max_vel_x,
                  std::fabs(WrapAngle(yaw2 - yaw1)) / config.max_vel_theta);
}

}  // namespace

void TebPlanner::InitHeadings(int slot) {
  TebBand& b = *bands_[slot];
  const int n = static_cast<int>(b.poses.size()) - 1;
  b.yaws.clear();
  b.yaws.push_back(start_yaw_);
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector2d d = b.poses[i + 1] - b.poses[i];
    b.yaws.push_back(std::atan2(d.y(), d.x()));
  }
  b.yaws.push_back(goal_yaw_);
  b.time_diffs.clear();
  for (int i = 0; i < n; ++i) {
    b.time_diffs.push_back(
        std::max(DiffDriveInterval(config_, b.poses[i], b.poses[i + 1], b.yaws[i], b.yaws[i + 1]),
                 TebBand::kMinTimeDiff * 2.0));
  }
}

void TebPlanner::UpdateBand(int slot, const TebInputs& in, const Eigen::Vector2d& goal) {
  TebBand& b = *bands_[slot];
  // Drop the poses the robot has passed: those before the pose nearest to it.
  int nearest = 0;
  double best = (b.poses[0] - in.p).norm();
  const int look = std::min(kPruneLookahead, static_cast<int>(b.poses.size()) - 2);
  for (int i = 1; i <= look; ++i) {
    const double d = (b.poses[i] - in.p).norm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  const int removable = static_cast<int>(b.poses.size()) - config_.min_samples;
  nearest = std::min(nearest, std::max(removable, 0));
  if (nearest > 0) {
    b.poses.erase(b.poses.begin(), b.poses.begin() + nearest);
    b.time_diffs.erase(b.time_diffs.begin(), b.time_diffs.begin() + nearest);
  }
  b.poses.front() = in.p;
  b.poses.back() = goal;
  if (model_ == TebRobotModel::kDiffDrive) {
    if (nearest > 0) b.yaws.erase(b.yaws.begin(), b.yaws.begin() + nearest);
    b.yaws.front() = start_yaw_;
    b.yaws.back() = goal_yaw_;
    for (const int i : {0, b.segments() - 1}) {
      b.time_diffs[i] = std::max(
          b.time_diffs[i],
          DiffDriveInterval(config_, b.poses[i], b.poses[i + 1], b.yaws[i], b.yaws[i + 1]));
    }
    return;
  }
  // The new first and last pieces may violate the speed limit: stretch their intervals.
  for (const int i : {0, b.segments() - 1}) {
    const double d = (b.poses[i + 1] - b.poses[i]).cwiseAbs().maxCoeff();
    b.time_diffs[i] = std::max(b.time_diffs[i], d / config_.max_vel_x);
  }
}

void TebPlanner::ResizeBand(int slot) {
  TebBand& b = *bands_[slot];
  const bool headings = model_ == TebRobotModel::kDiffDrive;
  const double upper = config_.dt_ref + config_.dt_hysteresis;
  const double lower = config_.dt_ref - config_.dt_hysteresis;
  for (int pass = 0; pass < kResizePasses; ++pass) {
    bool modified = false;
    for (int i = 0; i < b.segments(); ++i) {
      const int poses = static_cast<int>(b.poses.size());
      if (b.time_diffs[i] > upper && poses < config_.max_samples) {
        const double half = 0.5 * b.time_diffs[i];
        b.poses.insert(b.poses.begin() + i + 1, 0.5 * (b.poses[i] + b.poses[i + 1]));
        if (headings) {
          const double mid = WrapAngle(b.yaws[i] + 0.5 * WrapAngle(b.yaws[i + 1] - b.yaws[i]));
          b.yaws.insert(b.yaws.begin() + i + 1, mid);
        }
        b.time_diffs[i] = half;
        b.time_diffs.insert(b.time_diffs.begin() + i + 1, half);
        ++i;  // the second half is not split again in this pass
        modified = true;
      } else if (b.time_diffs[i] < lower && poses > config_.min_samples) {
        if (i + 1 < b.segments()) {  // merge with the next interval: drop pose i + 1
          b.time_diffs[i] += b.time_diffs[i + 1];
          b.time_diffs.erase(b.time_diffs.begin() + i + 1);
          b.poses.erase(b.poses.begin() + i + 1);
          if (headings) b.yaws.erase(b.yaws.begin() + i + 1);
        } else if (i > 0) {  // the last interval: drop pose i, keep the goal
          b.time_diffs[i - 1] += b.time_diffs[i];
          b.time_diffs.erase(b.time_diffs.begin() + i);
          b.poses.erase(b.poses.begin() + i);
          if (headings) b.yaws.erase(b.yaws.begin() + i);
        }
        modified = true;
      }
    }
    if (!modified) break;
  }
}

void TebPlanner::FillFallback(const TebInputs& in, SolveStatus status) {
  result_.status = status;
  result_.yaws.clear();
  if (model_ == TebRobotModel::kDiffDrive) {
    FillDiffDriveFallback(in);
    return;
  }
  const Eigen::Vector2d p0 = in.p.allFinite() ? in.p : Eigen::Vector2d::Zero();
  const Eigen::Vector2d v0 =
      in.v.allFinite() ? ClipBox(in.v, config_.max_vel_x) : Eigen::Vector2d::Zero();
  // Brake along the current velocity at acc_lim_x in steps of dt_ref.
  const double speed = v0.norm();
  result_.poses.clear();
  result_.time_diffs.clear();
  result_.poses.push_back(p0);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(speed / (config_.acc_lim_x * config_.dt_ref))));
  for (int k = 1; k <= steps && k < config_.max_samples; ++k) {
    const double braked = std::max(0.0, speed - config_.acc_lim_x * config_.dt_ref * k);
    const Eigen::Vector2d v =
        speed > 0.0 ? Eigen::Vector2d(v0 * (braked / speed)) : Eigen::Vector2d::Zero();
    result_.poses.push_back(result_.poses.back() + config_.dt_ref * v);
    result_.time_diffs.push_back(config_.dt_ref);
  }
}

void TebPlanner::FillDiffDriveFallback(const TebInputs& in) {
  // Brake along the heading at acc_lim_x in steps of dt_ref, not turning.
  const Eigen::Vector2d p0 = in.p.allFinite() ? in.p : Eigen::Vector2d::Zero();
  const double yaw = std::isfinite(in.yaw) ? WrapAngle(in.yaw) : 0.0;
  const Eigen::Vector2d h(std::cos(yaw), std::sin(yaw));
  const double forward =
      in.v.allFinite() ? std::clamp(in.v.dot(h), -config_.max_vel_x_backwards, config_.max_vel_x)
                       : 0.0;
  const double speed = std::fabs(forward);
  result_.poses.clear();
  result_.time_diffs.clear();
  result_.poses.push_back(p0);
  result_.yaws.push_back(yaw);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(speed / (config_.acc_lim_x * config_.dt_ref))));
  for (int k = 1; k <= steps && k < config_.max_samples; ++k) {
    const double braked = std::max(0.0, speed - config_.acc_lim_x * config_.dt_ref * k);
    const double v = forward < 0.0 ? -braked : braked;
    result_.poses.push_back(result_.poses.back() + config_.dt_ref * v * h);
    result_.yaws.push_back(yaw);
    result_.time_diffs.push_back(config_.dt_ref);
  }
}

}  // namespace dgap::baselines
