// SPDX-License-Identifier: MIT
#include "dgap/sim/world.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "box2d_backend.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/random.hpp"
#include "laser.hpp"
#include "pedestrians.hpp"

namespace dgap::sim {

namespace {

/// Cell edge of the wall index [m]: small enough that a laser cell holds a few wall segments of
/// a 0.05 m ROS map, large enough that a 5 m ray crosses few cells (tuned in bench/sim_bench).
constexpr double kWallCellSize = 0.5;
/// The robot touches a wall when its centre is closer than radius + this [m]. Walls have no
/// Box2D skin, so a disc pressed against a wall rests up to the 5 mm linear slop inside it; a
/// disc that has left keeps a visible gap.
constexpr double kWallContactTolerance = 1e-3;

std::string Point(const Eigen::Vector2d& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.3f, %.3f)", p.x(), p.y());
  return buffer;
}

/// Throws unless p is inside the map extent, not inside a wall (an occupied grid cell, when the
/// map has a grid) and at least `clearance` from every wall; the error names `key` at its line.
void CheckFreePoint(const StaticMap& map, const WallIndex& walls, const Scenario& scenario,
                    const std::string& key, const Eigen::Vector2d& p, double clearance) {
  const std::string& file = scenario.source;
  const int line = scenario.LineOf(key);
  const std::string written = scenario.KeyOf(key);
  const bool inside = p.allFinite() && p.x() >= map.min.x() && p.y() >= map.min.y() &&
                      p.x() <= map.max.x() && p.y() <= map.max.y();
  if (!inside) {
    throw InputError(
        file, line, written,
        Point(p) + " is outside the map extent " + Point(map.min) + " to " + Point(map.max));
  }
  const OccupancyGrid& grid = map.grid;
  if (grid.width > 0 && grid.height > 0) {
    const auto ix = static_cast<int>(std::floor((p.x() - grid.origin.x()) / grid.resolution));
    const auto iy = static_cast<int>(std::floor((p.y() - grid.origin.y()) / grid.resolution));
    if (grid.Occupied(ix, iy)) {
      char at[96];
      std::snprintf(at, sizeof at, "inside a wall at (%.2f, %.2f)", p.x(), p.y());
      throw InputError(file, line, written, at);
    }
  }
  const double distance = walls.Nearest(p, nullptr);
  // A point exactly at the clearance passes whatever rounding the wall coordinates carry
  // (pixel-map walls sit at origin + k·resolution).
  if (distance < clearance - 1e-9) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, " is %.3f m from a wall; it needs at least %.3f m",
                  distance, clearance);
    throw InputError(file, line, written, Point(p) + buffer);
  }
}

void ValidateGeometry(const StaticMap& map, const WallIndex& walls, const Scenario& scenario,
                      const SimConfig& config) {
  const std::string& file = scenario.source;
  CheckFreePoint(map, walls, scenario, "robot.start", scenario.start, config.robot.radius);
  CheckFreePoint(map, walls, scenario, "robot.goal", scenario.goal, config.robot.radius);
  for (std::size_t i = 0; i < scenario.agents.size(); ++i) {
    const std::string agent = "agents[" + std::to_string(i) + "]";
    const auto& waypoints = scenario.agents[i].waypoints;
    if (waypoints.empty()) throw InputError(file, 0, agent + ".waypoints", "has no waypoint");
    for (std::size_t k = 0; k < waypoints.size(); ++k) {
      CheckFreePoint(map, walls, scenario, agent + ".waypoints[" + std::to_string(k) + "]",
                     waypoints[k], scenario.agents[i].radius.value_or(config.pedestrians.radius));
    }
  }
}

double Clamp(double x, double limit) { return std::clamp(x, -limit, limit); }

std::uint64_t HashWord(std::uint64_t h, double x) {
  return Mix64(h ^ std::bit_cast<std::uint64_t>(x));
}

}  // namespace

struct World::Impl {
  Impl(const StaticMap& map_in, const Scenario& scenario, const SimConfig& config_in,
       std::unique_ptr<WallIndex> walls_in)
      : map(map_in),
        config(config_in),
        walls(std::move(walls_in)),
        crowd(config.pedestrians, scenario.agents, scenario.seed, config.physics_dt, walls.get()),
        physics(map.walls, config.robot, scenario.start, config.pedestrians, crowd.states()),
        laser(config.laser, SplitSeed(scenario.seed, Stream::kLaserNoise)) {
    robot.p_W = physics.RobotPosition();
    robot.yaw = scenario.start_yaw;
    const std::size_t per_pedestrian = config.pedestrians.body == PedestrianBody::kLegs ? 2 : 1;
    circles.resize(crowd.size() * per_pedestrian);
    ReadBack();
  }

