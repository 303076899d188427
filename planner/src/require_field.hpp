// SPDX-License-Identifier: MIT
#pragma once

// The one way the planner library's Validate() functions word a violated constraint.

#include <cmath>
#include <string>

#include "dgap/violation.hpp"

namespace dgap::detail {

/// Appends {name, "must be <rule>", value} to `out` when `ok` is false; `name` is the key below
/// the validated config (whoever nests the config prefixes its section).
template <typename T>
void Require(bool ok, const char* name, const char* rule, T value, Violations* out) {
  dgap::Require(ok, name, std::string("must be ") + rule, value, out);
}

inline bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }
inline bool NonNegativeFinite(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace dgap::detail
