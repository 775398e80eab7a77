#include "sim/score/behaviour.hpp"

#include "sim/score/plane.hpp"

#include <algorithm>
#include <cmath>

namespace bevsim {
namespace {

constexpr double kCellM = 16.0;          // lane segment grid
constexpr double kLaneReachM = 3.0;      // the ego is on a lane within this of its centreline
constexpr double kSameWayCos = 0.5;      // within 60 degrees
constexpr double kStopAheadM = 40.0;     // a stop line this far ahead is the ego's
constexpr double kStopSideM = 2.0;       // ... if its middle is within this to the side
constexpr double kJunctionStopM = 3.0;   // a stop line this near a junction's box signalizes it
constexpr double kStandingMps = 1.0;     // slower is standing, faster is moving

}  // namespace

BehaviourMap::BehaviourMap(const RoadMap& map) {
  for (const StopLine& s : map.stop_lines) {
    if (!s.signalized) continue;
    const Vec2 along = s.right - s.left;
    if (!s.left.allFinite() || !s.right.allFinite() || along.norm() < 1e-9) continue;
    stops_.push_back({s.lane_id, 0.5 * (s.left + s.right), Vec2(-along.y(), along.x()).normalized()});
  }
  for (const Junction& j : map.junctions) {
    if (j.polygon.size() < 3) continue;
    Area area{j.polygon, j.polygon[0], j.polygon[0]};
    for (const Vec2& v : j.polygon) {
      area.lo = area.lo.cwiseMin(v);
      area.hi = area.hi.cwiseMax(v);
    }
    const Vec2 lo = area.lo - Vec2::Constant(kJunctionStopM), hi = area.hi + Vec2::Constant(kJunctionStopM);
    const bool signalized = std::any_of(stops_.begin(), stops_.end(), [&](const Stop& s) {
      return s.middle.x() >= lo.x() && s.middle.x() <= hi.x() && s.middle.y() >= lo.y() && s.middle.y() <= hi.y();
    });
    if (signalized) junctions_.push_back(std::move(area));
  }
  for (const Lane& lane : map.lanes) {
    if (lane.internal || !lane.drivable) continue;
    for (std::size_t i = 0; i + 1 < lane.centreline.size(); ++i)
      segments_.push_back({lane.centreline[i], lane.centreline[i + 1], lane.max_speed});
  }
  std::vector<CellGrid::Box> boxes;
  for (const Segment& seg : segments_) boxes.push_back({seg.a.cwiseMin(seg.b), seg.a.cwiseMax(seg.b)});
  lanes_.build(boxes, kCellM, kLaneReachM);
}

bool BehaviourMap::in_signalized_junction(const Vec2& p) const {
  for (const Area& a : junctions_)
    if (p.x() >= a.lo.x() && p.x() <= a.hi.x() && p.y() >= a.lo.y() && p.y() <= a.hi.y() && point_in_polygon(p, a.polygon.data(), static_cast<std::uint32_t>(a.polygon.size())))
      return true;
  return false;
}

std::optional<double> BehaviourMap::speed_limit(const Pose& pose) const {
  const Vec2 p = pose.position();
  const Vec2 heading = pose.heading();
  double best = kLaneReachM;
  std::optional<double> limit;
  const auto [first, last] = lanes_.items_at(p);
  for (const std::uint32_t* k = first; k != last; ++k) {
    const Segment& s = segments_[*k];
    const Vec2 d = s.b - s.a;
    if (d.norm() < 1e-9 || d.normalized().dot(heading) < kSameWayCos) continue;
    const double dist = std::sqrt(squared_distance_to_segment(p, s.a, s.b));
    if (dist <= best) {
      best = dist;
      limit = s.limit;
    }
  }
  return limit;
}

std::string BehaviourMap::stop_line_ahead(const Pose& pose) const {
  const Vec2 heading = pose.heading();
  const Vec2 left(-heading.y(), heading.x());
  double nearest = kStopAheadM;
  std::string lane;
  for (const Stop& s : stops_) {
    const Vec2 d = s.middle - pose.position();
    const double ahead = d.dot(heading);
    if (ahead < 0.0 || ahead > nearest || std::fabs(d.dot(left)) > kStopSideM) continue;
    if (s.direction.dot(heading) < kSameWayCos) continue;
    nearest = ahead;
    lane = s.lane_id;
  }
  return lane;
}

void BehaviourTracker::add(const Frame& frame) {
  const Actor& ego = frame.ego;
  if (!started_) {
    started_ = true;
    first_t_ = frame.t;
  }
  // Junction crossing.
  const bool in = map_->in_signalized_junction(ego.pose.position());
  if (inside_ && !in && std::isnan(crossed_at_)) crossed_at_ = frame.t - first_t_;
  inside_ = in;
  // Speed over the limit.
  if (!in)
    if (const std::optional<double> limit = map_->speed_limit(ego.pose); limit && *limit > 0.0) {
      ratio_sum_ += ego.speed / *limit;
      ++ratio_ticks_;
    }
  // Start at green: the colour of the stop line ahead, tick to tick.
  if (!std::isnan(start_delay_)) return;
  if (!std::isnan(green_at_)) {
    if (ego.speed > kStandingMps) start_delay_ = frame.t - green_at_;
    return;
  }
  const std::string lane = map_->stop_line_ahead(ego.pose);
  std::optional<SignalColor> colour;
  if (!lane.empty()) {
    const auto it = std::lower_bound(frame.signals.begin(), frame.signals.end(), lane,
                                     [](const SignalState& s, const std::string& id) { return s.lane_id < id; });
    if (it != frame.signals.end() && it->lane_id == lane) colour = it->color;
  }
  if (lane == lane_ && colour_ && *colour_ != SignalColor::green && colour == SignalColor::green &&
      ego.speed < kStandingMps)
    green_at_ = frame.t;
  lane_ = lane;
  colour_ = colour;
}

BehaviourStats BehaviourTracker::finish() const {
  BehaviourStats s;
  s.junction_crossed_s = crossed_at_;
  if (ratio_ticks_ > 0) s.mean_speed_ratio = ratio_sum_ / static_cast<double>(ratio_ticks_);
  s.start_delay_s = start_delay_;
  return s;
}

}  // namespace bevsim
