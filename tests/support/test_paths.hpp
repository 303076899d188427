// SPDX-License-Identifier: MIT
#pragma once

// Paths of the source tree and of the external Arena data for tests.

#include <string>

namespace dgap::test {

/// Absolute path of `relative` inside the project source tree.
std::string SourcePath(const std::string& relative);
/// Absolute path of `relative` inside ../shared/arena, or "" when that folder is absent
/// (tests then GTEST_SKIP with a reason).
std::string ArenaPath(const std::string& relative);
/// A fresh empty temporary directory for one test: <tmp>/dgap_test_NAME_PID, so that tests
/// running side by side (ctest -j, other checkouts) never share one; removed at exit.
std::string TempDir(const std::string& name);

}  // namespace dgap::test
