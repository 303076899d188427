// SPDX-License-Identifier: MIT
// Proves that a planning cycle does not allocate after warm-up. Replaces the global allocation
// functions of this test binary with malloc-based ones that count while a thread-local flag is
// set (malloc is intercepted by ASan as well, so this also works in sanitizer builds).
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "../../planner/src/baselines/teb_band.hpp"
#include "dgap/baselines/dwa_planner.hpp"
#include "dgap/baselines/learned_policies.hpp"
#include "dgap/baselines/teb_planner.hpp"
#include "dgap/mpc/active_set_qp.hpp"
#include "dgap/planner.hpp"
#include "planner/baselines/learned_test_weights.hpp"
#include "support/scan_fixtures.hpp"

namespace {

/// The inflated radius of the default planner config (0.225 m · inf_ratio 1) [m].
constexpr double kRInfl = 0.225;
thread_local bool t_counting = false;
thread_local long t_allocations = 0;

void* CountedAlloc(std::size_t size) {
  if (t_counting) ++t_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) { return CountedAlloc(size); }
void* operator new[](std::size_t size) { return CountedAlloc(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace dgap {
namespace {

class AllocationScope {
 public:
  AllocationScope() {
    t_allocations = 0;
    t_counting = true;
  }
  ~AllocationScope() { t_counting = false; }
  long count() const { return t_allocations; }
};

TEST(PlannerAllocTest, PlanningCyclesDoNotAllocateAfterWarmUp) {
  Planner planner{PlannerConfig{}};
  // A hospital-like corridor with doorways and two pedestrians walking.
  test::SyntheticScan walls(512);
  walls.Segment({-8, 1.5}, {8, 1.5}).Segment({-8, -1.5}, {8, -1.5});
  walls.Segment({2, 1.5}, {2, 0.8}).Segment({2, -0.1}, {2, -1.5});
  const std::vector<Eigen::Vector2d> path{{0, 0}, {1.5, 0.35}, {3, 0.35}, {8, 0}};
  auto cycle = [&](int k) {
    test::SyntheticScan s = walls;
    s.Disc({3.0 - 0.04 * k, -0.8}, 0.3).Disc({1.0, 1.0 - 0.02 * k}, 0.3);
    const std::vector<double> r = s.Cast(Eigen::Vector2d(0.02 * k, 0.0));  // allocates: outside
    EgoState ego;
    ego.v_R = {0.5, 0.0};
    ego.p_OR = {0.02 * k, 0.0};
    long n = 0;
    {
      AllocationScope scope;
      planner.UpdateScan(s.View(r), ego, 0.04 * k);
      const PlanResult& res = planner.Plan({path});
      n = scope.count();
      EXPECT_NE(res.status, PlanStatus::kNoScan);
    }
    return n;
  };
  for (int k = 0; k < 5; ++k) cycle(k);
  long total = 0;
  for (int k = 5; k < 40; ++k) total += cycle(k);
  EXPECT_EQ(total, 0);
  // The counter itself works.
  AllocationScope scope;
  std::vector<int>* v = new std::vector<int>(3);
  delete v;
  EXPECT_EQ(scope.count(), 2);
}

TEST(PlannerAllocTest, DwaPlanningCallsDoNotAllocate) {
  baselines::DwaPlanner planner{baselines::DwaConfig{}};
  std::vector<Eigen::Vector2d> wall;
  for (int i = 0; i <= 70; ++i) wall.emplace_back(1.2, -3.0 + 0.05 * i);  // open above y = 0.5
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {1.0, 1.0}, {2.5, 1.5}};
  long total = 0;
  for (int k = 0; k < 20; ++k) {
    baselines::DwaInputs in;
    in.v_F = {0.05 * k, 0.0};
    in.p_odom = {0.05 * k, 0.0};
    in.obstacles_F = wall;
    in.path_F = path;
    in.goal_F = {4.0, 2.0};
    AllocationScope scope;
    const baselines::DwaResult& r = planner.Plan(in);
    total += scope.count();
    EXPECT_EQ(r.status, baselines::DwaStatus::kOk);
  }
  EXPECT_EQ(total, 0);
}

// The MPC's active-set shortcut, along a receding horizon with a wall and the speed limit
// binding: no allocation per solve.
TEST(PlannerAllocTest, ActiveSetShortcutDoesNotAllocate) {
  const mpc::MpcConfig config;
  mpc::MpcQp qp(config, kRInfl);
  mpc::ActiveSetQp shortcut(&qp, config.active_set_changes);
  mpc::QpPoint point;
  point.Resize(qp.num_variables(), qp.num_constraints());
  std::vector<Eigen::Vector2d> wall;
  for (int i = 0; i <= 60; ++i) wall.emplace_back(-1.0 + 0.1 * i, 0.6);
  std::vector<Eigen::Vector2d> p_des(config.horizon_steps);
  long total = 0;
  int solved = 0, with_constraints = 0;
  for (int k = 0; k < 30; ++k) {
    const mpc::State x0(0.05 * k, 0.0, 0.9, 0.0);
    for (int i = 0; i < config.horizon_steps; ++i) {
      p_des[i] = Eigen::Vector2d(x0.x() + 1.5 * (i + 1) * config.dt, 0.8);  // too fast, in the wall
    }
    qp.Update(x0, p_des, nullptr, wall);
    AllocationScope scope;
    const bool ok = shortcut.Solve(&point);
    total += scope.count();
    solved += ok ? 1 : 0;
    with_constraints += shortcut.working_set_size() > 0 ? 1 : 0;
  }
  EXPECT_EQ(total, 0);
  EXPECT_GT(solved, 20);
  EXPECT_GT(with_constraints, 20);
}

TEST(PlannerAllocTest, LearnedPolicyCallsDoNotAllocate) {
  baselines::RlcaPolicy rlca(test::RlcaTestTensors());
  baselines::TrailPolicy trail(test::TrailTestTensors());
  std::vector<float> x(baselines::RlcaLayout::kSize, 0.1f), y(baselines::TrailLayout::kSize, 0.1f);
  AllocationScope scope;
  for (int k = 0; k < 3; ++k) {
    rlca.Act(x);
    trail.Act(y);
  }
  EXPECT_EQ(scope.count(), 0);
}

TEST(PlannerAllocTest, BandedTebSolvesDoNotAllocate) {
  // The banded backend sizes every buffer by max_samples in its constructor: solving bands of
  // any length up to that, with obstacles, allocates nothing.
  baselines::TebConfig config;
  config.solver = "banded";
  baselines::TebBand band(config);
  baselines::TebSolver solver(config, &band);
  std::vector<Eigen::Vector2d> scratch;
  scratch.reserve(2048);
  const std::vector<Eigen::Vector2d> points{{1.0, 0.3}, {2.0, -0.35}, {3.0, 0.2}, {4.0, 0.5}};
  long total = 0;
  int usable = 0;
  for (const int poses : {12, 60, 30, 3, 45}) {
    band.poses.clear();
    band.time_diffs.clear();
    for (int i = 0; i < poses; ++i) band.poses.emplace_back(5.0 * i / (poses - 1), 0.0);
    for (int i = 0; i + 1 < poses; ++i) band.time_diffs.push_back(0.3);
    band.v_start = {0.5, 0.0};
    band.final_goal = poses % 2 == 0;
    band.Associate(points, config, &scratch);
    AllocationScope scope;
    for (int outer = 0; outer < 4; ++outer) {
      usable += baselines::TebBandUsable(solver.Solve().status) ? 1 : 0;
    }
    total += scope.count();
  }
  EXPECT_EQ(total, 0);
  EXPECT_EQ(usable, 20);
}

}  // namespace
}  // namespace dgap
