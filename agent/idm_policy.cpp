#include "agent/idm_policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "sim/world/error.hpp"

namespace bevsim::agent {

namespace {
// m, the farthest the ego may be from its route path (a lane and a half) and still follow it.
constexpr double kMaxRouteOffsetM = 5.0;
}  // namespace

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
  positive(max_lat_accel_mps2, "max_lat_accel_mps2");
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
    // The lanes' polylines with their corners rounded, so that the waypoints turn as a car can.
    path_ = smooth_corners(build_route_path(*input.map, *input.ego_route, ego.pose));
    have_path_ = path_.points.size() >= 2;
    curve_limits_ = curve_speed_limits(path_, params_.max_lat_accel_mps2);
    if (have_path_) near = path_.project(ego.pose.position());
  }
  // A route whose closest lane is far away (the ego left it) is no path to follow.
  if (have_path_ && std::abs(near.second) > kMaxRouteOffsetM) have_path_ = false;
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
  // The end of the path is the end of the route (or of the road the map knows): the ego stops
  // there, as a driver who has arrived does (SUMO takes its own arrivals out of the network),
  // instead of driving on past the last lane into what is no road.
  consider(path_.length() + params_.min_gap_m, 0.0);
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

  // 3. Roll the IDM forward over the horizon. The waypoints start at the ego, not at its
  //    projection onto the path: an ego beside the path or turned against it (after a braking
  //    fallback, or stopped in a junction that its route turns in) joins it. Its offset from the
  //    path, and the difference between its heading and the path's, fade out along a smoothstep
  //    over the first kJoinMinM (longer for a larger offset or speed) of the path, so the join
  //    leaves the ego along its heading and meets the path along the path. Without the join the
  //    first waypoint would be up to a lane away, or sideways to a car that has stopped askew,
  //    and no plan can meet either.
  //    The heading part counts only for an ego turned against the path by more than
  //    kAskewRad (fully from twice that): the few degrees by which a car's heading lags the
  //    path's through a turn would push the waypoints out of the turn.
  constexpr double kJoinMinM = 12.0, kJoinPerOffset = 4.0, kJoinHeadwayS = 2.0, kAskewRad = 0.2;
  const Vec2 offset = ego.pose.position() - path_.point_at(s0);
  const Vec2 tangent = path_.point_at(s0 + 0.5) - path_.point_at(s0 - 0.5);
  Vec2 turn(0.0, 0.0);
  if (tangent.norm() > 1e-9) {
    const Vec2 t = tangent.normalized(), h = ego.pose.heading();
    const double askew = std::abs(std::atan2(t.x() * h.y() - t.y() * h.x(), t.dot(h)));
    turn = std::clamp(askew / kAskewRad - 1.0, 0.0, 1.0) * (h - t);
  }
  const double join_m = std::max({kJoinMinM, kJoinPerOffset * offset.norm(), kJoinHeadwayS * ego.speed});
  auto joined = [&](double s) {
    return Vec2(path_.point_at(s) + fade_out((s - s0) / join_m) * (offset + (s - s0) * turn));
  };
  decision.waypoints_ego.reserve(kDecisionSteps);
  double s = s0, v = ego.speed, gap = lead_gap;
  const double dt = kDecisionDt;
  for (int k = 0; k < kDecisionSteps; ++k) {
    // The curves' speeds are a cap, not only the IDM's desired speed: the IDM's free-road term
    // approaches a lower desired speed at well under comfort_decel_mps2, so it would enter a
    // curve too fast. Below the cap's braking curve it drives as the IDM; above it, it brakes
    // down the curve (at up to max_decel_mps2).
    // A cap above both the desired speed and the fastest this step can reach changes nothing,
    // so the walk ahead needs to go no farther than braking from the higher of the two takes.
    const double desired = params_.desired_speed_mps > 0.0 ? params_.desired_speed_mps
                                                           : path_.speed_limit_ahead(s, params_.comfort_decel_mps2);
    const double curve_cap =
        limit_ahead(path_, curve_limits_, s, params_.comfort_decel_mps2,
                    std::max(v + params_.max_accel_mps2 * dt, desired));
    const double v0 = std::min(desired, curve_cap);
    double accel = params_.max_accel_mps2 * (1.0 - std::pow(v / std::max(v0, 0.1), params_.exponent));
    if (std::isfinite(gap)) {
      const double dv = v - lead_speed;
      const double s_star = params_.min_gap_m + std::max(0.0, v * params_.time_headway_s +
                                                                   v * dv / (2.0 * std::sqrt(params_.max_accel_mps2 *
                                                                                             params_.comfort_decel_mps2)));
      accel -= params_.max_accel_mps2 * std::pow(s_star / std::max(gap, 0.1), 2.0);
    }
    accel = std::clamp(accel, -params_.max_decel_mps2, params_.max_accel_mps2);
    const double v_next =
        std::max(0.0, std::min(v + accel * dt, std::max(curve_cap, v - params_.max_decel_mps2 * dt)));
    const double ds = 0.5 * (v + v_next) * dt;
    s += ds;
    gap += lead_speed * dt - ds;
    v = v_next;
    decision.waypoints_ego.push_back(body_from_world(ego.pose, joined(s)));
  }
  decision.valid = true;
  return decision;
}

}  // namespace bevsim::agent
