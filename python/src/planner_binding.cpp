// SPDX-License-Identifier: MIT
#include "planner_binding.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dgap/angles.hpp"
#include "dgap/navigator.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/adapters/dgap_controller.hpp"
#include "dgap/tools/config_section.hpp"

namespace py = pybind11;

namespace dgap::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

const char* ToString(CommandSource source) {
  switch (source) {
    case CommandSource::kNone:
      return "none";
    case CommandSource::kMpc:
      return "mpc";
    case CommandSource::kMpcFallback:
      return "mpc_fallback";
    case CommandSource::kRepulsion:
      return "repulsion";
  }
  return "unknown";
}

/// A 1-D array of exactly `n` finite numbers named `name`. @throws ValueError.
Array Vector(const py::handle& value, py::ssize_t n, const char* name) {
  Array a = py::cast<Array>(value);
  if (a.ndim() != 1 || a.shape(0) != n) {
    throw py::value_error(std::string(name) + " must have shape (" + std::to_string(n) + ",)");
  }
  for (py::ssize_t i = 0; i < n; ++i) {
    if (!std::isfinite(a.data()[i])) throw py::value_error(std::string(name) + " is not finite");
  }
  return a;
}

NavigatorConfig ConfigFrom(const std::string& json) {
  NavigatorConfig config = tools::DefaultDgapConfig(sim::SimConfig{});
  if (!json.empty()) {
    tools::ApplyOverrides(sim::LoadYamlString(json, "<config>"), "<config>", &config);
  }
  tools::ThrowIfViolated(Validate(config), "planner", "<config>",
                         [](const std::string&) { return 0; });
  return config;
}

/// Navigator driven by one call per control period: OnScan and Control every call, Plan at the
/// configured planning rate.
class PyPlanner {
 public:
  explicit PyPlanner(const std::string& config_json) : navigator_(ConfigFrom(config_json)) {}

  py::dict Step(double time, const py::handle& scan_obj, const py::handle& pose_obj,
                const py::handle& velocity_obj, const py::handle& goal_obj,
                const py::handle& path_obj, double angle_min, double range_max, double yaw_rate) {
    if (!std::isfinite(time)) throw py::value_error("time is not finite");
    if (time < last_time_) throw py::value_error("time must not go backwards");
    const Array scan = py::cast<Array>(scan_obj);
    if (scan.ndim() != 1 || scan.shape(0) < 2) {
      throw py::value_error("scan must be a 1-D array of ranges (360 degrees, counter-clockwise)");
    }
    const Array pose = Vector(pose_obj, 3, "pose");
    const Array velocity = Vector(velocity_obj, 2, "velocity");
    const Array goal = Vector(goal_obj, 2, "goal");
    NavigatorInput in;
    in.time = time;
    in.scan.angle_min = angle_min;
    in.scan.angle_increment = kTwoPi / static_cast<double>(scan.shape(0));
    in.scan.range_min = 0.0;
    in.scan.range_max = range_max;
    in.scan.ranges = {scan.data(), static_cast<std::size_t>(scan.shape(0))};
    in.p_W = {pose.data()[0], pose.data()[1]};
    in.yaw = pose.data()[2];
    in.v_W = {velocity.data()[0], velocity.data()[1]};
    in.yaw_rate = yaw_rate;
    in.goal_W = {goal.data()[0], goal.data()[1]};
    path_.clear();
    if (path_obj.is_none()) {
      path_ = {in.p_W, in.goal_W};
    } else {
      const Array path = py::cast<Array>(path_obj);
      if (path.ndim() != 2 || path.shape(1) != 2 || path.shape(0) < 1) {
        throw py::value_error("global_path must have shape (N, 2)");
      }
      for (py::ssize_t i = 0; i < path.shape(0); ++i) {
        path_.emplace_back(path.at(i, 0), path.at(i, 1));
      }
    }
    in.global_path_W = path_;
    navigator_.OnScan(in);
    const double plan_period = 1.0 / navigator_.config().plan_rate;
    bool planned = false;
    if (!have_plan_ || time - last_plan_time_ >= plan_period - 1e-9) {
      plan_ = navigator_.Plan(in);
      last_plan_time_ = time;
      have_plan_ = true;
      planned = true;
    }
    last_time_ = time;
    const Eigen::Vector2d v_W = navigator_.Control(in);
    return Result(v_W, in.yaw, planned);
  }

 private:
  py::dict Result(const Eigen::Vector2d& v_W, double yaw, bool planned) const {
    py::dict out;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double v[2] = {v_W.x(), v_W.y()};
    const double v_R[2] = {c * v_W.x() + s * v_W.y(), -s * v_W.x() + c * v_W.y()};
    out["velocity"] = Array({2}, v);
    out["velocity_robot"] = Array({2}, v_R);
    out["status"] = std::string(dgap::ToString(plan_.status));
    out["source"] = ToString(navigator_.last_source());
    out["planned"] = planned;
    py::dict debug;
    debug["goal_approach"] = plan_.goal_approach;
    if (const PlanResult* r = navigator_.last_plan()) {
      debug["scan_time"] = r->scan_time;
      Array trajectory({static_cast<py::ssize_t>(r->trajectory_O.size()), py::ssize_t{3}});
      auto t = trajectory.mutable_unchecked<2>();
      for (std::size_t i = 0; i < r->trajectory_O.size(); ++i) {
        const auto k = static_cast<py::ssize_t>(i);
        t(k, 0) = r->trajectory_O[i].time;
        t(k, 1) = r->trajectory_O[i].p.x();
        t(k, 2) = r->trajectory_O[i].p.y();
      }
      debug["trajectory"] = trajectory;
      const double w[2] = {r->local_waypoint_R.x(), r->local_waypoint_R.y()};
      debug["local_waypoint"] = Array({2}, w);
      debug["robot_in_contact"] = r->robot_in_contact;
      debug["raw_gaps"] = r->debug.raw_gaps.size();
      debug["gaps"] = r->debug.simplified_gaps.size();
      debug["candidates"] = r->debug.candidates.size();
      debug["selected_candidate"] = r->debug.selected_candidate;
      debug["moving_returns"] = r->debug.moving_returns;
    }
    out["debug"] = debug;
    return out;
  }

  Navigator navigator_;
  NavigatorPlan plan_;
  std::vector<Eigen::Vector2d> path_;
  double last_time_{-INFINITY};
  double last_plan_time_{0.0};
  bool have_plan_{false};
};

}  // namespace

void AddPlanner(py::module_& m) {
  py::class_<PyPlanner>(m, "_Planner")
      .def(py::init<const std::string&>(), py::arg("config_json"))
      .def("step", &PyPlanner::Step, py::arg("time"), py::arg("scan"), py::arg("pose"),
           py::arg("velocity"), py::arg("goal"), py::arg("global_path"), py::arg("angle_min"),
           py::arg("range_max"), py::arg("yaw_rate"));
}

}  // namespace dgap::python