  void ReadBack() {
    robot.p_W = physics.RobotPosition();
    robot.v_W = physics.RobotVelocity();
    for (std::size_t i = 0; i < crowd.size(); ++i) {
      crowd.SetBodyState(i, physics.PedestrianPosition(i), physics.PedestrianVelocity(i));
    }
  }

  void TrackVelocity(const VelocityCommand& command) {
    if (config.robot.model == RobotModel::kDiffDrive) return TrackUnicycle(command);
    const RobotConfig& rc = config.robot;
    const double dt = config.physics_dt;
    Eigen::Vector2d v = robot.v_W;
    for (int axis = 0; axis < 2; ++axis) {
      const double a = Clamp(rc.velocity_gain * (command.v_W[axis] - v[axis]), rc.max_accel);
      v[axis] = Clamp(v[axis] + dt * a, rc.max_speed);
    }
    robot.a_W = (v - robot.v_W) / dt;
    TrackYawRate(command.yaw_rate);
    robot.yaw = std::remainder(robot.yaw + dt * robot.yaw_rate, 2.0 * std::numbers::pi);
    physics.SetRobotVelocity(v);
  }

  void TrackYawRate(double yaw_rate_cmd) {
    const RobotConfig& rc = config.robot;
    const double alpha =
        Clamp(rc.velocity_gain * (yaw_rate_cmd - robot.yaw_rate), rc.max_yaw_accel);
    robot.yaw_rate = Clamp(robot.yaw_rate + config.physics_dt * alpha, rc.max_yaw_rate);
  }

  /// The unicycle: forward speed v and yaw rate ω tracked by the same P law within their limits,
  /// then one step of the exact arc. Box2D integrates p += dt·v_W, so v_W is the arc's chord over
  /// dt: length v·dt·sinc(ω·dt/2) along the mean heading yaw + ω·dt/2.
  void TrackUnicycle(const VelocityCommand& command) {
    const RobotConfig& rc = config.robot;
    const double dt = config.physics_dt;
    // The wheel speed the last step realised: Box2D's velocity along the chord it was given
    // (less than commanded when a wall held the body).
    const double speed = chord_scale > 0.0 ? robot.v_W.dot(chord_W) / chord_scale : 0.0;
    const Eigen::Vector2d heading(std::cos(robot.yaw), std::sin(robot.yaw));
    const double a = Clamp(rc.velocity_gain * (command.v_W.dot(heading) - speed), rc.max_accel);
    const double v = std::clamp(speed + dt * a, rc.min_speed, rc.max_speed);
    TrackYawRate(command.yaw_rate);
    const double half_turn = 0.5 * dt * robot.yaw_rate;
    const double mid = robot.yaw + half_turn;
    chord_W = Eigen::Vector2d(std::cos(mid), std::sin(mid));
    chord_scale = half_turn == 0.0 ? 1.0 : std::sin(half_turn) / half_turn;
    const Eigen::Vector2d v_W = v * chord_scale * chord_W;
    robot.a_W = (v_W - robot.v_W) / dt;
    robot.yaw = std::remainder(robot.yaw + 2.0 * half_turn, 2.0 * std::numbers::pi);
    physics.SetRobotVelocity(v_W);
  }

  /// Pedestrian bodies as the laser and the contact check see them.
  void UpdateCircles() {
    const PedestrianConfig& pc = config.pedestrians;
    const auto peds = crowd.states();
    for (std::size_t i = 0; i < peds.size(); ++i) {
      if (pc.body == PedestrianBody::kDisc) {
        circles[i] = Circle{peds[i].p_W, peds[i].radius};
      } else {
        const Eigen::Vector2d across(-std::sin(peds[i].yaw), std::cos(peds[i].yaw));
        circles[2 * i] = Circle{peds[i].p_W + pc.leg_offset * across, pc.leg_radius};
        circles[2 * i + 1] = Circle{peds[i].p_W - pc.leg_offset * across, pc.leg_radius};
      }
    }
  }

  /// Index of the pedestrian a body circle belongs to.
  std::size_t PedestrianOf(std::size_t circle) const {
    return config.pedestrians.body == PedestrianBody::kDisc ? circle : circle / 2;
  }

