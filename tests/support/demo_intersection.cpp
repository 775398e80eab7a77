// The synthetic intersection of make_demo_intersection(): a hand-built RoadMap and Frame that
// stand in for a SUMO scenario in benchmarks, tests and pictures.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "tests/support/demo_intersection.hpp"

#include "sim/world/error.hpp"

namespace bevsim {
namespace {

constexpr double kLaneWidth = 3.2;     // m
constexpr double kRoadLength = 150.0;  // m, from the junction edge outwards
constexpr double kSidewalkWidth = 2.0;
constexpr double kCrosswalkWidth = 4.0;
const Vec2 kCentre(500.0, 300.0);
const char* const kApproach[4] = {"E", "N", "W", "S"};

// Point and heading at arc length s along a polyline (clamped to its ends).
Pose pose_along(const Polyline& line, double s) {
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 d = line[i] - line[i - 1];
    const double len = d.norm();
    if (s <= len || i + 1 == line.size()) {
      const double t = len > 0.0 ? std::clamp(s / len, 0.0, 1.0) : 0.0;
      const Vec2 p = line[i - 1] + t * d;
      return {p.x(), p.y(), std::atan2(d.y(), d.x())};
    }
    s -= len;
  }
  return {line.front().x(), line.front().y(), 0.0};
}

// Uniform [0, 1) from the raw 32-bit engine output: std::uniform_real_distribution is not
// specified bit for bit across standard libraries, the engine is.
double uniform(std::mt19937& rng) { return static_cast<double>(rng()) / 4294967296.0; }

std::string lane_name(const char* approach, const char* dir, int i) {
  return std::string(approach) + "_" + dir + "_" + std::to_string(i);
}

}  // namespace

