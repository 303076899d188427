// SPDX-License-Identifier: MIT
#pragma once

// The message of the sim::InputError a call throws, for tests of bad-input wording.

#include <string>

#include "dgap/sim/input_error.hpp"

namespace dgap::test {

/// What `f()` throws as sim::InputError, or "" when it returns.
template <class F>
std::string InputErrorOf(F&& f) {
  try {
    f();
  } catch (const sim::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace dgap::test
