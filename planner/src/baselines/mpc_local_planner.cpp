// SPDX-License-Identifier: MIT
#include "dgap/baselines/mpc_local_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "../require_field.hpp"
#include "dgap/angles.hpp"
#include "dgap/baselines/local_geometry.hpp"
#include "dgap/mpc/active_set_qp.hpp"
#include "dgap/mpc/condensable_qp.hpp"
#include "dgap/mpc/ipopt_qp_backend.hpp"

namespace dgap::baselines {
namespace {

using detail::Require;

constexpr auto Positive = detail::PositiveFinite;
constexpr auto NonNegative = detail::NonNegativeFinite;

Eigen::Vector2d ClipBox(const Eigen::Vector2d& v, double limit) {
  return v.cwiseMax(-limit).cwiseMin(limit);
}

// Inactive obstacle rows: zero coefficients and the trivially true 0 ≥ −1.
constexpr double kInactiveLower = -1.0;
// An infinite bound for the QP solvers.
constexpr double kInfinity = mpc::kQpInfinity;

const Eigen::Vector2d kNoPoint(std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::quiet_NaN());

// Slot of each selected point (−1: none), so that a slot keeps last call's point or its
// nearest successor: repeatedly the closest (slot, point) pair within `radius`, then the
// remaining points into the remaining slots in distance order. With `radius` half the
// spacing of the selected points, a previous point has at most one candidate.
void AssignSlots(std::span<const Eigen::Vector2d> previous,
                 std::span<const Eigen::Vector2d> selected, double radius,
                 std::array<int, 32>* point_of_slot) {
  const int k = static_cast<int>(previous.size());
  const int m = static_cast<int>(selected.size());
  std::array<bool, 32> taken{};
  point_of_slot->fill(-1);
  const double radius2 = radius * radius;
  while (true) {
    double best = radius2;
    int best_slot = -1, best_point = -1;
    for (int j = 0; j < k; ++j) {
      if ((*point_of_slot)[j] >= 0 || !previous[j].allFinite()) continue;
      for (int i = 0; i < m; ++i) {
        if (taken[i]) continue;
        const double d2 = (selected[i] - previous[j]).squaredNorm();
        if (d2 <= best) {
          best = d2;
          best_slot = j;
          best_point = i;
        }
      }
    }
    if (best_slot < 0) break;
    (*point_of_slot)[best_slot] = best_point;
    taken[best_point] = true;
  }
  int slot = 0;
  for (int i = 0; i < m; ++i) {
    if (taken[i]) continue;
    while ((*point_of_slot)[slot] >= 0) ++slot;
    (*point_of_slot)[slot] = i;
  }
}

}  // namespace

Violations Validate(const MpcLocalConfig& c) {
  Violations e;
  Require(c.robot_model == "holonomic" || c.robot_model == "diff_drive", "robot_model",
          "holonomic or diff_drive", c.robot_model, &e);
  Require(c.grid_size_ref >= 1 && c.grid_size_ref <= 100, "grid_size_ref", "in [1, 100]",
          c.grid_size_ref, &e);
  Require(Positive(c.dt_ref), "dt_ref", "> 0", c.dt_ref, &e);
  Require(Positive(c.max_vel_x), "max_vel_x", "> 0", c.max_vel_x, &e);
  Require(Positive(c.acc_lim_x), "acc_lim_x", "> 0", c.acc_lim_x, &e);
  Require(NonNegative(c.max_vel_x_backwards), "max_vel_x_backwards", ">= 0", c.max_vel_x_backwards,
          &e);
  Require(Positive(c.max_vel_theta), "max_vel_theta", "> 0", c.max_vel_theta, &e);
  Require(Positive(c.acc_lim_theta), "acc_lim_theta", "> 0", c.acc_lim_theta, &e);
  Require(NonNegative(c.robot_radius), "robot_radius", ">= 0", c.robot_radius, &e);
  Require(NonNegative(c.min_obstacle_dist), "min_obstacle_dist", ">= 0", c.min_obstacle_dist, &e);
  Require(NonNegative(c.obstacle_cutoff_dist), "obstacle_cutoff_dist", ">= 0",
          c.obstacle_cutoff_dist, &e);
  Require(c.obstacles_per_stage >= 0 && c.obstacles_per_stage <= 32, "obstacles_per_stage",
          "in [0, 32]", c.obstacles_per_stage, &e);
  Require(NonNegative(c.obstacle_spacing), "obstacle_spacing", ">= 0", c.obstacle_spacing, &e);
  Require(NonNegative(c.recovery_speed), "recovery_speed", ">= 0", c.recovery_speed, &e);
  Require(Positive(c.reference_speed), "reference_speed", "> 0", c.reference_speed, &e);
  Require(NonNegative(c.weight_position), "weight_position", ">= 0", c.weight_position, &e);
  Require(NonNegative(c.weight_terminal), "weight_terminal", ">= 0", c.weight_terminal, &e);
  // R > 0 keeps the QP strictly convex in the controls: a unique solution.
  Require(Positive(c.weight_velocity), "weight_velocity", "> 0", c.weight_velocity, &e);
  Require(NonNegative(c.weight_yaw), "weight_yaw", ">= 0", c.weight_yaw, &e);
  Require(NonNegative(c.weight_terminal_yaw), "weight_terminal_yaw", ">= 0", c.weight_terminal_yaw,
          &e);
  Require(Positive(c.weight_yaw_rate), "weight_yaw_rate", "> 0", c.weight_yaw_rate, &e);
  Require(Positive(c.tol), "tol", "> 0", c.tol, &e);
  Require(c.max_iter >= 0, "max_iter", ">= 0", c.max_iter, &e);
  Require(Positive(c.max_cpu_time), "max_cpu_time", "> 0", c.max_cpu_time, &e);
  Require(c.active_set_changes >= 0 && c.active_set_changes <= 10000, "active_set_changes",
          "in [0, 10000]", c.active_set_changes, &e);
  return e;
}

MpcRobotModel RobotModelOf(const MpcLocalConfig& config) {
  return config.robot_model == "diff_drive" ? MpcRobotModel::kDiffDrive : MpcRobotModel::kHolonomic;
}

UnicycleCommand MpcLocalResult::UnicycleAt(double elapsed, double dt_ref) const {
  if (commands.empty()) return {};
  const int last = static_cast<int>(commands.size()) - 1;
  const int k = std::clamp(static_cast<int>(std::floor(std::max(elapsed, 0.0) / dt_ref)), 0, last);
  return commands[static_cast<std::size_t>(k)];
}

Eigen::Vector2d MpcLocalResult::VelocityAt(double elapsed, double dt_ref) const {
  if (velocities.empty()) return Eigen::Vector2d::Zero();
  const int last = static_cast<int>(velocities.size()) - 1;
  const int k = std::clamp(static_cast<int>(std::floor(std::max(elapsed, 0.0) / dt_ref)), 0, last);
  return velocities[static_cast<std::size_t>(k)];
}

/// The QP in solver-neutral sparse form, read by both solvers through Condensable():
///   min ½ zᵀ diag(h) z + cᵀz + c0   s.t.  g_L ≤ J z ≤ g_U,  z_L ≤ z ≤ z_U
struct MpcLocalQp {
  int num_variables{0};
  int num_inputs{0};  ///< the inputs come first, then the states
  int num_constraints{0};
  std::vector<double> hess_diag;  ///< h, size num_variables
  std::vector<int> hess_index;    ///< 0, 1, …, num_variables − 1 (the diagonal's structure)
  std::vector<double> linear;     ///< c
  double constant{0.0};           ///< c0
  std::vector<int> jac_rows, jac_cols;
  std::vector<double> jac_values;
  std::vector<double> z_lower, z_upper, g_lower, g_upper;

