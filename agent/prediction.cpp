#include "agent/prediction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "agent/dataset.hpp"
#include "sim/world/error.hpp"

namespace bevsim::agent {

std::string prediction_horizon_label(double s) {
  char text[24];
  std::snprintf(text, sizeof text, "%gs", s);
  return text;
}

double mean_squared_error(const float* a, const float* b, std::size_t n) {
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    sum += d * d;
  }
  return sum / static_cast<double>(n);
}

double mask_iou(const float* a, const float* b, std::size_t n, float threshold) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool in_a = a[i] > threshold, in_b = b[i] > threshold;
    both += in_a && in_b;
    either += in_a || in_b;
  }
  return either == 0 ? 1.0 : static_cast<double>(both) / static_cast<double>(either);
}

Frame constant_velocity_frame(const Frame& t0, const Actor& ego, double dt_s) {
  Frame out = t0;
  out.t = t0.t + dt_s;
  out.ego = ego;
  for (Actor& a : out.actors) {
    const Vec2 step = a.speed * dt_s * a.pose.heading();
    a.pose.x += step.x();
    a.pose.y += step.y();
    a.accel = 0.0;
  }
  return out;
}

PredictionScore score_dyn(const float* predicted, const float* truth, int height, int width) {
  const std::size_t plane = static_cast<std::size_t>(height) * width;
  PredictionScore s;
  s.dyn_mse = mean_squared_error(predicted, truth, 2 * plane);
  s.actor_iou = mask_iou(predicted, truth, plane, kActorIouThreshold);
  s.signal_iou = mask_iou(predicted + plane, truth + plane, plane, kSignalIouThreshold);
  return s;
}

PredictionInputs prediction_inputs(const std::vector<Frame>& frames, std::size_t t0, int context_steps, int steps) {
  if (context_steps < 1 || steps < 1) throw Error("prediction: context_steps and steps must be >= 1");
  if (t0 + static_cast<std::size_t>(steps) >= frames.size())
    throw Error("prediction: t0 = " + std::to_string(t0) + " plus " + std::to_string(steps) + " steps is past the run's " +
                std::to_string(frames.size()) + " frames");
  PredictionInputs in;
  const std::size_t first = t0 + 1 >= static_cast<std::size_t>(context_steps) ? t0 + 1 - context_steps : 0;
  in.history.assign(frames.begin() + static_cast<std::ptrdiff_t>(first),
                    frames.begin() + static_cast<std::ptrdiff_t>(t0 + 1));
  for (int h = 1; h <= steps; ++h) in.logged_ego.push_back(frames[t0 + static_cast<std::size_t>(h)].ego);
  return in;
}

namespace {

// The last K steps: the inputs (K, C, H, W) and motion (K, 4), oldest first.
class Window {
 public:
  Window(int capacity, std::size_t bev_floats) : capacity_(capacity), bev_floats_(bev_floats) {
    bev_.resize(static_cast<std::size_t>(capacity) * bev_floats);
    motion_.resize(static_cast<std::size_t>(capacity) * kGptMotionDim);
  }
  int steps() const { return steps_; }
  const float* bev() const { return bev_.data(); }
  const float* motion() const { return motion_.data(); }

  // Appends a step with a zero motion (its action is not known yet); returns its bev slot.
  float* push() {
    if (steps_ == capacity_) {
      std::memmove(bev_.data(), bev_.data() + bev_floats_, (bev_.size() - bev_floats_) * sizeof(float));
      std::memmove(motion_.data(), motion_.data() + kGptMotionDim,
                   (motion_.size() - kGptMotionDim) * sizeof(float));
      --steps_;
    }
    ++steps_;
    std::fill_n(motion_.data() + static_cast<std::size_t>(steps_ - 1) * kGptMotionDim, kGptMotionDim, 0.0f);
    return bev_.data() + static_cast<std::size_t>(steps_ - 1) * bev_floats_;
  }
  // The action of the last step: the ego's motion from it to the next.
  void set_last_motion(const std::array<float, kGptMotionDim>& m) {
    std::copy(m.begin(), m.end(), motion_.data() + static_cast<std::size_t>(steps_ - 1) * kGptMotionDim);
  }

