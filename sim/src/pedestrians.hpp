// SPDX-License-Identifier: MIT
#pragma once

// Social-force pedestrians in the pedsim style (arena-benchmark-notes §3.3–3.4), pure C++.
//
// Per step: every agent first updates its own discrete state (waypoint switch on arrival,
// walk/run toggle, random-force key frame), then all forces are computed from the same snapshot
// of positions and velocities, then all velocities are integrated (two-phase update). Positions
// are advanced by the caller: the World lets Box2D move the bodies so walls stop them, tests
// without physics call AdvancePositions().
//
// Choices (documented here, asserted by tests):
//   * social distance is centre to centre (Arena's effective SFM radius is 0, notes §3.2); the
//     wall force uses the body radius: magnitude min(1/(dist − r), 10), 10 when dist ≤ r (or
//     pedsim's reference exp(−(dist − r)/σ) with obstacle_sigma σ > 0);
//   * waypoints are visited in a loop i → i+1 mod N (ping-pong with two), first target index 1;
//   * pedsim's "stuck" rule (notes §3.4) on two timers of stuck_period each: one samples |v|²
//     (the body's velocity after physics) into the agent's ring, the other checks the full
//     ring's mean and, when it is below stuck_mean_speed_sq, moves the target on one waypoint,
//     sets the agent walking and delays its next check by stuck_backoff. The ring is kept, so an
//     agent that stays slow switches again after period + backoff;
//   * pedsim's force along walls as pedsim_simulator computes it: the speed, the centre's
//     distance to the nearest wall point and the angle between the desired direction and that
//     point decide; the push follows the nearest segment, unweighted by obstacle_factor;
//   * the one-cycle force latency of pedsim_agents is not modelled.
// Randomness: one Rng per agent, seeded SplitSeed(root, kPedestrians, index), so results do
// not depend on update order.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "dgap/sim/random.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/social_force.hpp"
#include "dgap/sim/world.hpp"
#include "laser.hpp"

namespace dgap::sim {

/// Constants of the Moussaïd–Helbing social force as used by pedsim.
struct SocialForceConstants {
  static constexpr double kLambda = 2.0;         ///< weight of the relative velocity
  static constexpr double kGamma = 0.35;         ///< interaction range scale
  static constexpr double kN = 2.0;              ///< angular decay of the sideways term
  static constexpr double kNPrime = 3.0;         ///< angular decay of the braking term
  static constexpr double kMaxWallForce = 10.0;  ///< wall force cap [m/s²]
  static constexpr double kRandomPeriod = 1.0;   ///< random force key-frame period [s]
  /// The heading follows the velocity only above this speed [m/s]: slower motion (a body held
  /// against a wall, the along-wall push's step-to-step chatter there) does not turn a person,
  /// which with the leg body would swing the legs through the wall.
  static constexpr double kHeadingSpeed = 0.05;
  /// Fastest turn of the heading [rad/s]: the leg body turns with it, and a leg swung in one
  /// step through a zero-thickness wall would be pushed out on the far side.
  static constexpr double kMaxTurnRate = 3.141592653589793;
};

class Crowd {
 public:
  /// @param walls nearest-wall queries; may be null (no wall force)
  /// @param dt    step [s]; periods are rounded to whole steps
  Crowd(const PedestrianConfig& config, std::span<const AgentSpec> agents, std::uint64_t root_seed,
        double dt, const WallIndex* walls);

  /// Phases 1 and 2: all forces from the current state, then all velocities. Positions are
  /// unchanged. `robot` is included as a neighbour when config.react_to_robot. Does not allocate.
  void UpdateVelocities(const Eigen::Vector2d& robot_p, const Eigen::Vector2d& robot_v);

  /// p ← p + dt·v for every agent (for use without a physics engine).
  void AdvancePositions();

  /// Overwrites agent i's body state after the physics engine moved it.
  void SetBodyState(std::size_t i, const Eigen::Vector2d& p, const Eigen::Vector2d& v);

  std::span<const PedestrianState> states() const { return states_; }
  std::size_t size() const { return states_.size(); }
  /// Waypoint switches agent i made because the stuck rule fired.
  int StuckSwitches(std::size_t i) const { return agents_[i].stuck_switches; }
  /// Speed limit of agent i now [m/s]: v0, or run_factor·v0 while running.
  double MaxSpeed(std::size_t i) const;

 private:
  struct Agent {
    std::vector<Eigen::Vector2d> waypoints;
    Rng rng;
    Eigen::Vector2d random_from{0.0, 0.0};  ///< random force at the last key frame
    Eigen::Vector2d random_to{0.0, 0.0};    ///< random force at the next key frame
    std::int64_t stuck_samples{0};          ///< |v|² samples recorded so far
    std::int64_t next_stuck_check{0};       ///< step of the next stuck check
    int stuck_switches{0};                  ///< waypoint switches by the stuck rule
  };

  void UpdateDiscreteState(std::size_t i);
  /// Fills neighbours_ and pair_force_ from the current snapshot.
  void ComputePairForces();
  /// pedsim's stuck rule for agent i at this step (both of its timers).
  void ApplyStuckRule(std::size_t i);
  Eigen::Vector2d Acceleration(std::size_t i, const Eigen::Vector2d& robot_p,
                               const Eigen::Vector2d& robot_v) const;
  /// The nearest-wall repulsion at the gap g = distance − radius [m/s², unweighted].
  double WallForceMagnitude(double gap) const;
  /// pedsim's push along the nearest wall for an agent that walks into it (PedestrianConfig
  /// along_wall_*); `to_wall` = nearest wall point − p, `wall_dist` its length.
  Eigen::Vector2d AlongWallForce(const PedestrianState& self, const Eigen::Vector2d& e_hat,
                                 const Eigen::Vector2d& to_wall, double wall_dist,
                                 const Eigen::Vector2d& wall_direction) const;
  /// `yaw` turned toward `wanted` by at most kMaxTurnRate·dt [rad].
  double TurnToward(double yaw, double wanted) const;
  static Eigen::Vector2d DrawRandomForce(Rng* rng);

  PedestrianConfig config_;
  double dt_;
  const WallIndex* walls_;
  std::int64_t random_period_steps_;
  std::int64_t toggle_period_steps_;
  std::int64_t stuck_period_steps_;
  std::int64_t stuck_backoff_steps_;
  std::size_t stuck_window_;  ///< ring length; 0 = rule off
  double cos_along_wall_angle_;
  std::int64_t step_{0};
  std::vector<Agent> agents_;
  std::vector<PedestrianState> states_;
  std::vector<Eigen::Vector2d> accel_;  ///< phase-1 results, sized once
  /// SocialForce on i from j at [i·n + j] where neighbours_ is set, n × n, sized once. Each pair
  /// is evaluated once: the force on j from i is the exact negation of the force on i from j
  /// (every operation of SocialForce is odd in the swap: the differences and quotients change
  /// sign, the angle and the exponentials do not; zeros may differ in sign only, which no sum
  /// from +0 sees).
  std::vector<Eigen::Vector2d> pair_force_;
  /// 1 where i and j are distinct and within neighbour_range of each other (symmetric).
  std::vector<std::uint8_t> neighbours_;
  std::vector<double> stuck_ring_;      ///< agent i's |v|² ring at [i·window, (i+1)·window)
};

}  // namespace dgap::sim
