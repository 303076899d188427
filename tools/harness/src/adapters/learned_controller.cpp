// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/learned_controller.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "dgap/angles.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/tools/data_dir.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;
using nlohmann::json;
namespace nn = baselines::nn;

namespace {

constexpr std::size_t kMaxBytes = 5u << 20;  // the committed weights' size limit

Eigen::Vector2d ToRobot(const Eigen::Vector2d& v_W, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v_W.x() + s * v_W.y(), -s * v_W.x() + c * v_W.y()};
}

/// The field `key` of `object`, of the JSON type `type`. @throws sim::InputError.
const json& Field(const json& object, const std::string& key, json::value_t type,
                  const std::string& file, const std::string& path) {
  const std::string name = path.empty() ? key : path + "." + key;
  if (!object.is_object() || !object.contains(key)) {
    throw sim::InputError(file, 0, name, "missing");
  }
  const json& value = object.at(key);
  const bool ok = type == json::value_t::number_unsigned
                      ? value.is_number_unsigned()
                      : (type == json::value_t::number_integer ? value.is_number_integer()
                                                               : value.type() == type);
  if (!ok) throw sim::InputError(file, 0, name, "has the wrong type (" + value.dump() + ")");
  return value;
}

}  // namespace

const char* ToString(LearnedPolicy policy) {
  return policy == LearnedPolicy::kRlca ? "rlca" : "trail";
}

fs::path DefaultWeightsPath(LearnedPolicy policy) {
  return DataPath(std::string("planner/weights/") + ToString(policy) + ".json");
}

WeightFile LoadWeightFile(const fs::path& json_path, const std::string& architecture) {
  const std::string file = json_path.string();
  std::ifstream in(json_path);
  if (!in) throw sim::InputError(file, 0, "", "cannot open the weights header");
  const json header = json::parse(in, nullptr, false);
  if (header.is_discarded() || !header.is_object()) {
    throw sim::InputError(file, 0, "", "not a JSON object");
  }
  using T = json::value_t;
  if (Field(header, "format", T::string, file, "") != "dgap-weights") {
    throw sim::InputError(file, 0, "format", "must be \"dgap-weights\"");
  }
  if (Field(header, "version", T::number_unsigned, file, "") != 1) {
    throw sim::InputError(file, 0, "version", "must be 1");
  }
  if (Field(header, "architecture", T::string, file, "") != architecture) {
    throw sim::InputError(
        file, 0, "architecture",
        "is " + header["architecture"].dump() + ", expected \"" + architecture + "\"");
  }
  if (Field(header, "dtype", T::string, file, "") != "float32") {
    throw sim::InputError(file, 0, "dtype", "must be \"float32\"");
  }
  if (Field(header, "byte_order", T::string, file, "") != "little") {
    throw sim::InputError(file, 0, "byte_order", "must be \"little\"");
  }
  const std::size_t bytes = Field(header, "bytes", T::number_unsigned, file, "").get<std::size_t>();
  if (bytes > kMaxBytes) throw sim::InputError(file, 0, "bytes", "larger than 5 MB");
  const fs::path data_path =
      json_path.parent_path() / Field(header, "data", T::string, file, "").get<std::string>();
  std::ifstream data_in(data_path, std::ios::binary);
  if (!data_in) throw sim::InputError(file, 0, "data", "cannot open " + data_path.string());
  const std::vector<char> data((std::istreambuf_iterator<char>(data_in)),
                               std::istreambuf_iterator<char>());
  if (data.size() != bytes) {
    throw sim::InputError(file, 0, "bytes",
                          "is " + std::to_string(bytes) + " but " + data_path.string() + " has " +
                              std::to_string(data.size()));
  }
  WeightFile out{.path = file, .header = header, .tensors = {}};
  const json& tensors = Field(header, "tensors", T::array, file, "");
  std::size_t expected_offset = 0;
  for (std::size_t i = 0; i < tensors.size(); ++i) {
    const std::string at = "tensors[" + std::to_string(i) + "]";
    nn::Tensor t;
    t.name = Field(tensors[i], "name", T::string, file, at).get<std::string>();
    for (const nn::Tensor& other : out.tensors) {
      if (other.name == t.name) throw sim::InputError(file, 0, at + ".name", "repeats " + t.name);
    }
    std::size_t count = 1;
    for (const json& d : Field(tensors[i], "shape", T::array, file, at)) {
      if (!d.is_number_unsigned() || d.get<std::size_t>() == 0 || d.get<std::size_t>() > bytes) {
        throw sim::InputError(file, 0, at + ".shape", "must hold positive integers");
      }
      t.shape.push_back(d.get<int>());
      count *= d.get<std::size_t>();
    }
    const std::size_t offset =
        Field(tensors[i], "offset", T::number_unsigned, file, at).get<std::size_t>();
    if (offset != expected_offset) {
      throw sim::InputError(file, 0, at + ".offset",
                            "is " + std::to_string(offset) + ", expected " +
                                std::to_string(expected_offset) + " (tensors follow each other)");
    }
    if (count > (bytes - offset) / sizeof(float)) {
      throw sim::InputError(file, 0, at + ".shape", "runs past the end of the data");
    }
    t.data.resize(count);
    std::copy_n(data.data() + offset, count * sizeof(float),
                reinterpret_cast<char*>(t.data.data()));
    expected_offset = offset + count * sizeof(float);
    out.tensors.push_back(std::move(t));
  }
  if (expected_offset != bytes) {
    throw sim::InputError(
        file, 0, "tensors",
        "cover " + std::to_string(expected_offset) + " of " + std::to_string(bytes) + " bytes");
  }
  return out;
}

