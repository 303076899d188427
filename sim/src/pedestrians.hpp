// SPDX-License-Identifier: MIT
#pragma once

// Social-force pedestrians in the pedsim style (arena-benchmark-notes §3.3–3.4), pure C++.
//
// Per step: every agent first updates its own discrete state (waypoint switch on arrival, waits,
// walk/run toggle, random-force key frame, its reaction to the robot), then all forces are
// computed from the same snapshot of positions and velocities, then all velocities are
// integrated (two-phase update). Positions are advanced by the caller: the World lets Box2D move
// the bodies so walls stop them, tests without physics call AdvancePositions().
//
// Choices (documented here, asserted by tests):
//   * social distance is centre to centre (Arena's effective SFM radius is 0, notes §3.2); the
//     wall force uses the body radius: magnitude min(1/(dist − r), 10), 10 when dist ≤ r (or
//     pedsim's reference exp(−(dist − r)/σ) with obstacle_sigma σ > 0);
//   * waypoints are visited in the agent's loop order (cycle by default: i → i+1 mod N,
//     ping-pong with two), first target index 1;
//   * pedsim's "stuck" rule (notes §3.4) on two timers of stuck_period each: one samples |v|²
//     (the body's velocity after physics) into the agent's ring, the other checks the full
//     ring's mean and, when it is below stuck_mean_speed_sq, moves the target on one waypoint,
//     sets the agent walking and delays its next check by stuck_backoff. The ring is kept, so an
//     agent that stays slow switches again after period + backoff. An agent that stands on
//     purpose (a wait, the end of a `once` route, a reaction) neither samples nor checks;
//   * pedsim's force along walls as pedsim_simulator computes it: the speed, the centre's
//     distance to the nearest wall point and the angle between the desired direction and that
//     point decide; the push follows the nearest segment, unweighted by obstacle_factor;
//   * a standing agent (waiting, done with a `once` route, or a reaction that stands) wants zero
//     velocity and feels no random force, so it stays where it stopped unless pushed;
//   * the one-cycle force latency of pedsim_agents is not modelled.
// Randomness: one Rng per agent, seeded SplitSeed(root, kPedestrians, index), so results do
// not depend on update order. Behaviours and groups draw no random numbers.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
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
  /// @param agents validated specs (scenario.cpp): at least one waypoint each, group followers
  ///               with their start only
  /// @param walls  nearest-wall queries; may be null (no wall force)
  /// @param dt     step [s]; periods are rounded to whole steps
  Crowd(const PedestrianConfig& config, std::span<const AgentSpec> agents, std::uint64_t root_seed,
        double dt, const WallIndex* walls);

  /// Phases 1 and 2: all forces from the current state, then all velocities. Positions are
  /// unchanged. The robot enters each agent's forces as its behaviour says. Does not allocate.
  void UpdateVelocities(const Eigen::Vector2d& robot_p, const Eigen::Vector2d& robot_v);

  /// p ← p + dt·v for every agent (for use without a physics engine).
  void AdvancePositions();

  /// Overwrites agent i's body state after the physics engine moved it.
  void SetBodyState(std::size_t i, const Eigen::Vector2d& p, const Eigen::Vector2d& v);

  std::span<const PedestrianState> states() const { return states_; }
  std::size_t size() const { return states_.size(); }
  /// Waypoint switches agent i made because the stuck rule fired.
  int StuckSwitches(std::size_t i) const { return agents_[i].stuck_switches; }
  /// Speed limit of agent i now [m/s]: its v0, ×run_factor while running, ×the behaviour's
  /// speed factor while it reacts (scared, threatening).
  double MaxSpeed(std::size_t i) const;
  /// The behaviour agent i follows (its own, else the config's default).
  Behavior behavior(std::size_t i) const { return agents_[i].behavior; }
  /// Whether agent i's reaction to the robot is on now.
  bool Reacting(std::size_t i) const { return agents_[i].reacting; }
  /// Whether agent i wants to stand still now (a wait, the end of a `once` route, a standing
  /// reaction).
  bool Standing(std::size_t i) const;
  /// Pairs of agents within neighbour_range of each other at the last step (a cost indicator
  /// for benchmarks: one social force each).
  std::size_t neighbour_pairs() const { return pair_count_; }

 private:
  struct Agent {
    Rng rng;
    std::vector<Eigen::Vector2d> waypoints;
    std::vector<std::int64_t> wait_steps;  ///< per waypoint; empty = no waits
    WaypointLoop loop{WaypointLoop::kCycle};
    double v0{0.0};
    Behavior behavior{Behavior::kImpassive};
    int group{-1};              ///< index into group_start_, −1 alone
    bool leader{false};         ///< first member of its group: owns the route and its waits
    std::size_t group_slot{0};  ///< its place among the members (0 = the leader)
    Eigen::Vector2d random_from{0.0, 0.0};  ///< random force at the last key frame
    Eigen::Vector2d random_to{0.0, 0.0};    ///< random force at the next key frame
    std::int64_t stuck_samples{0};          ///< |v|² samples recorded so far
    std::int64_t next_stuck_check{0};       ///< step of the next stuck check
    int stuck_switches{0};                  ///< waypoint switches by the stuck rule
    int direction{1};                       ///< shuttle: +1 forward, −1 back
    std::int64_t wait_until{-1};            ///< standing at its target until this step
    bool finished{false};                   ///< `once` route done: stands
    bool reacting{false};                   ///< reaction to the robot on
    bool armed{true};                       ///< may react (re-armed when the robot leaves)
    std::int64_t reaction_end{0};           ///< step its timed reaction ends
  };

  void UpdateDiscreteState(std::size_t i, const Eigen::Vector2d& robot_p);
  /// Arrival, waits and the loop order of a walker (or group leader) i.
  void UpdateRoute(std::size_t i);
  void UpdateReaction(std::size_t i, const Eigen::Vector2d& robot_p);
  /// The waypoint index after `target` in agent i's loop order (updates its direction and
  /// `finished`).
  int NextTarget(std::size_t i, int target);
  /// Fills neighbour_bits_ with the pairs within neighbour_range, found on a uniform grid, and
  /// social_ with every agent's sum of their social forces.
  void ComputePairForces();
  /// Marks agent i and each agent grid_agents_[begin, end) within neighbour_range of it as
  /// neighbours.
  void MarkNear(std::size_t i, std::size_t begin, std::size_t end);
  /// Evaluates the queued pairs, adds each force to both agents' social_ sums and empties the
  /// block.
  void FlushPairs();
  /// Sorts the agents into the grid's cells (at least neighbour_range wide) over their
  /// bounding box. Does not allocate.
  void BuildNeighbourGrid();
  std::size_t CellOf(const Eigen::Vector2d& p) const;
  std::size_t GridCell(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid_nx_) +
           static_cast<std::size_t>(ix);
  }
  /// pedsim's stuck rule for agent i at this step (both of its timers).
  void ApplyStuckRule(std::size_t i);
  /// The agent whose route and waits agent i follows (itself, or its group's leader).
  std::size_t RouteOwner(std::size_t i) const;
  /// Velocity agent i wants now [m/s]; `e_hat` = its walking direction (to its waypoint, as
  /// pedsim's desired direction; else the unit desired velocity).
  Eigen::Vector2d DesiredVelocity(std::size_t i, const Eigen::Vector2d& robot_p,
                                  const Eigen::Vector2d& robot_v, Eigen::Vector2d* e_hat) const;
  /// The velocity of a reaction with its own motion or of standing; none when agent i walks
  /// its route.
  std::optional<Eigen::Vector2d> ReactionOrStandVelocity(std::size_t i,
                                                         const Eigen::Vector2d& robot_p,
                                                         const Eigen::Vector2d& robot_v) const;
  /// The robot as one more neighbour in agent i's social force, as its behaviour sees it
  /// (unweighted; zero for impassive agents and during a reaction with its own motion).
  Eigen::Vector2d RobotSocialForce(std::size_t i, const Eigen::Vector2d& robot_p,
                                   const Eigen::Vector2d& robot_v) const;
  /// A reacting scared agent's extra push away from the robot [m/s²].
  Eigen::Vector2d ScaredForce(std::size_t i, const Eigen::Vector2d& robot_p) const;
  /// pedsim's group gaze, coherence and repulsion on member i walking along e_hat.
  Eigen::Vector2d GroupForce(std::size_t i, const Eigen::Vector2d& e_hat) const;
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
  /// Sum over the neighbours j in index order of the social force on i from j (none from
  /// members of i's own group while it stands in formation), this step's, sized once.
  std::vector<Eigen::Vector2d> social_;
  std::vector<int> formation_;  ///< the group agent i stands in formation with this step, or −1
  std::size_t pair_count_{0};   ///< pairs within neighbour_range this step
  /// Row i (neighbour_words_ words, bit j % 64 of word j / 64) has bit j set where i and j are
  /// distinct and within neighbour_range of each other (symmetric). A row's set bits give the
  /// neighbours in index order without visiting the others.
  std::vector<std::uint64_t> neighbour_bits_;
  std::size_t neighbour_words_{0};
  /// Pairs evaluated together, in structure-of-arrays form for SIMD lanes.
  static constexpr std::size_t kPairBlock = 64;
  struct PairBlock {
    using Lanes = Eigen::Array<double, kPairBlock, 1>;
    std::size_t count{0};
    /// Agent indices, i < j.
    std::array<std::uint32_t, kPairBlock> i{};
    std::array<std::uint32_t, kPairBlock> j{};
    Lanes dx{Lanes::Zero()}, dy{Lanes::Zero()};    ///< p_j − p_i [m]
    Lanes dvx{Lanes::Zero()}, dvy{Lanes::Zero()};  ///< v_i − v_j [m/s]
    Lanes dist;                                    ///< |p_j − p_i| [m]
    Lanes dhx, dhy;                                ///< unit direction to the neighbour
    Lanes tx, ty;                                  ///< unit interaction direction
    Lanes length;                                  ///< interaction length before normalising
    Lanes cross, dot;  ///< sine and cosine parts of the angle from t̂ to d̂
    Lanes theta;       ///< the angle from t̂ to d̂ [rad]
  };
  PairBlock pairs_;
  // The neighbour grid of this step, buffers sized once (grid_capacity_ cells at most).
  std::size_t grid_capacity_{0};
  Eigen::Vector2d grid_origin_{0.0, 0.0};
  double grid_cell_{1.0};
  int grid_nx_{1};
  int grid_ny_{1};
  std::vector<std::size_t> grid_start_;   ///< agents of cell c: grid_agents_[start[c], start[c+1])
  std::vector<std::size_t> grid_fill_;    ///< counting-sort cursors
  std::vector<std::size_t> grid_agents_;  ///< agent indices by cell
  std::vector<std::size_t> agent_cell_;   ///< cell of agent i
  std::vector<double> stuck_ring_;        ///< agent i's |v|² ring at [i·window, (i+1)·window)
  /// Members of group g: group_members_[group_start_[g] … group_start_[g + 1]), by index.
  std::vector<std::size_t> group_start_;
  std::vector<std::size_t> group_members_;
};

}  // namespace dgap::sim
