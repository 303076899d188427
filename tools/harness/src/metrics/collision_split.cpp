// SPDX-License-Identifier: MIT
// Who hit whom: each collision (a rising edge of robot contact, from the world's contact
// events) is a wall collision, or, with a pedestrian, robot-on-person when the robot's closing
// speed along the contact normal is at least the pedestrian's, else person-on-robot.
#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"robot_on_person", "count",
     "pedestrian collisions with robot closing speed ≥ the pedestrian's (v·n along the "
     "centre line)"},
    {"person_on_robot", "count",
     "pedestrian collisions with the pedestrian closing faster than the robot"},
    {"wall_collisions", "count", "collisions with a wall"},
};

class CollisionSplit final : public Metric {
 public:
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState& s) override {
    for (const sim::ContactEvent& c : s.contacts) {
      if (c.other == sim::ContactBody::kWall) {
        ++wall_;
      } else if (c.robot_closing >= c.other_closing) {
        ++robot_on_person_;
      } else {
        ++person_on_robot_;
      }
    }
  }
  void Write(nlohmann::json* record) const override {
    (*record)["robot_on_person"] = robot_on_person_;
    (*record)["person_on_robot"] = person_on_robot_;
    (*record)["wall_collisions"] = wall_;
  }

 private:
  int robot_on_person_{0};
  int person_on_robot_{0};
  int wall_{0};
};

}  // namespace

std::unique_ptr<Metric> MakeCollisionSplit() { return std::make_unique<CollisionSplit>(); }

}  // namespace dgap::tools::metrics
