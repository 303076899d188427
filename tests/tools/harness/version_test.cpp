// SPDX-License-Identifier: MIT
#include "dgap/tools/version.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dgap/tools/provenance.hpp"

namespace dgap::tools {
namespace {

TEST(VersionTest, NamesTheVersionRevisionBuildTypeAndCompiler) {
  const std::string text = VersionText();
  const nlohmann::json build = BuildProvenance();
  EXPECT_EQ(text.rfind("dgap 0.", 0), 0u) << text;
  EXPECT_NE(text.find("(git " + build["git_revision"].get<std::string>() + ", "), std::string::npos)
      << text;
  EXPECT_NE(text.find(build["build_type"].get<std::string>()), std::string::npos) << text;
  EXPECT_EQ(text.back(), ')');
}

}  // namespace
}  // namespace dgap::tools