  /// Sizes every array for the layout: zero Hessian and cost, free bounds, rows fixed at 0.
  MpcLocalQp(int variables, int inputs, int constraints)
      : num_variables(variables), num_inputs(inputs), num_constraints(constraints) {
    const auto nv = static_cast<std::size_t>(variables);
    const auto nc = static_cast<std::size_t>(constraints);
    hess_diag.assign(nv, 0.0);
    hess_index.resize(nv);
    std::iota(hess_index.begin(), hess_index.end(), 0);
    linear.assign(nv, 0.0);
    z_lower.assign(nv, -kInfinity);
    z_upper.assign(nv, kInfinity);
    g_lower.assign(nc, 0.0);
    g_upper.assign(nc, 0.0);
  }

  /// Appends the Jacobian entry (row, col) = value; its index in jac_values.
  int Add(int row, int col, double value) {
    jac_rows.push_back(row);
    jac_cols.push_back(col);
    jac_values.push_back(value);
    return static_cast<int>(jac_values.size()) - 1;
  }

  /// Inputs first (holonomic v_0..v_{N−1}), states after them, dynamics rows first.
  mpc::CondensableQp Condensable() const {
    return {.num_inputs = num_inputs,
            .num_states = num_variables - num_inputs,
            .num_constraints = num_constraints,
            .hess_diag = hess_diag,
            .hess_index = hess_index,
            .linear = linear,
            .constant = &constant,
            .jac_rows = jac_rows,
            .jac_cols = jac_cols,
            .jac_values = jac_values,
            .z_lower = z_lower,
            .z_upper = z_upper,
            .g_lower = g_lower,
            .g_upper = g_upper};
  }
};

/// Variable layout z = [v_0 .. v_{N−1}, p_1 .. p_N]; rows: 2N dynamics, 2N acceleration,
/// K·N obstacle half-planes (stage k = 1..N, slot j).
struct MpcLocalPlanner::Problem {
  int n{0};  ///< stages N
  int k{0};  ///< obstacle slots per stage
  MpcLocalQp qp;
  mpc::QpPoint start, solution;
  std::vector<int> obstacle_nz;  ///< first Jacobian entry of each obstacle row
  /// The exact solver on this QP's arrays (constructed once they have their final size).
  std::optional<mpc::ActiveSetQp> active_set;

  int V(int stage) const { return 2 * stage; }
  int P(int stage) const { return 2 * n + 2 * (stage - 1); }
  int DynamicsRow(int stage) const { return 2 * stage; }
  int AccelRow(int stage) const { return 2 * n + 2 * stage; }
  int ObstacleRow(int stage, int slot) const { return 4 * n + (stage - 1) * k + slot; }

  int Add(int row, int col, double value) { return qp.Add(row, col, value); }

