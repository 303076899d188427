// SPDX-License-Identifier: MIT
#include "pedestrians.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace dgap::sim {

namespace {

using SF = SocialForceConstants;

std::int64_t PeriodSteps(double period, double dt) {
  return std::max<std::int64_t>(1, std::llround(period / dt));
}

}  // namespace

Eigen::Vector2d SocialForce(const Eigen::Vector2d& p_i, const Eigen::Vector2d& v_i,
                            const Eigen::Vector2d& p_j, const Eigen::Vector2d& v_j) {
  const Eigen::Vector2d d = p_j - p_i;
  const double dist = d.norm();
  if (dist == 0.0) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d d_hat = d / dist;
  const Eigen::Vector2d interaction = SF::kLambda * (v_i - v_j) + d_hat;
  const double length = interaction.norm();
  if (length == 0.0) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d t_hat = interaction / length;
  const Eigen::Vector2d n_hat(-t_hat.y(), t_hat.x());
  // Signed angle that turns the interaction direction onto the direction to the neighbour.
  const double theta = std::atan2(t_hat.x() * d_hat.y() - t_hat.y() * d_hat.x(), t_hat.dot(d_hat));
  const double b = SF::kGamma * length;
  const double braking = std::exp(-dist / b - std::pow(SF::kNPrime * b * theta, 2));
  const double sideways = std::exp(-dist / b - std::pow(SF::kN * b * theta, 2));
  const double sign = theta > 0.0 ? 1.0 : (theta < 0.0 ? -1.0 : 0.0);
  return -braking * t_hat - sign * sideways * n_hat;
}

