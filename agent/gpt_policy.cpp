// Torch-free: it only uses GptModel's pimpl API (agent/gpt.hpp).
#include "agent/gpt_policy.hpp"

#include <Eigen/QR>
#include <cmath>

#include "agent/dataset.hpp"

namespace bevsim::agent {

std::vector<Vec2> fit_waypoints_cubic(const std::array<float, 2 * kGptWaypoints>& waypoints,
                                      double speed_mps) {
  // Per axis, the residual after the fixed linear term (v0 t along x, nothing along y) is
  // fitted by b t^2 + c t^3: one 40 x 2 least-squares problem with two right-hand sides.
  // The basis depends on the waypoint times only, so it and its factorisation are made once.
  using Basis = Eigen::Matrix<double, kGptWaypoints, 2>;
  static const Basis basis = [] {
    Basis b;
    for (int k = 0; k < kGptWaypoints; ++k) {
      const double t = (k + 1) * kDecisionDt;
      b.row(k) << t * t, t * t * t;
    }
    return b;
  }();
  static const Eigen::ColPivHouseholderQR<Basis> qr(basis);
  Eigen::Matrix<double, kGptWaypoints, 2> target;
  const double v0 = speed_mps;
  for (int k = 0; k < kGptWaypoints; ++k) {
    const double t = (k + 1) * kDecisionDt;
    target.row(k) << waypoints[2 * k] - v0 * t, waypoints[2 * k + 1];
  }
  const Eigen::Matrix<double, 2, 2> coeffs = qr.solve(target);
  const Eigen::Matrix<double, kGptWaypoints, 2> smooth = basis * coeffs;
  std::vector<Vec2> fitted;
  fitted.reserve(kGptWaypoints);
  for (int k = 0; k < kGptWaypoints; ++k)
    fitted.emplace_back(smooth(k, 0) + v0 * (k + 1) * kDecisionDt, smooth(k, 1));
  return fitted;
}

GptPolicy::GptPolicy(const std::string& checkpoint_path, const GptRuntime& runtime)
    : owned_(GptModel::load(checkpoint_path, runtime)), model_(&*owned_) {}

void GptPolicy::begin_run(const RoadMap& map) {
  rasterizer_.emplace(map, bev_config_for_size(model_->config().bev_size));
  input_.assign(model_->config().input_floats(), 0.0f);
  route_ = RouteChannel();
  route_step_ = 0;
  route_set_ = false;
  model_->reset();
  last_ego_.reset();
}

Decision GptPolicy::decide(const PolicyInput& input) {
  Decision decision;
  const Frame& now = input.history->back();
  if (!route_set_ && model_->config().route_channel) {
    route_set_ = true;  // once: a route the map cannot draw fails the first decision only
    if (input.ego_route && input.map) route_ = RouteChannel(*input.map, *input.ego_route);
  }
  draw_model_input(*rasterizer_, route_, route_step_, now, model_->config().input_channels(), input_.data());
  // The model takes a_{t-1} exactly when it holds an earlier step. A decision that failed after
  // the model took its step (waypoints that are not finite) still moves last_ego_ on, so that
  // the next tick reports its own cause, not "last_motion is null".
  const bool has_past = model_->cached_steps() > 0 && last_ego_;
  std::array<float, kGptMotionDim> motion{};
  if (has_past) motion = ego_motion(*last_ego_, now.ego);
  std::array<float, 2 * kGptWaypoints> waypoints;
  try {
    waypoints = model_->decide(input_.data(), has_past ? motion.data() : nullptr);
  } catch (...) {
    last_ego_ = now.ego;
    throw;
  }
  last_ego_ = now.ego;
  decision.waypoints_ego = fit_waypoints_cubic(waypoints, now.ego.speed);
  decision.valid = true;
  check_decision(decision);  // a NaN out of the model becomes an invalid decision (the ego brakes)
  return decision;
}

}  // namespace bevsim::agent