  Problem(const MpcLocalConfig& c)
      : n(c.grid_size_ref), k(c.obstacles_per_stage), qp(4 * n, 2 * n, 4 * n + k * n) {
    for (int s = 0; s < n; ++s) {
      for (int a = 0; a < 2; ++a) {
        qp.z_lower[V(s) + a] = -c.max_vel_x;
        qp.z_upper[V(s) + a] = c.max_vel_x;
        qp.hess_diag[V(s) + a] = 2.0 * c.weight_velocity;
        const double w = s + 1 == n ? c.weight_terminal : c.weight_position;
        qp.hess_diag[P(s + 1) + a] = 2.0 * w;
      }
    }
    // Dynamics p_{s+1} − p_s − dt·v_s = 0 (p_0 is data, moved into the bounds).
    for (int s = 0; s < n; ++s) {
      for (int a = 0; a < 2; ++a) {
        Add(DynamicsRow(s) + a, P(s + 1) + a, 1.0);
        if (s > 0) Add(DynamicsRow(s) + a, P(s) + a, -1.0);
        Add(DynamicsRow(s) + a, V(s) + a, -c.dt_ref);
      }
    }
    // Acceleration v_s − v_{s−1} ∈ ±acc_lim·dt (v_{−1} is the measured velocity).
    const double dv = c.acc_lim_x * c.dt_ref;
    for (int s = 0; s < n; ++s) {
      for (int a = 0; a < 2; ++a) {
        Add(AccelRow(s) + a, V(s) + a, 1.0);
        if (s > 0) Add(AccelRow(s) + a, V(s - 1) + a, -1.0);
        qp.g_lower[AccelRow(s) + a] = -dv;
        qp.g_upper[AccelRow(s) + a] = dv;
      }
    }
    for (int s = 1; s <= n; ++s) {
      for (int j = 0; j < k; ++j) {
        obstacle_nz.push_back(static_cast<int>(qp.jac_values.size()));
        Add(ObstacleRow(s, j), P(s), 0.0);
        Add(ObstacleRow(s, j), P(s) + 1, 0.0);
        qp.g_lower[ObstacleRow(s, j)] = kInactiveLower;
        qp.g_upper[ObstacleRow(s, j)] = kInfinity;
      }
    }
    start.Resize(qp.num_variables, qp.num_constraints);
    solution.Resize(qp.num_variables, qp.num_constraints);
    active_set.emplace(qp.Condensable(), c.active_set_changes,
                       mpc::WorkingSetFactor::kGivensUpdate);
  }
};

/// diff_drive: z = [u_0 .. u_{N−1}, x_1 .. x_N] with u_k = (v_k, ω_k), x_k = (x, y, θ); rows:
/// 3N dynamics (linearised, step k → x_{k+1}), 2N acceleration, K·N obstacle half-planes.
struct MpcLocalPlanner::UnicycleProblem {
  int n{0};  ///< stages N
  int k{0};  ///< obstacle slots per stage
  MpcLocalQp qp;
  mpc::QpPoint start, solution;
  std::vector<int> obstacle_nz;  ///< first Jacobian entry of each obstacle row
  /// Per step k ≥ 1: the Jacobian entries of ∂(x, y rows)/∂θ_k and ∂/∂v_k (x row, y row).
  std::vector<int> theta_nz, v_nz;
  int v0_nz[2]{};                            ///< the entries of ∂(x, y rows of step 0)/∂v_0
  std::vector<double> nominal_v, nominal_w;  ///< ū_k
  std::vector<Eigen::Vector3d> nominal;      ///< x̄_0 .. x̄_N
  std::vector<double> reference_yaw;         ///< θ_1^ref .. θ_N^ref
  std::vector<Eigen::Vector2d> anchor;       ///< nominal positions of stages 1..N
  /// The exact solver, its constants rebuilt for each call's dynamics (Relinearise).
  std::optional<mpc::ActiveSetQp> active_set;

  int U(int stage) const { return 2 * stage; }
  int X(int stage) const { return 2 * n + 3 * (stage - 1); }
  int DynamicsRow(int stage) const { return 3 * stage; }
  int AccelRow(int stage) const { return 3 * n + 2 * stage; }
  int ObstacleRow(int stage, int slot) const { return 5 * n + (stage - 1) * k + slot; }

  int Add(int row, int col, double value) { return qp.Add(row, col, value); }

  explicit UnicycleProblem(const MpcLocalConfig& c)
      : n(c.grid_size_ref), k(c.obstacles_per_stage), qp(5 * n, 2 * n, 5 * n + k * n) {
    for (int s = 0; s < n; ++s) {
      qp.z_lower[U(s)] = -c.max_vel_x_backwards;
      qp.z_upper[U(s)] = c.max_vel_x;
      qp.z_lower[U(s) + 1] = -c.max_vel_theta;
      qp.z_upper[U(s) + 1] = c.max_vel_theta;
      qp.hess_diag[U(s)] = 2.0 * c.weight_velocity;
      qp.hess_diag[U(s) + 1] = 2.0 * c.weight_yaw_rate;
      const bool terminal = s + 1 == n;
      const double w = terminal ? c.weight_terminal : c.weight_position;
      qp.hess_diag[X(s + 1)] = qp.hess_diag[X(s + 1) + 1] = 2.0 * w;
      qp.hess_diag[X(s + 1) + 2] = 2.0 * (terminal ? c.weight_terminal_yaw : c.weight_yaw);
    }
    // Dynamics x_{s+1} − x_s − dt·f_lin(x_s, u_s) = b_s; x_0 is data, moved into b_0.
    theta_nz.assign(static_cast<std::size_t>(n), -1);
    v_nz.assign(static_cast<std::size_t>(2 * n), -1);
    for (int s = 0; s < n; ++s) {
      for (int a = 0; a < 3; ++a) {
        Add(DynamicsRow(s) + a, X(s + 1) + a, 1.0);
        if (s > 0) Add(DynamicsRow(s) + a, X(s) + a, -1.0);
      }
      // x and y rows: −dt·cos θ̄·v + dt·v̄·sin θ̄·θ and −dt·sin θ̄·v − dt·v̄·cos θ̄·θ.
      v_nz[2 * s] = Add(DynamicsRow(s), U(s), 0.0);
      v_nz[2 * s + 1] = Add(DynamicsRow(s) + 1, U(s), 0.0);
      if (s > 0) {
        theta_nz[s] = Add(DynamicsRow(s), X(s) + 2, 0.0);
        Add(DynamicsRow(s) + 1, X(s) + 2, 0.0);  // theta_nz[s] + 1
      }
      Add(DynamicsRow(s) + 2, U(s) + 1, -c.dt_ref);
    }
    // Acceleration u_s − u_{s−1} within ±(acc_lim_x, acc_lim_theta)·dt (u_{−1} measured).
    for (int s = 0; s < n; ++s) {
      const double limit[2] = {c.acc_lim_x * c.dt_ref, c.acc_lim_theta * c.dt_ref};
      for (int a = 0; a < 2; ++a) {
        Add(AccelRow(s) + a, U(s) + a, 1.0);
        if (s > 0) Add(AccelRow(s) + a, U(s - 1) + a, -1.0);
        qp.g_lower[AccelRow(s) + a] = -limit[a];
        qp.g_upper[AccelRow(s) + a] = limit[a];
      }
    }
    for (int s = 1; s <= n; ++s) {
      for (int j = 0; j < k; ++j) {
        obstacle_nz.push_back(Add(ObstacleRow(s, j), X(s), 0.0));
        Add(ObstacleRow(s, j), X(s) + 1, 0.0);
        qp.g_lower[ObstacleRow(s, j)] = kInactiveLower;
        qp.g_upper[ObstacleRow(s, j)] = kInfinity;
      }
    }
    start.Resize(qp.num_variables, qp.num_constraints);
    solution.Resize(qp.num_variables, qp.num_constraints);
    nominal_v.assign(static_cast<std::size_t>(n), 0.0);
    nominal_w.assign(static_cast<std::size_t>(n), 0.0);
    nominal.assign(static_cast<std::size_t>(n) + 1, Eigen::Vector3d::Zero());
    reference_yaw.assign(static_cast<std::size_t>(n), 0.0);
    anchor.assign(static_cast<std::size_t>(n), Eigen::Vector2d::Zero());
    active_set.emplace(qp.Condensable(), c.active_set_changes,
                       mpc::WorkingSetFactor::kGivensUpdate);
  }

