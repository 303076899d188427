// SPDX-License-Identifier: MIT
#pragma once

#include <pybind11/pybind11.h>

namespace dgap::python {

/// Adds dgap._dgap._VecEnv (see vec_env.hpp).
void AddVecEnv(pybind11::module_& m);

}  // namespace dgap::python