  /// Whether the robot touches anything now; when it does, describes the body touched
  /// in `out` (the nearest touching pedestrian circle, else the nearest wall).
  bool RobotTouches(ContactEvent* out) const {
    const double r = config.robot.radius;
    std::size_t touched = circles.size();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const double d2 = (circles[i].centre - robot.p_W).squaredNorm();
      const double reach = r + circles[i].radius;
      if (d2 < reach * reach && d2 < best) {
        best = d2;
        touched = i;
      }
    }
    Eigen::Vector2d closest = robot.p_W;
    const double wall = walls->Nearest(robot.p_W, &closest);
    if (touched == circles.size() && !(wall < r + kWallContactTolerance)) return false;
    out->time = static_cast<double>(steps) * config.physics_dt;
    out->p_W = robot.p_W;
    out->robot_speed = robot.v_W.norm();
    Eigen::Vector2d toward = Eigen::Vector2d::Zero();
    if (touched < circles.size()) {
      const std::size_t k = PedestrianOf(touched);
      out->other = ContactBody::kPedestrian;
      out->pedestrian = static_cast<int>(k);
      toward = circles[touched].centre - robot.p_W;
      const double d = toward.norm();
      out->n_W = d > 0.0 ? Eigen::Vector2d(toward / d) : Eigen::Vector2d::Zero();
      out->other_closing = -crowd.states()[k].v_W.dot(out->n_W);
    } else {
      out->other = ContactBody::kWall;
      out->pedestrian = -1;
      toward = closest - robot.p_W;
      const double d = toward.norm();
      out->n_W = d > 0.0 ? Eigen::Vector2d(toward / d) : Eigen::Vector2d::Zero();
      out->other_closing = 0.0;
    }
    out->robot_closing = robot.v_W.dot(out->n_W);
    return true;
  }

  StaticMap map;
  SimConfig config;
  std::unique_ptr<WallIndex> walls;
  Crowd crowd;
  Box2DBackend physics;
  Laser laser;
  RobotState robot;
  std::vector<Circle> circles;
  // Diff drive: the chord direction and sinc factor of the last step (the realised wheel speed
  // is Box2D's velocity along chord_W over chord_scale; 0 before the first step).
  Eigen::Vector2d chord_W{1.0, 0.0};
  double chord_scale{0.0};
  std::int64_t steps{0};
  int collisions{0};
  bool contact{false};
  ContactEvent event;       // the contact now, when `contact`
  bool new_contact{false};  // `event` began in the last step
};