  /// The exact unicycle step (forward Euler) from `x` with (v, ω) over dt.
  static Eigen::Vector3d Step(const Eigen::Vector3d& x, double v, double w, double dt) {
    return {x.x() + dt * v * std::cos(x.z()), x.y() + dt * v * std::sin(x.z()), x.z() + dt * w};
  }

  /// The dynamics rows' coefficients and right-hand sides, linearised at the nominal
  /// trajectory (nominal, nominal_v): the nominal point satisfies them exactly.
  void Linearise(double dt) {
    for (int s = 0; s < n; ++s) {
      const Eigen::Vector3d& x = nominal[static_cast<std::size_t>(s)];
      const double v = nominal_v[static_cast<std::size_t>(s)];
      const double c = std::cos(x.z()), si = std::sin(x.z());
      qp.jac_values[static_cast<std::size_t>(v_nz[2 * s])] = -dt * c;
      qp.jac_values[static_cast<std::size_t>(v_nz[2 * s + 1])] = -dt * si;
      double b[3] = {0.0, 0.0, 0.0};
      if (s == 0) {
        b[0] = x.x();
        b[1] = x.y();
        b[2] = x.z();
      } else {
        const auto t = static_cast<std::size_t>(theta_nz[s]);
        qp.jac_values[t] = dt * v * si;
        qp.jac_values[t + 1] = -dt * v * c;
        b[0] = dt * v * si * x.z();
        b[1] = -dt * v * c * x.z();
      }
      for (int a = 0; a < 3; ++a)
        qp.g_lower[DynamicsRow(s) + a] = qp.g_upper[DynamicsRow(s) + a] = b[a];
    }
  }
};

namespace {

mpc::IpoptQpSettings IpoptQpSettingsOf(const MpcLocalConfig& config) {
  mpc::IpoptQpSettings s;
  s.tol = config.tol;
  s.max_iter = config.max_iter;
  s.max_cpu_time = config.max_cpu_time;
  // Measured with bench/classic_bench.cpp: 1e-4 needs fewer iterations than 1e-6 (the
  // shifted point is not central once pedestrians move the half-planes).
  s.warm_mu_init = 1e-4;
  // A fresh problem adapter per solve (OptimizeTNLP), as this planner was tuned with.
  s.reoptimize = false;
  return s;
}

const MpcLocalConfig& Validated(const MpcLocalConfig& config) {
  ThrowIfInvalid("MPC local planner", Validate(config));
  return config;
}

// dst block s = src at fractional block s + shift (linear interpolation, clamped at the last
// block), for `count` blocks of `block` doubles.
void ShiftBlocks(const double* src, double* dst, int count, int block, double shift) {
  for (int s = 0; s < count; ++s) {
    const double pos = s + shift;
    const int i = std::min(static_cast<int>(pos), count - 1);
    const int i1 = std::min(i + 1, count - 1);
    const double f = std::clamp(pos - i, 0.0, 1.0);
    for (int c = 0; c < block; ++c) {
      dst[s * block + c] = (1.0 - f) * src[i * block + c] + f * src[i1 * block + c];
    }
  }
}

}  // namespace

MpcLocalPlanner::MpcLocalPlanner(const MpcLocalConfig& config)
    : config_(Validated(config)),
      problem_(RobotModelOf(config_) == MpcRobotModel::kHolonomic
                   ? std::make_unique<Problem>(config_)
                   : nullptr),
      unicycle_(problem_ ? nullptr : std::make_unique<UnicycleProblem>(config_)),
      backend_(std::make_unique<mpc::IpoptQpBackend>(
          IpoptQpSettingsOf(config_),
          problem_ ? problem_->qp.Condensable() : unicycle_->qp.Condensable())) {
  const auto n = static_cast<std::size_t>(config_.grid_size_ref);
  reference_.assign(n, Eigen::Vector2d::Zero());
  anchor_.assign(n, Eigen::Vector2d::Zero());
  selected_.reserve(static_cast<std::size_t>(config_.obstacles_per_stage));
  slot_points_.assign(n * static_cast<std::size_t>(config_.obstacles_per_stage), kNoPoint);
  result_.velocities.assign(n, Eigen::Vector2d::Zero());
  result_.positions.assign(n + 1, Eigen::Vector2d::Zero());
  if (unicycle_) {
    result_.commands.assign(n, UnicycleCommand{});
    result_.yaws.assign(n + 1, 0.0);
  }
}

MpcLocalPlanner::~MpcLocalPlanner() = default;

void MpcLocalPlanner::Reset() noexcept {
  std::fill(slot_points_.begin(), slot_points_.end(), kNoPoint);
  have_previous_ = false;
  path_segment_ = 0;
  if (problem_) problem_->active_set->ClearWorkingSet();
  if (unicycle_) unicycle_->active_set->ClearWorkingSet();
}

bool MpcLocalPlanner::SetIpoptOption(std::string_view name, std::string_view value) {
  return backend_->SetOption(name, value);
}

bool MpcLocalPlanner::InputsAreValid(const MpcLocalInputs& in) const {
  if (!in.p.allFinite() || !in.v.allFinite() || !std::isfinite(in.time)) return false;
  if (unicycle_ && !(std::isfinite(in.yaw) && std::isfinite(in.yaw_rate))) return false;
  if (in.path.empty()) return false;
  return std::all_of(in.path.begin(), in.path.end(),
                     [](const Eigen::Vector2d& q) { return q.allFinite(); });
}

const MpcLocalResult& MpcLocalPlanner::Solve(const MpcLocalInputs& in) noexcept {
  result_.iterations = 0;
  result_.obstacle_constraints = 0;
  result_.warm_started = false;
  result_.objective = 0.0;
  result_.active_set_changes = 0;
  result_.ipopt_solves = 0;
  if (unicycle_) return SolveUnicycle(in);
  Problem& pr = *problem_;
  if (!InputsAreValid(in)) {
    have_previous_ = false;
    pr.active_set->ClearWorkingSet();
    FillFallback(in, SolveStatus::kInvalidInput);
    return result_;
  }
  const bool warm = have_previous_ && in.time >= previous_time_;
  BuildReference(in);
  BuildStart(in, warm);
  result_.warm_started = warm;

  // One QP per call, its obstacle half-planes linearised at the shifted previous plan (more
  // QPs re-linearised at the new plan, without a trust region, did not converge: see README).
  BuildObstacleRows(in);
  SolveStatus status = SolveQp(warm);
  if (HasSolution(status) && !ExtractSolution(in)) status = SolveStatus::kFailed;
  have_previous_ = HasSolution(status);
  previous_time_ = in.time;
  if (have_previous_) {
    result_.status = status;
    result_.objective = pr.solution.objective;
  } else {
    pr.active_set->ClearWorkingSet();
    FillFallback(in, status);
  }
  return result_;
}

SolveStatus MpcLocalPlanner::SolveQp(bool warm) {
  Problem& pr = *problem_;
  if (config_.active_set_changes > 0) {
    const bool solved = pr.active_set->Solve(&pr.solution);
    result_.active_set_changes += pr.active_set->changes();
    if (solved) return SolveStatus::kSolved;
    // Proved infeasible: Ipopt would only confirm it after its restoration phase.
    if (pr.active_set->proved_infeasible()) return SolveStatus::kInfeasible;
  }
  const SolveOutcome outcome = backend_->Solve(pr.start, warm, &pr.solution);
  result_.iterations += outcome.iterations;
  ++result_.ipopt_solves;
  // The next exact solve starts from Ipopt's active set.
  if (HasSolution(outcome.status)) pr.active_set->SeedFrom(pr.solution);
  return outcome.status;
}

void MpcLocalPlanner::BuildReference(const MpcLocalInputs& in) {
  Problem& pr = *problem_;
  const double s0 = ProjectOntoPath(in.path, in.p, &path_segment_);
  pr.qp.constant = 0.0;
  for (int s = 1; s <= pr.n; ++s) {
    const Eigen::Vector2d r =
        PointAtArcLength(in.path, s0 + s * config_.dt_ref * config_.reference_speed);
    reference_[static_cast<std::size_t>(s - 1)] = r;
    for (int a = 0; a < 2; ++a) {
      const double h = pr.qp.hess_diag[pr.P(s) + a];  // 2w
      pr.qp.linear[pr.P(s) + a] = -h * r[a];
      pr.qp.constant += 0.5 * h * r[a] * r[a];
    }
  }
  // p_0 and v_{−1} enter through the bounds of the first dynamics and acceleration rows.
  const Eigen::Vector2d v0 = ClipBox(in.v, config_.max_vel_x);
  const double dv = config_.acc_lim_x * config_.dt_ref;
  for (int a = 0; a < 2; ++a) {
    pr.qp.g_lower[pr.DynamicsRow(0) + a] = pr.qp.g_upper[pr.DynamicsRow(0) + a] = in.p[a];
    pr.qp.g_lower[pr.AccelRow(0) + a] = v0[a] - dv;
    pr.qp.g_upper[pr.AccelRow(0) + a] = v0[a] + dv;
  }
}

void MpcLocalPlanner::BuildStart(const MpcLocalInputs& in, bool warm) {
  Problem& pr = *problem_;
  const int n = pr.n;
  if (warm) {
    const double shift = (in.time - previous_time_) / config_.dt_ref;
    ShiftBlocks(&pr.solution.z[pr.V(0)], &pr.start.z[pr.V(0)], n, 2, shift);
    ShiftBlocks(&pr.solution.z_lower[pr.V(0)], &pr.start.z_lower[pr.V(0)], n, 2, shift);
    ShiftBlocks(&pr.solution.z_upper[pr.V(0)], &pr.start.z_upper[pr.V(0)], n, 2, shift);
    ShiftBlocks(&pr.solution.z_lower[pr.P(1)], &pr.start.z_lower[pr.P(1)], n, 2, shift);
    ShiftBlocks(&pr.solution.z_upper[pr.P(1)], &pr.start.z_upper[pr.P(1)], n, 2, shift);
    ShiftBlocks(&pr.solution.lambda[0], &pr.start.lambda[0], 2 * n, 2, shift);
    ShiftBlocks(&pr.solution.lambda[pr.ObstacleRow(1, 0)], &pr.start.lambda[pr.ObstacleRow(1, 0)],
                n, pr.k, shift);
  } else {
    // Cold: hold the measured velocity (clipped), zero multipliers.
    const Eigen::Vector2d v0 = ClipBox(in.v, config_.max_vel_x);
    for (int s = 0; s < n; ++s) pr.start.z.segment<2>(pr.V(s)) = v0;
    pr.start.z_lower.setZero();
    pr.start.z_upper.setZero();
    pr.start.lambda.setZero();
  }
  // Positions: the controls rolled out from the measured p_0, so the start satisfies the
  // dynamics exactly; they are also the linearisation points of the obstacle half-planes.
  Eigen::Vector2d p = in.p;
  for (int s = 1; s <= n; ++s) {
    p += config_.dt_ref * pr.start.z.segment<2>(pr.V(s - 1));
    pr.start.z.segment<2>(pr.P(s)) = p;
    anchor_[static_cast<std::size_t>(s - 1)] = warm ? p : in.p;
  }
}

namespace {

/// The obstacle half-planes of problem `pr` (either model: the stage positions' columns
/// through pr.obstacle_nz), linearised at `anchors` (stage 1..N), each relaxed to
/// reachable_at(normal, stage) when that is lower (the robot cannot get clear in time); the
/// rows in use.
template <class ProblemT, class ReachableFn>
int BuildObstacleRowsOf(ProblemT& pr, const MpcLocalConfig& config, const MpcLocalInputs& in,
                        ReachableFn&& reachable_at, const std::vector<Eigen::Vector2d>& anchors,
                        std::vector<Eigen::Vector2d>* selected,
                        std::vector<Eigen::Vector2d>* slot_points) {
  const double d_min = config.robot_radius + config.min_obstacle_dist;
  int active = 0;
  for (int s = 1; s <= pr.n; ++s) {
    const Eigen::Vector2d& anchor = anchors[static_cast<std::size_t>(s - 1)];
    SelectNearestPoints(anchor, in.obstacles, pr.k, config.obstacle_spacing,
                        config.obstacle_cutoff_dist, selected);
    const std::span<Eigen::Vector2d> slots(
        &(*slot_points)[static_cast<std::size_t>((s - 1) * pr.k)], static_cast<std::size_t>(pr.k));
    std::array<int, 32> point_of_slot{};
    AssignSlots(slots, *selected, 0.5 * config.obstacle_spacing, &point_of_slot);
    for (int j = 0; j < pr.k; ++j) {
      const int row = pr.ObstacleRow(s, j);
      const int nz = pr.obstacle_nz[static_cast<std::size_t>((s - 1) * pr.k + j)];
      Eigen::Vector2d normal = Eigen::Vector2d::Zero();
      double lower = kInactiveLower;
      slots[j] = kNoPoint;
      if (point_of_slot[j] >= 0) {
        const Eigen::Vector2d& o = (*selected)[static_cast<std::size_t>(point_of_slot[j])];
        slots[j] = o;
        // The outward normal at the linearisation point; when that point is itself too
        // close (a newly seen obstacle lies across the previous plan, so the anchor may be
        // inside it), the side facing the robot is the side known to be free.
        Eigen::Vector2d away = anchor - o;
        if (away.norm() < d_min) away = in.p - o;
        if (away.norm() >= 1e-6) {
          normal = away.normalized();
          // Required n·p_s ≥ n·o + d_min, relaxed when p_0 itself is closer than that.
          const double required = normal.dot(o) + d_min;
          const double reachable = reachable_at(normal, s);
          lower = std::min(required, reachable);
          ++active;
        }
      }
      pr.qp.jac_values[static_cast<std::size_t>(nz)] = normal.x();
      pr.qp.jac_values[static_cast<std::size_t>(nz) + 1] = normal.y();
      pr.qp.g_lower[row] = lower;
    }
  }
  return active;
}

}  // namespace

void MpcLocalPlanner::BuildObstacleRows(const MpcLocalInputs& in) {
  // The robot moves at recovery_speed in any direction: n·p_s can grow by that much a second.
  auto reachable = [&](const Eigen::Vector2d& normal, int s) {
    return normal.dot(in.p) + s * config_.dt_ref * config_.recovery_speed;
  };
  result_.obstacle_constraints =
      BuildObstacleRowsOf(*problem_, config_, in, reachable, anchor_, &selected_, &slot_points_);
}

bool MpcLocalPlanner::ExtractSolution(const MpcLocalInputs& in) {
  const Problem& pr = *problem_;
  if (!pr.solution.z.allFinite() || !std::isfinite(pr.solution.objective)) return false;
  result_.positions[0] = in.p;
  for (int s = 0; s < pr.n; ++s) {
    const auto i = static_cast<std::size_t>(s);
    result_.velocities[i] = ClipBox(pr.solution.z.segment<2>(pr.V(s)), config_.max_vel_x);
    result_.positions[i + 1] = pr.solution.z.segment<2>(pr.P(s + 1));
  }
  return true;
}

void MpcLocalPlanner::FillFallback(const MpcLocalInputs& in, SolveStatus status) {
  result_.status = status;
  const Eigen::Vector2d p0 = in.p.allFinite() ? in.p : Eigen::Vector2d::Zero();
  const Eigen::Vector2d v0 =
      in.v.allFinite() ? ClipBox(in.v, config_.max_vel_x) : Eigen::Vector2d::Zero();
  // Brake along the current velocity at acc_lim_x, one stage at a time.
  const double speed = v0.norm();
  Eigen::Vector2d p = p0;
  result_.positions[0] = p;
  for (std::size_t s = 0; s < result_.velocities.size(); ++s) {
    const double braked =
        std::max(0.0, speed - config_.acc_lim_x * config_.dt_ref * static_cast<double>(s + 1));
    result_.velocities[s] =
        speed > 0.0 ? Eigen::Vector2d(v0 * (braked / speed)) : Eigen::Vector2d::Zero();
    p += config_.dt_ref * result_.velocities[s];
    result_.positions[s + 1] = p;
  }
  result_.objective = 0.0;
}

const MpcLocalResult& MpcLocalPlanner::SolveUnicycle(const MpcLocalInputs& in) noexcept {
  UnicycleProblem& pr = *unicycle_;
  if (!InputsAreValid(in)) {
    have_previous_ = false;
    pr.active_set->ClearWorkingSet();
    FillUnicycleFallback(in, SolveStatus::kInvalidInput);
    return result_;
  }
  const bool warm = have_previous_ && in.time >= previous_time_;
  BuildUnicycleStart(in, warm);
  BuildUnicycleReference(in);
  result_.warm_started = warm;
  pr.Linearise(config_.dt_ref);
  // A unicycle cannot step aside or back off at will, but it can always brake straight on:
  // no half-plane asks more than that allows (the braking path moves p by at most
  // v₀·dt + v₀²/(2·acc_lim_x) in any direction), so the QP stays feasible.
  const double v0 = std::fabs(pr.nominal_v[0]);
  const double brake = v0 * config_.dt_ref + v0 * v0 / (2.0 * config_.acc_lim_x);
  auto reachable = [&](const Eigen::Vector2d& normal, int) { return normal.dot(in.p) - brake; };
  result_.obstacle_constraints =
      BuildObstacleRowsOf(pr, config_, in, reachable, pr.anchor, &selected_, &slot_points_);
  SolveStatus status = SolveStatus::kFailed;
  bool solved = false;
  if (config_.active_set_changes > 0 && pr.active_set->Relinearise()) {
    solved = pr.active_set->Solve(&pr.solution);
    result_.active_set_changes = pr.active_set->changes();
    if (solved) status = SolveStatus::kSolved;
    if (!solved && pr.active_set->proved_infeasible()) status = SolveStatus::kInfeasible;
  }
  if (!solved && status != SolveStatus::kInfeasible) {
    const SolveOutcome outcome = backend_->Solve(pr.start, warm, &pr.solution);
    result_.iterations = outcome.iterations;
    result_.ipopt_solves = 1;
    status = outcome.status;
    if (HasSolution(status)) pr.active_set->SeedFrom(pr.solution);
  }
  if (HasSolution(status) && !ExtractUnicycleSolution(in)) status = SolveStatus::kFailed;
  have_previous_ = HasSolution(status);
  previous_time_ = in.time;
  if (have_previous_) {
    result_.status = status;
    result_.objective = pr.solution.objective;
  } else {
    pr.active_set->ClearWorkingSet();
    FillUnicycleFallback(in, status);
  }
  return result_;
}

void MpcLocalPlanner::BuildUnicycleStart(const MpcLocalInputs& in, bool warm) {
  UnicycleProblem& pr = *unicycle_;
  const int n = pr.n;
  if (warm) {
    const double shift = (in.time - previous_time_) / config_.dt_ref;
    ShiftBlocks(&pr.solution.z[pr.U(0)], &pr.start.z[pr.U(0)], n, 2, shift);
    ShiftBlocks(&pr.solution.z_lower[pr.U(0)], &pr.start.z_lower[pr.U(0)], n, 2, shift);
    ShiftBlocks(&pr.solution.z_upper[pr.U(0)], &pr.start.z_upper[pr.U(0)], n, 2, shift);
    ShiftBlocks(&pr.solution.z_lower[pr.X(1)], &pr.start.z_lower[pr.X(1)], n, 3, shift);
    ShiftBlocks(&pr.solution.z_upper[pr.X(1)], &pr.start.z_upper[pr.X(1)], n, 3, shift);
    ShiftBlocks(&pr.solution.lambda[0], &pr.start.lambda[0], n, 3, shift);
    ShiftBlocks(&pr.solution.lambda[pr.AccelRow(0)], &pr.start.lambda[pr.AccelRow(0)], n, 2, shift);
    ShiftBlocks(&pr.solution.lambda[pr.ObstacleRow(1, 0)], &pr.start.lambda[pr.ObstacleRow(1, 0)],
                n, pr.k, shift);
  } else {
    // Cold: hold the measured (v, ω), clipped; zero multipliers.
    const double yaw = in.yaw;
    const double forward = in.v.dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw)));
    const double v0 = std::clamp(forward, -config_.max_vel_x_backwards, config_.max_vel_x);
    const double w0 = std::clamp(in.yaw_rate, -config_.max_vel_theta, config_.max_vel_theta);
    for (int s = 0; s < n; ++s) {
      pr.start.z[pr.U(s)] = v0;
      pr.start.z[pr.U(s) + 1] = w0;
    }
    pr.start.z_lower.setZero();
    pr.start.z_upper.setZero();
    pr.start.lambda.setZero();
  }
  // The nominal trajectory: those controls rolled out from the measured state with the exact
  // model. It is the linearisation point, the QP's start and the obstacle rows' anchor.
  pr.nominal[0] = {in.p.x(), in.p.y(), in.yaw};
  for (int s = 0; s < n; ++s) {
    const auto i = static_cast<std::size_t>(s);
    pr.nominal_v[i] = pr.start.z[pr.U(s)];
    pr.nominal_w[i] = pr.start.z[pr.U(s) + 1];
    pr.nominal[i + 1] =
        UnicycleProblem::Step(pr.nominal[i], pr.nominal_v[i], pr.nominal_w[i], config_.dt_ref);
    pr.start.z.segment<3>(pr.X(s + 1)) = pr.nominal[i + 1];
    pr.anchor[i] = warm ? Eigen::Vector2d(pr.nominal[i + 1].head<2>()) : in.p;
  }
}

