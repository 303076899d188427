// SPDX-License-Identifier: MIT
#pragma once

// The built `dgap` binary for tests that run the command line as users do.

#include <gtest/gtest.h>

#include <string>

namespace dgap::test {

/// $DGAP_BINARY when set (to test another build), else the dgap next to this test's build
/// folder (../tools/dgap); "" when it is not built.
std::string DgapBinary();

struct DgapOutcome {
  int exit_code{-1};  ///< -1 when dgap did not exit normally (a signal)
  std::string out;    ///< stdout
  std::string err;    ///< stderr
};

/// Runs `env` dgap `args` (both quoted by the caller where needed) with no terminal: stdin from
/// /dev/null, stdout and stderr captured.
DgapOutcome RunDgap(const std::string& args, const std::string& env = "");

}  // namespace dgap::test

/// Skips the test when the dgap binary is not built.
#define REQUIRE_DGAP() \
  if (::dgap::test::DgapBinary().empty()) GTEST_SKIP() << "the dgap binary is not built"
