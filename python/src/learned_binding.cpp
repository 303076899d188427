// SPDX-License-Identifier: MIT
#include "learned_binding.hpp"

#include <pybind11/numpy.h>

#include <string>

#include "dgap/baselines/learned_features.hpp"

namespace py = pybind11;

namespace dgap::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using FloatArray = py::array_t<float, py::array::c_style>;

void RequireSize(const Array& a, py::ssize_t size, const char* what) {
  if (a.size() != size) {
    throw py::value_error(std::string(what) + " must have " + std::to_string(size) +
                          " values (got " + std::to_string(a.size()) + ")");
  }
}

}  // namespace

void AddLearned(py::module_& m) {
  using baselines::RlcaLayout;
  using baselines::TrailLayout;
  m.attr("RLCA_FRAMES") = RlcaLayout::kFrames;
  m.attr("RLCA_SIZE") = RlcaLayout::kSize;
  m.attr("TRAIL_FRAMES") = TrailLayout::kFrames;
  m.attr("TRAIL_GRID") = TrailLayout::kGrid;
  m.attr("TRAIL_SIZE") = TrailLayout::kSize;
  m.def(
      "encode_rlca",
      [](const Array& scans, double range_max, const Array& goal, const Array& velocity,
         double max_speed) {
        RequireSize(scans, RlcaLayout::kFrames * RlcaLayout::kBeams, "scans");
        RequireSize(goal, 2, "goal");
        if (velocity.size() < 2) throw py::value_error("velocity must have at least 2 values");
        FloatArray out(RlcaLayout::kSize);
        baselines::EncodeRlca({scans.data(), static_cast<std::size_t>(scans.size())}, range_max,
                              goal.data()[0], goal.data()[1],
                              {velocity.data()[0], velocity.data()[1]}, max_speed,
                              {out.mutable_data(), static_cast<std::size_t>(out.size())});
        return out;
      },
      py::arg("scans"), py::arg("range_max"), py::arg("goal"), py::arg("velocity"),
      py::arg("max_speed"),
      "RLCA's input vector (float32) from the last 3 scans (oldest first), the goal (distance, "
      "bearing) and the robot-frame velocity");
  m.def(
      "encode_trail",
      [](const Array& scans, double range_max, const Array& pedestrians, const Array& subgoal) {
        RequireSize(scans, TrailLayout::kFrames * TrailLayout::kBeams, "scans");
        RequireSize(subgoal, 2, "subgoal");
        if (pedestrians.size() % 4 != 0) {
          throw py::value_error("pedestrians must be N × (x, y, v_x, v_y)");
        }
        FloatArray out(TrailLayout::kSize);
        baselines::EncodeTrail({scans.data(), static_cast<std::size_t>(scans.size())}, range_max,
                               {pedestrians.data(), static_cast<std::size_t>(pedestrians.size())},
                               {subgoal.data()[0], subgoal.data()[1]},
                               {out.mutable_data(), static_cast<std::size_t>(out.size())});
        return out;
      },
      py::arg("scans"), py::arg("range_max"), py::arg("pedestrians"), py::arg("subgoal"),
      "trail's input vector (float32): the 3 × 32 × 32 map of the last 8 scans (oldest first) "
      "and the robot-frame pedestrians N × (x, y, v_x, v_y), then the sub-goal / 2");
}

}  // namespace dgap::python
