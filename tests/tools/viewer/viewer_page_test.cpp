// SPDX-License-Identifier: MIT
#include "dgap/viewer/viewer_page.hpp"

#include <gtest/gtest.h>

namespace dgap::viewer {
namespace {

TEST(Base64, MatchesRfc4648Vectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x10", 3)), "/wAQ");
}

TEST(ViewerPage, InlinesEveryEpisodeAndTheScriptWithoutNetwork) {
  const std::string page = ViewerPage({"ab", "cd"}, "a <title>");
  EXPECT_NE(page.find("<title>a &lt;title&gt;</title>"), std::string::npos);
  EXPECT_NE(page.find("<script type=\"application/x-dgap-viewer\">YWI=</script>"),
            std::string::npos);
  EXPECT_NE(page.find("<script type=\"application/x-dgap-viewer\">Y2Q=</script>"),
            std::string::npos);
  EXPECT_NE(page.find("window.dgapViewer"), std::string::npos);  // viewer.js is inlined
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
}

TEST(ReportPage, EscapesScriptEndsInTheData) {
  const std::string page = ReportPage({{"title", "</script><b>"}}, "r");
  EXPECT_NE(page.find("<\\/script><b>"), std::string::npos);
  EXPECT_NE(page.find("window.dgapReport"), std::string::npos);
}

}  // namespace
}  // namespace dgap::viewer
