#include "agent/baselines.hpp"

#include <algorithm>
#include <cmath>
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

// The reference ego past the end of the log goes on at its last velocity: the scenario ended
// there, the car did not stop (a stop within the horizon would be a braking plan that the
// planner must reject at speed).
class ExtendedReference {
 public:
  explicit ExtendedReference(const std::vector<Frame>& reference) : reference_(reference) {
    const std::size_t n = reference.size();
    last_ = reference[n - 1].ego.pose.position();
    step_ = n >= 2 ? Vec2(last_ - reference[n - 2].ego.pose.position()) : Vec2(0.0, 0.0);
  }
  Vec2 position(std::size_t j) const {
    const std::size_t n = reference_.size();
    return j < n ? reference_[j].ego.pose.position()
                 : Vec2(last_ + static_cast<double>(j - (n - 1)) * step_);
  }
  // m/s: the step into tick j over the tick, as the reference drove it (the ego keeps the
  // reference's timetable, so that a replayed follower does not run into it), except on a slide
  // (slides_into), where it is SUMO's own speed: a standing car that SUMO slides sideways through
  // a lane change moves 0.8 m/s, but not along its path.
  double speed(std::size_t j) const {
    if (j >= reference_.size()) return step_.norm() / kDecisionDt;
    if (j == 0) return reference_[0].ego.speed;
    if (slides_into(j)) return reference_[j].ego.speed;
    return (position(j) - position(j - 1)).norm() / kDecisionDt;
  }
  // True when the reference's step into tick j is not one a car can drive: slower than
  // kSlideSpeed and keeping its heading (within kSlideTurnRad), it moves across that heading by
  // more than kSlideRatio of what it moves along it (SUMO's continuous lane change goes on at
  // its own lateral speed, 0.8 m/s, while the car slows to a stop or stands). Faster steps, and
  // steps round a lane polyline's corner (where SUMO's heading snaps), are left to the planner.
  bool slides_into(std::size_t j) const {
    constexpr double kSlideRatio = 0.2, kSlideM = 0.005, kSlideSpeed = 1.0, kSlideTurnRad = 5.0 * M_PI / 180.0;
    if (j == 0 || j >= reference_.size() || reference_[j].ego.speed >= kSlideSpeed) return false;
    if (std::abs(wrap_angle(reference_[j].ego.pose.yaw - reference_[j - 1].ego.pose.yaw)) >= kSlideTurnRad)
      return false;
    const Vec2 d = position(j) - position(j - 1), h = heading(j);
    const double across = std::abs(h.x() * d.y() - h.y() * d.x());
    return across > kSlideM && across > kSlideRatio * std::max(0.0, h.dot(d));
  }
  Vec2 heading(std::size_t j) const {
    if (j < reference_.size() || step_.norm() < 1e-9) {
      return reference_[std::min(j, reference_.size() - 1)].ego.pose.heading();
    }
    return step_.normalized();
  }

 private:
  const std::vector<Frame>& reference_;
  Vec2 last_, step_;
};

// A path of points walked by arc length; past its end it goes straight on along the last
// segment.
class WalkedPath {
 public:
  void add(const Vec2& p) {
    if (!points_.empty() && (p - points_.back()).norm() < 1e-9) return;
    points_.push_back(p);
  }
  // The point `along` m from the start (walked forwards only: `along` must not decrease
  // between calls).
  Vec2 at(double along) {
    while (segment_ + 2 < points_.size() && along > start_ + length(segment_)) {
      start_ += length(segment_);
      ++segment_;
    }
    if (points_.size() < 2) return points_.front();
    const Vec2 a = points_[segment_], b = points_[segment_ + 1];
    return a + (b - a) * ((along - start_) / length(segment_));
  }

