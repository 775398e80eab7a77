#include "agent/idm_policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "sim/world/error.hpp"

namespace bevsim::agent {

void IdmParams::validate() const {
  auto positive = [](double v, const char* field) {
    if (!std::isfinite(v) || v <= 0.0) throw Error(std::string("idm.") + field + ": must be a positive number");
  };
  if (!std::isfinite(desired_speed_mps) || desired_speed_mps < 0.0)
    throw Error("idm.desired_speed_mps: must be >= 0 (0 = the lane's speed limit)");
  positive(max_accel_mps2, "max_accel_mps2");
  positive(comfort_decel_mps2, "comfort_decel_mps2");
  positive(time_headway_s, "time_headway_s");
  positive(min_gap_m, "min_gap_m");
  positive(exponent, "exponent");
  positive(max_decel_mps2, "max_decel_mps2");
  positive(lookahead_m, "lookahead_m");
  positive(path_half_width_m, "path_half_width_m");
  positive(crossing_horizon_s, "crossing_horizon_s");
}

// ---- the route path ----

Vec2 RoutePath::point_at(double s) const {
  if (points.empty()) return {0.0, 0.0};
  if (s <= 0.0) return points.front();
  if (s >= arc.back()) {
    // Past the end: extend along the last segment so that a plan never folds back.
    const std::size_t n = points.size();
    if (n < 2) return points.back();
    const Vec2 d = (points[n - 1] - points[n - 2]).normalized();
    return points.back() + (s - arc.back()) * d;
  }
  const auto it = std::upper_bound(arc.begin(), arc.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - arc.begin()) - 1;
  const double seg = arc[i + 1] - arc[i];
  const double u = seg > 1e-9 ? (s - arc[i]) / seg : 0.0;
  return points[i] + u * (points[i + 1] - points[i]);
}

double RoutePath::speed_limit_at(double s) const {
  if (limits.empty()) return 13.89;
  const auto it = std::upper_bound(arc.begin(), arc.end(), s);
  const std::size_t i = std::min(limits.size() - 1, static_cast<std::size_t>(std::max<long>(0, it - arc.begin() - 1)));
  return limits[i];
}

std::pair<double, double> RoutePath::project(const Vec2& p, double s_min, double s_max) const {
  double best_d2 = std::numeric_limits<double>::infinity(), best_s = 0.0, best_lat = 0.0;
  // Segments are sorted by arc length: start at the first one that ends after s_min.
  const auto first = std::upper_bound(arc.begin(), arc.end(), s_min);
  const std::size_t start = first == arc.begin() ? 0 : static_cast<std::size_t>(first - arc.begin()) - 1;
  for (std::size_t i = start; i + 1 < points.size() && arc[i] <= s_max; ++i) {
    const Vec2 a = points[i], d = points[i + 1] - a;
    const double len2 = d.squaredNorm();
    const double u = len2 > 1e-12 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + u * d;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = arc[i] + u * std::sqrt(len2);
      const double cross = d.x() * (p - a).y() - d.y() * (p - a).x();
      best_lat = (cross >= 0 ? 1.0 : -1.0) * std::sqrt(d2);
    }
  }
  return {best_s, best_lat};
}

namespace {

double distance_to_lane(const Lane& lane, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < lane.centreline.size(); ++i) {
    const Vec2 a = lane.centreline[i], d = lane.centreline[i + 1] - a;
    const double len2 = d.squaredNorm();
    const double u = len2 > 1e-12 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + u * d)).norm());
  }
  return best;
}

// Follows internal lanes from `lane` until a lane on `edge`; returns the chain (without `lane`).
std::vector<std::size_t> chain_to_edge(const RoadMap& map, std::size_t lane, const std::string& edge) {
  // Breadth-first over successors, through internal lanes only.
  std::vector<std::vector<std::size_t>> frontier = {{lane}};
  for (int depth = 0; depth < 6 && !frontier.empty(); ++depth) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& chain : frontier) {
      for (const std::string& succ : map.lanes[chain.back()].successors) {
        const auto idx = map.lane_index(succ);
        if (!idx) continue;
        std::vector<std::size_t> grown = chain;
        grown.push_back(*idx);
        if (map.lanes[*idx].edge_id == edge) return {grown.begin() + 1, grown.end()};
        if (map.lanes[*idx].internal) next.push_back(std::move(grown));
      }
    }
    frontier = std::move(next);
  }
  return {};
}

}  // namespace

