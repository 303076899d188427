// SPDX-License-Identifier: MIT
// social_impulse, the robot's effect on people: ∫ Σ_i social_factor·|F(robot → i)| dt, the
// Moussaïd social force the crowd's own model gives from the robot onto each pedestrian within
// neighbour_range, per unit mass. Deterministic and defined whether or not the pedestrians
// react (sim.pedestrians.react_to_robot): when they do, it is the push they were given; when
// they do not, the push the robot's motion would have given them. Integrated over the recorded
// samples (the force is smooth; at every physics step it would cost a tenth of the physics).
#include "dgap/sim/social_force.hpp"
#include "metric_factories.hpp"

namespace dgap::tools::metrics {

namespace {

constexpr MetricField kFields[] = {
    {"social_impulse", "m/s",
     "∫ Σ_pedestrians social_factor·|social force of the robot on them| dt (the crowd's "
     "Moussaïd model, within neighbour_range; at the samples)"},
};

class SocialImpulse final : public Metric {
 public:
  std::span<const MetricField> fields() const override { return kFields; }
  void AfterStep(const StepState& s) override {
    elapsed_ += s.dt;
    if (!s.sample) return;
    const double range2 = s.neighbour_range * s.neighbour_range;
    double push = 0.0;
    for (const sim::PedestrianState& p : s.pedestrians) {
      if ((s.robot->p_W - p.p_W).squaredNorm() > range2) continue;
      push += sim::SocialForce(p.p_W, p.v_W, s.robot->p_W, s.robot->v_W).norm();
    }
    impulse_ += s.social_factor * push * elapsed_;
    elapsed_ = 0.0;
  }
  void Write(nlohmann::json* record) const override { (*record)["social_impulse"] = impulse_; }

 private:
  double elapsed_{0.0};  ///< time since the last sample [s]
  double impulse_{0.0};
};

}  // namespace

std::unique_ptr<Metric> MakeSocialImpulse() { return std::make_unique<SocialImpulse>(); }

}  // namespace dgap::tools::metrics