namespace {

/// The policies were trained on the holonomic robot and command world-aligned (v_x, v_y): they
/// refuse a differential-drive robot rather than drive it wrongly.
void RequireHolonomic(LearnedPolicy policy, const sim::SimConfig& sim_config) {
  if (sim_config.robot.model == sim::RobotModel::kHolonomic) return;
  throw sim::InputError("", 0, "sim.robot.model",
                        std::string(ToString(policy)) +
                            " is a learned policy trained for the holonomic robot (it commands "
                            "(v_x, v_y)); it cannot drive a " +
                            sim::ToString(sim_config.robot.model) +
                            " robot: use --robot rto or a classical planner (dgap, pgap, teb, "
                            "dwa, mpc, path)");
}

}  // namespace

LearnedController::LearnedController(LearnedPolicy policy, const WeightFile& weights,
                                     const sim::SimConfig& sim_config, std::size_t pedestrians)
    : policy_(policy),
      range_max_(sim_config.laser.range_max),
      max_speed_(sim_config.robot.max_speed),
      frames_(policy == LearnedPolicy::kRlca ? baselines::RlcaLayout::kFrames
                                             : baselines::TrailLayout::kFrames) {
  RequireHolonomic(policy, sim_config);
  if (sim_config.laser.beams != baselines::RlcaLayout::kBeams) {
    throw sim::InputError(
        weights.path, 0, "architecture",
        "the networks take 512 beams; the laser has " + std::to_string(sim_config.laser.beams));
  }
  try {
    if (policy == LearnedPolicy::kRlca) {
      rlca_ = std::make_unique<baselines::RlcaPolicy>(weights.tensors);
    } else {
      trail_ = std::make_unique<baselines::TrailPolicy>(weights.tensors);
    }
  } catch (const nn::WeightsError& e) {
    throw sim::InputError(weights.path, 0, "tensors." + e.tensor(), e.what());
  }
  scans_.assign(static_cast<std::size_t>(frames_ * baselines::RlcaLayout::kBeams), 0.0);
  pedestrians_.reserve(4 * pedestrians);
  features_.assign(
      policy == LearnedPolicy::kRlca ? baselines::RlcaLayout::kSize : baselines::TrailLayout::kSize,
      0.0f);
  config_ = {{"weights", weights.path},
             {"sha256", weights.header.value("sha256", "")},
             {"provenance", weights.header.value("provenance", json::object())}};
}

LearnedController::~LearnedController() = default;

void LearnedController::OnScan(const Observation& obs) {
  const std::vector<double>& r = obs.scan->ranges;
  const std::size_t n = r.size();
  if (!have_scan_) {
    // The first scan stands for the whole history (as in training).
    for (int f = 0; f < frames_; ++f) std::copy(r.begin(), r.end(), &scans_[f * n]);
    have_scan_ = true;
    return;
  }
  std::copy(scans_.begin() + static_cast<std::ptrdiff_t>(n), scans_.end(), scans_.begin());
  std::copy(r.begin(), r.end(), scans_.end() - static_cast<std::ptrdiff_t>(n));
}

