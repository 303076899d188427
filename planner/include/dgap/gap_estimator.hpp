// SPDX-License-Identifier: MIT
#pragma once

// Gap-point estimation (spec §3): one Kalman filter per gap point with state
// X = [p; v], the point relative to the robot in the rotating robot frame, dynamics
//   ṗ = v − ω × p,   v̇ = −a_e − ω × v   (constant gap-point velocity),
// measurement = the point's position. GapEstimator associates the points of each new scan with
// the previous scan's (GapAssociator), hands models over or starts new ones, and writes the
// model id and the gap-only velocity v_s = v + v_e into every gap point.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/gap_associator.hpp"
#include "dgap/types.hpp"

namespace dgap {

/// The filter of one gap point. The model is linear for constant ω and a over a sub-step, so
/// the "extended" filter's Jacobian is its exact transition matrix.
class GapPointEkf final {
 public:
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;

  /// Starts at measurement `z_R` with the static-world velocity −v_e (P0 from config).
  void Init(const PlannerConfig::Estimation& c, const Eigen::Vector2d& z_R,
            const Eigen::Vector2d& v_ego_R);
  /// Propagates over `dt` [s] with constant ω [rad/s] and ego acceleration a_R [m/s²],
  /// in sub-steps of at most c.max_substep.
  void Predict(const PlannerConfig::Estimation& c, double dt, double omega,
               const Eigen::Vector2d& a_ego_R);
  /// Standard measurement update: gain from the predicted covariance, then the correction.
  void Update(const PlannerConfig::Estimation& c, const Eigen::Vector2d& z_R);

  Eigen::Vector2d position() const { return x_.head<2>(); }
  /// Velocity relative to the robot, in the robot frame [m/s].
  Eigen::Vector2d relative_velocity() const { return x_.tail<2>(); }
  const Vector4& state() const { return x_; }
  const Matrix4& covariance() const { return P_; }

 private:
  Vector4 x_{Vector4::Zero()};
  Matrix4 P_{Matrix4::Identity()};
};

/// A tracked gap point.
struct PointModel {
  std::int64_t id{-1};
  double born{0.0};  ///< time of the scan that started it [s]
  GapPointEkf ekf;
  /// Static-point test: the odometry-frame measurement the point has stayed within
  /// estimation.static_radius of since `settled` [m], and the time it last left that disc [s].
  Eigen::Vector2d anchor_O{0.0, 0.0};
  double settled{0.0};
};

class GapEstimator final {
 public:
  /// Buffers for up to 2·detection.max_gaps points.
  explicit GapEstimator(const PlannerConfig& config);

  /// Associates and filters the ends of `gaps` (scan at `time` [s], ego state at that time)
  /// and fills each end's model_id and v_R. Restarts every model when time does not advance
  /// by (0, max_scan_interval]. Does not allocate.
  void Update(std::span<Gap> gaps, const EgoState& ego, double time);
  void Reset();

  /// Models of the last scan's points: [2k] = left end of gap k, [2k + 1] = right end.
  std::span<const PointModel> models() const { return current_; }

 private:
  PlannerConfig::Estimation config_;
  GapAssociator associator_;
  std::vector<PointModel> current_, previous_;
  std::vector<Eigen::Vector2d> measured_, previous_measured_;  // points as measured
  std::vector<int> match_;                                     // current → previous
  bool has_previous_{false};
  double previous_time_{0.0};
  EgoState previous_ego_;
  std::int64_t next_id_{0};
};

}  // namespace dgap
