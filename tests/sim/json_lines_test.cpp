// SPDX-License-Identifier: MIT
#include "dgap/sim/json_lines.hpp"

#include <gtest/gtest.h>

#include "dgap/sim/input_error.hpp"

namespace dgap::sim {
namespace {

TEST(JsonLinesTest, EveryValueHasTheLineOfItsKeyPath) {
  const JsonLines lines = IndexJsonLines(
      "{\n"
      "  \"robots\": [\n"
      "    {\"start\": [1, 2],\n"
      "     \"goal\": [3, \"a,b\"]}\n"
      "  ],\n"
      "  \"obstacles\": {\"dynamic\": []}\n"
      "}\n");
  EXPECT_EQ(lines.Line(""), 1);
  EXPECT_EQ(lines.Line("robots"), 2);
  EXPECT_EQ(lines.Line("robots[0].start"), 3);
  EXPECT_EQ(lines.Line("robots[0].start[1]"), 3);
  EXPECT_EQ(lines.Line("robots[0].goal[1]"), 4);
  EXPECT_EQ(lines.Line("obstacles.dynamic"), 6);
  EXPECT_EQ(lines.Line("obstacles.dynamic[3].pos"), 6);  // closest enclosing value
  EXPECT_TRUE(lines.duplicate.empty());
  EXPECT_EQ(lines.max_depth, 4);
}

TEST(JsonLinesTest, DuplicateKeysAreComparedAfterUnescaping) {
  try {
    ParseStrictJson("{\"robots\": [],\n \"\\u0072obots\": [1]}", "f.json");
    FAIL() << "an escaped duplicate was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "robots");
  }
  // Distinct keys stay distinct, escaped or not.
  EXPECT_NO_THROW(ParseStrictJson("{\"a\\\"b\": 1, \"a\": 2, \"\\u00e9\": 3, \"e\": 4}", "f.json"));
}

TEST(JsonLinesTest, DuplicateKeysAndDeepNestingAreErrorsWithTheirLine) {
  try {
    ParseStrictJson("{\"a\": 1,\n \"b\": {\"c\": 1,\n \"c\": 2}}", "f.json");
    FAIL() << "duplicate accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "b.c");
  }
  EXPECT_THROW(ParseStrictJson(std::string(100, '[') + std::string(100, ']'), "f.json"),
               InputError);
  try {
    ParseStrictJson("{\"a\":\n 1e99999}", "f.json", 10);
    FAIL() << "overflow accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 11);  // first_line 10, second line of the text
  }
}

}  // namespace
}  // namespace dgap::sim