Crowd::Crowd(const PedestrianConfig& config, std::span<const AgentSpec> agents,
             std::uint64_t root_seed, double dt, const WallIndex* walls)
    : config_(config),
      dt_(dt),
      walls_(walls),
      random_period_steps_(PeriodSteps(SF::kRandomPeriod, dt)),
      toggle_period_steps_(PeriodSteps(config.run_toggle_period, dt)),
      stuck_period_steps_(PeriodSteps(config.stuck_period, dt)),
      stuck_backoff_steps_(std::llround(config.stuck_backoff / dt)),
      stuck_window_(static_cast<std::size_t>(std::max(0, config.stuck_window))),
      cos_along_wall_angle_(std::cos(config.along_wall_angle)) {
  assert(dt > 0.0);
  assert(config.stuck_window >= 0 && config.stuck_backoff >= 0.0);
  agents_.reserve(agents.size());
  states_.reserve(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) {
    assert(!agents[i].waypoints.empty());
    Agent agent{agents[i].waypoints, Rng(SplitSeed(root_seed, Stream::kPedestrians, i)),
                Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    agent.random_to = DrawRandomForce(&agent.rng);
    agent.next_stuck_check = stuck_period_steps_;
    PedestrianState state;
    state.p_W = agent.waypoints.front();
    state.target = agent.waypoints.size() > 1 ? 1 : 0;
    const Eigen::Vector2d to_target =
        agent.waypoints[static_cast<std::size_t>(state.target)] - state.p_W;
    state.yaw = to_target.squaredNorm() > 0.0 ? std::atan2(to_target.y(), to_target.x()) : 0.0;
    agents_.push_back(std::move(agent));
    states_.push_back(state);
  }
  accel_.assign(agents.size(), Eigen::Vector2d::Zero());
  pair_force_.assign(agents.size() * agents.size(), Eigen::Vector2d::Zero());
  neighbours_.assign(agents.size() * agents.size(), 0);
  stuck_ring_.assign(agents.size() * stuck_window_, 0.0);
}

Eigen::Vector2d Crowd::DrawRandomForce(Rng* rng) {
  const double angle = rng->Uniform(0.0, 2.0 * std::numbers::pi);
  const double magnitude = rng->Normal();
  return magnitude * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

double Crowd::MaxSpeed(std::size_t i) const {
  return states_[i].running ? config_.run_factor * config_.v0 : config_.v0;
}

void Crowd::UpdateDiscreteState(std::size_t i) {
  Agent& agent = agents_[i];
  PedestrianState& state = states_[i];
  const auto target = static_cast<std::size_t>(state.target);
  if ((agent.waypoints[target] - state.p_W).norm() < config_.arrival_radius) {
    state.target = static_cast<int>((target + 1) % agent.waypoints.size());
  }
  if (step_ > 0 && step_ % toggle_period_steps_ == 0 &&
      agent.rng.Bernoulli(config_.run_toggle_probability)) {
    state.running = !state.running;
  }
  if (step_ > 0 && step_ % random_period_steps_ == 0) {
    agent.random_from = agent.random_to;
    agent.random_to = DrawRandomForce(&agent.rng);
  }
  if (stuck_window_ > 0) ApplyStuckRule(i);
}

void Crowd::ApplyStuckRule(std::size_t i) {
  Agent& agent = agents_[i];
  PedestrianState& state = states_[i];
  const auto window = static_cast<std::int64_t>(stuck_window_);
  double* ring = stuck_ring_.data() + i * stuck_window_;
  if (step_ > 0 && step_ % stuck_period_steps_ == 0) {
    ring[agent.stuck_samples % window] = state.v_W.squaredNorm();
    ++agent.stuck_samples;
  }
  if (step_ < agent.next_stuck_check) return;
  agent.next_stuck_check = step_ + stuck_period_steps_;
  if (agent.stuck_samples < window) return;
  double sum = 0.0;
  for (std::size_t k = 0; k < stuck_window_; ++k) sum += ring[k];
  if (sum / static_cast<double>(window) >= config_.stuck_mean_speed_sq) return;
  state.target =
      static_cast<int>((static_cast<std::size_t>(state.target) + 1) % agent.waypoints.size());
  state.running = false;
  agent.next_stuck_check += stuck_backoff_steps_;
  ++agent.stuck_switches;
}

Eigen::Vector2d Crowd::Acceleration(std::size_t i, const Eigen::Vector2d& robot_p,
                                    const Eigen::Vector2d& robot_v) const {
  const Agent& agent = agents_[i];
  const PedestrianState& self = states_[i];

  const Eigen::Vector2d to_target =
      agent.waypoints[static_cast<std::size_t>(self.target)] - self.p_W;
  const double target_dist = to_target.norm();
  const Eigen::Vector2d e_hat =
      target_dist > 0.0 ? Eigen::Vector2d(to_target / target_dist) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d desired = (MaxSpeed(i) * e_hat - self.v_W) / config_.tau;

  Eigen::Vector2d social = Eigen::Vector2d::Zero();
  const std::size_t n = states_.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (neighbours_[i * n + j] != 0) social += pair_force_[i * n + j];
  }
  const double range2 = config_.neighbour_range * config_.neighbour_range;
  if (config_.react_to_robot && (robot_p - self.p_W).squaredNorm() <= range2) {
    social += SocialForce(self.p_W, self.v_W, robot_p, robot_v);
  }

  Eigen::Vector2d obstacle = Eigen::Vector2d::Zero();
  Eigen::Vector2d along_wall = Eigen::Vector2d::Zero();
  if (walls_ != nullptr) {
    Eigen::Vector2d q;
    Eigen::Vector2d wall_direction = Eigen::Vector2d::Zero();
    const double dist = walls_->Nearest(self.p_W, &q, &wall_direction);
    if (std::isfinite(dist) && dist > 0.0) {
      const double gap = dist - config_.radius;
      const double magnitude = WallForceMagnitude(gap);
      obstacle = magnitude / dist * (self.p_W - q);
      along_wall = AlongWallForce(self, e_hat, q - self.p_W, dist, wall_direction);
    }
  }

  const double phase =
      static_cast<double>(step_ % random_period_steps_) / static_cast<double>(random_period_steps_);
  const Eigen::Vector2d random = agent.random_from + phase * (agent.random_to - agent.random_from);

  return desired + config_.social_factor * social + config_.obstacle_factor * obstacle +
         config_.random_factor * random + along_wall;
}

double Crowd::WallForceMagnitude(double gap) const {
  if (config_.obstacle_sigma > 0.0) return std::exp(-gap / config_.obstacle_sigma);
  return gap > 1.0 / SF::kMaxWallForce ? 1.0 / gap : SF::kMaxWallForce;
}

Eigen::Vector2d Crowd::AlongWallForce(const PedestrianState& self, const Eigen::Vector2d& e_hat,
                                      const Eigen::Vector2d& to_wall, double wall_dist,
                                      const Eigen::Vector2d& wall_direction) const {
  if (config_.along_wall_factor == 0.0 || self.v_W.norm() > config_.along_wall_speed ||
      wall_dist > config_.along_wall_distance) {
    return Eigen::Vector2d::Zero();
  }
  // The agent walks into the wall: its nearest point lies within the angle of its desired
  // direction (a zero desired direction fails the test).
  if (!(e_hat.dot(to_wall) >= cos_along_wall_angle_ * wall_dist)) return Eigen::Vector2d::Zero();
  const double length = wall_direction.norm();
  if (length == 0.0) return Eigen::Vector2d::Zero();
  const double side = e_hat.dot(wall_direction) >= 0.0 ? 1.0 : -1.0;
  return (side * config_.along_wall_factor / length) * wall_direction;
}

void Crowd::ComputePairForces() {
  const std::size_t n = states_.size();
  const double range2 = config_.neighbour_range * config_.neighbour_range;
  for (std::size_t i = 0; i < n; ++i) {
    neighbours_[i * n + i] = 0;
    for (std::size_t j = i + 1; j < n; ++j) {
      const PedestrianState& a = states_[i];
      const PedestrianState& b = states_[j];
      const bool near = !((b.p_W - a.p_W).squaredNorm() > range2);
      neighbours_[i * n + j] = neighbours_[j * n + i] = near ? 1 : 0;
      if (!near) continue;
      pair_force_[i * n + j] = SocialForce(a.p_W, a.v_W, b.p_W, b.v_W);
      pair_force_[j * n + i] = -pair_force_[i * n + j];
    }
  }
}

double Crowd::TurnToward(double yaw, double wanted) const {
  const double max_turn = SF::kMaxTurnRate * dt_;
  const double turn = std::clamp(std::remainder(wanted - yaw, 2.0 * std::numbers::pi), -max_turn,
                                 max_turn);
  return std::remainder(yaw + turn, 2.0 * std::numbers::pi);
}

void Crowd::UpdateVelocities(const Eigen::Vector2d& robot_p, const Eigen::Vector2d& robot_v) {
  for (std::size_t i = 0; i < states_.size(); ++i) UpdateDiscreteState(i);
  ComputePairForces();
  for (std::size_t i = 0; i < states_.size(); ++i) accel_[i] = Acceleration(i, robot_p, robot_v);
  for (std::size_t i = 0; i < states_.size(); ++i) {
    PedestrianState& state = states_[i];
    Eigen::Vector2d v = state.v_W + dt_ * accel_[i];
    const double speed = v.norm();
    const double v_max = MaxSpeed(i);
    if (speed > v_max) v *= std::sqrt(v_max * speed) / speed;  // pedsim's soft cap
    state.v_W = v;
    if (speed > SF::kHeadingSpeed) state.yaw = TurnToward(state.yaw, std::atan2(v.y(), v.x()));
  }
  ++step_;
}

void Crowd::AdvancePositions() {
  for (PedestrianState& state : states_) state.p_W += dt_ * state.v_W;
}

void Crowd::SetBodyState(std::size_t i, const Eigen::Vector2d& p, const Eigen::Vector2d& v) {
  states_[i].p_W = p;
  states_[i].v_W = v;
}

}  // namespace dgap::sim
