// SPDX-License-Identifier: MIT
#include "pedestrians.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>

namespace dgap::sim {

namespace {

using SF = SocialForceConstants;

std::int64_t PeriodSteps(double period, double dt) {
  return std::max<std::int64_t>(1, std::llround(period / dt));
}

/// Unit vector of v, zero for the zero vector.
Eigen::Vector2d Unit(const Eigen::Vector2d& v) {
  const double length = v.norm();
  return length > 0.0 ? Eigen::Vector2d(v / length) : Eigen::Vector2d::Zero();
}

/// Velocity toward `point` that slows down to stand on it: (point − p)/τ, at most `speed`.
Eigen::Vector2d ArriveVelocity(const Eigen::Vector2d& p, const Eigen::Vector2d& point, double speed,
                               double tau) {
  const Eigen::Vector2d v = (point - p) / tau;
  const double length = v.norm();
  return length > speed ? Eigen::Vector2d(v * (speed / length)) : v;
}

/// The behaviour of agent i when its spec sets none (PedestrianConfig::behavior).
Behavior DefaultBehavior(const PedestrianConfig& config, std::size_t i) {
  constexpr Behavior kMix[] = {Behavior::kRegular, Behavior::kImpassive, Behavior::kSurprised,
                               Behavior::kCurious, Behavior::kScared,    Behavior::kThreatening};
  switch (config.behavior) {
    case CrowdBehavior::kImpassive:
      return config.react_to_robot ? Behavior::kRegular : Behavior::kImpassive;
    case CrowdBehavior::kRegular:
      return Behavior::kRegular;
    case CrowdBehavior::kSurprised:
      return Behavior::kSurprised;
    case CrowdBehavior::kCurious:
      return Behavior::kCurious;
    case CrowdBehavior::kScared:
      return Behavior::kScared;
    case CrowdBehavior::kThreatening:
      return Behavior::kThreatening;
    case CrowdBehavior::kMix:
      return kMix[i % 6];
  }
  return Behavior::kImpassive;
}

/// The social force's tail from the pair's geometry: the distance to the neighbour, the unit
/// interaction direction t̂ and its length before normalising, and the signed angle from t̂ to
/// the direction to the neighbour. Shared by SocialForce and the crowd's batched pairs, so both
/// round alike.
Eigen::Vector2d ForceFromGeometry(double dist, const Eigen::Vector2d& t_hat, double length,
                                  double theta) {
  const Eigen::Vector2d n_hat(-t_hat.y(), t_hat.x());
  const double b = SF::kGamma * length;
  const double braking = std::exp(-dist / b - std::pow(SF::kNPrime * b * theta, 2));
  const double sideways = std::exp(-dist / b - std::pow(SF::kN * b * theta, 2));
  const double sign = theta > 0.0 ? 1.0 : (theta < 0.0 ? -1.0 : 0.0);
  return -braking * t_hat - sign * sideways * n_hat;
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
  // Signed angle that turns the interaction direction onto the direction to the neighbour.
  const double theta = std::atan2(t_hat.x() * d_hat.y() - t_hat.y() * d_hat.x(), t_hat.dot(d_hat));
  return ForceFromGeometry(dist, t_hat, length, theta);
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
  std::map<std::string, std::vector<std::size_t>> groups;  // construction only: ordered by id
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const AgentSpec& spec = agents[i];
    assert(!spec.waypoints.empty());
    assert(spec.waits.empty() || spec.waits.size() == spec.waypoints.size());
    Agent agent{Rng(SplitSeed(root_seed, Stream::kPedestrians, i))};
    agent.waypoints = spec.waypoints;
    for (const double wait : spec.waits) agent.wait_steps.push_back(std::llround(wait / dt));
    agent.loop = spec.loop;
    agent.v0 = spec.speed.value_or(config.v0);
    agent.behavior = spec.behavior.value_or(DefaultBehavior(config, i));
    agent.random_to = DrawRandomForce(&agent.rng);
    agent.next_stuck_check = stuck_period_steps_;
    PedestrianState state;
    state.p_W = agent.waypoints.front();
    state.radius = spec.radius.value_or(config.radius);
    if (!agent.wait_steps.empty() && agent.wait_steps.front() > 0) {
      state.target = 0;  // stands at its start first
      agent.wait_until = agent.wait_steps.front();
    } else {
      state.target = agent.waypoints.size() > 1 ? 1 : 0;
    }
    agent.finished = agent.waypoints.size() == 1;  // one waypoint: it stands there
    const Eigen::Vector2d to_target =
        agent.waypoints[static_cast<std::size_t>(state.target)] - state.p_W;
    state.yaw = to_target.squaredNorm() > 0.0 ? std::atan2(to_target.y(), to_target.x()) : 0.0;
    if (!spec.group.empty()) groups[spec.group].push_back(i);
    agents_.push_back(std::move(agent));
    states_.push_back(state);
  }
  // Groups in order of their first member, so indices do not depend on the ids' spelling.
  std::vector<std::vector<std::size_t>> ordered;
  for (auto& entry : groups) ordered.push_back(std::move(entry.second));
  std::sort(ordered.begin(), ordered.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  group_start_.push_back(0);
  for (const std::vector<std::size_t>& members : ordered) {
    const int g = static_cast<int>(group_start_.size()) - 1;
    for (const std::size_t m : members) {
      agents_[m].group = g;
      agents_[m].group_slot = group_members_.size() - group_start_.back();
      group_members_.push_back(m);
    }
    agents_[members.front()].leader = true;
    group_start_.push_back(group_members_.size());
  }
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (agents_[i].group >= 0 && !agents_[i].leader) {
      // A follower walks its leader's route from its own start.
      const std::size_t owner = RouteOwner(i);
      states_[i].target = states_[owner].target;
    }
  }
  accel_.assign(agents.size(), Eigen::Vector2d::Zero());
  social_.assign(agents.size(), Eigen::Vector2d::Zero());
  formation_.assign(agents.size(), -1);
  neighbour_words_ = (agents.size() + 63) / 64;
  neighbour_bits_.assign(agents.size() * neighbour_words_, 0);
  grid_capacity_ = std::max<std::size_t>(64, 4 * agents.size());
  grid_start_.assign(grid_capacity_ + 1, 0);
  grid_fill_.assign(grid_capacity_, 0);
  grid_agents_.assign(agents.size(), 0);
  agent_cell_.assign(agents.size(), 0);
  stuck_ring_.assign(agents.size() * stuck_window_, 0.0);
}

Eigen::Vector2d Crowd::DrawRandomForce(Rng* rng) {
  const double angle = rng->Uniform(0.0, 2.0 * std::numbers::pi);
  const double magnitude = rng->Normal();
  return magnitude * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

double Crowd::MaxSpeed(std::size_t i) const {
  const Agent& agent = agents_[i];
  double speed = states_[i].running ? config_.run_factor * agent.v0 : agent.v0;
  if (agent.reacting) {
    if (agent.behavior == Behavior::kScared) speed *= config_.behaviors.scared_speed_factor;
    if (agent.behavior == Behavior::kThreatening) {
      speed *= config_.behaviors.threatening_speed_factor;
    }
  }
  return speed;
}

std::size_t Crowd::RouteOwner(std::size_t i) const {
  const Agent& agent = agents_[i];
  if (agent.group < 0 || agent.leader) return i;
  return group_members_[group_start_[static_cast<std::size_t>(agent.group)]];
}

bool Crowd::Standing(std::size_t i) const {
  const Agent& owner = agents_[RouteOwner(i)];
  if (owner.finished || owner.wait_until > step_) return true;
  const Agent& agent = agents_[i];
  return agent.reacting && agent.behavior == Behavior::kSurprised;
}

int Crowd::NextTarget(std::size_t i, int target) {
  Agent& agent = agents_[i];
  const int n = static_cast<int>(agent.waypoints.size());
  switch (agent.loop) {
    case WaypointLoop::kCycle:
      return (target + 1) % n;
    case WaypointLoop::kShuttle:
      if (n == 1) return 0;
      if (target + agent.direction < 0 || target + agent.direction >= n) {
        agent.direction = -agent.direction;
      }
      return target + agent.direction;
    case WaypointLoop::kOnce:
      if (target + 1 >= n) {
        agent.finished = true;
        return target;
      }
      return target + 1;
  }
  return target;
}

void Crowd::UpdateRoute(std::size_t i) {
  Agent& agent = agents_[i];
  PedestrianState& state = states_[i];
  const auto target = static_cast<std::size_t>(state.target);
  if (agent.wait_until >= 0) {
    if (step_ < agent.wait_until) return;
    agent.wait_until = -1;  // the wait is over: on to the next waypoint
    state.target = NextTarget(i, state.target);
    return;
  }
  if (agent.finished) return;
  // A group leader arrives for the group when the group's centre does.
  Eigen::Vector2d p = state.p_W;
  if (agent.group >= 0) {
    const auto g = static_cast<std::size_t>(agent.group);
    p = Eigen::Vector2d::Zero();
    for (std::size_t k = group_start_[g]; k < group_start_[g + 1]; ++k) {
      p += states_[group_members_[k]].p_W;
    }
    p /= static_cast<double>(group_start_[g + 1] - group_start_[g]);
  }
  if ((agent.waypoints[target] - p).norm() < config_.arrival_radius) {
    if (!agent.wait_steps.empty() && agent.wait_steps[target] > 0) {
      agent.wait_until = step_ + agent.wait_steps[target];
    } else {
      state.target = NextTarget(i, state.target);
    }
  }
}

void Crowd::UpdateReaction(std::size_t i, const Eigen::Vector2d& robot_p) {
  Agent& agent = agents_[i];
  const BehaviorConfig& b = config_.behaviors;
  double range = 0.0;
  double duration = 0.0;
  switch (agent.behavior) {
    case Behavior::kRegular:
    case Behavior::kImpassive:
      return;
    case Behavior::kSurprised:
      range = b.surprised_range;
      duration = b.surprised_duration;
      break;
    case Behavior::kCurious:
      range = b.curious_range;
      duration = b.curious_duration;
      break;
    case Behavior::kScared:
      range = b.scared_range;
      break;
    case Behavior::kThreatening:
      range = b.threatening_range;
      duration = b.threatening_duration;
      break;
  }
  const bool within = (robot_p - states_[i].p_W).norm() <= range;
  if (agent.behavior == Behavior::kScared) {
    agent.reacting = within;
    return;
  }
  if (agent.reacting && step_ >= agent.reaction_end) agent.reacting = false;
  if (!agent.reacting && agent.armed && within) {
    agent.reacting = true;
    agent.armed = false;
    agent.reaction_end = step_ + std::llround(duration / dt_);
  }
  if (!within) agent.armed = true;
}

void Crowd::UpdateDiscreteState(std::size_t i, const Eigen::Vector2d& robot_p) {
  Agent& agent = agents_[i];
  PedestrianState& state = states_[i];
  if (RouteOwner(i) == i) {
    UpdateRoute(i);
  } else {
    state.target = states_[RouteOwner(i)].target;  // the leader was updated first
  }
  UpdateReaction(i, robot_p);
  if (step_ > 0 && step_ % toggle_period_steps_ == 0 &&
      agent.rng.Bernoulli(config_.run_toggle_probability)) {
    state.running = !state.running;
  }
  if (step_ > 0 && step_ % random_period_steps_ == 0) {
    agent.random_from = agent.random_to;
    agent.random_to = DrawRandomForce(&agent.rng);
  }
  if (stuck_window_ > 0 && !Standing(i) && !agent.reacting && RouteOwner(i) == i) {
    ApplyStuckRule(i);
  }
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
  state.target = NextTarget(i, state.target);
  state.running = false;
  agent.next_stuck_check += stuck_backoff_steps_;
  ++agent.stuck_switches;
}

Eigen::Vector2d Crowd::DesiredVelocity(std::size_t i, const Eigen::Vector2d& robot_p,
                                       const Eigen::Vector2d& robot_v,
                                       Eigen::Vector2d* e_hat) const {
  if (const std::optional<Eigen::Vector2d> v = ReactionOrStandVelocity(i, robot_p, robot_v)) {
    *e_hat = Unit(*v);
    return *v;
  }
  const Agent& owner = agents_[RouteOwner(i)];
  const PedestrianState& self = states_[i];
  const Eigen::Vector2d to_target =
      owner.waypoints[static_cast<std::size_t>(self.target)] - self.p_W;
  const double target_dist = to_target.norm();
  *e_hat = target_dist > 0.0 ? Eigen::Vector2d(to_target / target_dist) : Eigen::Vector2d::Zero();
  return MaxSpeed(i) * *e_hat;
}

std::optional<Eigen::Vector2d> Crowd::ReactionOrStandVelocity(
    std::size_t i, const Eigen::Vector2d& robot_p, const Eigen::Vector2d& robot_v) const {
  const Agent& agent = agents_[i];
  const PedestrianState& self = states_[i];
  const BehaviorConfig& b = config_.behaviors;
  if (agent.reacting) {
    switch (agent.behavior) {
      case Behavior::kSurprised:
        return Eigen::Vector2d::Zero();
      case Behavior::kCurious: {
        // Slowly to the robot, then stands at curious_distance from it.
        const Eigen::Vector2d to_robot = robot_p - self.p_W;
        const double d = to_robot.norm();
        if (d <= b.curious_distance) return Eigen::Vector2d::Zero();
        const Eigen::Vector2d stop = robot_p - b.curious_distance * (to_robot / d);
        return ArriveVelocity(self.p_W, stop, b.curious_speed_factor * agent.v0, config_.tau);
      }
      case Behavior::kThreatening: {
        // Into the robot's path: the point lookahead ahead of it on its motion (toward the
        // agent while the robot stands), and stands there.
        Eigen::Vector2d ahead = Unit(robot_v);
        if (robot_v.norm() < 0.05) ahead = Unit(self.p_W - robot_p);
        const Eigen::Vector2d block = robot_p + b.threatening_lookahead * ahead;
        return ArriveVelocity(self.p_W, block, MaxSpeed(i), config_.tau);
      }
      default:
        break;
    }
  }
  const Agent& owner = agents_[RouteOwner(i)];
  if (owner.finished || owner.wait_until > step_) {
    if (agent.group < 0) return Eigen::Vector2d::Zero();
    // A standing group: member k of n on the circle of group_formation_radius around the
    // waypoint at the bearing 2πk/n, facing it (an F-formation).
    const auto g = static_cast<std::size_t>(agent.group);
    const std::size_t n = group_start_[g + 1] - group_start_[g];
    const double bearing =
        2.0 * std::numbers::pi * static_cast<double>(agent.group_slot) / static_cast<double>(n);
    const Eigen::Vector2d centre = owner.waypoints[static_cast<std::size_t>(self.target)];
    const Eigen::Vector2d slot = centre + config_.group_formation_radius *
                                              Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    return ArriveVelocity(self.p_W, slot, agent.v0, config_.tau);
  }
  return std::nullopt;
}

Eigen::Vector2d Crowd::RobotSocialForce(std::size_t i, const Eigen::Vector2d& robot_p,
                                        const Eigen::Vector2d& robot_v) const {
  const Agent& agent = agents_[i];
  const PedestrianState& self = states_[i];
  const double range2 = config_.neighbour_range * config_.neighbour_range;
  if (!((robot_p - self.p_W).squaredNorm() <= range2)) return Eigen::Vector2d::Zero();
  switch (agent.behavior) {
    case Behavior::kRegular:
    case Behavior::kScared:
    case Behavior::kThreatening:
      // A threatening agent blocks the robot's path but walks around its body to get there,
      // as a person would, rather than through it.
      return SocialForce(self.p_W, self.v_W, robot_p, robot_v);
    case Behavior::kSurprised:
    case Behavior::kCurious:
      // Regular toward the robot until they react (the reaction has its own motion).
      if (agent.reacting) return Eigen::Vector2d::Zero();
      return SocialForce(self.p_W, self.v_W, robot_p, robot_v);
    case Behavior::kImpassive:
      break;
  }
  return Eigen::Vector2d::Zero();
}

Eigen::Vector2d Crowd::ScaredForce(std::size_t i, const Eigen::Vector2d& robot_p) const {
  const BehaviorConfig& b = config_.behaviors;
  const Eigen::Vector2d away = states_[i].p_W - robot_p;
  const double d = away.norm();
  if (d == 0.0) return Eigen::Vector2d::Zero();
  return b.scared_factor * std::exp((b.scared_distance - d) / b.scared_sigma) * (away / d);
}

Eigen::Vector2d Crowd::GroupForce(std::size_t i, const Eigen::Vector2d& e_hat) const {
  const Agent& agent = agents_[i];
  const auto g = static_cast<std::size_t>(agent.group);
  const std::size_t begin = group_start_[g];
  const std::size_t end = group_start_[g + 1];
  const double members = static_cast<double>(end - begin);
  const Eigen::Vector2d& p = states_[i].p_W;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Vector2d repulsion = Eigen::Vector2d::Zero();
  for (std::size_t k = begin; k < end; ++k) {
    const std::size_t j = group_members_[k];
    sum += states_[j].p_W;
    if (j == i) continue;
    const Eigen::Vector2d diff = p - states_[j].p_W;
    if (diff.norm() < config_.group_repulsion_distance) repulsion += diff;
  }
  Eigen::Vector2d force = config_.group_repulsion_factor * repulsion;
  // A standing group holds its formation instead of walking together.
  if (members < 2.0 || Standing(i)) return force;
  // Coherence toward the centre of all members, beyond (members − 1)/2 from it.
  const Eigen::Vector2d to_centre = sum / members - p;
  if (to_centre.norm() >= (members - 1.0) / 2.0) {
    force += config_.group_coherence_factor * Unit(to_centre);
  }
  // Gaze: the centre of the others should lie within the vision angle of the walking
  // direction; beyond it the agent slows down by the rotation it would need.
  const Eigen::Vector2d to_others = (sum - p) / (members - 1.0) - p;
  const double others_dist = to_others.norm();
  if (e_hat.squaredNorm() > 0.0 && others_dist > 0.0) {
    const double angle = std::acos(std::clamp(e_hat.dot(to_others) / others_dist, -1.0, 1.0));
    if (angle > config_.group_vision_angle) {
      force -= config_.group_gaze_factor * (angle - config_.group_vision_angle) * e_hat;
    }
  }
  return force;
}

Eigen::Vector2d Crowd::Acceleration(std::size_t i, const Eigen::Vector2d& robot_p,
                                    const Eigen::Vector2d& robot_v) const {
  const Agent& agent = agents_[i];
  const PedestrianState& self = states_[i];

  Eigen::Vector2d e_hat;
  const Eigen::Vector2d v_desired = DesiredVelocity(i, robot_p, robot_v, &e_hat);
  const Eigen::Vector2d desired = (v_desired - self.v_W) / config_.tau;

  Eigen::Vector2d social = social_[i];
  if (agent.behavior != Behavior::kImpassive) social += RobotSocialForce(i, robot_p, robot_v);

  Eigen::Vector2d obstacle = Eigen::Vector2d::Zero();
  Eigen::Vector2d along_wall = Eigen::Vector2d::Zero();
  if (walls_ != nullptr) {
    Eigen::Vector2d q;
    Eigen::Vector2d wall_direction = Eigen::Vector2d::Zero();
    const double dist = walls_->Nearest(self.p_W, &q, &wall_direction);
    if (std::isfinite(dist) && dist > 0.0) {
      const double gap = dist - self.radius;
      const double magnitude = WallForceMagnitude(gap);
      obstacle = magnitude / dist * (self.p_W - q);
      along_wall = AlongWallForce(self, e_hat, q - self.p_W, dist, wall_direction);
    }
  }

  Eigen::Vector2d random = Eigen::Vector2d::Zero();
  if (!Standing(i)) {
    const double phase = static_cast<double>(step_ % random_period_steps_) /
                         static_cast<double>(random_period_steps_);
    random = agent.random_from + phase * (agent.random_to - agent.random_from);
  }

  Eigen::Vector2d total = desired + config_.social_factor * social +
                          config_.obstacle_factor * obstacle + config_.random_factor * random +
                          along_wall;
  if (agent.behavior == Behavior::kScared && agent.reacting) total += ScaredForce(i, robot_p);
  if (agent.group >= 0) total += GroupForce(i, e_hat);
  return total;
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

void Crowd::BuildNeighbourGrid() {
  const std::size_t n = states_.size();
  Eigen::Vector2d lo = states_.front().p_W;
  Eigen::Vector2d hi = lo;
  for (const PedestrianState& s : states_) {
    lo = lo.cwiseMin(s.p_W);
    hi = hi.cwiseMax(s.p_W);
  }
  // Cells at least neighbour_range wide, so every pair in range lies in the same or adjacent
  // cells; wider when the crowd is spread so far that the cells would not fit the buffers.
  const Eigen::Vector2d extent = hi - lo;
  assert(extent.allFinite());
  double cell = config_.neighbour_range;
  while ((std::floor(extent.x() / cell) + 1.0) * (std::floor(extent.y() / cell) + 1.0) >
         static_cast<double>(grid_capacity_)) {
    cell *= 2.0;
  }
  grid_origin_ = lo;
  grid_cell_ = cell;
  grid_nx_ = static_cast<int>(std::floor(extent.x() / cell)) + 1;
  grid_ny_ = static_cast<int>(std::floor(extent.y() / cell)) + 1;
  const auto cells = static_cast<std::size_t>(grid_nx_) * static_cast<std::size_t>(grid_ny_);
  std::fill(grid_start_.begin(), grid_start_.begin() + static_cast<std::ptrdiff_t>(cells + 1), 0);
  for (std::size_t i = 0; i < n; ++i) {
    agent_cell_[i] = CellOf(states_[i].p_W);
    ++grid_start_[agent_cell_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) grid_start_[c + 1] += grid_start_[c];
  // Counting sort by cell, agents in index order within a cell.
  std::copy(grid_start_.begin(), grid_start_.begin() + static_cast<std::ptrdiff_t>(cells),
            grid_fill_.begin());
  for (std::size_t i = 0; i < n; ++i) grid_agents_[grid_fill_[agent_cell_[i]]++] = i;
}

std::size_t Crowd::CellOf(const Eigen::Vector2d& p) const {
  const auto ix =
      std::clamp(static_cast<int>((p.x() - grid_origin_.x()) / grid_cell_), 0, grid_nx_ - 1);
  const auto iy =
      std::clamp(static_cast<int>((p.y() - grid_origin_.y()) / grid_cell_), 0, grid_ny_ - 1);
  return static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid_nx_) +
         static_cast<std::size_t>(ix);
}

void Crowd::ComputePairForces() {
  const std::size_t n = states_.size();
  if (n == 0) return;
  std::fill(neighbour_bits_.begin(), neighbour_bits_.end(), std::uint64_t{0});
  BuildNeighbourGrid();
  // Each unordered pair once: a cell's agents against the later ones of the same cell and all
  // of the four cells east, north-west, north and north-east of it.
  constexpr int kForward[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (int cy = 0; cy < grid_ny_; ++cy) {
    for (int cx = 0; cx < grid_nx_; ++cx) {
      const std::size_t c = GridCell(cx, cy);
      for (std::size_t k = grid_start_[c]; k < grid_start_[c + 1]; ++k) {
        const std::size_t i = grid_agents_[k];
        MarkNear(i, k + 1, grid_start_[c + 1]);
        for (const auto& offset : kForward) {
          const int x = cx + offset[0];
          const int y = cy + offset[1];
          if (x < 0 || x >= grid_nx_ || y >= grid_ny_) continue;
          const std::size_t other = GridCell(x, y);
          MarkNear(i, grid_start_[other], grid_start_[other + 1]);
        }
      }
    }
  }
  // Members of a standing group hold their formation slots: among them only the group
  // repulsion acts (the social force's sideways term, which flips sign across a neighbour's
  // bearing, kept a ring of standing members circling its slots).
  for (std::size_t i = 0; i < n; ++i) {
    social_[i] = Eigen::Vector2d::Zero();
    formation_[i] = agents_[i].group >= 0 && Standing(i) ? agents_[i].group : -1;
  }
  // The pairs i < j in lexicographic order: every agent then receives its forces in the index
  // order of the neighbour (those from lower indices while they are the pair's i, then those
  // from higher ones), the order of the sum over neighbours j = 0 … n − 1.
  pair_count_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t* row = neighbour_bits_.data() + i * neighbour_words_;
    const std::size_t first = i / 64;
    for (std::size_t w = first; w < neighbour_words_; ++w) {
      // In i's own word only the bits above i.
      std::uint64_t bits = w == first ? row[w] & ~((std::uint64_t{2} << (i % 64)) - 1) : row[w];
      for (; bits != 0; bits &= bits - 1) {
        PairBlock& q = pairs_;
        q.i[q.count] = static_cast<std::uint32_t>(i);
        q.j[q.count] = static_cast<std::uint32_t>(64 * w + std::countr_zero(bits));
        if (++q.count == kPairBlock) FlushPairs();
      }
    }
  }
  FlushPairs();
}

void Crowd::MarkNear(std::size_t i, std::size_t begin, std::size_t end) {
  const double range2 = config_.neighbour_range * config_.neighbour_range;
  const Eigen::Vector2d p = states_[i].p_W;
  for (std::size_t k = begin; k < end; ++k) {
    const std::size_t j = grid_agents_[k];
    // Whether j is in range is as good as random: the bits are or-ed with the test's outcome
    // (no branch on it).
    const std::uint64_t near = !((states_[j].p_W - p).squaredNorm() > range2) ? 1 : 0;
    neighbour_bits_[i * neighbour_words_ + j / 64] |= near << (j % 64);
    neighbour_bits_[j * neighbour_words_ + i / 64] |= near << (i % 64);
  }
}

void Crowd::FlushPairs() {
  PairBlock& q = pairs_;
  const auto m = static_cast<Eigen::Index>(q.count);
  if (m == 0) return;
  for (Eigen::Index k = 0; k < m; ++k) {
    const PedestrianState& a = states_[q.i[static_cast<std::size_t>(k)]];
    const PedestrianState& b = states_[q.j[static_cast<std::size_t>(k)]];
    q.dx[k] = b.p_W.x() - a.p_W.x();
    q.dy[k] = b.p_W.y() - a.p_W.y();
    q.dvx[k] = a.v_W.x() - b.v_W.x();
    q.dvy[k] = a.v_W.y() - b.v_W.y();
  }
  // SocialForce up to the angle, a block of pairs at a time in SIMD lanes: the same IEEE
  // operations in the same order per pair (square roots and quotients round exactly in a lane
  // as in a scalar register), so every pair's force is bit-identical to SocialForce's.
  // All lanes, the unused ones too (finite or NaN, never read): fixed-size loops without
  // peeling.
  q.dist = (q.dx.square() + q.dy.square()).sqrt();
  q.dhx = q.dx / q.dist;
  q.dhy = q.dy / q.dist;
  q.tx = SF::kLambda * q.dvx + q.dhx;
  q.ty = SF::kLambda * q.dvy + q.dhy;
  q.length = (q.tx.square() + q.ty.square()).sqrt();
  q.tx /= q.length;
  q.ty /= q.length;
  q.cross = q.tx * q.dhy - q.ty * q.dhx;
  q.dot = q.tx * q.dhx + q.ty * q.dhy;
  // The angles first, in a loop of their own: no call waits for the one before.
  for (Eigen::Index k = 0; k < m; ++k) q.theta[k] = std::atan2(q.cross[k], q.dot[k]);
  for (Eigen::Index k = 0; k < m; ++k) {
    Eigen::Vector2d f = Eigen::Vector2d::Zero();  // coincident, or no interaction direction
    if (q.dist[k] != 0.0 && q.length[k] != 0.0) {
      f = ForceFromGeometry(q.dist[k], Eigen::Vector2d(q.tx[k], q.ty[k]), q.length[k], q.theta[k]);
    }
    const std::size_t i = q.i[static_cast<std::size_t>(k)];
    const std::size_t j = q.j[static_cast<std::size_t>(k)];
    // The force on j from i is the exact negation of the force on i from j (every operation of
    // SocialForce is odd in the swap: the differences and quotients change sign, the angle and
    // the exponentials do not; zeros may differ in sign only, which no sum from +0 sees).
    if (formation_[i] < 0 || agents_[j].group != formation_[i]) social_[i] += f;
    if (formation_[j] < 0 || agents_[i].group != formation_[j]) social_[j] -= f;
  }
  pair_count_ += q.count;
  q.count = 0;
}

double Crowd::TurnToward(double yaw, double wanted) const {
  const double max_turn = SF::kMaxTurnRate * dt_;
  const double turn =
      std::clamp(std::remainder(wanted - yaw, 2.0 * std::numbers::pi), -max_turn, max_turn);
  return std::remainder(yaw + turn, 2.0 * std::numbers::pi);
}

void Crowd::UpdateVelocities(const Eigen::Vector2d& robot_p, const Eigen::Vector2d& robot_v) {
  for (std::size_t i = 0; i < states_.size(); ++i) UpdateDiscreteState(i, robot_p);
  ComputePairForces();
  for (std::size_t i = 0; i < states_.size(); ++i) accel_[i] = Acceleration(i, robot_p, robot_v);
  for (std::size_t i = 0; i < states_.size(); ++i) {
    PedestrianState& state = states_[i];
    Eigen::Vector2d v = state.v_W + dt_ * accel_[i];
    const double speed = v.norm();
    const double v_max = MaxSpeed(i);
    if (speed > v_max) v *= std::sqrt(v_max * speed) / speed;  // pedsim's soft cap
    state.v_W = v;
    if (agents_[i].reacting && agents_[i].behavior == Behavior::kSurprised) {
      const Eigen::Vector2d to_robot = robot_p - state.p_W;
      if (to_robot.squaredNorm() > 0.0) {
        state.yaw = TurnToward(state.yaw, std::atan2(to_robot.y(), to_robot.x()));
      }
    } else if (speed > SF::kHeadingSpeed) {
      state.yaw = TurnToward(state.yaw, std::atan2(v.y(), v.x()));
    }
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
