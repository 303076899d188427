// SPDX-License-Identifier: MIT
// The extension module dgap._dgap: Env's core, run_episode and Planner. The Python package
// (python/dgap/__init__.py) adds the gymnasium-style API, rewards and result loading.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/input_limits.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/metrics.hpp"
#include "dgap/tools/robot_presets.hpp"
#include "env.hpp"
#include "learned_binding.hpp"
#include "planner_binding.hpp"
#include "vec_env_binding.hpp"

namespace py = pybind11;

namespace dgap::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A NumPy array over `data`: a copy, or a read-only view kept alive by `owner`.
py::array Export(const double* data, std::vector<py::ssize_t> shape, bool copy,
                 const py::object& owner) {
  if (copy) return Array(shape, data);
  Array view(shape, data, owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

/// The robot-frame command (v_x, v_y[, yaw rate]) of an action. @throws ValueError/TypeError.
void ParseAction(const py::handle& action, double out[3]) {
  Array a;
  try {
    a = py::cast<Array>(action);
  } catch (const py::cast_error&) {
    throw py::type_error("action must be a sequence of 2 or 3 numbers (v_x, v_y[, yaw_rate])");
  }
  if (a.ndim() != 1 || (a.shape(0) != 2 && a.shape(0) != 3)) {
    throw py::value_error("action must have shape (2,) or (3,): v_x, v_y[, yaw_rate] (got ndim " +
                          std::to_string(a.ndim()) + ", size " + std::to_string(a.size()) + ")");
  }
  const double* d = a.data();
  out[0] = d[0];
  out[1] = d[1];
  out[2] = a.shape(0) == 3 ? d[2] : 0.0;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(out[i])) {
      throw py::value_error("action[" + std::to_string(i) + "] is not finite");
    }
  }
}

py::dict Observation(const Env& env, bool copy, const py::object& owner) {
  py::dict obs;
  obs["scan"] = Export(env.scan(), {env.beams()}, copy, owner);
  if (env.scan_stack() > 1) {
    obs["scans"] = Export(env.scans(), {env.scan_stack(), env.beams()}, copy, owner);
  }
  obs["goal"] = Array({2}, env.goal());
  obs["velocity"] = Array({3}, env.velocity());
  obs["pose"] = Array({3}, env.pose());
  obs["subgoal"] = Array({2}, env.subgoal());
  return obs;
}

void AddPedestrians(const Env& env, py::dict& obs) {
  obs["pedestrians"] = Array({env.pedestrian_count(), 4}, env.pedestrians());
}

/// The Python-facing environment core: observations as NumPy arrays, steps returning the raw
/// facts the reward and the gymnasium tuple are made of.
class PyEnv {
 public:
  PyEnv(const EnvOptions& options, bool copy_obs)
      : env_(options), copy_(copy_obs), pedestrians_(options.pedestrians) {}

  py::dict Reset(py::object self, std::optional<std::uint64_t> seed) {
    env_.Reset(seed);
    return Observe(self);
  }

  py::tuple Step(py::object self, const py::handle& action) {
    if (action.is_none()) {
      env_.Step(nullptr);
    } else {
      double command[3];
      ParseAction(action, command);
      env_.Step(command);
    }
    return py::make_tuple(Observe(self), ToString(env_.status()), env_.new_collisions());
  }

  py::dict Info() const {
    py::dict info;
    info["time"] = env_.time();
    info["distance_to_goal"] = env_.distance_to_goal();
    info["collisions"] = env_.collisions();
    const CommandController& c = env_.controller();
    info["action"] = Array({3}, c.applied_R());
    if (c.has_planner()) info["planner_action"] = Array({3}, c.planner_R());
    return info;
  }

  std::string RecordJson() const { return env_.record().dump(); }
  std::int64_t StepZero(std::int64_t n) { return env_.StepZero(n); }
  const Env& env() const { return env_; }
  Env& mutable_env() { return env_; }

 private:
  py::dict Observe(const py::object& self) {
    py::dict obs = Observation(env_, copy_, self);
    if (pedestrians_) AddPedestrians(env_, obs);
    return obs;
  }

  Env env_;
  bool copy_;
  bool pedestrians_;
};

}  // namespace

}  // namespace dgap::python

