// SPDX-License-Identifier: MIT
#include "dgap/viewer/viewer_data.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dgap::viewer {

namespace {

constexpr double kCentimetresPerMetre = 100.0;
constexpr double kMilliradiansPerRadian = 1000.0;
constexpr double kPi = 3.14159265358979323846;
/// Document format version; viewer.js refuses other versions.
constexpr int kFormatVersion = 2;

std::int64_t Centimetres(double metres) { return std::llround(metres * kCentimetresPerMetre); }

/// Heading change wrapped to (-π, π], in milliradians, so a turn across ±π stays a small number.
std::int64_t HeadingDelta(double heading, std::int64_t previous_mrad) {
  double delta = heading - static_cast<double>(previous_mrad) / kMilliradiansPerRadian;
  delta = std::remainder(delta, 2.0 * kPi);
  return std::llround(delta * kMilliradiansPerRadian);
}

/// Indices of `keep` (≤ n) elements spread evenly over [0, n), first and last included.
template <typename F>
void ForEvenlySpread(std::size_t n, std::size_t keep, F&& visit) {
  if (n <= keep) {
    for (std::size_t i = 0; i < n; ++i) visit(i);
    return;
  }
  for (std::size_t k = 0; k < keep; ++k) visit(keep > 1 ? k * (n - 1) / (keep - 1) : 0);
}

nlohmann::json Pair(const render::Point2& p) { return {Centimetres(p.x()), Centimetres(p.y())}; }

}  // namespace

ViewerDataWriter::ViewerDataWriter(const render::MapRecord& map, double frame_rate,
                                   ViewerLimits limits)
    : limits_(limits), frame_rate_(frame_rate) {
  std::vector<std::int64_t> walls;
  walls.reserve(4 * map.walls.size());
  for (const render::WallSegment& wall : map.walls) {
    walls.insert(walls.end(), {Centimetres(wall.a_W.x()), Centimetres(wall.a_W.y()),
                               Centimetres(wall.b_W.x()), Centimetres(wall.b_W.y())});
  }
  map_ = {{"min", Pair(map.min_W)}, {"max", Pair(map.max_W)}, {"walls", walls}};
}

int ViewerDataWriter::StringIndex(const std::string& text) {
  const auto it = std::find(strings_.begin(), strings_.end(), text);
  if (it != strings_.end()) return static_cast<int>(it - strings_.begin());
  strings_.push_back(text);
  return static_cast<int>(strings_.size()) - 1;
}

void ViewerDataWriter::AddPolyline(const render::Polyline& path, std::vector<int>* counts,
                                   std::vector<std::int64_t>* values) const {
  std::int64_t x = previous_.x;
  std::int64_t y = previous_.y;
  int count = 0;
  ForEvenlySpread(path.size(), static_cast<std::size_t>(limits_.max_path_points),
                  [&](std::size_t i) {
                    const std::int64_t px = Centimetres(path[i].x());
                    const std::int64_t py = Centimetres(path[i].y());
                    values->insert(values->end(), {px - x, py - y});
                    x = px;
                    y = py;
                    ++count;
                  });
  counts->push_back(count);
}

void ViewerDataWriter::Add(const render::FrameRecord& frame) {
  if (time_ms_.empty()) {
    global_path_W_ = frame.global_path_W;
    goal_W_ = frame.goal_W;
    goal_radius_ = frame.goal_radius;
    robot_radius_ = frame.robot.radius;
    if (!frame.pedestrians.empty()) pedestrian_radius_ = frame.pedestrians.front().radius;
  }
  const std::int64_t t = std::llround(frame.time * 1e3);
  time_ms_.push_back(t - previous_.time_ms);
  previous_.time_ms = t;

  const std::int64_t x = Centimetres(frame.robot.p_W.x());
  const std::int64_t y = Centimetres(frame.robot.p_W.y());
  const std::int64_t dh = HeadingDelta(frame.robot.heading, previous_.heading);
  robot_.insert(robot_.end(),
                {x - previous_.x, y - previous_.y, dh, Centimetres(frame.robot.v_W.norm())});
  previous_.x = x;
  previous_.y = y;
  previous_.heading += dh;

  const std::size_t peds =
      std::min(frame.pedestrians.size(), static_cast<std::size_t>(limits_.max_pedestrians));
  ped_counts_.push_back(static_cast<int>(peds));
  if (previous_.ped_xy.size() < 2 * peds) previous_.ped_xy.resize(2 * peds, 0);
  for (std::size_t i = 0; i < peds; ++i) {
    const render::PedestrianState& ped = frame.pedestrians[i];
    const std::int64_t px = Centimetres(ped.p_W.x());
    const std::int64_t py = Centimetres(ped.p_W.y());
    peds_.insert(peds_.end(), {px - previous_.ped_xy[2 * i], py - previous_.ped_xy[2 * i + 1],
                               Centimetres(ped.v_W.x()), Centimetres(ped.v_W.y()),
                               ped.gait == render::PedestrianGait::kRunning ? 1 : 0});
    previous_.ped_xy[2 * i] = px;
    previous_.ped_xy[2 * i + 1] = py;
  }

  std::vector<std::size_t> hits;
  for (std::size_t i = 0; i < frame.laser.size(); ++i) {
    if (frame.laser[i].hit == render::LaserHit::kHit) hits.push_back(i);
  }
  std::int64_t sx = x;
  std::int64_t sy = y;
  int scan_count = 0;
  ForEvenlySpread(hits.size(), static_cast<std::size_t>(limits_.max_scan_points),
                  [&](std::size_t k) {
                    const render::Point2& p = frame.laser[hits[k]].p_W;
                    const std::int64_t px = Centimetres(p.x());
                    const std::int64_t py = Centimetres(p.y());
                    scan_.insert(scan_.end(), {px - sx, py - sy});
                    sx = px;
                    sy = py;
                    ++scan_count;
                  });
  scan_counts_.push_back(scan_count);

  const render::PlannerDebugRecord empty;
  const render::PlannerDebugRecord& debug = frame.has_planner_debug ? frame.planner : empty;
  const std::size_t gaps = std::min(debug.gaps.size(), static_cast<std::size_t>(limits_.max_gaps));
  gap_counts_.push_back(static_cast<int>(gaps));
  for (std::size_t i = 0; i < gaps; ++i) {
    const render::GapRecord& gap = debug.gaps[i];
    const bool infeasible = gap.feasibility == render::GapFeasibility::kInfeasible;
    gaps_.insert(gaps_.end(),
                 {Centimetres(gap.sides.left_W.x()) - x, Centimetres(gap.sides.left_W.y()) - y,
                  Centimetres(gap.sides.right_W.x()) - x, Centimetres(gap.sides.right_W.y()) - y,
                  2 * StringIndex(gap.label) + (infeasible ? 1 : 0)});
  }
  AddPolyline(debug.selected_W, &selected_counts_, &selected_);
  AddPolyline(debug.mpc_prediction_W, &mpc_counts_, &mpc_);
  status_.push_back(StringIndex(frame.status));
}

