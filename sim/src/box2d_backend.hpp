// SPDX-License-Identifier: MIT
#pragma once

// The only adapter to Box2D 2.4.1 (its headers appear in box2d_backend.cpp alone).
//
// Bodies: one static body holding every wall as a two-sided b2EdgeShape with zero skin radius
// (so the physical wall is exactly the map segment; a resting disc sinks at most Box2D's
// linear slop, 5 mm, into it), a dynamic disc for the robot, and a dynamic body per pedestrian
// (one disc, or two leg circles across its heading). All bodies have fixed rotation and never
// sleep. Collision filtering: robot and pedestrians collide with walls only. Pedestrians do not
// push each other (the social force keeps them apart, as in pedsim) and the robot drives
// through them physically (as in Arena, notes §3.6); the World detects robot–pedestrian overlap
// geometrically and counts it as a collision.
//
// Velocities are set before each step by the caller; Box2D integrates positions and resolves
// wall contacts, which is what stops a body at a wall. Box2D computes in float.

#include <Eigen/Core>
#include <memory>
#include <span>

#include "dgap/sim/static_map.hpp"
#include "dgap/sim/world.hpp"

namespace dgap::sim {

class Box2DBackend {
 public:
  Box2DBackend(std::span<const Segment> walls, const RobotConfig& robot,
               const Eigen::Vector2d& robot_start, const PedestrianConfig& pedestrians,
               std::span<const PedestrianState> initial_pedestrians);
  ~Box2DBackend();
  Box2DBackend(const Box2DBackend&) = delete;
  Box2DBackend& operator=(const Box2DBackend&) = delete;

  void SetRobotVelocity(const Eigen::Vector2d& v_W);
  /// Velocity for the next step and heading (legs are placed across it).
  void SetPedestrian(std::size_t i, const Eigen::Vector2d& v_W, double yaw);
  void Step(double dt);

  Eigen::Vector2d RobotPosition() const;
  Eigen::Vector2d RobotVelocity() const;
  Eigen::Vector2d PedestrianPosition(std::size_t i) const;
  Eigen::Vector2d PedestrianVelocity(std::size_t i) const;

  /// Reference ray cast through b2World::RayCast: smallest t ≤ t_max where origin + t·dir (dir
  /// unit) hits a wall or pedestrian fixture (never the robot), +inf when none. Slow; for tests.
  double RayCast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double t_max) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dgap::sim