namespace {

enum class Rule { kPositive, kNonNegative, kNonPositive, kUnitInterval };

/// The rule of every real-valued field, by its VisitFields key (the others are checked below).
constexpr std::pair<std::string_view, Rule> kRealRules[] = {
    {"physics_dt", Rule::kPositive},
    {"robot.radius", Rule::kPositive},
    {"robot.max_speed", Rule::kPositive},
    {"robot.min_speed", Rule::kNonPositive},
    {"robot.max_yaw_rate", Rule::kNonNegative},
    {"robot.velocity_gain", Rule::kPositive},
    {"robot.max_accel", Rule::kPositive},
    {"robot.max_yaw_accel", Rule::kNonNegative},
    {"laser.range_min", Rule::kNonNegative},
    {"laser.noise_stddev", Rule::kNonNegative},
    {"pedestrians.v0", Rule::kNonNegative},
    {"pedestrians.run_factor", Rule::kPositive},
    {"pedestrians.run_toggle_probability", Rule::kUnitInterval},
    {"pedestrians.run_toggle_period", Rule::kPositive},
    {"pedestrians.tau", Rule::kPositive},
    {"pedestrians.arrival_radius", Rule::kPositive},
    {"pedestrians.radius", Rule::kPositive},
    {"pedestrians.leg_radius", Rule::kPositive},
    {"pedestrians.leg_offset", Rule::kNonNegative},
    {"pedestrians.social_factor", Rule::kNonNegative},
    {"pedestrians.obstacle_factor", Rule::kNonNegative},
    {"pedestrians.obstacle_sigma", Rule::kNonNegative},
    {"pedestrians.random_factor", Rule::kNonNegative},
    {"pedestrians.neighbour_range", Rule::kPositive},
    {"pedestrians.stuck_period", Rule::kPositive},
    {"pedestrians.stuck_mean_speed_sq", Rule::kNonNegative},
    {"pedestrians.stuck_backoff", Rule::kNonNegative},
    {"pedestrians.along_wall_factor", Rule::kNonNegative},
    {"pedestrians.along_wall_speed", Rule::kNonNegative},
    {"pedestrians.along_wall_distance", Rule::kNonNegative},
    {"pedestrians.along_wall_angle", Rule::kNonNegative},
    {"pedestrians.group_gaze_factor", Rule::kNonNegative},
    {"pedestrians.group_coherence_factor", Rule::kNonNegative},
    {"pedestrians.group_repulsion_factor", Rule::kNonNegative},
    {"pedestrians.group_repulsion_distance", Rule::kNonNegative},
    {"pedestrians.group_vision_angle", Rule::kNonNegative},
    {"pedestrians.group_formation_radius", Rule::kNonNegative},
    {"pedestrians.behaviors.surprised.range", Rule::kPositive},
    {"pedestrians.behaviors.surprised.duration", Rule::kNonNegative},
    {"pedestrians.behaviors.curious.range", Rule::kPositive},
    {"pedestrians.behaviors.curious.distance", Rule::kNonNegative},
    {"pedestrians.behaviors.curious.speed_factor", Rule::kPositive},
    {"pedestrians.behaviors.curious.duration", Rule::kNonNegative},
    {"pedestrians.behaviors.scared.range", Rule::kPositive},
    {"pedestrians.behaviors.scared.distance", Rule::kNonNegative},
    {"pedestrians.behaviors.scared.factor", Rule::kNonNegative},
    {"pedestrians.behaviors.scared.sigma", Rule::kPositive},
    {"pedestrians.behaviors.scared.speed_factor", Rule::kPositive},
    {"pedestrians.behaviors.threatening.range", Rule::kPositive},
    {"pedestrians.behaviors.threatening.lookahead", Rule::kNonNegative},
    {"pedestrians.behaviors.threatening.speed_factor", Rule::kPositive},
    {"pedestrians.behaviors.threatening.duration", Rule::kNonNegative},
};

void CheckReal(std::string_view key, double x, Violations* v) {
  for (const auto& [name, rule] : kRealRules) {
    if (name != key) continue;
    switch (rule) {
      case Rule::kPositive:
        return Require(std::isfinite(x) && x > 0.0, key, "must be > 0", x, v);
      case Rule::kNonNegative:
        return Require(std::isfinite(x) && x >= 0.0, key, "must be >= 0", x, v);
      case Rule::kNonPositive:
        return Require(std::isfinite(x) && x <= 0.0, key, "must be <= 0", x, v);
      case Rule::kUnitInterval:
        return Require(x >= 0.0 && x <= 1.0, key, "must be in [0, 1]", x, v);
    }
  }
}

}  // namespace

namespace {

constexpr Named<RobotModel> kRobotModels[] = {{RobotModel::kHolonomic, "holonomic"},
                                              {RobotModel::kDiffDrive, "diff_drive"}};
constexpr Named<PedestrianBody> kPedestrianBodies[] = {{PedestrianBody::kDisc, "disc"},
                                                       {PedestrianBody::kLegs, "legs"}};
constexpr Named<CrowdBehavior> kCrowdBehaviors[] = {{CrowdBehavior::kImpassive, "impassive"},
                                                    {CrowdBehavior::kRegular, "regular"},
                                                    {CrowdBehavior::kSurprised, "surprised"},
                                                    {CrowdBehavior::kCurious, "curious"},
                                                    {CrowdBehavior::kScared, "scared"},
                                                    {CrowdBehavior::kThreatening, "threatening"},
                                                    {CrowdBehavior::kMix, "mix"}};

}  // namespace

std::span<const Named<RobotModel>> Names(RobotModel) { return kRobotModels; }
std::span<const Named<PedestrianBody>> Names(PedestrianBody) { return kPedestrianBodies; }
std::span<const Named<CrowdBehavior>> Names(CrowdBehavior) { return kCrowdBehaviors; }

