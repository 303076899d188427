// SPDX-License-Identifier: MIT
#include "dgap/solve_status.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "dgap/mpc/mpc_solver.hpp"

namespace dgap {
namespace {

TEST(SolveStatusTest, NamesAreStableAndDistinct) {
  EXPECT_EQ(ToString(SolveStatus::kSolved), "solved");
  EXPECT_EQ(ToString(SolveStatus::kCpuTime), "cpu_time");
  EXPECT_EQ(ToString(SolveStatus::kInvalidInput), "invalid_input");
  std::set<std::string> names;
  for (int s = 0; s < kNumSolveStatus; ++s) {
    names.insert(std::string(ToString(static_cast<SolveStatus>(s))));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kNumSolveStatus));
}

TEST(SolveStatusTest, OnlySolvedAndAcceptableCarryASolution) {
  for (int s = 0; s < kNumSolveStatus; ++s) {
    const auto status = static_cast<SolveStatus>(s);
    EXPECT_EQ(HasSolution(status),
              status == SolveStatus::kSolved || status == SolveStatus::kAcceptable)
        << ToString(status);
  }
}

TEST(SolveStatusTest, TheMpcStatusIsTheSameEnum) {
  EXPECT_EQ(ToString(mpc::MpcStatus::kMaxIter), ToString(SolveStatus::kMaxIter));
}

}  // namespace
}  // namespace dgap
