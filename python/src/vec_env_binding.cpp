// SPDX-License-Identifier: MIT
#include "vec_env_binding.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>

#include "vec_env.hpp"

namespace py = pybind11;

namespace dgap::python {

namespace {

/// A NumPy view of `data` with `shape`, kept alive by `owner` (the VecEnv), C-contiguous.
template <typename T>
py::array View(T* data, std::vector<py::ssize_t> shape, const py::object& owner) {
  return py::array_t<T>(shape, data, owner);
}

FeatureKind ParseFeatures(const std::string& name) {
  if (name.empty() || name == "none") return FeatureKind::kNone;
  if (name == "rlca") return FeatureKind::kRlca;
  if (name == "trail") return FeatureKind::kTrail;
  throw py::value_error("features must be 'rlca', 'trail' or 'none' (got '" + name + "')");
}

}  // namespace

void AddVecEnv(py::module_& m) {
  py::class_<VecEnv>(m, "_VecEnv")
      .def(py::init([](const std::vector<std::string>& scenarios, int n, std::uint64_t seed,
                       double control_rate, std::optional<double> timeout, int scan_stack,
                       bool pedestrians, const std::string& features, double range_max,
                       double max_speed) {
             VecEnvOptions o;
             o.scenarios = scenarios;
             o.count = n;
             o.seed = seed;
             o.control_rate = control_rate;
             o.timeout = timeout;
             o.scan_stack = scan_stack;
             o.pedestrians = pedestrians;
             o.features = ParseFeatures(features);
             o.range_max = range_max;
             o.max_speed = max_speed;
             return std::make_unique<VecEnv>(o);
           }),
           py::arg("scenarios"), py::arg("n"), py::arg("seed"), py::arg("control_rate"),
           py::arg("timeout"), py::arg("scan_stack"), py::arg("pedestrians"), py::arg("features"),
           py::arg("range_max"), py::arg("max_speed"))
      .def("set_weights", &VecEnv::SetWeights, py::arg("weights"))
      .def(
          "step",
          [](VecEnv& v, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
            if (a.ndim() != 2 || a.shape(0) != v.count() || a.shape(1) != 2) {
              throw py::value_error("actions must have shape (" + std::to_string(v.count()) +
                                    ", 2)");
            }
            v.Step(a.data());
          },
          py::arg("actions"))
      .def("buffers",
           [](py::object self) {
             VecEnv& v = self.cast<VecEnv&>();
             const py::ssize_t n = v.count();
             py::dict d;
             d["features"] = View(v.features(), {n, v.feature_size()}, self);
             d["final_features"] = View(v.final_features(), {n, v.feature_size()}, self);
             d["scans"] = View(v.scans(), {n, v.scan_stack(), v.beams()}, self);
             d["goal"] = View(v.goal(), {n, 2}, self);
             d["velocity"] = View(v.velocity(), {n, 3}, self);
             d["subgoal"] = View(v.subgoal(), {n, 2}, self);
             d["pedestrians"] = View(v.pedestrians(), {n, v.max_pedestrians(), 4}, self);
             d["pedestrian_count"] = View(v.pedestrian_count(), {n}, self);
             d["scenario_index"] = View(v.scenario_index(), {n}, self);
             d["episode_seed"] = View(v.episode_seed(), {n}, self);
             d["status"] = View(v.status(), {n}, self);
             d["progress"] = View(v.progress(), {n}, self);
             d["distance"] = View(v.distance(), {n}, self);
             d["scan_min"] = View(v.scan_min(), {n}, self);
             d["new_collisions"] = View(v.new_collisions(), {n}, self);
             d["ended_scenario"] = View(v.ended_scenario(), {n}, self);
             return d;
           })
      .def_property_readonly("n", &VecEnv::count)
      .def_property_readonly("feature_size", &VecEnv::feature_size)
      .def_property_readonly("max_pedestrians", &VecEnv::max_pedestrians);
}

}  // namespace dgap::python
