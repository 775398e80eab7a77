// A route as a path along lane centrelines: the ego's navigation route (edge ids) turned into
// one polyline with cumulative arc length, lane ids and speed limits. Used by the IDM policy to
// follow its route and by the scorer to measure progress along the route.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sim/world/world.hpp"

namespace bevsim {

// A path along lane centrelines with cumulative arc length.
struct RoutePath {
  Polyline points;
  std::vector<double> arc;                 // arc[i]: m from points[0]
  std::vector<std::string> lane_of_point;  // lane id each point belongs to
  std::vector<std::pair<std::string, double>> lane_ends;  // (lane id, arc at its end)
  double speed_limit_at(double s) const;
  // m/s, the highest speed at arc length s from which every speed limit ahead can still be met
  // braking at `decel` (m/s^2, > 0): min over the limits ahead of sqrt(limit^2 + 2 decel d), d
  // the distance to where that limit starts. A driver who keeps to it slows for a turn (whose
  // internal lane has a lower limit) before the turn, as SUMO's drivers do.
  double speed_limit_ahead(double s, double decel) const;
  std::vector<double> limits;              // per point, m/s
  Vec2 point_at(double s) const;           // clamped to [0, length]
  double length() const { return arc.empty() ? 0.0 : arc.back(); }
  // Arc length and lateral offset (positive left) of p's projection, over the segments that
  // overlap the arc range [s_min, s_max] (the whole path by default).
  std::pair<double, double> project(const Vec2& p, double s_min = -1e300, double s_max = 1e300) const;
};

// m/s, the highest speed at arc length s of `path` from which every limit of `limits` (one per
// point of the path, the limit of the segment that starts there) ahead can still be met braking
// at `decel` (m/s^2, > 0), as RoutePath::speed_limit_ahead computes it for the lanes' limits,
// and at most `ceiling` (m/s): the walk ahead stops where braking from the ceiling reaches any
// limit, so that limits of +infinity (straights) do not make it walk to the path's end.
double limit_ahead(const RoutePath& path, const std::vector<double>& limits, double s, double decel,
                   double ceiling = std::numeric_limits<double>::infinity());

// m/s per point of `path`: the speed at which its curvature there takes `lat_accel` (m/s^2,
// > 0), sqrt(lat_accel / kappa), with kappa the turn between the chords over the `window_m`
// before and after the point, divided by the arc between the chords' midpoints (so one polyline
// corner counts as the bend it stands for); +infinity on straight parts.
std::vector<double> curve_speed_limits(const RoutePath& path, double lat_accel, double window_m = 3.0);

// Builds the centreline path of `route` (edge ids) starting from the lane closest to `start`.
// Lanes that the next edge cannot be reached from are left towards one that can.
RoutePath build_route_path(const RoadMap& map, const std::vector<std::string>& route, const Pose& start);

// `path` with its corners rounded: `passes` rounds of corner cutting (Chaikin's, each segment
// cut at both ends by a quarter of its length but at most max_cut_m), so that a path through a
// junction, whose lanes are polylines of a few points, turns smoothly instead of kinking at
// every vertex. Points keep the lane and speed limit of the segment they lie on; lane ends are
// moved to the projection of where they were.
RoutePath smooth_corners(const RoutePath& path, int passes = 2, double max_cut_m = 2.0);

// The edges a driven path runs along (the closest drivable, non-internal lane of each position,
// consecutive repeats removed): a navigation route for logs, which carry positions, not routes.
std::vector<std::string> route_from_positions(const RoadMap& map, const std::vector<Vec2>& positions);

// `route` (edge ids) extended beyond its last edge until it is at least `ahead_m` longer, or no
// edge follows: at each junction the straightest next edge (the one whose first lane leaves in
// the direction closest to the direction the last edge ends in). What an ego that knows only
// where it has been can assume; open-loop evaluation uses it so that no policy sees the logged
// future. Unknown edge ids end the extension.
std::vector<std::string> extend_route_straight(const RoadMap& map, std::vector<std::string> route,
                                               double ahead_m);

// The lanes of a navigation route, step by step: step i holds the drivable lanes of edge
// `edges[i]` and the internal lanes through the junction from edge i to edge i+1 (the ways any
// lane of edge i reaches edge i+1). The BEV's route channel draws the steps the ego has not yet
// passed, and `step_at` says which step the ego is on.
struct RouteLanes {
  struct Piece {
    std::size_t lane = 0;  // index into RoadMap::lanes
    std::size_t step = 0;  // index into edges
    Polyline centreline;   // the lane's, so that step_at needs no map
    double width = 0.0;    // m
  };
  std::vector<std::string> edges;
  std::vector<Piece> pieces;  // ordered by step

  bool empty() const { return pieces.empty(); }
  // The step of the first piece at or after `from` whose lane holds `p` (within half its width
  // plus 0.5 m of its centreline), or `from` when none does: an ego that leaves its route keeps
  // the step it last had. A route that passes the same place twice is matched at its earlier
  // pass, so callers carry `from` forward tick by tick.
  std::size_t step_at(const Vec2& p, std::size_t from = 0) const;
};

// The lanes of `edges` (a route, edge ids) on `map`. Throws bevsim::Error naming the first edge
// that has no drivable lane on the map. An empty route gives empty lanes.
RouteLanes route_lanes(const RoadMap& map, const std::vector<std::string>& edges);

}  // namespace bevsim