 private:
  double length(std::size_t i) const { return (points_[i + 1] - points_[i]).norm(); }
  std::vector<Vec2> points_;
  std::size_t segment_ = 0;  // the segment [segment_, segment_ + 1] holding the last `along`
  double start_ = 0.0;       // m along the polyline where segment_ starts
};

// Appends a join to `path`: the reference's positions from tick `first` on, shifted by
// (start - position(first)) times a weight that falls from 1 to 0 over the first `join_m` of
// the reference's path (a smoothstep, flat at both ends: the join leaves `start` along the
// reference's direction and meets the path along it, and it follows the path's curves).
// Returns the first tick past the join.
std::size_t add_join(WalkedPath& path, const ExtendedReference& reference, const Vec2& start,
                     std::size_t first, double join_m) {
  constexpr std::size_t kJoinSearchTicks = 1200;
  const Vec2 offset = start - reference.position(first);
  double along = 0.0;
  std::size_t j = first;
  for (; j < first + kJoinSearchTicks; ++j) {
    if (j > first) along += (reference.position(j) - reference.position(j - 1)).norm();
    if (along >= join_m) break;
    const double u = along / join_m;
    path.add(reference.position(j) + fade_out(u) * offset);
  }
  return j;
}

// The path of an ego that has left the reference's timetable and matched reference tick `at`.
//  - Off the reference's path (farther than kOnPathM across it, or turned by more than
//    kOnPathRad): a join (add_join) from the ego to the path, then the path.
//  - On it: the reference's path ahead of the ego. Where the reference slides (ticks
//    `slide` .. `slide_end`, ExtendedReference::slides_into), the path goes on from the
//    slide's start by a join to the path past its end: the ego stops where the reference
//    stopped, and changes lanes by driving, as a car must, once the reference drives on.
// A join is at least kJoinMinM long, and longer for a larger offset or speed.
WalkedPath catch_up_path(const ExtendedReference& reference, std::size_t at, const Pose& ego,
                       double speed, std::optional<std::size_t> slide, std::size_t slide_end) {
  constexpr double kOnPathM = 0.3, kOnPathRad = 0.2;
  constexpr double kJoinMinM = 12.0, kJoinPerOffset = 4.0, kJoinHeadwayS = 2.0;
  constexpr std::size_t kPathTicks = 4 * kDecisionSteps, kAheadSearchTicks = 1200;
  WalkedPath path;
  const Vec2 start = ego.position();
  const Vec2 along_path = reference.heading(at);
  const Vec2 offset = start - reference.position(at);
  const double across = std::abs(along_path.x() * offset.y() - along_path.y() * offset.x());
  const double turned = std::abs(wrap_angle(ego.yaw - std::atan2(along_path.y(), along_path.x())));
  const std::size_t past_slide = slide ? slide_end + 1 : at;
  auto join_length = [&](const Vec2& from, std::size_t first) {
    return std::max({kJoinMinM, kJoinPerOffset * (from - reference.position(first)).norm(),
                     kJoinHeadwayS * speed});
  };
  std::size_t j = at;
  if (across > kOnPathM || turned > kOnPathRad) {
    j = add_join(path, reference, start, past_slide, join_length(start, past_slide));
  } else {
    path.add(start);
    auto behind = [&](std::size_t m) {
      return reference.heading(m).dot(reference.position(m) - start) < 1e-3;
    };
    while (j < at + kAheadSearchTicks && behind(j) && !(slide && j >= *slide)) ++j;
    if (slide) {
      for (; j < *slide; ++j) path.add(reference.position(j));
      const Vec2 stop = reference.position(*slide - 1);
      j = add_join(path, reference, stop, past_slide, join_length(stop, past_slide));
    }
  }
  const std::size_t end = std::max(j, at + kPathTicks);
  for (; j <= end; ++j) path.add(reference.position(j));
  return path;
}