void MpcLocalPlanner::BuildUnicycleReference(const MpcLocalInputs& in) {
  UnicycleProblem& pr = *unicycle_;
  const double s0 = ProjectOntoPath(in.path, in.p, &path_segment_);
  const double length = PathLength(in.path);
  pr.qp.constant = 0.0;
  // Headings unwrapped stage by stage from the measured one, so a reference never asks for
  // a turn the long way round.
  double previous_yaw = in.yaw;
  constexpr double kTangent = 0.25;  // half the chord that gives the path's direction [m]
  for (int s = 1; s <= pr.n; ++s) {
    const double arc = s0 + s * config_.dt_ref * config_.reference_speed;
    const Eigen::Vector2d r = PointAtArcLength(in.path, arc);
    const Eigen::Vector2d tangent =
        PointAtArcLength(in.path, std::min(arc + kTangent, length)) -
        PointAtArcLength(in.path, std::max(std::min(arc, length) - kTangent, 0.0));
    const double yaw =
        tangent.norm() > 1e-9
            ? previous_yaw + WrapAngle(std::atan2(tangent.y(), tangent.x()) - previous_yaw)
            : previous_yaw;
    pr.reference_yaw[static_cast<std::size_t>(s - 1)] = yaw;
    previous_yaw = yaw;
    const double target[3] = {r.x(), r.y(), yaw};
    for (int a = 0; a < 3; ++a) {
      const double h = pr.qp.hess_diag[pr.X(s) + a];  // 2w
      pr.qp.linear[pr.X(s) + a] = -h * target[a];
      pr.qp.constant += 0.5 * h * target[a] * target[a];
    }
  }
  // u_{−1} enters through the bounds of the first acceleration rows.
  const double forward = in.v.dot(Eigen::Vector2d(std::cos(in.yaw), std::sin(in.yaw)));
  const double measured[2] = {
      std::clamp(forward, -config_.max_vel_x_backwards, config_.max_vel_x),
      std::clamp(in.yaw_rate, -config_.max_vel_theta, config_.max_vel_theta)};
  const double limit[2] = {config_.acc_lim_x * config_.dt_ref,
                           config_.acc_lim_theta * config_.dt_ref};
  for (int a = 0; a < 2; ++a) {
    pr.qp.g_lower[pr.AccelRow(0) + a] = measured[a] - limit[a];
    pr.qp.g_upper[pr.AccelRow(0) + a] = measured[a] + limit[a];
  }
}

