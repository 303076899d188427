// SPDX-License-Identifier: MIT
// The `dgap` command line itself (commands.cpp) through the built binary (../tools/dgap).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using ::testing::HasSubstr;

TEST(VersionCli, PrintsTheVersionAndGitRevision) {
  REQUIRE_DGAP();
  const test::DgapOutcome o = test::RunDgap("--version");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, ::testing::StartsWith("dgap 0."));
  EXPECT_THAT(o.out, HasSubstr("(git "));
}

TEST(CommandsCli, EverySubcommandIsListedAndOneIsRequired) {
  REQUIRE_DGAP();
  const std::string help = test::RunDgap("--help").out;
  for (const char* name : {"run", "render", "bench", "merge", "check", "compare", "metrics",
                           "scenarios", "worlds", "exp1"}) {
    EXPECT_THAT(help, HasSubstr(std::string("\n  ") + name + " ")) << name << " in\n" << help;
  }
  EXPECT_EQ(test::RunDgap("").exit_code, 2);
  EXPECT_THAT(test::RunDgap("").err, HasSubstr("dgap: error: A subcommand is required"));
}

}  // namespace
}  // namespace dgap::tools
