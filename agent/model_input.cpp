// The model's input per step (agent/model_input.hpp).
#include "agent/model_input.hpp"


#include "sim/world/error.hpp"

namespace bevsim::agent {

RouteChannel::RouteChannel(const RoadMap& map, const std::vector<std::string>& edges)
    : lanes_(route_lanes(map, edges)), shapes_(make_bev_route(map, lanes_)) {}

void RouteChannel::draw(BevRasterizer& raster, const Pose& ego_pose, std::size_t step, float* out) const {
  raster.route(ego_pose, shapes_, step, out);
}

void draw_model_input(BevRasterizer& raster, const RouteChannel& route, std::size_t& step, const Frame& frame,
                      int input_channels, float* out) {
  if (input_channels != 3 && input_channels != 4)
    throw Error("model input: " + std::to_string(input_channels) + " channels (expected 3 or 4)");
  raster.full(frame, frame.ego.pose, out);
  if (input_channels == 3) return;
  const std::size_t plane = static_cast<std::size_t>(raster.config().width_px) * raster.config().height_px;
  step = route.follow(frame.ego.pose.position(), step);
  route.draw(raster, frame.ego.pose, step, out + 3 * plane);
}

}  // namespace bevsim::agent