RoutePath build_route_path(const RoadMap& map, const std::vector<std::string>& route, const Pose& start) {
  std::map<std::string, std::vector<std::size_t>> lanes_of_edge;
  for (std::size_t i = 0; i < map.lanes.size(); ++i)
    if (map.lanes[i].drivable) lanes_of_edge[map.lanes[i].edge_id].push_back(i);

  // The route edge the ego is on now: the closest lane among the route's edges, preferring one
  // that points the way the ego faces.
  std::size_t edge_pos = 0, current = SIZE_MAX;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < route.size(); ++e) {
    for (std::size_t li : lanes_of_edge[route[e]]) {
      const Lane& lane = map.lanes[li];
      double d = distance_to_lane(lane, start.position());
      if (lane.centreline.size() >= 2) {
        const Vec2 dir = lane.centreline.back() - lane.centreline.front();
        if (dir.norm() > 1e-6 && dir.normalized().dot(start.heading()) < 0.0) d += 10.0;
      }
      if (d < best) {
        best = d;
        edge_pos = e;
        current = li;
      }
    }
  }
  RoutePath path;
  auto append_lane = [&](std::size_t li, double skip_m) {
    const Lane& lane = map.lanes[li];
    double walked = 0.0;
    for (std::size_t i = 0; i < lane.centreline.size(); ++i) {
      if (i > 0) walked += (lane.centreline[i] - lane.centreline[i - 1]).norm();
      if (walked < skip_m && i + 1 < lane.centreline.size()) continue;
      const Vec2 p = lane.centreline[i];
      if (!path.points.empty() && (p - path.points.back()).norm() < 0.05) continue;
      path.arc.push_back(path.points.empty() ? 0.0 : path.arc.back() + (p - path.points.back()).norm());
      path.points.push_back(p);
      path.lane_of_point.push_back(lane.id);
      path.limits.push_back(lane.max_speed);
    }
    if (!path.arc.empty()) path.lane_ends.emplace_back(lane.id, path.arc.back());
  };
  if (current == SIZE_MAX) return path;
  // Start a little behind the ego so that its projection is inside the path.
  append_lane(current, 0.0);
  for (std::size_t e = edge_pos; e + 1 < route.size(); ++e) {
    std::vector<std::size_t> chain = chain_to_edge(map, current, route[e + 1]);
    if (chain.empty()) {
      // The lane has no connection to the next edge: move over to a sibling lane that has one.
      for (std::size_t sibling : lanes_of_edge[route[e]]) {
        chain = chain_to_edge(map, sibling, route[e + 1]);
        if (!chain.empty()) {
          // Merge over the last part of the current lane (skip its end, join the sibling's end).
          const Lane& s = map.lanes[sibling];
          const Vec2 end = s.centreline.back();
          path.arc.push_back(path.arc.back() + (end - path.points.back()).norm());
          path.points.push_back(end);
          path.lane_of_point.push_back(s.id);
          path.limits.push_back(s.max_speed);
          path.lane_ends.emplace_back(s.id, path.arc.back());
          break;
        }
      }
    }
    if (chain.empty()) break;  // the route cannot be followed further on this map
    for (std::size_t li : chain) append_lane(li, 0.0);
    current = chain.back();
  }
  return path;
}

std::vector<std::string> route_from_positions(const RoadMap& map, const std::vector<Vec2>& positions) {
  std::vector<std::string> route;
  for (const Vec2& p : positions) {
    double best = std::numeric_limits<double>::infinity();
    const Lane* closest = nullptr;
    for (const Lane& lane : map.lanes) {
      if (!lane.drivable || lane.internal) continue;
      const double d = distance_to_lane(lane, p);
      if (d < best) {
        best = d;
        closest = &lane;
      }
    }
    if (closest && best < 0.5 * closest->width + 1.0 && (route.empty() || route.back() != closest->edge_id))
      route.push_back(closest->edge_id);
  }
  return route;
}

// ---- the policy ----

IdmPolicy::IdmPolicy(IdmParams params) : params_(params) { params_.validate(); }

void IdmPolicy::begin_run(const RoadMap& /*map*/) { have_path_ = false; }

