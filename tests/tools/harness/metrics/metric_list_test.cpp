// SPDX-License-Identifier: MIT
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "dgap/tools/episode.hpp"
#include "dgap/tools/metrics.hpp"

namespace dgap::tools {
namespace {

using ::testing::HasSubstr;

TEST(MetricList, NamesAreUniqueAndEachHasAUnitAndADefinition) {
  std::set<std::string_view> names;
  for (const MetricField& f : MetricList()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_FALSE(f.unit.empty()) << f.name;
    EXPECT_FALSE(f.definition.empty()) << f.name;
  }
  for (const char* name : {"spl", "barn_score", "min_ttc", "robot_on_person", "intimate_share",
                           "space_compliance", "social_impulse", "mean_jerk", "path_length"}) {
    EXPECT_NE(FindMetric(name), nullptr) << name;
  }
  EXPECT_EQ(FindMetric("no_such_metric"), nullptr);
}

TEST(MetricList, TheMarkdownTableHasARowPerField) {
  const std::string md = MetricTableMarkdown();
  for (const MetricField& f : MetricList()) {
    EXPECT_THAT(md, HasSubstr("| `" + std::string(f.name) + "` | " + std::string(f.unit) + " |"));
  }
}

TEST(MetricsConfig, ValidateNamesEveryBadThreshold) {
  MetricsConfig c;
  EXPECT_TRUE(Validate(c, 0.005).empty());
  c.ttc_cap = -1.0;
  c.curvature_rate = 3.0;  // 1/3 s is not a whole number of 5 ms steps
  c.personal_zone = 0.3;   // below the intimate zone
  const Violations errors = Validate(c, 0.005);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(ToString(errors[0]), "ttc_cap: must be > 0 (got -1)");
  EXPECT_EQ(errors[1].key, "curvature_rate");
  EXPECT_EQ(errors[2].key, "personal_zone");
  EpisodeConfig episode;
  episode.metrics.progress_window = 0.0012;
  const Violations of_episode = Validate(episode, 0.005);
  ASSERT_EQ(of_episode.size(), 1u);
  EXPECT_EQ(of_episode[0].key, "metrics.progress_window");
}

}  // namespace
}  // namespace dgap::tools
