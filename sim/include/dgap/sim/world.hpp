// SPDX-License-Identifier: MIT
#pragma once

// The deterministic simulated world: a disc robot (holonomic, or a differential-drive unicycle),
// pedestrians moved by a social-force model, a 360° ray-cast laser that turns with the robot and
// rising-edge collision events. Fixed time step; time =
// step × dt; no clock reads. Box2D types stay inside sim/src (pImpl).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/violation.hpp"

namespace dgap::sim {

/// A config enum's value beside its name in configs and records. Every enum a SimConfig field
/// holds has a Names(Enum) overload listing all its values, which the readers and writers of
/// configs use (one mechanism for every enum: no per-type parsing).
template <class Enum>
struct Named {
  Enum value;
  const char* name;
};

/// The name of `value` in configs ("?" for a value Names does not list).
template <class Enum>
const char* NameOf(Enum value) {
  for (const Named<Enum>& named : Names(value)) {
    if (named.value == value) return named.name;
  }
  return "?";
}

/// How the robot's base turns a velocity command into motion.
enum class RobotModel {
  /// Arena's `rto`: world-frame velocity tracked per axis, yaw independent of motion.
  kHolonomic,
  /// A unicycle (differential drive): the base drives along its heading at forward speed v and
  /// turns at ω. It takes the command's component along its heading as v and its yaw_rate as ω,
  /// and drops the lateral component, as a ROS diff-drive base drops Twist.linear.y.
  kDiffDrive,
};
const char* ToString(RobotModel model);
std::span<const Named<RobotModel>> Names(RobotModel);

/// The robot's body and base; defaults are Arena's holonomic `rto`.
struct RobotConfig {
  RobotModel model{RobotModel::kHolonomic};
  double radius{0.225};  ///< disc radius [m]
  /// Linear speed limit [m/s]: per axis when holonomic, on the forward speed v for diff drive.
  double max_speed{1.0};
  /// Diff drive: the lowest forward speed, ≤ 0 (reverse down to it; 0 = never reverses) [m/s].
  /// Not used by a holonomic robot.
  double min_speed{0.0};
  double max_yaw_rate{1.0};   ///< angular speed limit [rad/s]
  double velocity_gain{5.0};  ///< P gain of the velocity tracker, a = gain·(v_cmd − v) [1/s]
  /// Linear acceleration limit [m/s²]: per axis when holonomic, on dv/dt for diff drive.
  double max_accel{5.0};
  double max_yaw_accel{5.0};  ///< angular acceleration limit [rad/s²]
};

/// 360° laser at the robot centre.
struct LaserConfig {
  int beams{512};            ///< rays over 2π, first at −π, counter-clockwise
  double range_max{5.0};     ///< [m]; a ray with no return reports range_max
  double range_min{0.0};     ///< [m]
  double noise_stddev{0.0};  ///< Gaussian range noise [m], seeded from the episode seed
};

enum class PedestrianBody { kDisc, kLegs };
std::span<const Named<PedestrianBody>> Names(PedestrianBody);

/// Parameters of the reactive behaviours (AgentSpec::behavior; README "Pedestrian behaviours"),
/// after HuNavSim's. Regular agents see the robot as a pedestrian within neighbour_range;
/// each other behaviour but impassive reacts while the robot's centre is within its range of the
/// agent's centre; a reaction with a duration ends after it, and the agent reacts again only
/// once the robot has left the range.
struct BehaviorConfig {
  double surprised_range{4.0};           ///< surprised: reacts within this [m]
  double surprised_duration{4.0};        ///< stands turned to the robot this long [s]
  double curious_range{5.0};             ///< curious: reacts within this [m]
  double curious_distance{1.2};          ///< walks to the robot until this close (centres) [m]
  double curious_speed_factor{0.6};      ///< approach speed = factor·v0
  double curious_duration{20.0};         ///< then goes on after this long [s]
  double scared_range{4.0};              ///< scared: reacts within this [m]
  double scared_distance{2.5};           ///< repulsion factor·exp((distance − d)/sigma) [m]
  double scared_factor{2.0};             ///< repulsion at d = distance [m/s²]
  double scared_sigma{0.5};              ///< decay length of the repulsion [m]
  double scared_speed_factor{1.5};       ///< speed limit ×factor while reacting
  double threatening_range{5.0};         ///< threatening: reacts within this [m]
  double threatening_lookahead{1.0};     ///< walks to this far ahead of the robot on its motion [m]
  double threatening_speed_factor{1.5};  ///< speed limit ×factor while reacting
  double threatening_duration{20.0};     ///< then goes on after this long [s]
};

/// The behaviour of the agents that set none of their own (`sim.pedestrians.behavior`): one of
/// the six for all of them, or kMix: agent i takes the (i mod 6)-th of regular, impassive,
/// surprised, curious, scared, threatening.
enum class CrowdBehavior {
  kImpassive,
  kRegular,
  kSurprised,
  kCurious,
  kScared,
  kThreatening,
  kMix
};
std::span<const Named<CrowdBehavior>> Names(CrowdBehavior);

/// Social-force pedestrians in the pedsim style (arena-benchmark-notes §3.3).
struct PedestrianConfig {
  static constexpr int kMaxStuckWindow = 1000;  ///< largest stuck_window accepted

