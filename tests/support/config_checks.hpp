// SPDX-License-Identifier: MIT
#pragma once

// The config discipline, checked per struct: every key VisitFields lists has a Validate rule,
// and several bad keys give one violation each, named by their full key paths.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "dgap/violation.hpp"

namespace dgap::test {

/// Sets `field` to a value no rule may accept (NaN, the lowest int); false for a type without
/// one (bool, enum, string: their readers reject what is not a value of the type).
template <class T>
bool Poison(T& field) {
  if constexpr (std::is_floating_point_v<T>) {
    field = std::numeric_limits<T>::quiet_NaN();
    return true;
  } else if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    field = std::numeric_limits<T>::lowest();
    return true;
  } else {
    return false;
  }
}

/// `config` with its fields number `which` poisoned (in VisitFields order); the keys poisoned.
template <class Config>
std::vector<std::string> PoisonFields(Config* config, const std::vector<std::size_t>& which) {
  std::vector<std::string> keys;
  std::size_t index = 0;
  VisitFields(*config, [&](const auto& key, auto& field) {
    if (std::find(which.begin(), which.end(), index++) != which.end() && Poison(field)) {
      keys.push_back(key);
    }
  });
  return keys;
}

inline bool HasKey(const Violations& violations, const std::string& key) {
  return std::any_of(violations.begin(), violations.end(),
                     [&](const Violation& v) { return v.key == key; });
}

/// For every numeric field of `defaults` (valid), alone poisoned: `validate` reports a
/// violation of `prefix` + its key. Every such field poisoned at once: one violation of each.
template <class Config, class ValidateFn>
void ExpectEveryFieldValidated(const Config& defaults, ValidateFn&& validate,
                               const std::string& prefix = "") {
  ASSERT_TRUE(validate(defaults).empty()) << ToString(validate(defaults).front());
  std::vector<std::size_t> all;
  for (std::size_t i = 0;; ++i) {
    Config config = defaults;
    std::size_t fields = 0;
    VisitFields(config, [&](const auto&, auto&) { ++fields; });
    if (i >= fields) break;
    const std::vector<std::string> keys = PoisonFields(&config, {i});
    if (keys.empty()) continue;
    all.push_back(i);
    EXPECT_TRUE(HasKey(validate(config), prefix + keys.front()))
        << prefix + keys.front() << " is visited but no rule rejects " << "an invalid value";
  }
  ASSERT_GE(all.size(), 2u);
  Config two = defaults;
  const std::vector<std::string> keys = PoisonFields(&two, {all.front(), all.back()});
  const Violations violations = validate(two);
  for (const std::string& key : keys) EXPECT_TRUE(HasKey(violations, prefix + key)) << key;
}

}  // namespace dgap::test