BevDemoScene make_demo_intersection(int lanes_per_direction, int actors, std::uint32_t seed) {
  if (lanes_per_direction < 1 || lanes_per_direction > 6)
    throw Error("make_demo_intersection: lanes_per_direction must be in [1, 6], got " +
                std::to_string(lanes_per_direction));
  if (actors < 0 || actors > 2000)
    throw Error("make_demo_intersection: actors must be in [0, 2000], got " +
                std::to_string(actors));
  const int n = lanes_per_direction;
  const double road_half = n * kLaneWidth;
  const double jh = road_half + kSidewalkWidth + 5.0;  // junction half size
  BevDemoScene scene;
  RoadMap& map = scene.map;

  auto dir = [](int a) { return Vec2(std::cos(a * M_PI / 2), std::sin(a * M_PI / 2)); };
  auto left = [](int a) { return Vec2(-std::sin(a * M_PI / 2), std::cos(a * M_PI / 2)); };
  // Lane i (0 = rightmost) sits this far from the road's centre line.
  auto offset = [&](int i) { return (n - i - 0.5) * kLaneWidth; };

  auto add_lane = [&](const std::string& id, const std::string& edge, Polyline centre, double width,
                      bool internal, bool drivable) {
    Lane lane;
    lane.id = id;
    lane.edge_id = edge;
    lane.centreline = std::move(centre);
    lane.width = width;
    lane.internal = internal;
    lane.drivable = drivable;
    map.lanes.push_back(std::move(lane));
  };

  // 1. Approaches: incoming lanes run towards the junction on the +left side of the outward
  // direction, outgoing ones away from it on the other side (right-hand traffic).
  for (int a = 0; a < 4; ++a) {
    const Vec2 d = dir(a), l = left(a);
    for (int i = 0; i < n; ++i) {
      const Vec2 in_o = offset(i) * l, out_o = -offset(i) * l;
      add_lane(lane_name(kApproach[a], "in", i), std::string(kApproach[a]) + "_in",
               {kCentre + (jh + kRoadLength) * d + in_o, kCentre + jh * d + in_o}, kLaneWidth,
               false, true);
      add_lane(lane_name(kApproach[a], "out", i), std::string(kApproach[a]) + "_out",
               {kCentre + jh * d + out_o, kCentre + (jh + kRoadLength) * d + out_o}, kLaneWidth,
               false, true);
      const Vec2 stop = kCentre + jh * d + in_o;
      map.stop_lines.push_back({lane_name(kApproach[a], "in", i), stop - 0.5 * kLaneWidth * l,
                                stop + 0.5 * kLaneWidth * l, true});
    }
    const double sw = road_half + 0.5 * kSidewalkWidth;
    add_lane(std::string(kApproach[a]) + "_in_sw", std::string(kApproach[a]) + "_in",
             {kCentre + (jh + kRoadLength) * d + sw * l, kCentre + jh * d + sw * l}, kSidewalkWidth,
             false, false);
    add_lane(std::string(kApproach[a]) + "_out_sw", std::string(kApproach[a]) + "_out",
             {kCentre + jh * d - sw * l, kCentre + (jh + kRoadLength) * d - sw * l}, kSidewalkWidth,
             false, false);
    Crosswalk cw;
    cw.id = ":J_c" + std::to_string(a);
    const double cw_at = jh - 0.5 * kCrosswalkWidth - 1.0;
    cw.centreline = {kCentre + cw_at * d - (road_half + 1.0) * l,
                     kCentre + cw_at * d + (road_half + 1.0) * l};
    cw.width = kCrosswalkWidth;
    map.crosswalks.push_back(std::move(cw));
  }

  // 2. Junction-internal lanes: straight on from every lane, right turns from the rightmost and
  // left turns from the leftmost lane, as quadratic Bezier curves.
  int internal = 0;
  for (int a = 0; a < 4; ++a) {
    for (int i = 0; i < n; ++i) {
      const Vec2 p0 = kCentre + jh * dir(a) + offset(i) * left(a);
      const std::string from = lane_name(kApproach[a], "in", i);
      auto connect = [&](int b, int j) {
        const Vec2 p2 = kCentre + jh * dir(b) - offset(j) * left(b);
        const std::string to = lane_name(kApproach[b], "out", j);
        Polyline centre;
        if ((a + 2) % 4 == b) {
          centre = {p0, p2};
        } else {
          // The incoming line p0 - t d_a meets the outgoing line p2 + t d_b at the control point;
          // the approaches are perpendicular, so it takes one coordinate from each end.
          const Vec2 da = dir(a);
          const Vec2 ctrl = std::abs(da.x()) > 0.5 ? Vec2(p2.x(), p0.y()) : Vec2(p0.x(), p2.y());
          for (int k = 0; k <= 8; ++k) {
            const double t = k / 8.0;
            centre.push_back((1 - t) * (1 - t) * p0 + 2 * (1 - t) * t * ctrl + t * t * p2);
          }
        }
        char id[32];
        std::snprintf(id, sizeof id, ":J_%d_0", internal++);
        add_lane(id, std::string(id).substr(0, std::string(id).size() - 2), centre, kLaneWidth,
                 true, true);
        map.lanes.back().successors = {to};
        for (Lane& lane : map.lanes)
          if (lane.id == from) lane.successors.push_back(id);
      };
      connect((a + 2) % 4, i);
      if (i == 0) connect((a + 1) % 4, 0);
      if (i == n - 1) connect((a + 3) % 4, n - 1);
    }
  }
  Junction junction;
  junction.id = "J";
  for (const Vec2& corner : {Vec2(jh, jh), Vec2(-jh, jh), Vec2(-jh, -jh), Vec2(jh, -jh)})
    junction.polygon.push_back(kCentre + corner);
  map.junctions.push_back(junction);
  map.finalize();

  // 3. Signals: east-west has green (its left-turn lanes yellow), north-south red.
  Frame& frame = scene.frame;
  frame.t = 12.3;
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < n; ++i) {
      const SignalColor color = a % 2 == 1   ? SignalColor::red
                                : i == n - 1 ? SignalColor::yellow
                                             : SignalColor::green;
      frame.signals.push_back({lane_name(kApproach[a], "in", i), color});
    }
  std::sort(frame.signals.begin(), frame.signals.end(),
            [](const SignalState& x, const SignalState& y) { return x.lane_id < y.lane_id; });

  // 4. The ego: eastbound in the middle incoming lane of the west approach.
  const Lane& ego_lane = map.lanes[*map.lane_index(lane_name("W", "in", n / 2))];
  frame.ego.id = "ego";
  frame.ego.kind = ActorKind::vehicle;
  frame.ego.pose = pose_along(ego_lane.centreline, kRoadLength - 25.0);
  frame.ego.length = 4.8;
  frame.ego.width = 1.9;
  frame.ego.speed = 8.0;

  // 5. Traffic on lanes and crosswalks, kept apart by rejection sampling.
  std::mt19937 rng(seed);
  std::vector<const Lane*> roads, walks;
  for (const Lane& lane : map.lanes) {
    if (lane.drivable)
      roads.push_back(&lane);
    else
      walks.push_back(&lane);
  }
  std::vector<Actor> placed{frame.ego};
  int next_id = 0;
  for (int attempt = 0;
       static_cast<int>(frame.actors.size()) < actors && attempt < 100 * actors + 100; ++attempt) {
    Actor a;
    const double kind_draw = uniform(rng);
    Pose pose;
    if (kind_draw < 0.08) {
      a.kind = ActorKind::pedestrian;
      a.length = 0.3;
      a.width = 0.5;
      if (uniform(rng) < 0.5) {
        const Crosswalk& cw = map.crosswalks[rng() % map.crosswalks.size()];
        pose =
            pose_along(cw.centreline, uniform(rng) * (cw.centreline[1] - cw.centreline[0]).norm());
      } else {
        const Lane& lane = *walks[rng() % walks.size()];
        pose = pose_along(lane.centreline, uniform(rng) * lane.length());
      }
    } else {
      const Lane& lane = *roads[rng() % roads.size()];
      pose = pose_along(lane.centreline, uniform(rng) * lane.length());
      if (kind_draw < 0.13) {
        a.kind = ActorKind::cyclist;
        a.length = 1.8;
        a.width = 0.6;
      } else {
        a.kind = ActorKind::vehicle;
        a.length = 4.2 + 1.0 * uniform(rng);
        a.width = 1.8;
        if (uniform(rng) < 0.1) {  // a bus or truck now and then
          a.length = 12.0;
          a.width = 2.5;
        }
      }
      a.speed = 10.0 * uniform(rng);
    }
    a.pose = pose;
    const double clearance = 0.5 * (a.length + 5.0) + 1.0;
    const bool free = std::none_of(placed.begin(), placed.end(), [&](const Actor& other) {
      return (other.pose.position() - a.pose.position()).norm() < clearance + 0.5 * other.length;
    });
    if (!free) continue;
    char id[32];
    std::snprintf(id, sizeof id, "%s_%03d", to_string(a.kind), next_id++);
    a.id = id;
    placed.push_back(a);
    frame.actors.push_back(std::move(a));
  }
  std::sort(frame.actors.begin(), frame.actors.end(),
            [](const Actor& x, const Actor& y) { return x.id < y.id; });
  return scene;
}

}  // namespace bevsim