Violations Validate(const SimConfig& c) {
  Violations v;
  VisitFields(c, [&](std::string_view key, const auto& value) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(value)>, double>) {
      CheckReal(key, value, &v);
    }
  });
  Require(!(c.robot.min_speed < -c.robot.max_speed), "robot.min_speed",
          "must be >= -robot.max_speed", c.robot.min_speed, &v);
  Require(c.robot.model == RobotModel::kDiffDrive || c.robot.min_speed == 0.0, "robot.min_speed",
          "must be 0 for a holonomic robot (reverse applies to robot.model diff_drive)",
          c.robot.min_speed, &v);
  Require(c.laser.beams > 0, "laser.beams", "must be > 0", c.laser.beams, &v);
  Require(std::isfinite(c.laser.range_max) && c.laser.range_max > c.laser.range_min,
          "laser.range_max", "must be > laser.range_min", c.laser.range_max, &v);
  const PedestrianConfig& p = c.pedestrians;
  Require(p.stuck_window >= 0 && p.stuck_window <= PedestrianConfig::kMaxStuckWindow,
          "pedestrians.stuck_window",
          "must be in [0, " + std::to_string(PedestrianConfig::kMaxStuckWindow) + "] (0 = off)",
          p.stuck_window, &v);
  Require(!(p.along_wall_angle > std::numbers::pi), "pedestrians.along_wall_angle",
          "must be in [0, pi] [rad]", p.along_wall_angle, &v);
  Require(!p.plan_around_walls, "pedestrians.plan_around_walls",
          "must be false (not implemented yet: pedestrians walk straight at their waypoint)",
          p.plan_around_walls, &v);
  return v;
}

World::World(const StaticMap& map, const Scenario& scenario, const SimConfig& config) {
  if (const Violations violations = Validate(config); !violations.empty()) {
    // The readers validate first and name the origin; this guards other callers. The error
    // carries the first violation's key; its message lists the others too.
    std::string what = Described(violations.front());
    for (std::size_t i = 1; i < violations.size(); ++i) what += "; " + ToString(violations[i]);
    throw InputError("", 0, violations.front().key, what);
  }
  auto walls = std::make_unique<WallIndex>(map.walls, map.min, map.max, kWallCellSize);
  ValidateGeometry(map, *walls, scenario, config);
  impl_ = std::make_unique<Impl>(map, scenario, config, std::move(walls));
}

World::~World() = default;

void World::Step(const VelocityCommand& command) {
  Impl& w = *impl_;
  w.crowd.UpdateVelocities(w.robot.p_W, w.robot.v_W);
  const auto peds = w.crowd.states();
  for (std::size_t i = 0; i < peds.size(); ++i)
    w.physics.SetPedestrian(i, peds[i].v_W, peds[i].yaw);
  w.TrackVelocity(command);
  w.physics.Step(w.config.physics_dt);
  w.ReadBack();
  ++w.steps;
  w.UpdateCircles();
  const bool touching = w.RobotTouches(&w.event);
  w.new_contact = touching && !w.contact;
  if (w.new_contact) ++w.collisions;
  w.contact = touching;
}

void World::Scan(LaserScan* out) {
  Impl& w = *impl_;
  w.UpdateCircles();
  w.laser.Scan(*w.walls, w.circles, w.robot.p_W, w.robot.yaw, out);
}

double World::time() const { return static_cast<double>(impl_->steps) * impl_->config.physics_dt; }
std::int64_t World::step_count() const { return impl_->steps; }
const RobotState& World::robot() const { return impl_->robot; }
std::span<const PedestrianState> World::pedestrians() const { return impl_->crowd.states(); }
int World::collision_count() const { return impl_->collisions; }
std::span<const ContactEvent> World::contact_events() const {
  return impl_->new_contact ? std::span<const ContactEvent>(&impl_->event, 1)
                            : std::span<const ContactEvent>();
}

const char* ToString(RobotModel model) { return NameOf(model); }

const char* ToString(ContactBody body) {
  return body == ContactBody::kPedestrian ? "pedestrian" : "wall";
}
bool World::in_contact() const { return impl_->contact; }
const SimConfig& World::config() const { return impl_->config; }
const StaticMap& World::map() const { return impl_->map; }

const PedestrianState* World::NearestPedestrian() const {
  const PedestrianState* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const PedestrianState& p : impl_->crowd.states()) {
    const double d = (p.p_W - impl_->robot.p_W).squaredNorm();
    if (d < best) {
      best = d;
      nearest = &p;
    }
  }
  return nearest;
}

double World::NearestPedestrianDistance() const {
  const PedestrianState* p = NearestPedestrian();
  return p != nullptr ? (p->p_W - impl_->robot.p_W).norm()
                      : std::numeric_limits<double>::infinity();
}

std::uint64_t World::StateHash() const {
  const RobotState& r = impl_->robot;
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const double x : {r.p_W.x(), r.p_W.y(), r.v_W.x(), r.v_W.y(), r.yaw, r.yaw_rate}) {
    h = HashWord(h, x);
  }
  for (const PedestrianState& p : impl_->crowd.states()) {
    for (const double x : {p.p_W.x(), p.p_W.y(), p.v_W.x(), p.v_W.y()}) h = HashWord(h, x);
  }
  return h;
}

}  // namespace dgap::sim