nlohmann::json ViewerDataWriter::Finish(const render::EpisodeRecord& episode,
                                        const nlohmann::json& record) const {
  std::vector<std::int64_t> path;
  for (const render::Point2& p : global_path_W_) {
    path.insert(path.end(), {Centimetres(p.x()), Centimetres(p.y())});
  }
  nlohmann::json collisions = nlohmann::json::array();
  for (const render::CollisionRecord& c : episode.collisions) {
    collisions.push_back({{"t", c.time}, {"p", Pair(c.p_W)}});
  }
  return {{"format", "dgap-viewer"},
          {"version", kFormatVersion},
          {"frame_rate", frame_rate_},
          {"map", map_},
          {"start", Pair(episode.start_W)},
          {"goal", Pair(goal_W_)},
          {"goal_radius", goal_radius_},
          {"robot_radius", robot_radius_},
          {"pedestrian_radius", pedestrian_radius_},
          {"global_path", path},
          {"outcome", episode.outcome},
          {"collisions", collisions},
          {"strings", strings_},
          {"frames",
           {{"count", time_ms_.size()},
            {"t", time_ms_},
            {"robot", robot_},
            {"ped_counts", ped_counts_},
            {"peds", peds_},
            {"scan_counts", scan_counts_},
            {"scan", scan_},
            {"gap_counts", gap_counts_},
            {"gaps", gaps_},
            {"selected_counts", selected_counts_},
            {"selected", selected_},
            {"mpc_counts", mpc_counts_},
            {"mpc", mpc_},
            {"status", status_}}},
          {"record", record}};
}

std::string CompressViewerData(const nlohmann::json& document) {
  const std::string text = document.dump();
  uLongf size = compressBound(static_cast<uLong>(text.size()));
  std::string out(size, '\0');
  const int status = compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                               reinterpret_cast<const Bytef*>(text.data()),
                               static_cast<uLong>(text.size()), Z_BEST_COMPRESSION);
  if (status != Z_OK) throw std::runtime_error("zlib compress2 failed");
  out.resize(size);
  return out;
}

nlohmann::json DecompressViewerData(const std::string& bytes, const std::string& source) {
  z_stream stream{};
  if (inflateInit(&stream) != Z_OK) throw std::runtime_error("zlib inflateInit failed");
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  std::string text;
  char buffer[1 << 16];
  int status = Z_OK;
  while (status == Z_OK) {
    stream.next_out = reinterpret_cast<Bytef*>(buffer);
    stream.avail_out = sizeof buffer;
    status = inflate(&stream, Z_NO_FLUSH);
    text.append(buffer, sizeof buffer - stream.avail_out);
  }
  inflateEnd(&stream);
  if (status != Z_STREAM_END) {
    throw std::runtime_error(source + ": not viewer data (a zlib stream written by dgap)");
  }
  nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
  if (document.is_discarded() || document.value("format", "") != "dgap-viewer") {
    throw std::runtime_error(source + ": the zlib stream holds no dgap viewer document");
  }
  if (document.value("version", 0) != kFormatVersion) {
    throw std::runtime_error(source + ": viewer data of format version " +
                             std::to_string(document.value("version", 0)) + ", this dgap reads " +
                             std::to_string(kFormatVersion) + " (record it again)");
  }
  return document;
}

}  // namespace dgap::viewer
