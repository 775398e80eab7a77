#include "agent/baselines.hpp"

#include <algorithm>
#include <optional>

namespace bevsim::agent {

std::vector<Vec2> logged_future_ego(const std::vector<Frame>& frames, std::size_t k) {
  const Pose& now = frames[k].ego.pose;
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

// Waypoints along the reference's path from tick `at` (positions from `reference_at`) for an
// ego that has fallen behind and moves at `speed`: the speed of waypoint i is the reference's
// speed at tick at+i, but at most kCatchUpAccelMps2 * t faster than the ego's now, so that a
// stopped ego gets a departure it can drive instead of the reference's speed at once.
template <class ReferenceAt>
std::vector<Vec2> catch_up(const ReferenceAt& reference_at, std::size_t at, double speed) {
  constexpr double kCatchUpAccelMps2 = 1.5;
  std::vector<Vec2> out;
  out.reserve(kDecisionSteps);
  std::size_t segment = at;  // the path's segment [segment, segment + 1] holding `along`
  double along = 0.0;        // m from reference_at(segment)
  double v = speed;
  for (int i = 1; i <= kDecisionSteps; ++i) {
    const std::size_t j = at + static_cast<std::size_t>(i);
    const double reference_speed = (reference_at(j) - reference_at(j - 1)).norm() / kDecisionDt;
    v = std::min(reference_speed, v + kCatchUpAccelMps2 * kDecisionDt);
    along += v * kDecisionDt;
    for (int guard = 0; guard < 4 * kDecisionSteps; ++guard) {  // the path may stand still for a while
      const double length = (reference_at(segment + 1) - reference_at(segment)).norm();
      if (along <= length) break;
      along -= length;
      ++segment;
    }
    const Vec2 a = reference_at(segment), b = reference_at(segment + 1);
    const double length = (b - a).norm();
    out.push_back(length > 1e-9 ? Vec2(a + (b - a) * std::min(1.0, along / length)) : a);
  }
  return out;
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
  if (!reference_tick(reference, input.tick) || !input.history || input.history->empty()) {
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
  auto reference_at = [&](std::size_t j) {
    return j < n ? reference[j].ego.pose.position() : Vec2(last + static_cast<double>(j - (n - 1)) * step);
  };
  // The reference tick the ego is at: the tick itself while the ego is within kOnScheduleM of
  // the reference's position; else the nearest position from the last match up to the tick
  // (of those within kSameSpotM of the nearest, the latest: a reference that stood still).
  constexpr double kOnScheduleM = 2.0, kSameSpotM = 0.05;
  const auto tick = static_cast<std::size_t>(input.tick);
  std::size_t at = tick;
  auto distance = [&](std::size_t m) { return (reference_at(m) - now.position()).norm(); };
  if (distance(tick) > kOnScheduleM) {
    const std::size_t first = std::min(matched_, tick);
    double nearest = distance(tick);
    for (std::size_t m = first; m < tick; ++m) nearest = std::min(nearest, distance(m));
    while (at > first && distance(at) > nearest + kSameSpotM) --at;
  }
  matched_ = at;
  std::vector<Vec2> targets;
  if (at < tick) {
    targets = catch_up(reference_at, at, input.history->back().ego.speed);
  } else {
    targets.reserve(kDecisionSteps);
    for (int i = 1; i <= kDecisionSteps; ++i) targets.push_back(reference_at(at + static_cast<std::size_t>(i)));
  }
  d.waypoints_ego.reserve(kDecisionSteps);
  for (const Vec2& target : targets) d.waypoints_ego.push_back(body_from_world(now, target));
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
