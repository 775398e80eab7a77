#include "agent/baselines.hpp"

#include <algorithm>
#include <optional>

namespace bevsim::agent {

std::vector<Vec2> logged_future_ego(const std::vector<Frame>& frames, std::size_t k) {
  return logged_future_ego(frames, k, frames[k].ego.pose);
}

std::vector<Vec2> logged_future_ego(const std::vector<Frame>& frames, std::size_t k,
                                    const Pose& now) {
  std::vector<Vec2> out;
  out.reserve(kDecisionSteps);
  for (int i = 1; i <= kDecisionSteps; ++i) {
    const std::size_t j = std::min(k + static_cast<std::size_t>(i), frames.size() - 1);
    out.push_back(body_from_world(now, frames[j].ego.pose.position()));
  }
  return out;
}

namespace {

// The reference tick of decision tick `tick`, clamped to the log; nullopt for an empty log.
std::optional<std::size_t> reference_tick(const std::vector<Frame>& reference, long tick) {
  if (reference.empty() || tick < 0) return std::nullopt;
  return std::min(static_cast<std::size_t>(tick), reference.size() - 1);
}

}  // namespace

Decision ExpertReplayPolicy::decide_on_reference(const PolicyInput& input,
                                                 const std::vector<Frame>& reference) {
  Decision d;
  const auto k = reference_tick(reference, input.tick);
  if (!k) {
    d.error = "expert replay needs the reference pass";
    return d;
  }
  d.waypoints_ego = logged_future_ego(reference, *k);
  d.valid = true;
  return d;
}

Decision TrackPolicy::decide_on_reference(const PolicyInput& input,
                                          const std::vector<Frame>& reference) {
  Decision d;
  const auto k = reference_tick(reference, input.tick);
  if (!k || !input.history || input.history->empty()) {
    d.error = "track needs the reference pass and the current frame";
    return d;
  }
  // Past the end of the log the reference goes on at its last velocity: the scenario ended
  // there, the car did not stop (a stop within the horizon would be a braking plan that the
  // planner must reject at speed).
  const Pose& now = input.history->back().ego.pose;
  const std::size_t n = reference.size();
  const Vec2 last = reference[n - 1].ego.pose.position();
  const Vec2 step = n >= 2 ? Vec2(last - reference[n - 2].ego.pose.position()) : Vec2(0.0, 0.0);
  d.waypoints_ego.reserve(kDecisionSteps);
  for (int i = 1; i <= kDecisionSteps; ++i) {
    const std::size_t j = static_cast<std::size_t>(input.tick) + static_cast<std::size_t>(i);
    const Vec2 target = j < n ? reference[j].ego.pose.position()
                              : Vec2(last + static_cast<double>(j - (n - 1)) * step);
    d.waypoints_ego.push_back(body_from_world(now, target));
  }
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
