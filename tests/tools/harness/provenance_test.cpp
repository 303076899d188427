// SPDX-License-Identifier: MIT
#include "dgap/tools/provenance.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

TEST(ProvenanceTest, TextHashIsSixtyFourBitFnv1aInHex) {
  EXPECT_EQ(TextHash(""), "cbf29ce484222325");  // the FNV-1a offset basis
  EXPECT_EQ(TextHash("a"), "af63dc4c8601ec8c");
  EXPECT_NE(TextHash("ab"), TextHash("ba"));
}

TEST(ProvenanceTest, FileHashIsTheHashOfTheFilesBytes) {
  const std::string path = test::TempDir("provenance_test") + "/f.bin";
  const std::string bytes("line\n\0binary", 12);
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(FileHash(path), TextHash(bytes));
  EXPECT_EQ(FileHash(path + ".absent"), "missing");
}

TEST(ProvenanceTest, BuildProvenanceNamesRevisionBuildCompilerAndSanitizer) {
  const nlohmann::json build = BuildProvenance();
  ASSERT_TRUE(build.contains("git_revision"));
  EXPECT_FALSE(build["git_revision"].get<std::string>().empty());
  EXPECT_TRUE(build["build_type"].is_string());
  EXPECT_TRUE(build["compiler"].is_string());
  EXPECT_TRUE(build["sanitized"].is_boolean());
}

}  // namespace
}  // namespace dgap::tools