PYBIND11_MODULE(_dgap, m) {
  using namespace dgap::python;
  m.doc() = "dgap: dynamic gap crowd navigation (C++ core)";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const dgap::sim::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::logic_error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });

  py::class_<PyEnv>(m, "_Env")
      .def(py::init([](const std::string& scenario, const std::string& map,
                       const std::string& planner, std::optional<std::uint64_t> seed,
                       double control_rate, const std::string& overrides_json,
                       std::optional<double> timeout, int scan_stack, bool pedestrians,
                       bool terminate_on_collision, bool copy_obs, bool allow_long, int render_size,
                       const std::string& robot) {
             EnvOptions o;
             o.scenario = scenario;
             o.map = map;
             o.planner = planner;
             o.seed = seed;
             o.control_rate = control_rate;
             o.overrides_json = overrides_json;
             o.timeout = timeout;
             o.scan_stack = scan_stack;
             o.pedestrians = pedestrians;
             o.terminate_on_collision = terminate_on_collision;
             o.allow_long = allow_long;
             o.render_size = render_size;
             o.robot = robot;
             return std::make_unique<PyEnv>(o, copy_obs);
           }),
           py::arg("scenario"), py::arg("map"), py::arg("planner"), py::arg("seed"),
           py::arg("control_rate"), py::arg("overrides_json"), py::arg("timeout"),
           py::arg("scan_stack"), py::arg("pedestrians"), py::arg("terminate_on_collision"),
           py::arg("copy_obs"), py::arg("allow_long"), py::arg("render_size"),
           py::arg("robot") = "")
      .def(
          "reset",
          [](py::object self, std::optional<std::uint64_t> seed) {
            return self.cast<PyEnv&>().Reset(self, seed);
          },
          py::arg("seed"))
      .def("step", [](py::object self,
                      py::handle action) { return self.cast<PyEnv&>().Step(self, action); })
      .def("info", &PyEnv::Info)
      .def("render_rgb",
           [](PyEnv& e) {
             const int size = e.env().render_size();
             std::vector<std::uint8_t> rgb = e.mutable_env().RenderRgb();
             return py::array_t<std::uint8_t>({size, size, 3}, rgb.data());
           })
      .def("record_json", &PyEnv::RecordJson)
      .def("step_zero", &PyEnv::StepZero, py::arg("max_steps"),
           "Zero commands stepped in C++ until the end or max_steps; the number taken")
      .def_property_readonly("time", [](const PyEnv& e) { return e.env().time(); })
      .def_property_readonly("status",
                             [](const PyEnv& e) { return std::string(ToString(e.env().status())); })
      .def_property_readonly("started", [](const PyEnv& e) { return e.env().started(); })
      .def_property_readonly("beams", [](const PyEnv& e) { return e.env().beams(); })
      .def_property_readonly("pedestrian_count",
                             [](const PyEnv& e) { return e.env().pedestrian_count(); })
      .def_property_readonly("timeout", [](const PyEnv& e) { return e.env().scenario().timeout; })
      .def_property_readonly("seed", [](const PyEnv& e) { return e.env().scenario().seed; })
      .def_property_readonly("range_max",
                             [](const PyEnv& e) { return e.env().sim_config().laser.range_max; })
      .def_property_readonly("max_speed",
                             [](const PyEnv& e) { return e.env().sim_config().robot.max_speed; })
      .def_property_readonly("max_yaw_rate",
                             [](const PyEnv& e) { return e.env().sim_config().robot.max_yaw_rate; })
      .def_property_readonly("min_speed",
                             [](const PyEnv& e) { return e.env().sim_config().robot.min_speed; })
      .def_property_readonly(
          "robot_model",
          [](const PyEnv& e) {
            return std::string(dgap::sim::ToString(e.env().sim_config().robot.model));
          })
      .def_property_readonly("scenario_name",
                             [](const PyEnv& e) { return e.env().scenario().name; });

  m.def(
      "_run_episode_json",
      [](const std::string& scenario, const std::string& planner, const std::string& map,
         std::optional<std::uint64_t> seed, std::optional<double> timeout,
         const std::string& overrides_json, bool allow_long, const std::string& robot) {
        py::gil_scoped_release release;
        return RunEpisodeRecord(scenario, planner, map, seed, timeout, overrides_json, allow_long,
                                robot)
            .dump();
      },
      py::arg("scenario"), py::arg("planner"), py::arg("map"), py::arg("seed"), py::arg("timeout"),
      py::arg("overrides_json"), py::arg("allow_long"), py::arg("robot") = "");

  m.def(
      "_robot_presets",
      [] {
        py::list presets;
        for (const dgap::tools::RobotPreset& p : dgap::tools::RobotPresets()) {
          py::dict entry;
          entry["name"] = p.name;
          py::dict values;
          for (const auto& [key, value] : p.values) values[py::str(key)] = value;
          entry["values"] = values;
          entry["source"] = p.source;
          presets.append(entry);
        }
        return presets;
      },
      "The robot presets: one dict (name, values as sim.robot.* YAML text, source) each.");

  m.def(
      "_limits",
      [] {
        std::vector<std::pair<std::string, double>> rows;
        for (const auto& limit : dgap::sim::limits::InputLimitTable()) {
          rows.emplace_back(limit.name, limit.value);
        }
        return rows;
      },
      "The limits table of every input format (sim/input_limits.hpp), (name, value) rows");

  m.def(
      "_planners",
      [] {
        py::list planners;
        for (const dgap::tools::PlannerEntry& p : dgap::tools::Planners()) {
          py::dict entry;
          entry["name"] = p.name;
          entry["sections"] = p.sections;
          entry["description"] = p.description;
          planners.append(entry);
        }
        return planners;
      },
      "The planner registry: one dict (name, sections, description) per planner.");

  m.def(
      "_metric_list",
      [] {
        py::list out;
        for (const dgap::tools::MetricField& f : dgap::tools::MetricList()) {
          py::dict d;
          d["name"] = std::string(f.name);
          d["unit"] = std::string(f.unit);
          d["definition"] = std::string(f.definition);
          d["over"] = f.scope == dgap::tools::MetricScope::kSuccessful ? "successes" : "all";
          out.append(d);
        }
        return out;
      },
      "The per-episode metrics of a record, in order: name, unit, definition, over");

  AddPlanner(m);
  AddLearned(m);
  AddVecEnv(m);
}
