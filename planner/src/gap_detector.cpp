// SPDX-License-Identifier: MIT
#include "dgap/gap_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dgap/angles.hpp"

namespace dgap {
namespace {

GapPoint MakePoint(const ScanData& scan, int i) {
  GapPoint p;
  p.index = i;
  p.range = scan.Range(i);
  p.p_R = scan.Point(i);
  return p;
}

// Smallest range over the beams from `from` counter-clockwise to `to`, both included.
double MinRangeCcw(const ScanData& scan, int from, int to) {
  const int n = scan.size();
  double m = std::numeric_limits<double>::infinity();
  for (int i = from;; i = (i + 1) % n) {
    m = std::min(m, scan.Range(i));
    if (i == to) break;
  }
  return m;
}

class Detector {
 public:
  Detector(const PlannerConfig& c, const ScanData& scan, std::vector<Gap>* gaps)
      : scan_(scan),
        gaps_(gaps),
        jump_(c.detection.radial_jump_factor * c.robot.robot_radius),
        min_chord_(c.detection.swept_chord_factor * c.robot.robot_radius),
        large_span_(c.detection.large_swept_span),
        radial_angle_(c.detection.radial_near_angle) {}

  // Handles the step between consecutive beams prev → i.
  void Step(int prev, int i) {
    const bool hit_prev = !scan_.Free(prev);
    const bool hit = !scan_.Free(i);
    if (hit_prev && hit) {
      if ((scan_.Point(prev) - scan_.Point(i)).norm() > jump_) {
        Emit(MakePoint(scan_, prev), MakePoint(scan_, i));
      }
    } else if (hit_prev) {
      StartSwept(prev);
    } else if (hit) {
      EndSwept(i);
    }
  }
  void StartSwept(int right) {
    in_swept_ = true;
    swept_right_ = MakePoint(scan_, right);
  }
  void EndSwept(int left) {
    if (!in_swept_) return;
    in_swept_ = false;
    const GapPoint l = MakePoint(scan_, left);
    const double span = CcwAngle(scan_.Bearing(swept_right_.index), scan_.Bearing(left));
    if (span > large_span_ || (l.p_R - swept_right_.p_R).norm() > min_chord_) {
      Emit(swept_right_, l);
    }
  }
  void Emit(const GapPoint& right, const GapPoint& left) {
    Gap g;
    g.left = left;
    g.right = right;
    Classify(radial_angle_, &g);
    if (!PushBounded(gaps_, g)) overflow_ = true;
  }
  bool overflow() const { return overflow_; }

 private:
  const ScanData& scan_;
  std::vector<Gap>* gaps_;
  double jump_, min_chord_, large_span_, radial_angle_;
  bool in_swept_{false};
  GapPoint swept_right_;
  bool overflow_{false};
};

}  // namespace

bool DetectGaps(const PlannerConfig& config, const ScanData& scan, std::vector<Gap>* gaps) {
  gaps->clear();
  const int n = scan.size();
  if (n < 2) return true;
  Detector d(config, scan, gaps);
  if (scan.full_circle) {
    int start = 0;
    while (start < n && scan.Free(start)) ++start;
    if (start == n) {
      d.StartSwept(0);
      d.EndSwept(n - 1);
      return !d.overflow();
    }
    // Walking once around from an obstacle beam encloses every free run, including the one
    // through index 0, and checks the N−1 → 0 neighbours too.
    for (int k = 1; k <= n; ++k) d.Step((start + k - 1) % n, (start + k) % n);
  } else {
    if (scan.Free(0)) d.StartSwept(0);
    for (int i = 1; i < n; ++i) d.Step(i - 1, i);
    d.EndSwept(n - 1);
  }
  return !d.overflow();
}

bool SimplifyGaps(const PlannerConfig& config, const ScanData& scan, std::span<const Gap> raw,
                  std::vector<Gap>* simplified) {
  std::vector<Gap>& s = *simplified;
  s.clear();
  const double r = config.robot.robot_radius;
  const double clearance = config.detection.merge_clearance_factor * r;
  const double swept_match = config.detection.swept_merge_factor * r;
  const double radial_angle = config.detection.radial_near_angle;
  bool overflow = false;
  bool merging = false;
  for (const Gap& g : raw) {
    if (!merging || (g.radial && g.right_type)) {
      // Copy until the first radial right-type gap; from then on such gaps open a new one.
      overflow |= !PushBounded(simplified, g);
      merging = merging || (g.radial && g.right_type);
      continue;
    }
    if (g.radial) {
      // Left type: close the smallest-index open gap whose separating structure lies farther
      // than both merged ends by the clearance.
      int best = -1;
      double rho_min = std::numeric_limits<double>::infinity();
      int cursor = g.right.index;
      for (int j = static_cast<int>(s.size()) - 1; j >= 0; --j) {
        rho_min = std::min(rho_min, MinRangeCcw(scan, s[j].left.index, cursor));
        cursor = s[j].left.index;
        const bool clear =
            g.left.range <= rho_min - clearance && s[j].right.range <= rho_min - clearance;
        if (clear && (s[j].right_type || !s[j].radial)) best = j;
      }
      if (best >= 0) {
        s.erase(s.begin() + best + 1, s.end());
        s[best].left = g.left;
        Classify(radial_angle, &s[best]);
      } else {
        overflow |= !PushBounded(simplified, g);
      }
      continue;
    }
    Gap& back = s.back();
    if (std::abs(g.left.range - back.right.range) < swept_match && back.radial && back.right_type) {
      back.left = g.left;
      Classify(radial_angle, &back);
    } else {
      overflow |= !PushBounded(simplified, g);
    }
  }
  return !overflow;
}

}  // namespace dgap
