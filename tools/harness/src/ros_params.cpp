// SPDX-License-Identifier: MIT
#include "dgap/tools/ros_params.hpp"

#include <algorithm>
#include <set>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"

namespace dgap::tools {

const std::vector<RosParam>& RosParamTable() {
  static const std::vector<RosParam> table = {
      // Mapped onto our keys.
      {"robot_radius", {"dgap.robot.robot_radius"}, ""},
      {"max_vel_x", {"dgap.robot.max_vel_x", "mpc.v_max", "projection.v_max"}, ""},
      {"xy_goal_tolerance", {"dgap.trajectory.goal_stop_radius"}, ""},
      {"assoc_thresh", {"dgap.association.assoc_thresh"}, ""},
      {"rgc_angle", {"dgap.manipulation.rgc_angle"}, ""},
      {"integrate_maxt", {"dgap.propagation.integrate_maxt"}, ""},
      {"integrate_stept", {"dgap.propagation.integrate_stept"}, ""},
      {"max_pose_to_scan_dist", {"dgap.scoring.max_pose_to_scan_dist"}, ""},
      {"Q", {"dgap.scoring.Q"}, ""},
      {"pen_exp_weight", {"dgap.scoring.pen_exp_weight"}, ""},
      {"inf_ratio", {"dgap.robot.inf_ratio"}, ""},
      {"Q_f", {"dgap.scoring.Q_f"}, ""},
      {"r_unity", {"projection.r_unity"}, ""},
      {"r_zero", {"projection.r_zero"}, ""},
      {"estimation/Q", {"dgap.estimation.Q"}, ""},
      {"estimation/R", {"dgap.estimation.R"}, ""},
      // Known, with no equivalent here: warned about with the reason.
      {"max_vel_y", {}, "one per-axis speed limit here: max_vel_x"},
      {"max_vel_theta", {}, "the planner commands no yaw rate"},
      {"max_range", {}, "taken from the scan (sim.laser.range_max)"},
      {"holonomic", {}, "the robot is always holonomic here"},
      {"heading", {}, "no yaw tracking here"},
      {"projection_operator", {}, "the projection operator is always on here"},
      {"future_scan_propagation", {}, "always on here"},
      {"egocircle_prop_cheat", {}, "not supported (ground-truth scan propagation)"},
      {"gap_feasibility_check", {}, "always on here"},
      {"perfect_gap_models", {}, "unused in the original too"},
      {"man_ctrl", {}, "no manual control here"},
      {"ctrl_ahead_pose", {}, "the MPC tracks the whole trajectory here"},
      {"yaw_goal_tolerance", {}, "the goal test ignores heading"},
      {"xy_waypoint_tolerance", {}, "no equivalent"},
      {"epsilon1", {}, "set dgap.manipulation.rgc_angle = atan2(epsilon2, epsilon1) instead"},
      {"epsilon2", {}, "set dgap.manipulation.rgc_angle = atan2(epsilon2, epsilon1) instead"},
      {"radial_extend", {}, "a no-op in the original too"},
      {"k_fb_x", {}, "the MPC replaces the feedback law"},
      {"k_fb_y", {}, "the MPC replaces the feedback law"},
      {"k_fb_theta", {}, "the MPC replaces the feedback law"},
      {"k_po_x", {}, "no projection gain here (projection.r_unity, r_zero shape it)"},
      {"control/linear_vel_x", {}, "no manual control here"},
      {"control/linear_vel_y", {}, "no manual control here"},
      {"control/angular_vel_z", {}, "no manual control here"},
  };
  return table;
}

namespace {

struct RosValue {
  std::string name;  ///< nested names joined with '/'
  YAML::Node value;
  int line{0};
};

void Collect(const YAML::Node& node, const std::string& name, int line,
             std::vector<RosValue>* out) {
  if (!node.IsMap()) {
    out->push_back({name, node, line});
    return;
  }
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    Collect(item.second, name.empty() ? key : name + "/" + key, sim::LineOf(item.first), out);
  }
}

/// The table entry of `name` or of its shortest suffix after a namespace ("ns/inf_ratio").
const RosParam* Find(const std::string& name) {
  const auto& table = RosParamTable();
  for (std::size_t begin = 0;;) {
    const std::string suffix = name.substr(begin);
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const RosParam& p) { return suffix == p.name; });
    if (it != table.end()) return &*it;
    const std::size_t slash = name.find('/', begin);
    if (slash == std::string::npos) return nullptr;
    begin = slash + 1;
  }
}

}  // namespace

std::vector<OverrideEntry> ReadRosParams(const std::string& path,
                                         std::vector<std::string>* warnings) {
  const YAML::Node root = sim::LoadYamlFile(path);
  if (!root.IsMap()) {
    throw sim::InputError(path, sim::LineOf(root), "",
                          "expected a mapping of ROS parameter names (e.g. inf_ratio: 1.5)");
  }
  std::vector<RosValue> values;
  Collect(root, "", 0, &values);
  std::vector<OverrideEntry> entries;
  std::set<std::string> warned;
  for (const RosValue& v : values) {
    const RosParam* param = Find(v.name);
    if (param != nullptr && !param->keys.empty()) {
      for (const char* key : param->keys) entries.push_back({key, v.value, path, v.line});
      continue;
    }
    // Once per name, in whichever namespace it stands.
    const std::string name = param != nullptr ? param->name : v.name.substr(v.name.rfind('/') + 1);
    if (!warned.insert(name).second) continue;
    const std::string why = param != nullptr ? param->note : "unknown DynamicGap parameter";
    warnings->push_back(path + ":" + std::to_string(v.line) + ": " + v.name + ": " + why +
                        ", ignored");
  }
  return entries;
}

}  // namespace dgap::tools