 private:
  int capacity_;
  std::size_t bev_floats_;
  int steps_ = 0;
  std::vector<float> bev_, motion_;
};

void check_output(const ModelStep& out, std::size_t dyn_floats, int h) {
  const std::string where = "prediction step " + std::to_string(h) + ": the model's ";
  if (out.next_dyn.size() != dyn_floats)
    throw Error(where + "predicted dynamics have " + std::to_string(out.next_dyn.size()) + " values, not " +
                std::to_string(dyn_floats));
  for (const float v : out.next_dyn)
    if (!std::isfinite(v)) throw Error(where + "predicted dynamics are not finite (NaN or inf)");
}

}  // namespace

Rollout predict_rollout(const std::vector<Frame>& history, BevRasterizer& raster, const StepModel& model,
                        const EgoStep& ego_step, const RolloutOptions& options) {
  if (history.empty()) throw Error("prediction: no history frame");
  if (options.context_steps < 1 || options.steps < 1)
    throw Error("prediction: context_steps and steps must be >= 1");
  const int H = raster.config().height_px, W = raster.config().width_px;
  const std::size_t plane = static_cast<std::size_t>(H) * W;
  const int channels = options.route ? 4 : 3;
  const std::size_t input_floats = static_cast<std::size_t>(channels) * plane, dyn_floats = 2 * plane;

  Window window(options.context_steps, input_floats);
  static const RouteChannel no_route;
  const RouteChannel& route = options.route ? *options.route : no_route;
  std::size_t route_step = 0;
  const std::size_t first = history.size() > static_cast<std::size_t>(options.context_steps)
                                ? history.size() - static_cast<std::size_t>(options.context_steps)
                                : 0;
  // The route step of the frames before the window, so that its first one is matched in order.
  for (std::size_t i = 0; options.route && i < first; ++i)
    route_step = route.follow(history[i].ego.pose.position(), route_step);
  for (std::size_t i = first; i < history.size(); ++i) {
    if (i > first) window.set_last_motion(ego_motion(history[i - 1].ego, history[i].ego));
    draw_model_input(raster, route, route_step, history[i], channels, window.push());
  }

  Bev bev;
  Rollout out;
  out.height = H;
  out.width = W;
  out.ego.reserve(static_cast<std::size_t>(options.steps));
  out.dyn.resize(static_cast<std::size_t>(options.steps) * dyn_floats);
  Actor ego = history.back().ego;
  const std::array<float, 2 * kGptWaypoints> no_decision{};
  for (int h = 1; h <= options.steps; ++h) {
    // The decision at the last step reads its BEV and the earlier actions only (causal), so the
    // zero placeholder of its own action does not enter it.
    std::array<float, 2 * kGptWaypoints> decision = no_decision;
    if (options.needs_decision) decision = model(window.bev(), window.motion(), window.steps()).waypoints;
    const Actor next = ego_step(h, ego, decision);
    if (!next.pose.is_finite()) throw Error("prediction step " + std::to_string(h) + ": the ego pose is not finite");
    window.set_last_motion(ego_motion(ego, next));
    const ModelStep step = model(window.bev(), window.motion(), window.steps());
    check_output(step, dyn_floats, h);
    float* dyn = out.dyn.data() + static_cast<std::size_t>(h - 1) * dyn_floats;
    std::copy(step.next_dyn.begin(), step.next_dyn.end(), dyn);
    ego = next;
    out.ego.push_back(ego);
    if (h == options.steps) break;
    // BEV_{t0+h}: the map at the new pose plus the predicted dynamics (channels are disjoint),
    // then the route there.
    raster.env(ego.pose, bev);
    float* input = window.push();
    std::copy(bev.data.begin(), bev.data.begin() + static_cast<std::ptrdiff_t>(plane), input);
    std::copy(dyn, dyn + dyn_floats, input + plane);
    if (options.route) {
      route_step = route.follow(ego.pose.position(), route_step);
      route.draw(raster, ego.pose, route_step, input + 3 * plane);
    }
  }
  return out;
}

}  // namespace bevsim::agent