bool MpcLocalPlanner::ExtractUnicycleSolution(const MpcLocalInputs& in) {
  const UnicycleProblem& pr = *unicycle_;
  if (!pr.solution.z.allFinite() || !std::isfinite(pr.solution.objective)) return false;
  // The controls clipped to the limits and rolled out with the exact model: the prediction
  // is what the robot would do, not the linearised states.
  Eigen::Vector3d x(in.p.x(), in.p.y(), in.yaw);
  result_.positions[0] = in.p;
  result_.yaws[0] = in.yaw;
  for (int s = 0; s < pr.n; ++s) {
    const auto i = static_cast<std::size_t>(s);
    const double v =
        std::clamp(pr.solution.z[pr.U(s)], -config_.max_vel_x_backwards, config_.max_vel_x);
    const double w =
        std::clamp(pr.solution.z[pr.U(s) + 1], -config_.max_vel_theta, config_.max_vel_theta);
    result_.commands[i] = {v, w};
    result_.velocities[i] = v * Eigen::Vector2d(std::cos(x.z()), std::sin(x.z()));
    x = UnicycleProblem::Step(x, v, w, config_.dt_ref);
    result_.positions[i + 1] = x.head<2>();
    result_.yaws[i + 1] = x.z();
  }
  return true;
}

