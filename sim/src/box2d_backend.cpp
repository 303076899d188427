// SPDX-License-Identifier: MIT
#include "box2d_backend.hpp"

#include <box2d/box2d.h>

#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

namespace dgap::sim {

namespace {

// Collision categories.
constexpr uint16 kWallBits = 0x0001;
constexpr uint16 kRobotBits = 0x0002;
constexpr uint16 kPedestrianBits = 0x0004;

// Flatland's defaults (notes §6.1).
constexpr int32 kVelocityIterations = 10;
constexpr int32 kPositionIterations = 10;

constexpr float kRobotFriction = 0.1f;  // rto footprint (notes §5.1)

b2Vec2 ToB2(const Eigen::Vector2d& v) {
  return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y()));
}

Eigen::Vector2d FromB2(const b2Vec2& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y)};
}

b2Fixture* AddCircle(b2Body* body, const b2Vec2& centre, double radius, uint16 category,
                     uint16 mask, float friction) {
  b2CircleShape shape;
  shape.m_p = centre;
  shape.m_radius = static_cast<float>(radius);
  b2FixtureDef def;
  def.shape = &shape;
  def.density = 1.0f;
  def.friction = friction;
  def.restitution = 0.0f;
  def.filter.categoryBits = category;
  def.filter.maskBits = mask;
  return body->CreateFixture(&def);
}

b2Body* AddDynamicBody(b2World* world, const Eigen::Vector2d& p, double angle) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = ToB2(p);
  def.angle = static_cast<float>(angle);
  def.fixedRotation = true;
  def.allowSleep = false;
  return world->CreateBody(&def);
}

/// Keeps the closest hit among walls and pedestrians.
class ClosestHit final : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* fixture, const b2Vec2& /*point*/, const b2Vec2& /*normal*/,
                      float fraction) override {
    if ((fixture->GetFilterData().categoryBits & (kWallBits | kPedestrianBits)) == 0) return -1.0f;
    if (fraction < fraction_) fraction_ = fraction;
    return fraction;  // clip the ray: later reports can only be closer
  }
  float fraction() const { return fraction_; }

 private:
  float fraction_{2.0f};
};

}  // namespace

struct Box2DBackend::Impl {
  b2World world{b2Vec2(0.0f, 0.0f)};
  b2Body* robot{nullptr};
  std::vector<b2Body*> pedestrians;
  bool legs{false};
};

Box2DBackend::Box2DBackend(std::span<const Segment> walls, const RobotConfig& robot,
                           const Eigen::Vector2d& robot_start, const PedestrianConfig& config,
                           std::span<const PedestrianState> initial_pedestrians)
    : impl_(std::make_unique<Impl>()) {
  b2World& world = impl_->world;
  world.SetAllowSleeping(false);

  b2BodyDef wall_def;  // static by default
  b2Body* wall_body = world.CreateBody(&wall_def);
  for (const Segment& s : walls) {
    if (ToB2(s.a) == ToB2(s.b)) continue;  // degenerate in float: nothing to collide with
    b2EdgeShape edge;
    edge.SetTwoSided(ToB2(s.a), ToB2(s.b));
    edge.m_radius = 0.0f;  // no skin: the wall is exactly the segment
    b2FixtureDef def;
    def.shape = &edge;
    def.filter.categoryBits = kWallBits;
    def.filter.maskBits = kRobotBits | kPedestrianBits;
    wall_body->CreateFixture(&def);
  }

  impl_->robot = AddDynamicBody(&world, robot_start, 0.0);
  AddCircle(impl_->robot, b2Vec2(0.0f, 0.0f), robot.radius, kRobotBits, kWallBits, kRobotFriction);

  impl_->legs = config.body == PedestrianBody::kLegs;
  impl_->pedestrians.reserve(initial_pedestrians.size());
  for (const PedestrianState& state : initial_pedestrians) {
    b2Body* body = AddDynamicBody(&world, state.p_W, state.yaw);
    if (impl_->legs) {
      const auto offset = static_cast<float>(config.leg_offset);
      AddCircle(body, b2Vec2(0.0f, offset), config.leg_radius, kPedestrianBits, kWallBits, 0.0f);
      AddCircle(body, b2Vec2(0.0f, -offset), config.leg_radius, kPedestrianBits, kWallBits, 0.0f);
    } else {
      AddCircle(body, b2Vec2(0.0f, 0.0f), state.radius, kPedestrianBits, kWallBits, 0.0f);
    }
    impl_->pedestrians.push_back(body);
  }
}

Box2DBackend::~Box2DBackend() = default;

void Box2DBackend::SetRobotVelocity(const Eigen::Vector2d& v_W) {
  impl_->robot->SetLinearVelocity(ToB2(v_W));
}

void Box2DBackend::SetPedestrian(std::size_t i, const Eigen::Vector2d& v_W, double yaw) {
  b2Body* body = impl_->pedestrians[i];
  if (impl_->legs) body->SetTransform(body->GetPosition(), static_cast<float>(yaw));
  body->SetLinearVelocity(ToB2(v_W));
}

void Box2DBackend::Step(double dt) {
  impl_->world.Step(static_cast<float>(dt), kVelocityIterations, kPositionIterations);
}

Eigen::Vector2d Box2DBackend::RobotPosition() const { return FromB2(impl_->robot->GetPosition()); }

Eigen::Vector2d Box2DBackend::RobotVelocity() const {
  return FromB2(impl_->robot->GetLinearVelocity());
}

Eigen::Vector2d Box2DBackend::PedestrianPosition(std::size_t i) const {
  return FromB2(impl_->pedestrians[i]->GetPosition());
}

Eigen::Vector2d Box2DBackend::PedestrianVelocity(std::size_t i) const {
  return FromB2(impl_->pedestrians[i]->GetLinearVelocity());
}

double Box2DBackend::RayCast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                             double t_max) const {
  assert(t_max > 0.0);
  ClosestHit callback;
  impl_->world.RayCast(&callback, ToB2(origin), ToB2(origin + t_max * dir));
  return callback.fraction() <= 1.0f ? static_cast<double>(callback.fraction()) * t_max
                                     : std::numeric_limits<double>::infinity();
}

}  // namespace dgap::sim
