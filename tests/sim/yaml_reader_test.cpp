// SPDX-License-Identifier: MIT
#include "dgap/sim/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace dgap::sim {
namespace {

/// The InputError of loading `text` (and reading `key` as a number when given).
InputError ErrorOf(const std::string& text, const std::string& key = "") {
  try {
    YamlMap map(LoadYamlString(text, "t.yaml"), "t.yaml");
    if (!key.empty()) map.Get<double>(key);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << text;
  return InputError("", 0, "", "");
}

TEST(YamlReaderTest, DuplicateKeysAreErrorsAtTheSecondOne) {
  const InputError e = ErrorOf("a: 1\nb:\n  c: 1\n  c: 2\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "b.c");
  EXPECT_EQ(ErrorOf("s: [{x: 1, x: 2}]\n").key(), "s[0].x");
}

TEST(YamlReaderTest, QuotedAndTaggedNumbersAreStrings) {
  EXPECT_EQ(ErrorOf("t: \"300\"\n", "t").key(), "t");
  EXPECT_EQ(ErrorOf("t: '300'\n", "t").key(), "t");
  EXPECT_EQ(ErrorOf("t: !!str 5\n", "t").key(), "t");
  YamlMap plain(LoadYamlString("t: 300\n", "t.yaml"), "t.yaml");
  EXPECT_EQ(plain.Get<double>("t"), 300.0);
}

TEST(YamlReaderTest, SecondDocumentsAliasesAndDeepNestingAreErrors) {
  EXPECT_EQ(ErrorOf("a: 1\n---\na: 2\n").line(), 2);
  EXPECT_EQ(ErrorOf("a: &x 1\nb: *x\n").line(), 2);
  EXPECT_NE(std::string(ErrorOf("a: " + std::string(100, '[') + std::string(100, ']')).what())
                .find("nested deeper"),
            std::string::npos);
}

TEST(YamlReaderTest, SeedsAreDecimalDigitsUpTo2To64Minus1) {
  std::uint64_t v = 0;
  EXPECT_TRUE(ParseUint64("18446744073709551615", &v));
  EXPECT_EQ(v, 18446744073709551615ULL);
  for (const char* bad : {"", "-1", "+1", "0x10", "1.5", " 1", "18446744073709551616"}) {
    EXPECT_FALSE(ParseUint64(bad, &v)) << bad;
  }
}

}  // namespace
}  // namespace dgap::sim
