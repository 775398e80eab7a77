// Long-horizon driving-scenario prediction (`bevsim predict`, docs/DESIGN.md "Prediction"), with
// no torch dependency: the model is a callback, so that the rollout, the metrics and the
// baselines are tested on their own.
//
// The rollout (the paper's third task). It starts from the ground truth: the K frames of history
// that end at t0, rasterized at their own ego poses, and the ego motions between them. Each later
// step t0+h (h = 1..N) is built from the model's own output only:
//   1. the ego moves one tick: to its logged pose (actions `logged`), or along the planner's
//      execution of the model's decision at t0+h-1 (actions `model`, through `EgoStep`);
//   2. that motion is the action token a_{t0+h-1}, and the model's prediction head gives the
//      dynamic channels (actors, signals) of BEV_{t0+h};
//   3. BEV_{t0+h} = env(ego pose at t0+h), from the experience rasterizer, + the predicted
//      dynamics; it joins the window (the oldest step leaves once it holds K).
// No frame after t0 reaches the rollout: its inputs are the history frames and, with `logged`
// actions, the ego's future poses, never the other actors or signals of a later frame.
//
// The model sees the last min(K, t) steps of the window through a full forward pass
// (GptModel::forward): the plain causal window of training, not the KV cache's ever-growing
// receptive field.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "agent/gpt.hpp"
#include "agent/model_input.hpp"
#include "sim/bev/rasterizer.hpp"
#include "sim/world/world.hpp"

namespace bevsim::agent {

// The horizons that `bevsim predict` scores, in s.
constexpr std::array<double, 7> kPredictionHorizonsS = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
// A pixel of the actor channel is "occupied" above this value: every actor class (vehicle 1.0,
// pedestrian or cyclist 0.7, ego 0.5) is above it, and an anti-aliased fringe pixel under a
// quarter of its intensity is not.
constexpr float kActorIouThreshold = 0.25f;
// A pixel of the signal channel is "lit" above this value (green 0.3, yellow 0.6, red 1.0).
constexpr float kSignalIouThreshold = 0.15f;

// The horizon part of prediction.json keys ("IoU@2s"): 0.5 -> "0.5s", 2 -> "2s".
std::string prediction_horizon_label(double s);

// Mean squared difference over n values.
double mean_squared_error(const float* a, const float* b, std::size_t n);
// Intersection over union of {a > threshold} and {b > threshold} over n values; 1 when both are
// empty (the two agree that nothing is there).
double mask_iou(const float* a, const float* b, std::size_t n, float threshold);

// The constant-velocity baseline's world at t0 + dt_s: every actor of `t0` moved along its
// heading at its own speed for dt_s (heading and size kept), the ego replaced by `ego`, the
// signals held as they were at t0.
Frame constant_velocity_frame(const Frame& t0, const Actor& ego, double dt_s);

// What the model gives for the last step of a window of `steps` steps: the decision at s_last
// (40 waypoints, ego frame, m) and the predicted dynamic channels of the next BEV, (2, H, W).
struct ModelStep {
  std::array<float, 2 * kGptWaypoints> waypoints{};
  std::vector<float> next_dyn;
};
// The model: a window of `steps` steps, bev (steps, 3, H, W) and motion (steps, 4).
using StepModel = std::function<ModelStep(const float* bev, const float* motion, int steps)>;
// The ego one tick after `now` for future step h (1..N), given the decision at `now` (ego frame
// of `now`). For `logged` actions it returns the logged ego and ignores the decision.
using EgoStep = std::function<Actor(int h, const Actor& now, const std::array<float, 2 * kGptWaypoints>& decision)>;

// What a rollout from frame t0 of a run may read: the history, frames t0-K'+1 .. t0 with
// K' = min(K, t0 + 1), and the logged ego at t0+1 .. t0+steps (the `logged` actions). Nothing
// else of a frame after t0. Throws bevsim::Error when t0 + steps is past the last frame.
struct PredictionInputs {
  std::vector<Frame> history;
  std::vector<Actor> logged_ego;
};
PredictionInputs prediction_inputs(const std::vector<Frame>& frames, std::size_t t0, int context_steps, int steps);

struct RolloutOptions {
  int context_steps = 8;     // K: the most steps the model sees
  int steps = 60;            // N: future steps (6 s at 0.1 s)
  bool needs_decision = false;  // `model` actions: a forward pass for the decision before each step
  // A model with the route channel (GptConfig::route_channel): each step's input gets the ego's
  // route (agent/model_input.hpp), followed from the first history frame to the predicted ego.
  const RouteChannel* route = nullptr;
};

struct Rollout {
  std::vector<Actor> ego;       // the ego at t0+1 .. t0+N
  std::vector<float> dyn;       // (N, 2, H, W): predicted dynamic channels of BEV_{t0+h}
  int height = 0, width = 0;
  const float* dyn_at(int h) const {  // h in 1..N
    return dyn.data() + static_cast<std::size_t>(h - 1) * 2 * height * width;
  }
};

// Rolls the model out from `history` (1..K frames ending at t0, oldest first, each with its ego
// as `ego`) for options.steps steps; see the header comment. `raster` must make the model's
// raster size. Throws bevsim::Error when the model's output has the wrong size or a value that
// is not finite (naming the step), or a pose cannot be rasterized.
Rollout predict_rollout(const std::vector<Frame>& history, BevRasterizer& raster, const StepModel& model,
                        const EgoStep& ego_step, const RolloutOptions& options);

// The scores of one method at one horizon.
struct PredictionScore {
  double dyn_mse = 0.0;     // MSE over both dynamic channels
  double actor_iou = 0.0;   // IoU of the actor channel at kActorIouThreshold
  double signal_iou = 0.0;  // IoU of the signal channel at kSignalIouThreshold
};
// Scores a predicted (2, H, W) against the truth (2, H, W).
PredictionScore score_dyn(const float* predicted, const float* truth, int height, int width);

}  // namespace bevsim::agent