  double v0{0.5};                      ///< walking desired speed [m/s]
  double run_factor{2.0};              ///< running speed = run_factor·v0
  double run_toggle_probability{0.1};  ///< chance to toggle walk/run per toggle period
  double run_toggle_period{0.5};       ///< [s]
  double tau{0.5};                     ///< relaxation time of the desired force [s]
  double arrival_radius{0.3};          ///< waypoint reached within this distance [m]
  double radius{0.3};                  ///< body radius for laser and collisions [m]
  PedestrianBody body{PedestrianBody::kDisc};
  double leg_radius{0.13};  ///< leg circle radius for kLegs [m]
  double leg_offset{
      0.19};  ///< leg centre distance from the body centre, across the heading, for kLegs [m]
  double social_factor{5.0};    ///< weight of the Moussaïd social force
  double obstacle_factor{1.0};  ///< weight of the nearest-wall repulsion
  /// Law of the nearest-wall repulsion over the gap g = distance − radius: 0 = Arena's
  /// min(1/g, 10) (arena-benchmark-notes §3.3); > 0 = pedsim's reference exp(−g/σ) with this σ
  /// (§3.7: 0.2 m with obstacle_factor 10) [m].
  double obstacle_sigma{0.0};
  double random_factor{0.1};     ///< weight of the random force
  double neighbour_range{10.0};  ///< social interaction range [m]
  bool react_to_robot{false};    ///< treat the robot as one more pedestrian in social forces
  /// Behaviour of every agent that sets none; impassive (the paper's setting) turns regular
  /// with react_to_robot.
  CrowdBehavior behavior{CrowdBehavior::kImpassive};
  bool plan_around_walls{false};  ///< follow an A* path to the next waypoint instead of a line
  // pedsim's "stuck" rule (arena-benchmark-notes §3.4): every stuck_period the agent's |v|² goes
  // into a ring of stuck_window samples; at every later sample, once the ring is full, a mean
  // below stuck_mean_speed_sq sends the agent on to its next waypoint (back to walking) and the
  // next check waits stuck_backoff longer. The ring is kept across a switch.
  double stuck_period{1.5};         ///< time between samples and between checks [s]
  int stuck_window{30};             ///< samples in the ring; 0 turns the rule off
  double stuck_mean_speed_sq{0.3};  ///< stuck below this mean of |v|² [m²/s²]
  double stuck_backoff{10.0};       ///< extra wait before the check after a switch [s]
  // pedsim's force along walls (pedsim_simulator's AlongWallForce, arena-benchmark-notes §3.3):
  // an agent at most along_wall_speed fast whose nearest wall point lies within
  // along_wall_distance of its centre and within along_wall_angle of its desired direction
  // (it walks into that wall) is pushed along the nearest wall segment, toward the end its
  // desired direction points to, with along_wall_factor.
  double along_wall_factor{2.0};    ///< magnitude of the push [m/s²]; 0 turns it off
  double along_wall_speed{0.2};     ///< active at or below this speed [m/s]
  double along_wall_distance{0.6};  ///< active with the nearest wall this close to the centre [m]
  double along_wall_angle{0.3490658503988659};  ///< 20°: wall point this close to the desired
                                                ///< direction [rad]
  // Groups (AgentSpec::group), Moussaïd et al. 2010 as pedsim_simulator implements them; each
  // force is added unweighted by the other factors. Gaze: when the centre of the other members
  // lies more than group_vision_angle off the desired direction, −factor·(angle − vision)·ê.
  // Coherence: factor·(unit vector to the group centre) beyond (members − 1)/2 m from it.
  // Repulsion: factor·(p_i − p_j) for every member j closer than group_repulsion_distance.
  double group_gaze_factor{3.0};                  ///< [m/s² per rad]
  double group_coherence_factor{2.0};             ///< [m/s²]
  double group_repulsion_factor{1.0};             ///< [1/s²]
  double group_repulsion_distance{0.5};           ///< [m]
  double group_vision_angle{1.5707963267948966};  ///< 90°: half field of view [rad]
  double group_formation_radius{0.7};  ///< a standing group's members stand this far from its
                                       ///< centre, facing it (an F-formation) [m]
  BehaviorConfig behaviors;
};

struct SimConfig {
  double physics_dt{0.005};  ///< fixed physics step [s]
  RobotConfig robot;
  LaserConfig laser;
  PedestrianConfig pedestrians;
};

/// Every violated rule, keys as VisitFields names them (empty when valid).
Violations Validate(const SimConfig& config);

/// Calls visit(key, field) for every field of a (const or mutable) SimConfig, keys "group.name"
/// as the record's "config.sim" and `--set sim.…` name them. Adding a field: one line here and
/// its rule in Validate.
template <ConfigOf<SimConfig> Config, class Visitor>
void VisitFields(Config& c, Visitor&& visit) {
  visit("physics_dt", c.physics_dt);
  visit("robot.model", c.robot.model);
  visit("robot.radius", c.robot.radius);
  visit("robot.max_speed", c.robot.max_speed);
  visit("robot.min_speed", c.robot.min_speed);
  visit("robot.max_yaw_rate", c.robot.max_yaw_rate);
  visit("robot.velocity_gain", c.robot.velocity_gain);
  visit("robot.max_accel", c.robot.max_accel);
  visit("robot.max_yaw_accel", c.robot.max_yaw_accel);
  visit("laser.beams", c.laser.beams);
  visit("laser.range_max", c.laser.range_max);
  visit("laser.range_min", c.laser.range_min);
  visit("laser.noise_stddev", c.laser.noise_stddev);
  visit("pedestrians.v0", c.pedestrians.v0);
  visit("pedestrians.run_factor", c.pedestrians.run_factor);
  visit("pedestrians.run_toggle_probability", c.pedestrians.run_toggle_probability);
  visit("pedestrians.run_toggle_period", c.pedestrians.run_toggle_period);
  visit("pedestrians.tau", c.pedestrians.tau);
  visit("pedestrians.arrival_radius", c.pedestrians.arrival_radius);
  visit("pedestrians.radius", c.pedestrians.radius);
  visit("pedestrians.body", c.pedestrians.body);
  visit("pedestrians.leg_radius", c.pedestrians.leg_radius);
  visit("pedestrians.leg_offset", c.pedestrians.leg_offset);
  visit("pedestrians.social_factor", c.pedestrians.social_factor);
  visit("pedestrians.obstacle_factor", c.pedestrians.obstacle_factor);
  visit("pedestrians.obstacle_sigma", c.pedestrians.obstacle_sigma);
  visit("pedestrians.random_factor", c.pedestrians.random_factor);
  visit("pedestrians.neighbour_range", c.pedestrians.neighbour_range);
  visit("pedestrians.react_to_robot", c.pedestrians.react_to_robot);
  visit("pedestrians.behavior", c.pedestrians.behavior);
  visit("pedestrians.plan_around_walls", c.pedestrians.plan_around_walls);
  visit("pedestrians.stuck_period", c.pedestrians.stuck_period);
  visit("pedestrians.stuck_window", c.pedestrians.stuck_window);
  visit("pedestrians.stuck_mean_speed_sq", c.pedestrians.stuck_mean_speed_sq);
  visit("pedestrians.stuck_backoff", c.pedestrians.stuck_backoff);
  visit("pedestrians.along_wall_factor", c.pedestrians.along_wall_factor);
  visit("pedestrians.along_wall_speed", c.pedestrians.along_wall_speed);
  visit("pedestrians.along_wall_distance", c.pedestrians.along_wall_distance);
  visit("pedestrians.along_wall_angle", c.pedestrians.along_wall_angle);
  visit("pedestrians.group_gaze_factor", c.pedestrians.group_gaze_factor);
  visit("pedestrians.group_coherence_factor", c.pedestrians.group_coherence_factor);
  visit("pedestrians.group_repulsion_factor", c.pedestrians.group_repulsion_factor);
  visit("pedestrians.group_repulsion_distance", c.pedestrians.group_repulsion_distance);
  visit("pedestrians.group_vision_angle", c.pedestrians.group_vision_angle);
  visit("pedestrians.group_formation_radius", c.pedestrians.group_formation_radius);
  visit("pedestrians.behaviors.surprised.range", c.pedestrians.behaviors.surprised_range);
  visit("pedestrians.behaviors.surprised.duration", c.pedestrians.behaviors.surprised_duration);
  visit("pedestrians.behaviors.curious.range", c.pedestrians.behaviors.curious_range);
  visit("pedestrians.behaviors.curious.distance", c.pedestrians.behaviors.curious_distance);
  visit("pedestrians.behaviors.curious.speed_factor", c.pedestrians.behaviors.curious_speed_factor);
  visit("pedestrians.behaviors.curious.duration", c.pedestrians.behaviors.curious_duration);
  visit("pedestrians.behaviors.scared.range", c.pedestrians.behaviors.scared_range);
  visit("pedestrians.behaviors.scared.distance", c.pedestrians.behaviors.scared_distance);
  visit("pedestrians.behaviors.scared.factor", c.pedestrians.behaviors.scared_factor);
  visit("pedestrians.behaviors.scared.sigma", c.pedestrians.behaviors.scared_sigma);
  visit("pedestrians.behaviors.scared.speed_factor", c.pedestrians.behaviors.scared_speed_factor);
  visit("pedestrians.behaviors.threatening.range", c.pedestrians.behaviors.threatening_range);
  visit("pedestrians.behaviors.threatening.lookahead",
        c.pedestrians.behaviors.threatening_lookahead);
  visit("pedestrians.behaviors.threatening.speed_factor",
        c.pedestrians.behaviors.threatening_speed_factor);
  visit("pedestrians.behaviors.threatening.duration", c.pedestrians.behaviors.threatening_duration);
}

/// Robot state in the world frame W.
struct RobotState {
  Eigen::Vector2d p_W{0.0, 0.0};  ///< position [m]
  Eigen::Vector2d v_W{0.0, 0.0};  ///< velocity [m/s]
  Eigen::Vector2d a_W{0.0, 0.0};  ///< acceleration applied in the last step [m/s²]
  double yaw{0.0};                ///< heading [rad]
  double yaw_rate{0.0};           ///< [rad/s]
};

struct PedestrianState {
  Eigen::Vector2d p_W{0.0, 0.0};  ///< position [m]
  Eigen::Vector2d v_W{0.0, 0.0};  ///< velocity [m/s]
  double yaw{0.0};                ///< heading: direction of the last non-negligible velocity [rad]
  int target{0};                  ///< index of the waypoint it walks to
  bool running{false};            ///< running at run_factor·v0 instead of walking at v0
  double radius{0.3};             ///< body disc radius: its own or pedestrians.radius [m]
};

/// A laser scan in the robot frame: index i ↔ bearing angle_min + i·angle_increment.
struct LaserScan {
  double angle_min{0.0};
  double angle_increment{0.0};
  double range_min{0.0};
  double range_max{0.0};
  std::vector<double> ranges;  ///< no return = range_max
};

/// What the robot touched.
enum class ContactBody { kWall, kPedestrian };
const char* ToString(ContactBody body);

/// A robot contact that began during a step (a rising edge of "the robot touches something"),
/// as a physics engine's begin-contact event: who was touched, where and how fast they closed.
struct ContactEvent {
  double time{0.0};                       ///< simulated time at the end of the step [s]
  ContactBody other{ContactBody::kWall};  ///< a pedestrian when one touches, else the wall
  int pedestrian{-1};                     ///< index into pedestrians(), −1 for walls
  Eigen::Vector2d p_W{0.0, 0.0};          ///< robot centre [m]
  Eigen::Vector2d n_W{0.0, 0.0};          ///< unit normal robot → touched body [-]
  double robot_speed{0.0};                ///< |v_robot| [m/s]
  double robot_closing{0.0};              ///< v_robot · n [m/s]
  double other_closing{0.0};              ///< −v_pedestrian · n; 0 for walls [m/s]
};

/// Robot velocity command in the world frame. A diff-drive base takes v_W's component along its
/// heading as its forward speed and drops the rest (RobotModel::kDiffDrive).
struct VelocityCommand {
  Eigen::Vector2d v_W{0.0, 0.0};  ///< [m/s]
  double yaw_rate{0.0};           ///< [rad/s]
};

class World final {
 public:
  /// @throws InputError when the scenario's geometry is impossible in this map.
  World(const StaticMap& map, const Scenario& scenario, const SimConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances one physics step of config.physics_dt with the given command. Does not allocate.
  void Step(const VelocityCommand& command);

  /// Ray-casts the laser from the current robot pose into `out` (resized once). Does not
  /// allocate after the first call.
  void Scan(LaserScan* out);

  double time() const;  ///< step_count × dt [s]
  std::int64_t step_count() const;
  const RobotState& robot() const;
  std::span<const PedestrianState> pedestrians() const;
  int collision_count() const;  ///< rising edges of robot contact so far
  /// The contacts that began during the last Step (at most one: contacts are rising edges of
  /// touching anything). Valid until the next Step.
  std::span<const ContactEvent> contact_events() const;
  bool in_contact() const;  ///< robot overlaps a wall or pedestrian now
  /// Distance from the robot centre to the nearest pedestrian centre [m] (+inf with none).
  double NearestPedestrianDistance() const;
  /// The pedestrian whose centre is nearest the robot's (null with none).
  const PedestrianState* NearestPedestrian() const;
  /// Hash of every body's position and velocity bits, for determinism tests.
  std::uint64_t StateHash() const;
  const SimConfig& config() const;
  const StaticMap& map() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dgap::sim
