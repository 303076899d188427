// SPDX-License-Identifier: MIT
#pragma once

// The one way the planner library's Validate() functions word a violated constraint.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace dgap::detail {

/// Appends "<section>.<name>: must be <rule> (got <value>)" to `errors` when `ok` is false.
template <typename T>
void RequireField(const char* section, bool ok, const char* name, const char* rule, T value,
                  std::vector<std::string>* errors) {
  if (ok) return;
  std::ostringstream message;
  message << section << "." << name << ": must be " << rule << " (got " << value << ")";
  errors->push_back(message.str());
}

inline bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }
inline bool NonNegativeFinite(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace dgap::detail