// Waypoints along catch_up_path for an ego that has fallen behind and moves at `speed`: the
// speed of waypoint i is the reference's speed at tick at+i, raised by `catch_up_share` of it
// to win back the lag, but at most kCatchUpAccelMps2 * t faster than the ego's now, so that a
// stopped ego gets a departure it can drive instead of the reference's speed at once.
std::vector<Vec2> catch_up(const ExtendedReference& reference, std::size_t at, const Pose& ego,
                           double speed, std::optional<std::size_t> slide, std::size_t slide_end,
                           double catch_up_share) {
  constexpr double kCatchUpAccelMps2 = 1.5;
  WalkedPath path = catch_up_path(reference, at, ego, speed, slide, slide_end);
  std::vector<Vec2> out;
  out.reserve(kDecisionSteps);
  double along = 0.0, v = speed;
  for (int i = 1; i <= kDecisionSteps; ++i) {
    v = std::min((1.0 + catch_up_share) * reference.speed(at + static_cast<std::size_t>(i)),
                 v + kCatchUpAccelMps2 * kDecisionDt);
    along += v * kDecisionDt;
    out.push_back(path.at(along));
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
  const Pose& now = input.history->back().ego.pose;
  const ExtendedReference ref(reference);
  // The reference tick the ego is at: the tick itself while the ego is within kOnScheduleM of
  // the reference's position; else, from the last match up to the tick, the one nearest to the
  // ego along the reference's heading there (of those within kSameSpotM of the nearest, the
  // latest: a reference that stood still). Across the heading, only what lies beyond a lane
  // (kLaneM) counts: a reference that slid into the next lane while standing is still level
  // with an ego that stands where it stood.
  constexpr double kOnScheduleM = 2.0, kSameSpotM = 0.05, kLaneM = 4.0;
  const auto tick = static_cast<std::size_t>(input.tick);
  std::size_t at = tick;
  auto distance = [&](std::size_t m) {
    const Vec2 d = now.position() - ref.position(m), h = ref.heading(m);
    const double along = std::abs(h.dot(d)), across = std::abs(h.x() * d.y() - h.y() * d.x());
    return along + std::max(0.0, across - kLaneM);
  };
  if ((ref.position(tick) - now.position()).norm() > kOnScheduleM) {
    const std::size_t first = std::min(matched_, tick);
    double nearest = distance(tick);
    for (std::size_t m = first; m < tick; ++m) nearest = std::min(nearest, distance(m));
    while (at > first && distance(at) > nearest + kSameSpotM) --at;
  }
  matched_ = at;
  // The reference's slides within the horizon: the first tick slid into and the last.
  std::optional<std::size_t> slide;
  std::size_t slide_end = at;
  for (std::size_t j = at + 1; j <= at + kDecisionSteps; ++j) {
    if (!ref.slides_into(j)) continue;
    if (!slide) slide = j;
    slide_end = j;
  }
  if (slide) {  // a slide goes on until SUMO's lane change ends
    while (slide_end < at + 4 * kDecisionSteps && ref.slides_into(slide_end + 1)) ++slide_end;
  }
  // Behind the timetable, the ego drives up to kCatchUpMaxShare faster than the reference did
  // (kCatchUpSharePerM per metre of lag), so that it wins the lag back: with a replayed
  // background the reference's follower comes on at the reference's pace.
  constexpr double kCatchUpMaxShare = 0.2, kCatchUpSharePerM = 0.005;
  const double lag_m = (ref.position(tick) - now.position()).norm();
  const double catch_up_share = at < tick ? std::min(kCatchUpMaxShare, kCatchUpSharePerM * lag_m) : 0.0;
  std::vector<Vec2> targets;
  if (slide || lag_m > kOnScheduleM) {
    targets = catch_up(ref, at, now, input.history->back().ego.speed, slide, slide_end, catch_up_share);
  } else {
    targets.reserve(kDecisionSteps);
    for (int i = 1; i <= kDecisionSteps; ++i) targets.push_back(ref.position(at + static_cast<std::size_t>(i)));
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
