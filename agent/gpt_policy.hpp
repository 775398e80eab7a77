// The GPT policy (`--policy gpt:model.pt`): BEV of the current frame -> the GPT agent (with its
// KV cache) -> 40 waypoints, smoothed by fit_waypoints_cubic. The runner then plans a min-jerk
// trajectory through them.
//
// The model is fed one step per decision, so it expects decisions every tick (0.1 s), as it was
// trained; the action token of the previous step is the ego motion executed since then (its
// pose now in the ego frame of the previous decision, and its speed now).
//
// A model with a route channel reads the ego's route (PolicyInput::ego_route, SUMO's route of
// the ego) from the step the ego is on (agent/model_input.hpp); without a route the channel is
// empty.
//
// Per decision nothing image-sized is allocated or copied: the rasterizer draws into the
// policy's own input buffer, which the model reads in place (torch::from_blob). Threads: see
// GptRuntime (agent/gpt.hpp).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/gpt.hpp"
#include "agent/model_input.hpp"
#include "sim/bev/rasterizer.hpp"
#include "sim/world/policy.hpp"

namespace bevsim::agent {

// The least-squares fit of a plan by p(t) = v0 t + b t^2 + c t^3 per axis, in the ego frame:
// p(0) = 0 (the ego's centre) and p'(0) = v0 = (speed_mps, 0) (the ego's velocity) are fixed,
// b and c fitted. `waypoints` holds the kGptWaypoints points (x, y) of the plan at
// t = 0.1 s, 0.2 s, ..., 4.0 s, ego frame, in m; the result holds the fitted curve at the same
// times. A plan that is such a cubic comes back unchanged (to rounding); jitter between
// neighbouring waypoints is averaged out.
//
// Why the GPT policy fits: the network's waypoints carry a few centimetres of jitter from one to
// the next, and their implied start speed need not be the ego's. At 0.1 s spacing either is
// metres per second squared of acceleration (and at low speed extreme curvature) that the
// planner would have to reject. The fit keeps the network's shape and starts where the ego is,
// as fast as it goes.
std::vector<Vec2> fit_waypoints_cubic(const std::array<float, 2 * kGptWaypoints>& waypoints,
                                      double speed_mps);

class GptPolicy final : public Policy {
 public:
  // Loads the checkpoint; throws bevsim::Error naming the file for a missing or bad one.
  explicit GptPolicy(const std::string& checkpoint_path, const GptRuntime& runtime = {});
  // Decides with a model the caller owns and keeps alive (fine-tuning rolls out the weights it
  // trains). begin_run resets its KV cache.
  explicit GptPolicy(GptModel& model) : model_(&model) {}
  std::string name() const override { return "gpt"; }
  std::string model_hash() const override { return model_->file_hash(); }
  void begin_run(const RoadMap& map) override;
  Decision decide(const PolicyInput& input) override;

  const GptConfig& config() const { return model_->config(); }

 private:
  std::optional<GptModel> owned_;  // the model it loaded, if it loaded one
  GptModel* model_;
  std::optional<BevRasterizer> rasterizer_;
  std::vector<float> input_;       // the current input, (C, H, W), reused every decision
  RouteChannel route_;
  std::size_t route_step_ = 0;     // the ego's step along route_
  bool route_set_ = false;         // route_ is made from the first decision's ego_route
  std::optional<Actor> last_ego_;  // the ego at the previous decision
};

}  // namespace bevsim::agent
