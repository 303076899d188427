// SPDX-License-Identifier: MIT
// `dgap scenarios generate|list|check` through the built dgap binary (../tools/dgap).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(ScenariosCommandTest, GeneratedScenariosAreListedAndPassTheCheck) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("scenarios_command_gen");
  const test::DgapOutcome made =
      test::RunDgap("scenarios generate --world empty --count 2 --seed 7 --out " + dir + "/s");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  EXPECT_EQ(Lines(made.out), 2);
  EXPECT_TRUE(fs::is_regular_file(dir + "/s/empty_00.yaml"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/s/empty_01.yaml"));

  const test::DgapOutcome listed = test::RunDgap("scenarios list " + dir + "/s");
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_EQ(Lines(listed.out), 2);
  EXPECT_THAT(listed.out, HasSubstr("empty_00"));
  EXPECT_THAT(listed.out, HasSubstr("start→goal"));

  const test::DgapOutcome checked = test::RunDgap("scenarios check " + dir + "/s");
  ASSERT_EQ(checked.exit_code, 0) << checked.err;
  EXPECT_THAT(checked.out, ::testing::StartsWith("ok  "));
}

TEST(ScenariosCommandTest, TheSameSeedWritesTheSameFiles) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("scenarios_command_seed");
  for (const char* out : {"/a", "/b"}) {
    ASSERT_EQ(
        test::RunDgap("scenarios generate --world empty --count 1 --seed 3 --out " + dir + out)
            .exit_code,
        0);
  }
  EXPECT_EQ(test::ReadText(dir + "/a/empty_00.yaml"), test::ReadText(dir + "/b/empty_00.yaml"));
}

TEST(ScenariosCommandTest, ACheckThatFindsABrokenConstraintExitsTwoNamingIt) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("scenarios_command_check");
  ASSERT_EQ(test::RunDgap("scenarios generate --world empty --count 1 --seed 5 --out " + dir + "/s")
                .exit_code,
            0);
  // Without its pedestrians the scenario breaks the generator's 15 agents.
  std::string text = test::ReadText(dir + "/s/empty_00.yaml");
  const std::size_t agents = text.find("agents:");
  ASSERT_NE(agents, std::string::npos);
  text = text.substr(0, agents) + "agents: []\n";
  std::ofstream(dir + "/s/empty_00.yaml") << text;
  const test::DgapOutcome o = test::RunDgap("scenarios check " + dir + "/s");
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.out, ::testing::StartsWith("FAIL"));
  EXPECT_THAT(o.err, HasSubstr("1 of 1 scenarios break the generator's constraints"));
}

TEST(ScenariosCommandTest, AnUnknownWorldNamesTheAvailableOnes) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("scenarios_command_bad");
  const test::DgapOutcome o =
      test::RunDgap("scenarios generate --world atlantis --count 1 --seed 1 --out " + dir + "/s");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--world"));
  EXPECT_THAT(o.err, HasSubstr("available: "));
  EXPECT_FALSE(fs::exists(dir + "/s"));
}

}  // namespace
}  // namespace dgap::tools
