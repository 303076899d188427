// SPDX-License-Identifier: MIT
#pragma once

// dgap.Planner: the dynamic gap pipeline (dgap::Navigator) alone, fed NumPy scans, for a
// user's own simulator.

#include <pybind11/pybind11.h>

namespace dgap::python {

/// Adds the class `Planner` to the module.
void AddPlanner(pybind11::module_& m);

}  // namespace dgap::python
