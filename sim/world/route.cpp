// Route paths along lane centrelines (sim/world/route.hpp).
#include "sim/world/route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "sim/world/error.hpp"

namespace bevsim {

namespace {

// m, the distance over which a route path moves over to a sibling lane whose end connects to the
// next edge (see build_route_path): 3.2 m across 30 m is a 6 degree lane change.
constexpr double kMergeLength = 30.0;

}  // namespace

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

double RoutePath::speed_limit_ahead(double s, double decel) const {
  if (limits.empty()) return speed_limit_at(s);
  return limit_ahead(*this, limits, s, decel);
}

double limit_ahead(const RoutePath& path, const std::vector<double>& limits, double s, double decel,
                   double ceiling) {
  const std::vector<double>& arc = path.arc;
  if (limits.empty() || arc.empty()) return ceiling;
  const auto next = std::upper_bound(arc.begin(), arc.end(), s);
  double v = std::min(ceiling, limits[std::min(limits.size() - 1,
                                               static_cast<std::size_t>(std::max<long>(0, next - arc.begin() - 1)))]);
  for (auto it = next; it != arc.end(); ++it) {
    const std::size_t i = static_cast<std::size_t>(it - arc.begin());
    if (i >= limits.size()) break;
    const double reach = 2.0 * decel * (*it - s);
    if (reach >= v * v) break;  // no limit from here on can be lower than v after braking
    v = std::min(v, std::sqrt(limits[i] * limits[i] + reach));
  }
  return v;
}

std::vector<double> curve_speed_limits(const RoutePath& path, double lat_accel, double window_m) {
  const std::size_t n = path.points.size();
  std::vector<double> out(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const double from = std::max(0.0, path.arc[i] - window_m), to = std::min(path.length(), path.arc[i] + window_m);
    const Vec2 before = path.points[i] - path.point_at(from), after = path.point_at(to) - path.points[i];
    if (before.norm() < 1e-6 || after.norm() < 1e-6) continue;  // an end of the path
    const double turn = std::abs(std::atan2(before.x() * after.y() - before.y() * after.x(), before.dot(after)));
    // The chords' directions are those of their midpoints, (to - from) / 2 apart along the path.
    const double kappa = turn / (0.5 * (to - from));
    if (kappa > 1e-9) out[i] = std::sqrt(lat_accel / kappa);
  }
  return out;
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

double distance_to_polyline(const Polyline& line, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 a = line[i], d = line[i + 1] - a;
    const double len2 = d.squaredNorm();
    const double u = len2 > 1e-12 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + u * d)).norm());
  }
  return best;
}