PlanOutcome LearnedController::Plan(const Observation& obs) {
  action_ = Act(obs);
  planned_ = true;
  return PlanOutcome::kOk;
}

Eigen::Vector2f LearnedController::Act(const Observation& obs) {
  const sim::RobotState& robot = *obs.robot;
  Eigen::Vector2f action;
  if (policy_ == LearnedPolicy::kRlca) {
    const Eigen::Vector2d to_goal = obs.goal - robot.p_W;
    const double bearing = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - robot.yaw);
    baselines::EncodeRlca(scans_, range_max_, to_goal.norm(), bearing,
                          ToRobot(robot.v_W, robot.yaw), max_speed_, features_);
    action = rlca_->Act(features_);
  } else {
    const Eigen::Vector2d subgoal_R = ToRobot(
        baselines::PathLookahead(obs.global_path, robot.p_W, baselines::TrailLayout::kLookahead) -
            robot.p_W,
        robot.yaw);
    pedestrians_.clear();
    for (const sim::PedestrianState& p : obs.pedestrians) {
      if (pedestrians_.size() + 4 > pedestrians_.capacity()) break;
      const Eigen::Vector2d p_R = ToRobot(p.p_W - robot.p_W, robot.yaw);
      const Eigen::Vector2d v_R = ToRobot(p.v_W, robot.yaw);
      pedestrians_.insert(pedestrians_.end(), {p_R.x(), p_R.y(), v_R.x(), v_R.y()});
    }
    baselines::EncodeTrail(scans_, range_max_, pedestrians_, subgoal_R, features_);
    action = trail_->Act(features_);
  }
  ++calls_;
  return action;
}

sim::VelocityCommand LearnedController::Control(const Observation& obs) {
  // The scheduler calls Plan just before Control on the same observation (both at 10 Hz), so
  // the network's time lands in planner_time as the classical planners' does; a caller that
  // drives Control alone (learned_bench) gets the forward pass here.
  const Eigen::Vector2f action = planned_ ? action_ : Act(obs);
  planned_ = false;
  const sim::RobotState& robot = *obs.robot;
  const Eigen::Vector2d v_R = max_speed_ * action.cast<double>();
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  return {.v_W = {c * v_R.x() - s * v_R.y(), s * v_R.x() + c * v_R.y()}, .yaw_rate = 0.0};
}

void LearnedController::Report(EpisodeResult* result) const {
  result->counters[std::string(ToString(policy_)) + ".calls"] = calls_;
  result->controller_config = {{ToString(policy_), config_}};
}

std::unique_ptr<Controller> MakeLearnedController(LearnedPolicy policy,
                                                  const sim::Scenario& scenario,
                                                  const sim::SimConfig& sim_config) {
  RequireHolonomic(policy, sim_config);  // before the weights are read
  const WeightFile weights = LoadWeightFile(DefaultWeightsPath(policy), ToString(policy));
  return std::make_unique<LearnedController>(policy, weights, sim_config, scenario.agents.size());
}

namespace {

template <LearnedPolicy kPolicy>
std::unique_ptr<Controller> MakeLearned(const sim::Scenario& scenario,
                                        const sim::SimConfig& sim_config) {
  return MakeLearnedController(kPolicy, scenario, sim_config);
}

}  // namespace

PlannerEntry RlcaPlannerEntry() {
  return {"rlca",
          {},
          &MakeLearned<LearnedPolicy::kRlca>,
          nullptr,
          "RLCA (Long et al. 2018), trained here: CNN over the last scans, heads for the goal",
          PlannerEntry::DiffDrive::kRefused};
}

PlannerEntry TrailPlannerEntry() {
  return {"trail",
          {},
          &MakeLearned<LearnedPolicy::kTrail>,
          nullptr,
          "DRL-VO-style policy (Xie & Dames 2023), trained here; reads pedestrian states",
          PlannerEntry::DiffDrive::kRefused};
}

}  // namespace dgap::tools
