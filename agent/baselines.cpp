#include "agent/baselines.hpp"

#include <algorithm>

namespace bevsim::agent {

std::vector<Vec2> logged_future_ego(const std::vector<Frame>& frames, std::size_t k) {
  std::vector<Vec2> out;
  out.reserve(kDecisionSteps);
  const Pose& now = frames[k].ego.pose;
  for (int i = 1; i <= kDecisionSteps; ++i) {
    const std::size_t j = std::min(k + static_cast<std::size_t>(i), frames.size() - 1);
    out.push_back(body_from_world(now, frames[j].ego.pose.position()));
  }
  return out;
}

Decision ExpertReplayPolicy::decide(const PolicyInput& input) {
  Decision d;
  if (!input.reference || input.reference->empty()) {
    d.error = "expert replay needs the reference pass";
    return d;
  }
  const std::size_t k = std::min(static_cast<std::size_t>(input.tick), input.reference->size() - 1);
  d.waypoints_ego = logged_future_ego(*input.reference, k);
  d.valid = true;
  return d;
}

Decision ConstantVelocityPolicy::decide(const PolicyInput& input) {
  Decision d;
  const Actor& ego = input.history->back().ego;
  d.waypoints_ego.reserve(kDecisionSteps);
  for (int i = 1; i <= kDecisionSteps; ++i) d.waypoints_ego.emplace_back(ego.speed * kDecisionDt * i, 0.0);
  d.valid = true;
  return d;
}

}  // namespace bevsim::agent
