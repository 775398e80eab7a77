// What the GPT reads per step, made the same way by the dataset (training), the closed-loop
// policy and the prediction rollout: the BEV's three channels (sim/bev/rasterizer.hpp), then,
// for a model with a route channel (GptConfig::route_channel), the ego's route.
//
// The route channel. The lanes of the navigation route's edges that the ego has not yet passed,
// and the junction lanes that lead from each route edge to the next (RouteLanes), drawn at
// BevConfig::route (1.0) over zeros. It is static given the route and the ego's step along it,
// so it belongs to the experience rasterizer: it needs no Frame, only a pose. The step follows
// the ego: each frame the ego is at moves it to the first step at or after the last whose lanes
// hold the ego (RouteLanes::step_at), so passed edges drop out and a route that passes a place
// twice is matched in order. An ego off its route keeps the step it had. Where the route comes
// from: SUMO's route of the vehicle (the scenario's ego in the loop, every recorded vehicle in a
// log, sim/log/log.hpp's SceneMeta::route).
#pragma once

#include <string>
#include <vector>

#include "sim/bev/rasterizer.hpp"
#include "sim/world/route.hpp"
#include "sim/world/world.hpp"

namespace bevsim::agent {

// A route prepared for the route channel. Immutable, so that one can be shared by threads; the
// caller keeps the ego's step along it.
class RouteChannel {
 public:
  RouteChannel() = default;
  // The route `edges` on `map`. Throws bevsim::Error naming the first edge the map lacks.
  RouteChannel(const RoadMap& map, const std::vector<std::string>& edges);

  bool empty() const { return lanes_.empty(); }
  // The step of an ego at `ego` (world frame) that was at step `step` the frame before (0 at
  // the first frame): call once per frame, in time order.
  std::size_t follow(const Vec2& ego, std::size_t step) const { return lanes_.step_at(ego, step); }
  // The route channel from `step` on at `ego_pose` into `out` (H * W floats); zeros for an
  // empty route.
  void draw(BevRasterizer& raster, const Pose& ego_pose, std::size_t step, float* out) const;

 private:
  RouteLanes lanes_;
  BevRoute shapes_;
};

// The input of one step into `out` (input_channels * H * W floats): raster.full of `frame` at its
// ego pose, then with input_channels == 4 the route channel there, `step` first followed to the
// frame's ego. input_channels is 3 or 4.
void draw_model_input(BevRasterizer& raster, const RouteChannel& route, std::size_t& step, const Frame& frame,
                      int input_channels, float* out);

}  // namespace bevsim::agent
