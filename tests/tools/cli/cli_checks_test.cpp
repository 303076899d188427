// SPDX-License-Identifier: MIT
#include "dgap/tools/cli_checks.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using ::testing::HasSubstr;

/// CLI11 runs a validator on the option's text; "" accepts it, anything else is the message.
std::string Check(CLI::Validator validator, std::string text) { return validator(text); }

TEST(CliChecks, SeedsAreDecimalDigitsUpTo2To64Minus1) {
  EXPECT_EQ(Check(SeedText(), "0"), "");
  EXPECT_EQ(Check(SeedText(), "18446744073709551615"), "");
  for (const char* bad : {"-1", "+1", "18446744073709551616", "0x10", "abc", "", " 1"}) {
    EXPECT_THAT(Check(SeedText(), bad), HasSubstr("is not a seed")) << bad;
  }
}

TEST(CliChecks, NumbersAreWordedAsEveryOtherViolation) {
  EXPECT_EQ(Check(PositiveValue(), "0.5"), "");
  EXPECT_EQ(Check(PositiveValue(), "0"), "must be > 0, got 0");
  EXPECT_EQ(Check(PositiveValue(), "nan"), "must be > 0, got nan");
  EXPECT_EQ(Check(PositiveValue(), "1e999"), "must be > 0, got 1e999");
  EXPECT_EQ(Check(NonNegativeValue(), "0"), "");
  EXPECT_EQ(Check(NonNegativeValue(), "-1"), "must be >= 0, got -1");
  EXPECT_EQ(Check(NonNegativeValue(), "many"), "must be >= 0, got many");
}

TEST(CliChecks, IntegersAreWholeDecimalNumbersInTheirRange) {
  EXPECT_EQ(Check(IntegerValue(1), "25"), "");
  EXPECT_EQ(Check(IntegerValue(1), "0"), "must be an integer >= 1, got 0");
  EXPECT_EQ(Check(IntegerValue(1), "1.5"), "must be an integer >= 1, got 1.5");
  EXPECT_EQ(Check(IntegerValue(0), "many"), "must be an integer >= 0, got many");
  EXPECT_EQ(Check(IntegerValue(0), "99999999999"), "must be an integer >= 0, got 99999999999");
  EXPECT_EQ(Check(IntegerValue(16, 8192), "8192"), "");
  EXPECT_EQ(Check(IntegerValue(16, 8192), "8193"), "must be an integer in [16, 8192], got 8193");
}

TEST(CliChecks, TheOutputFolderIsMadeOrMustBeAFolder) {
  const std::string dir = test::TempDir("cli_checks_out");
  PrepareOutputFolder(dir + "/a/b", "--out");
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/a/b"));
  PrepareOutputFolder(dir + "/a/b", "--out");  // exists: fine
  std::ofstream(dir + "/file") << "x";
  try {
    PrepareOutputFolder(dir + "/file", "--out");
    ADD_FAILURE() << "accepted a file";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.key(), "--out");
    EXPECT_THAT(e.what(), HasSubstr("exists and is not a folder"));
  }
}

}  // namespace
}  // namespace dgap::tools