double distance_to_lane(const Lane& lane, const Vec2& p) { return distance_to_polyline(lane.centreline, p); }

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
  auto append_lane = [&](std::size_t li) {
    const Lane& lane = map.lanes[li];
    for (const Vec2& p : lane.centreline) {
      if (!path.points.empty() && (p - path.points.back()).norm() < 0.05) {
        // The lane starts where the previous one ended: the segment from that shared point on
        // belongs to this lane, and so does its speed limit.
        path.limits.back() = lane.max_speed;
        continue;
      }
      path.arc.push_back(path.points.empty() ? 0.0 : path.arc.back() + (p - path.points.back()).norm());
      path.points.push_back(p);
      path.lane_of_point.push_back(lane.id);
      path.limits.push_back(lane.max_speed);
    }
    if (!path.arc.empty()) path.lane_ends.emplace_back(lane.id, path.arc.back());
  };
  // Cuts the path back to arc length s_cut (m), ending exactly there.
  auto cut_at = [&](double s_cut) {
    const Vec2 end = path.point_at(s_cut);
    while (path.arc.size() > 1 && path.arc.back() > s_cut - 1e-9) {
      path.arc.pop_back();
      path.points.pop_back();
      path.lane_of_point.pop_back();
      path.limits.pop_back();
    }
    if ((end - path.points.back()).norm() >= 0.05) {
      path.arc.push_back(path.arc.back() + (end - path.points.back()).norm());
      path.points.push_back(end);
      path.lane_of_point.push_back(path.lane_of_point.back());
      path.limits.push_back(path.limits.back());
    }
  };
  if (current == SIZE_MAX) return path;
  // The whole lane the ego is on, from its start, so that the ego's projection is inside it.
  append_lane(current);
  for (std::size_t e = edge_pos; e + 1 < route.size(); ++e) {
    std::vector<std::size_t> chain = chain_to_edge(map, current, route[e + 1]);
    if (chain.empty()) {
      // The lane has no connection to the next edge: move over to a sibling lane that has one.
      for (std::size_t sibling : lanes_of_edge[route[e]]) {
        chain = chain_to_edge(map, sibling, route[e + 1]);
        if (!chain.empty()) {
          // Merge over the last part of the current lane: leave it kMergeLength before its end
          // (at most half of it) and join the sibling at its end, a lane change of a few degrees
          // instead of a sideways step at the end. The current lane's end is not on the path.
          const Lane& s = map.lanes[sibling];
          const double lane_start = path.lane_ends.size() > 1 ? path.lane_ends[path.lane_ends.size() - 2].second : 0.0;
          const double lane_end = path.lane_ends.back().second;
          cut_at(std::max(lane_start, lane_end - std::min(kMergeLength, 0.5 * (lane_end - lane_start))));
          path.lane_ends.pop_back();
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
    for (std::size_t li : chain) append_lane(li);
    current = chain.back();
  }
  return path;
}

RoutePath smooth_corners(const RoutePath& path, int passes, double max_cut_m) {
  RoutePath out = path;
  for (int pass = 0; pass < passes && out.points.size() >= 3; ++pass) {
    const RoutePath in = std::move(out);
    out = RoutePath{};
    auto add = [&](const Vec2& p, std::size_t segment) {
      out.arc.push_back(out.points.empty() ? 0.0 : out.arc.back() + (p - out.points.back()).norm());
      out.points.push_back(p);
      out.lane_of_point.push_back(in.lane_of_point[segment]);
      out.limits.push_back(in.limits[segment]);
    };
    const std::size_t n = in.points.size();
    add(in.points.front(), 0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Vec2 a = in.points[i], b = in.points[i + 1];
      const double length = (b - a).norm();
      if (length < 1e-9) continue;
      const Vec2 cut = (b - a) * (std::min(0.25 * length, max_cut_m) / length);
      if (i > 0) add(a + cut, i);          // the corner at a is cut
      if (i + 2 < n) add(b - cut, i);      // and the one at b
    }
    add(in.points.back(), n - 2);
  }
  for (const auto& [lane, s_end] : path.lane_ends)
    out.lane_ends.emplace_back(lane, out.project(path.point_at(s_end), s_end - 30.0, s_end + 30.0).first);
  return out;
}

namespace {

// The direction (unit) of a polyline's first or last segment; zero for a degenerate one.
Vec2 end_direction(const Polyline& line, bool at_start) {
  if (line.size() < 2) return Vec2::Zero();
  const Vec2 d = at_start ? Vec2(line[1] - line[0]) : Vec2(line[line.size() - 1] - line[line.size() - 2]);
  return d.norm() > 1e-9 ? Vec2(d.normalized()) : Vec2::Zero();
}

}  // namespace

std::vector<std::string> extend_route_straight(const RoadMap& map, std::vector<std::string> route,
                                               double ahead_m) {
  if (route.empty()) return route;
  std::map<std::string, std::vector<const Lane*>> lanes_of;
  for (const Lane& lane : map.lanes)
    if (lane.drivable && !lane.internal) lanes_of[lane.edge_id].push_back(&lane);
  double added = 0.0;
  while (added < ahead_m) {
    const auto here = lanes_of.find(route.back());
    if (here == lanes_of.end()) break;
    const Vec2 out = end_direction(here->second.front()->centreline, false);
    // The non-internal edges reachable from any lane of the last edge, through internal lanes.
    std::string best;
    double best_cos = -2.0;
    const Lane* best_lane = nullptr;
    for (const Lane* lane : here->second) {
      std::vector<std::string> frontier = lane->successors;
      for (int depth = 0; depth < 8 && !frontier.empty(); ++depth) {
        std::vector<std::string> next;
        for (const std::string& id : frontier) {
          const auto index = map.lane_index(id);
          if (!index) continue;
          const Lane& candidate = map.lanes[*index];
          if (candidate.internal) {
            next.insert(next.end(), candidate.successors.begin(), candidate.successors.end());
            continue;
          }
          if (!candidate.drivable || candidate.edge_id == route.back()) continue;
          const double c = out.dot(end_direction(candidate.centreline, true));
          if (c > best_cos || (c == best_cos && candidate.edge_id < best)) {
            best_cos = c;
            best = candidate.edge_id;
            best_lane = &candidate;
          }
        }
        frontier = std::move(next);
      }
    }
    if (!best_lane || std::find(route.begin(), route.end(), best) != route.end()) break;  // a dead end, or a loop
    route.push_back(best);
    added += best_lane->length();
  }
  return route;
}

RouteLanes route_lanes(const RoadMap& map, const std::vector<std::string>& edges) {
  std::map<std::string, std::vector<std::size_t>> lanes_of_edge;
  for (std::size_t i = 0; i < map.lanes.size(); ++i)
    if (map.lanes[i].drivable && !map.lanes[i].internal) lanes_of_edge[map.lanes[i].edge_id].push_back(i);
  RouteLanes route;
  route.edges = edges;
  for (std::size_t step = 0; step < edges.size(); ++step) {
    const auto here = lanes_of_edge.find(edges[step]);
    if (here == lanes_of_edge.end())
      throw Error("route: edge '" + edges[step] + "' (step " + std::to_string(step) + " of " +
                  std::to_string(edges.size()) + ") has no drivable lane on this network");
    std::vector<std::size_t> through;  // internal lanes to the next edge, each once
    auto add = [&](std::size_t lane) {
      route.pieces.push_back({lane, step, map.lanes[lane].centreline, map.lanes[lane].width});
    };
    for (std::size_t lane : here->second) {
      add(lane);
      if (step + 1 == edges.size()) continue;
      for (std::size_t li : chain_to_edge(map, lane, edges[step + 1]))
        if (map.lanes[li].internal && std::find(through.begin(), through.end(), li) == through.end())
          through.push_back(li);
    }
    for (std::size_t li : through) add(li);
  }
  return route;
}

std::size_t RouteLanes::step_at(const Vec2& p, std::size_t from) const {
  for (const Piece& piece : pieces) {
    if (piece.step < from) continue;
    if (distance_to_polyline(piece.centreline, p) <= 0.5 * piece.width + 0.5) return piece.step;
  }
  return from;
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

}  // namespace bevsim
