// SPDX-License-Identifier: MIT
#include "dgap/tools/batch_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dgap/sim/input_error.hpp"

namespace dgap::tools {
namespace {

BatchProgress At(int done, double elapsed, int total = 100) {
  BatchProgress p;
  p.total = total;
  p.done = done;
  p.elapsed = elapsed;
  return p;
}

TEST(ProgressLog, ALinePerNEpisodes) {
  ProgressLog log(10, 30.0);
  int lines = 0;
  for (int done = 1; done <= 35; ++done) lines += log.Due(At(done, 0.1 * done));
  EXPECT_EQ(lines, 3);  // at 10, 20, 30
}

TEST(ProgressLog, ALineAfterThirtySecondsEvenBetweenTheNth) {
  ProgressLog log(10, 30.0);
  EXPECT_FALSE(log.Due(At(1, 5.0)));
  EXPECT_TRUE(log.Due(At(2, 31.0)));
  EXPECT_FALSE(log.Due(At(3, 40.0)));
  EXPECT_TRUE(log.Due(At(4, 61.5)));
}

TEST(ProgressLog, TheLastEpisodeAlwaysGetsALine) {
  ProgressLog log(10, 30.0);
  EXPECT_FALSE(log.Due(At(1, 0.1, 3)));
  EXPECT_FALSE(log.Due(At(2, 0.2, 3)));
  EXPECT_TRUE(log.Due(At(3, 0.3, 3)));
}

TEST(UsableCpus, SlurmCpusPerTaskWinsOverTheAffinityMask) {
  EXPECT_EQ(UsableCpus(std::string("3"), 64), 3);
  EXPECT_EQ(UsableCpus(std::nullopt, 5), 5);
  EXPECT_EQ(UsableCpus(std::nullopt, 0), 1);
}

TEST(UsableCpus, ABadSlurmValueIsAnInputError) {
  for (const std::string bad : {"0", "-2", "two", "2x", ""}) {
    try {
      UsableCpus(bad, 4);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const sim::InputError& e) {
      EXPECT_EQ(e.key(), "SLURM_CPUS_PER_TASK");
    }
  }
}

TEST(UsableCpus, ThisProcessHasAtLeastOne) { EXPECT_GE(UsableCpus(), 1); }

}  // namespace
}  // namespace dgap::tools
