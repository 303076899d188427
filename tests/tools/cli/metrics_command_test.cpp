// SPDX-License-Identifier: MIT
// `dgap metrics` prints the metric list's table, and the README's metric table is that table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dgap/tools/metrics.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

TEST(MetricsCli, PrintsTheTableOfTheMetricList) {
  REQUIRE_DGAP();
  const test::DgapOutcome o = test::RunDgap("metrics");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(o.out, MetricTableMarkdown());
}

TEST(MetricsCli, TheReadmesMetricTableIsTheListsTable) {
  // After adding or changing a metric: paste `dgap metrics` into README.md.
  EXPECT_THAT(test::ReadText(test::SourcePath("README.md")),
              ::testing::HasSubstr(MetricTableMarkdown()));
}

}  // namespace
}  // namespace dgap::tools
