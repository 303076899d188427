// SPDX-License-Identifier: MIT
#pragma once

// The observation encoders of the learned baselines (dgap/baselines/learned_features.hpp), for
// the trainers in python/train/: the networks see the numbers the C++ controllers feed them.

#include <pybind11/pybind11.h>

namespace dgap::python {

/// Adds `encode_rlca`, `encode_trail` and the layout constants to the module.
void AddLearned(pybind11::module_& m);

}  // namespace dgap::python