void MpcLocalPlanner::FillUnicycleFallback(const MpcLocalInputs& in, SolveStatus status) {
  result_.status = status;
  const Eigen::Vector2d p0 = in.p.allFinite() ? in.p : Eigen::Vector2d::Zero();
  const double yaw = std::isfinite(in.yaw) ? in.yaw : 0.0;
  const Eigen::Vector2d h(std::cos(yaw), std::sin(yaw));
  const double forward =
      in.v.allFinite() ? std::clamp(in.v.dot(h), -config_.max_vel_x_backwards, config_.max_vel_x)
                       : 0.0;
  // Brake along the heading at acc_lim_x, not turning, one stage at a time.
  Eigen::Vector2d p = p0;
  result_.positions[0] = p;
  result_.yaws[0] = yaw;
  for (std::size_t s = 0; s < result_.commands.size(); ++s) {
    const double braked = std::max(
        0.0, std::fabs(forward) - config_.acc_lim_x * config_.dt_ref * static_cast<double>(s + 1));
    const double v = forward < 0.0 ? -braked : braked;
    result_.commands[s] = {v, 0.0};
    result_.velocities[s] = v * h;
    p += config_.dt_ref * v * h;
    result_.positions[s + 1] = p;
    result_.yaws[s + 1] = yaw;
  }
  result_.objective = 0.0;
}

}  // namespace dgap::baselines
