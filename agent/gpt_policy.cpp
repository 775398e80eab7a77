// Torch-free: it only uses GptModel's pimpl API (agent/gpt.hpp).
#include "agent/gpt_policy.hpp"

#include <Eigen/QR>
#include <cmath>

#include "agent/dataset.hpp"
#include "sim/world/io.hpp"

namespace bevsim::agent {

GptPolicy::GptPolicy(const std::string& checkpoint_path, const GptRuntime& runtime)
    : model_(GptModel::load(checkpoint_path, runtime)), checkpoint_hash_(file_hash(checkpoint_path)) {}

void GptPolicy::begin_run(const RoadMap& map) {
  rasterizer_.emplace(map, bev_config_for_size(model_.config().bev_size));
  model_.reset();
  last_ego_.reset();
}

Decision GptPolicy::decide(const PolicyInput& input) {
  Decision decision;
  const Frame& now = input.history->back();
  rasterizer_->full(now, now.ego.pose, bev_);
  std::array<float, kGptMotionDim> motion{};
  if (last_ego_) motion = ego_motion(*last_ego_, now.ego);
  const auto waypoints = model_.decide(bev_.data.data(), last_ego_ ? motion.data() : nullptr);
  last_ego_ = now.ego;
  // The network's waypoints carry a few centimetres of jitter from one to the next, and their
  // implied start speed need not be the ego's. At 0.1 s spacing either is metres per second
  // squared of acceleration (and at low speed extreme curvature) that the planner would have to
  // reject. So the plan keeps the network's shape as a least-squares fit p(t) = v0 t + b t^2 +
  // c t^3 per axis, which starts at the ego with its actual velocity (v0 = (speed, 0) in the ego
  // frame).
  Eigen::Matrix<double, kGptWaypoints, 2> basis;
  Eigen::Matrix<double, kGptWaypoints, 2> target;
  const double v0 = now.ego.speed;
  for (int k = 0; k < kGptWaypoints; ++k) {
    const double t = (k + 1) * kDecisionDt;
    basis.row(k) << t * t, t * t * t;
    target.row(k) << waypoints[2 * k] - v0 * t, waypoints[2 * k + 1];
  }
  const Eigen::Matrix<double, 2, 2> coeffs = basis.colPivHouseholderQr().solve(target);
  const Eigen::Matrix<double, kGptWaypoints, 2> smooth = basis * coeffs;
  decision.waypoints_ego.reserve(kGptWaypoints);
  for (int k = 0; k < kGptWaypoints; ++k)
    decision.waypoints_ego.emplace_back(smooth(k, 0) + v0 * (k + 1) * kDecisionDt, smooth(k, 1));
  decision.valid = true;
  check_decision(decision);  // a NaN out of the model becomes an invalid decision (the ego brakes)
  return decision;
}

}  // namespace bevsim::agent
