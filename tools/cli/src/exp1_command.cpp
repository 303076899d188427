// SPDX-License-Identifier: MIT
// `dgap exp1`: Experiment 1 of the spec (§8), counts per outcome to stdout and a JSON file.
#include <fmt/core.h>

#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/cli_checks.hpp"
#include "dgap/tools/commands.hpp"
#include "dgap/tools/exp1.hpp"
#include "dgap/tools/exp1_figure.hpp"

namespace dgap::tools {
namespace {

/// `--sweep`: one row of counts per speed, and the rows in the JSON file.
void RunSweep(const Exp1Options& base, const std::vector<double>& speeds, const std::string& out) {
  fmt::print("{:>9}", "speed_mps");
  for (int k = 0; k < kExp1OutcomeCount; ++k) {
    fmt::print(" {:>{}}", Exp1OutcomeName(static_cast<Exp1Outcome>(k)),
               Exp1OutcomeName(static_cast<Exp1Outcome>(k)).size());
  }
  const bool diff_drive = base.robot == Exp1Robot::kDiffDrive;
  if (diff_drive) fmt::print(" max_yaw_rate");
  fmt::print("\n");
  nlohmann::json rows = nlohmann::json::array();
  for (const double speed : speeds) {
    Exp1Options o = base;
    o.robot_speed = speed;
    const Exp1Summary s = RunExp1(o);
    nlohmann::json counts;
    fmt::print("{:>9.3g}", speed);
    for (int k = 0; k < kExp1OutcomeCount; ++k) {
      const std::string_view name = Exp1OutcomeName(static_cast<Exp1Outcome>(k));
      counts[std::string(name)] = s.counts[static_cast<std::size_t>(k)];
      fmt::print(" {:>{}}", s.counts[static_cast<std::size_t>(k)], name.size());
    }
    if (diff_drive) fmt::print(" {:>12.3g}", s.max_yaw_rate);
    fmt::print("\n");
    rows.push_back({{"robot_speed_mps", speed}, {"counts", counts}, {"seconds", s.seconds}});
    if (diff_drive) rows.back()["max_yaw_rate_radps"] = s.max_yaw_rate;
  }
  fmt::print("{} trials per speed, seed {}, robot {}\n", base.trials, base.seed,
             Exp1RobotName(base.robot));
  nlohmann::json result{{"experiment", "exp1"},
                        {"robot", Exp1RobotName(base.robot)},
                        {"trials", base.trials},
                        {"seed", base.seed},
                        {"sweep", rows}};
  if (diff_drive) result["look_ahead_m"] = LookAheadDistance(base);
  std::ofstream f(out);
  if (!f) throw sim::InputError(out, 0, "", "cannot write the result file");
  f << result.dump(2) << "\n";
}

}  // namespace

void AddExp1Command(CLI::App& app) {
  auto options = std::make_shared<Exp1Options>();
  auto out = std::make_shared<std::string>("exp1.json");
  auto figure = std::make_shared<std::string>();
  auto sweep = std::make_shared<std::vector<double>>();
  CLI::App* cmd = app.add_subcommand(
      "exp1", "Experiment 1: random single gaps in ideal conditions, outcome counts");
  cmd->add_option("--trials", options->trials, "number of random gaps")->check(IntegerValue(1));
  cmd->add_option("--seed", options->seed, "root seed")->check(SeedText());
  CLI::Option* speed =
      cmd->add_option("--speed", options->robot_speed, "robot speed [m/s]")->check(PositiveValue());
  cmd->add_option("--sweep", *sweep,
                  "Run the trials at each of these robot speeds [m/s], one row of counts each")
      ->delimiter(',')
      ->check(PositiveValue())
      ->excludes(speed);
  cmd->add_option("--robot", options->robot,
                  "holonomic (the paper's) or diff_drive: a unicycle driven through its "
                  "look-ahead point, the body judged")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, Exp1Robot>{{"holonomic", Exp1Robot::kHolonomic},
                                           {"diff_drive", Exp1Robot::kDiffDrive}},
          CLI::ignore_case));
  cmd->add_option("--look-ahead-ratio", options->look_ahead_ratio,
                  "diff_drive: look-ahead distance over the robot radius")
      ->check(PositiveValue());
  cmd->add_option("--out", *out, "JSON result file");
  cmd->add_option("--figure", *figure,
                  "Also draw a few trials (one per outcome class) into this PNG file");
  cmd->callback([options, out, figure, sweep] {
    if (!sweep->empty()) {
      if (!figure->empty()) throw sim::InputError("", 0, "--figure", "not with --sweep");
      RunSweep(*options, *sweep, *out);
      return;
    }
    if (!figure->empty()) CheckExp1FigureSupported();  // fail before the trials run
    const Exp1Summary s = RunExp1(*options);
    nlohmann::json counts;
    for (int k = 0; k < kExp1OutcomeCount; ++k) {
      const std::string name(Exp1OutcomeName(static_cast<Exp1Outcome>(k)));
      counts[name] = s.counts[static_cast<std::size_t>(k)];
      fmt::print("{:<28} {:>7}\n", name, s.counts[static_cast<std::size_t>(k)]);
    }
    fmt::print("{} trials in {:.3f} s\n", options->trials, s.seconds);
    if (options->robot == Exp1Robot::kDiffDrive) {
      fmt::print("look-ahead {:.3f} m, largest |yaw rate| of a success {:.3g} rad/s\n",
                 LookAheadDistance(*options), s.max_yaw_rate);
    }
    const nlohmann::json infeasible{
        {"no_intercept",
         s.infeasible_by_reason[static_cast<std::size_t>(RejectReason::kKinematicallyInfeasible)]},
        {"closes_before_intercept",
         s.infeasible_by_reason[static_cast<std::size_t>(RejectReason::kClosesBeforeIntercept)]},
        {"gap_end_crosses_path",
         s.infeasible_by_reason[static_cast<std::size_t>(RejectReason::kEndsInTheWay)]}};
    fmt::print("  infeasible split: {}\n", infeasible.dump());
    nlohmann::json config;
    const PlannerConfig planner_config = Exp1PlannerConfig(*options);
    VisitFields(planner_config, [&](const char* key, const auto& v) { config[key] = v; });
    const nlohmann::json result{
        {"experiment", "exp1"},
        {"robot", Exp1RobotName(options->robot)},
        {"trials", options->trials},
        {"seed", options->seed},
        {"counts", counts},
        {"kinematically_infeasible_split", infeasible},
        {"seconds", s.seconds},
        {"max_yaw_rate_radps", s.max_yaw_rate},
        {"look_ahead_m", LookAheadDistance(*options)},
        {"choices",
         {{"robot_speed_mps", options->robot_speed},
          {"robot_radius_m", options->robot_radius},
          {"horizon_s", options->horizon},
          {"goal_stop_radius_m", options->goal_stop_radius},
          {"judge_step_s", options->judge_step},
          {"local_waypoint", "on the gap bisector, 10 m out (no global path)"},
          {"passing_through",
           "first instant the robot centre crosses the chord between the moving un-inflated gap "
           "points (between them, from the start side) or is farther out than both inside the "
           "gap's angular span; at the latest the parallel-navigation intercept time, when it "
           "reaches the gap goal (beyond the gap by construction); must be within the horizon"},
          {"robot_motion",
           "library pursuit trajectory (integrate_stept samples, stop radius 0.01 m), continued "
           "at constant velocity to the horizon"},
          {"collision",
           "robot centre closer than robot_radius to either moving un-inflated gap point, exact "
           "closest approach per trajectory segment, up to the pass time"}}},
        {"planner_config", config}};
    std::ofstream f(*out);
    if (!f) throw sim::InputError(*out, 0, "", "cannot write the result file");
    f << result.dump(2) << "\n";
    if (!figure->empty()) {
      WriteExp1Figure(*options, *figure);
      fmt::print("figure: {}\n", *figure);
    }
  });
}

}  // namespace dgap::tools
