// SPDX-License-Identifier: MIT
#pragma once

// Violations in their one wording, for tests that compare messages.

#include <string>
#include <vector>

#include "dgap/violation.hpp"

namespace dgap::test {

/// ToString of every violation, in order.
inline std::vector<std::string> Messages(const Violations& violations) {
  std::vector<std::string> messages;
  for (const Violation& v : violations) messages.push_back(ToString(v));
  return messages;
}

}  // namespace dgap::test