Decision IdmPolicy::decide(const PolicyInput& input) {
  Decision decision;
  const Frame& now = input.history->back();
  const Actor& ego = now.ego;
  // The ego moves less than 20 m between decisions: search near where it was.
  auto near = have_path_ ? path_.project(ego.pose.position(), last_s_ - 20.0, last_s_ + 60.0)
                         : std::pair<double, double>{0.0, 1e9};
  if (!have_path_ || std::abs(near.second) > 4.0) {
    path_ = build_route_path(*input.map, *input.ego_route, ego.pose);
    have_path_ = path_.points.size() >= 2;
    if (have_path_) near = path_.project(ego.pose.position());
  }
  if (!have_path_) {
    decision.error = "idm: no route path near the ego";
    return decision;
  }
  const double s0 = near.first;
  last_s_ = s0;
  const double window_lo = s0 - 5.0, window_hi = s0 + params_.lookahead_m + 10.0;

  // 1. Leaders: the closest obstacle ahead along the path, as (gap to its rear, its speed along
  //    the path).
  double lead_gap = std::numeric_limits<double>::infinity(), lead_speed = 0.0;
  auto consider = [&](double s_obstacle_rear, double speed_along) {
    const double gap = s_obstacle_rear - (s0 + 0.5 * ego.length);
    if (gap < -0.5 * ego.length || gap > params_.lookahead_m) return;
    if (gap < lead_gap) {
      lead_gap = gap;
      lead_speed = speed_along;
    }
  };
  for (const Actor& a : now.actors) {
    const double dist = (a.pose.position() - ego.pose.position()).norm();
    if (dist > params_.lookahead_m + 10.0) continue;
    const auto [s, lat] = path_.project(a.pose.position(), window_lo, window_hi);
    if (s <= s0) continue;
    const Vec2 tangent = (path_.point_at(s + 0.5) - path_.point_at(s - 0.5)).normalized();
    const double along = a.speed * a.pose.heading().dot(tangent);
    const double reach = params_.path_half_width_m + 0.5 * a.width;
    if (std::abs(lat) < reach) {
      consider(s - 0.5 * a.length, std::max(0.0, along));
      continue;
    }
    // Crossing traffic: an actor whose constant-velocity future meets the path ahead is a
    // stopped obstacle where it meets it.
    for (double tau = 0.5; tau <= params_.crossing_horizon_s; tau += 0.5) {
      const Vec2 future = a.pose.position() + tau * a.speed * a.pose.heading();
      const auto [fs, flat] = path_.project(future, window_lo, window_hi);
      if (fs > s0 && std::abs(flat) < reach) {
        consider(fs - 0.5 * a.width - 1.0, 0.0);
        break;
      }
    }
  }
  // 2. Signals: stop at the end of a path lane whose signal is red, or yellow when the ego
  //    can still stop comfortably before the line.
  std::map<std::string, SignalColor> signal_of;
  for (const SignalState& sig : now.signals) signal_of[sig.lane_id] = sig.color;
  for (const auto& [lane_id, s_end] : path_.lane_ends) {
    if (s_end <= s0 + 0.5 * ego.length - 1.0) continue;
    const auto it = signal_of.find(lane_id);
    if (it == signal_of.end() || it->second == SignalColor::green) continue;
    const double dist = s_end - (s0 + 0.5 * ego.length);
    const double stopping = ego.speed * ego.speed / (2.0 * params_.comfort_decel_mps2);
    if (it->second == SignalColor::yellow && dist < stopping) continue;  // too late to stop: clear it
    consider(s_end + params_.min_gap_m - 0.5, 0.0);  // the line itself, not s0 behind it
  }

  // 3. Roll the IDM forward over the horizon.
  decision.waypoints_ego.reserve(kDecisionSteps);
  double s = s0, v = ego.speed, gap = lead_gap;
  const double dt = kDecisionDt;
  for (int k = 0; k < kDecisionSteps; ++k) {
    const double v0 = params_.desired_speed_mps > 0.0 ? params_.desired_speed_mps : path_.speed_limit_at(s);
    double accel = params_.max_accel_mps2 * (1.0 - std::pow(v / std::max(v0, 0.1), params_.exponent));
    if (std::isfinite(gap)) {
      const double dv = v - lead_speed;
      const double s_star = params_.min_gap_m + std::max(0.0, v * params_.time_headway_s +
                                                                   v * dv / (2.0 * std::sqrt(params_.max_accel_mps2 *
                                                                                             params_.comfort_decel_mps2)));
      accel -= params_.max_accel_mps2 * std::pow(s_star / std::max(gap, 0.1), 2.0);
    }
    accel = std::clamp(accel, -params_.max_decel_mps2, params_.max_accel_mps2);
    const double v_next = std::max(0.0, v + accel * dt);
    const double ds = 0.5 * (v + v_next) * dt;
    s += ds;
    gap += lead_speed * dt - ds;
    v = v_next;
    decision.waypoints_ego.push_back(body_from_world(ego.pose, path_.point_at(s)));
  }
  decision.valid = true;
  return decision;
}

}  // namespace bevsim::agent
