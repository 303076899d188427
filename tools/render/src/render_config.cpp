// SPDX-License-Identifier: MIT
#include "dgap/render/render_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dgap::render {

void Validate(const RenderConfig& config) {
  std::vector<std::string> errors;
  const auto check = [&errors](bool ok, const std::string& what, double got) {
    if (ok) return;
    std::ostringstream s;
    s << "render." << what << " (got " << got << ")";
    errors.push_back(s.str());
  };
  check(config.width >= 16 && config.width <= 8192, "width must be in [16, 8192]", config.width);
  check(config.height >= 16 && config.height <= 8192, "height must be in [16, 8192]",
        config.height);
  check(config.margin >= 0 && 2 * config.margin < std::min(config.width, config.height),
        "margin must be >= 0 and leave room for the picture", config.margin);
  check(std::isfinite(config.follow_window) && config.follow_window > 0.0,
        "follow_window must be > 0 [m]", config.follow_window);
  check(config.text_scale >= 1 && config.text_scale <= 8, "text_scale must be in [1, 8]",
        config.text_scale);
  check(std::isfinite(config.velocity_arrow_time) && config.velocity_arrow_time >= 0.0,
        "velocity_arrow_time must be >= 0 [s]", config.velocity_arrow_time);
  check(config.wall_width >= 1.0 && config.wall_width <= 20.0, "wall_width must be in [1, 20] [px]",
        config.wall_width);
  check(config.selected_width >= 1.0 && config.selected_width <= 20.0,
        "selected_width must be in [1, 20] [px]", config.selected_width);
  check(config.laser_point_size >= 1.0 && config.laser_point_size <= 20.0,
        "laser_point_size must be in [1, 20] [px]", config.laser_point_size);
  if (errors.empty()) return;
  std::string message = "invalid render config:";
  for (const std::string& e : errors) message += "\n  " + e;
  throw std::invalid_argument(message);
}

}  // namespace dgap::render
