// Tests of the route builders (sim/world/route.hpp) on a hand-built map:
//
//        E0r_0  <------------------------------ (100, 4.8)          (a reverse edge)
//        E0_1   (0, 1.6) ----------------------> (100, 1.6)          no connection onward
//        E0_0   (0,-1.6) ----------------------> (100,-1.6) -:J_0_0-> (110,-1.6) -E1_0-> (160,-1.6)
//        W_0    (0,-4.5) sidewalk, not drivable                        then 40 m at 30° to the left
//
// E1 has two lanes (E1_1 is E1_0 offset 3.2 m to the left). Limits: E0 13.89 m/s, the junction
// 8 m/s, E1 20 m/s.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "sim/world/route.hpp"
#include "sim/world/world.hpp"

namespace bevsim {
namespace {

constexpr double kE0Limit = 13.89;  // m/s
constexpr double kJunctionLimit = 8.0;
constexpr double kE1Limit = 20.0;

// The end of E1_0: 40 m from (160, -1.6) at 30° to the left of +x.
const Vec2 kE1End(160.0 + 40.0 * std::cos(M_PI / 6), -1.6 + 40.0 * std::sin(M_PI / 6));

Lane make_lane(const std::string& id, const std::string& edge, Polyline centreline, double limit,
               std::vector<std::string> successors = {}) {
  Lane lane;
  lane.id = id;
  lane.edge_id = edge;
  lane.centreline = std::move(centreline);
  lane.max_speed = limit;
  lane.successors = std::move(successors);
  lane.internal = !id.empty() && id[0] == ':';
  return lane;
}

RoadMap two_edge_map() {
  RoadMap map;
  map.lanes.push_back(make_lane("E0_0", "E0", {{0.0, -1.6}, {100.0, -1.6}}, kE0Limit, {":J_0_0"}));
  map.lanes.push_back(make_lane("E0_1", "E0", {{0.0, 1.6}, {100.0, 1.6}}, kE0Limit));
  map.lanes.push_back(
      make_lane(":J_0_0", ":J", {{100.0, -1.6}, {110.0, -1.6}}, kJunctionLimit, {"E1_0"}));
  const Polyline e1 = {{110.0, -1.6}, {160.0, -1.6}, kE1End};
  map.lanes.push_back(make_lane("E1_0", "E1", e1, kE1Limit));
  map.lanes.push_back(make_lane("E1_1", "E1", offset_polyline(e1, 3.2), kE1Limit));
  map.lanes.push_back(make_lane("E0r_0", "E0r", {{100.0, 4.8}, {0.0, 4.8}}, kE0Limit));
  Lane sidewalk = make_lane("W_0", "W", {{0.0, -4.5}, {100.0, -4.5}}, kE0Limit);
  sidewalk.width = 2.0;
  sidewalk.drivable = false;
  map.lanes.push_back(sidewalk);
  map.finalize();
  return map;
}

const std::vector<std::string> kRoute = {"E0", "E1"};

// The distinct lanes of a path in order (consecutive repeats removed).
std::vector<std::string> lane_sequence(const RoutePath& path) {
  std::vector<std::string> seq;
  for (const std::string& id : path.lane_of_point)
    if (seq.empty() || seq.back() != id) seq.push_back(id);
  return seq;
}

void expect_arc_matches_spacing(const RoutePath& path) {
  ASSERT_EQ(path.arc.size(), path.points.size());
  ASSERT_EQ(path.lane_of_point.size(), path.points.size());
  ASSERT_EQ(path.limits.size(), path.points.size());
  ASSERT_FALSE(path.arc.empty());
  EXPECT_EQ(path.arc[0], 0.0);
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    const double step = (path.points[i] - path.points[i - 1]).norm();
    EXPECT_GT(step, 0.0) << "duplicate point " << i;
    EXPECT_NEAR(path.arc[i] - path.arc[i - 1], step, 1e-9) << "point " << i;
  }
  EXPECT_DOUBLE_EQ(path.length(), path.arc.back());
}

void expect_vec_near(const Vec2& got, const Vec2& want, double tol = 1e-9) {
  EXPECT_NEAR(got.x(), want.x(), tol);
  EXPECT_NEAR(got.y(), want.y(), tol);
}

TEST(BuildRoutePath, FollowsTheRouteThroughTheJunction) {
  const RoadMap map = two_edge_map();
  // Near the start of E0's right lane, facing along it.
  const RoutePath path = build_route_path(map, kRoute, Pose{5.0, -1.4, 0.0});
  expect_arc_matches_spacing(path);
  ASSERT_EQ(path.points.size(), 5u);
  expect_vec_near(path.points[0], {0.0, -1.6});
  expect_vec_near(path.points[1], {100.0, -1.6});
  expect_vec_near(path.points[2], {110.0, -1.6});
  expect_vec_near(path.points[3], {160.0, -1.6});
  expect_vec_near(path.points[4], kE1End);
  EXPECT_EQ(lane_sequence(path), (std::vector<std::string>{"E0_0", ":J_0_0", "E1_0"}));
  EXPECT_NEAR(path.length(), 200.0, 1e-9);  // 100 + 10 + 50 + 40
  ASSERT_EQ(path.lane_ends.size(), 3u);
  EXPECT_EQ(path.lane_ends[0].first, "E0_0");
  EXPECT_NEAR(path.lane_ends[0].second, 100.0, 1e-9);
  EXPECT_EQ(path.lane_ends[1].first, ":J_0_0");
  EXPECT_NEAR(path.lane_ends[1].second, 110.0, 1e-9);
  EXPECT_EQ(path.lane_ends[2].first, "E1_0");
  EXPECT_NEAR(path.lane_ends[2].second, 200.0, 1e-9);
}

TEST(BuildRoutePath, StartsOnTheRouteEdgeTheEgoIsOn) {
  const RoadMap map = two_edge_map();
  // Halfway along E1's first segment: the path starts at E1_0, not at the route's first edge.
  const RoutePath path = build_route_path(map, kRoute, Pose{135.0, -1.5, 0.0});
  expect_arc_matches_spacing(path);
  EXPECT_EQ(lane_sequence(path), (std::vector<std::string>{"E1_0"}));
  expect_vec_near(path.points.front(), {110.0, -1.6});
  EXPECT_NEAR(path.length(), 90.0, 1e-9);
}

TEST(BuildRoutePath, PrefersTheLaneThatFacesTheEgosWay) {
  const RoadMap map = two_edge_map();
  const std::vector<std::string> route = {"E0", "E0r"};
  // (50, 2.9) is 1.3 m from E0_1 (eastbound) and 1.9 m from E0r_0 (westbound).
  const RoutePath east = build_route_path(map, route, Pose{50.0, 2.9, 0.0});
  ASSERT_GE(east.points.size(), 2u);
  EXPECT_EQ(east.lane_of_point.front(), "E0_1");
  EXPECT_GT((east.points[1] - east.points[0]).x(), 0.0);

  const RoutePath west = build_route_path(map, route, Pose{50.0, 2.9, M_PI});
  ASSERT_GE(west.points.size(), 2u);
  EXPECT_EQ(west.lane_of_point.front(), "E0r_0");
  EXPECT_EQ(lane_sequence(west), (std::vector<std::string>{"E0r_0"}));
  expect_vec_near(west.points.front(), {100.0, 4.8});
  EXPECT_LT((west.points[1] - west.points[0]).x(), 0.0);  // the path runs west, the ego's way
}

TEST(BuildRoutePath, MovesOverToASiblingLaneThatConnects) {
  const RoadMap map = two_edge_map();
  // On E0's left lane, which has no connection to E1.
  const RoutePath path = build_route_path(map, kRoute, Pose{5.0, 1.4, 0.0});
  expect_arc_matches_spacing(path);
  expect_vec_near(path.points.front(), {0.0, 1.6});
  EXPECT_EQ(lane_sequence(path), (std::vector<std::string>{"E0_1", "E0_0", ":J_0_0", "E1_0"}));
  expect_vec_near(path.points.back(), kE1End);
  // The path leaves E0_1 before its end, so E0_1's end (and its stop line) is not on it; the
  // end of E0_0, where it joins, is.
  ASSERT_EQ(path.lane_ends.size(), 3u);
  EXPECT_EQ(path.lane_ends[0].first, "E0_0");
  EXPECT_EQ(path.lane_ends[1].first, ":J_0_0");
  EXPECT_EQ(path.lane_ends[2].first, "E1_0");
  EXPECT_NEAR(path.lane_ends[0].second, std::hypot(30.0, 3.2) + 70.0, 1e-9);  // 30 m merge
  for (std::size_t i = 1; i < path.lane_ends.size(); ++i)
    EXPECT_GT(path.lane_ends[i].second, path.lane_ends[i - 1].second);
  // The path ends where the right lane's path ends, at most a lane change longer.
  EXPECT_GE(path.length(), 200.0 - 1e-9);
  EXPECT_LE(path.length(), 200.0 + 3.2 + 1e-9);
}

// The move to the sibling lane is a lane change along the road, not a sideways step at the lane's
// end (which once was a 3.2 m segment at 90° to the road, that no planner accepts): every turn
// between consecutive segments stays well below 45° (the only real bend here is 30°).
TEST(BuildRoutePath, MoveToASiblingLaneAdvancesAlongTheRoad) {
  const RoadMap map = two_edge_map();
  const RoutePath path = build_route_path(map, kRoute, Pose{5.0, 1.4, 0.0});
  ASSERT_GE(path.points.size(), 3u);
  for (std::size_t i = 2; i < path.points.size(); ++i) {
    const Vec2 a = (path.points[i - 1] - path.points[i - 2]).normalized();
    const Vec2 b = (path.points[i] - path.points[i - 1]).normalized();
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    EXPECT_LT(std::abs(turn), M_PI / 4) << "turn of " << turn * 180.0 / M_PI << "° at point "
                                        << i - 1 << " (" << path.points[i - 1].transpose() << ")";
  }
}

TEST(BuildRoutePath, RouteNotOnTheMapGivesAnEmptyPath) {
  const RoadMap map = two_edge_map();
  EXPECT_TRUE(build_route_path(map, {}, Pose{5.0, -1.6, 0.0}).points.empty());
  EXPECT_TRUE(build_route_path(map, {"nowhere"}, Pose{5.0, -1.6, 0.0}).points.empty());
  // A non-drivable edge is no route either.
  EXPECT_TRUE(build_route_path(map, {"W"}, Pose{5.0, -4.5, 0.0}).points.empty());
}

TEST(RoutePathPointAt, InterpolatesAndExtendsPastTheEnd) {
  const RoadMap map = two_edge_map();
  const RoutePath path = build_route_path(map, kRoute, Pose{5.0, -1.4, 0.0});
  ASSERT_EQ(path.points.size(), 5u);
  expect_vec_near(path.point_at(50.0), {50.0, -1.6});
  expect_vec_near(path.point_at(105.0), {105.0, -1.6});
  // Halfway along the bent last segment.
  const Vec2 bend_dir(std::cos(M_PI / 6), std::sin(M_PI / 6));
  expect_vec_near(path.point_at(180.0), Vec2(160.0, -1.6) + 20.0 * bend_dir);
  // Clamped before the start.
  expect_vec_near(path.point_at(-3.0), {0.0, -1.6});
  // Past the end: straight on along the last segment, so that a plan never folds back.
  expect_vec_near(path.point_at(200.0), kE1End);
  expect_vec_near(path.point_at(210.0), kE1End + 10.0 * bend_dir);
}

TEST(RoutePathProject, ReturnsArcAndSignedLateralOffset) {
  const RoadMap map = two_edge_map();
  const RoutePath path = build_route_path(map, kRoute, Pose{5.0, -1.4, 0.0});
  ASSERT_EQ(path.points.size(), 5u);
  auto [s, lat] = path.project({50.0, 0.0});  // 1.6 m left of E0_0
  EXPECT_NEAR(s, 50.0, 1e-9);
  EXPECT_NEAR(lat, 1.6, 1e-9);
  std::tie(s, lat) = path.project({50.0, -3.0});  // 1.4 m right
  EXPECT_NEAR(s, 50.0, 1e-9);
  EXPECT_NEAR(lat, -1.4, 1e-9);
  // On the bent segment, 2 m to its left and to its right.
  const Vec2 dir(std::cos(M_PI / 6), std::sin(M_PI / 6)), left(-dir.y(), dir.x());
  const Vec2 on = Vec2(160.0, -1.6) + 20.0 * dir;
  std::tie(s, lat) = path.project(on + 2.0 * left);
  EXPECT_NEAR(s, 180.0, 1e-9);
  EXPECT_NEAR(lat, 2.0, 1e-9);
  std::tie(s, lat) = path.project(on - 2.0 * left);
  EXPECT_NEAR(s, 180.0, 1e-9);
  EXPECT_NEAR(lat, -2.0, 1e-9);
  // The arc window: with s_min = 120 only the segments from arc 110 on count, so a point at
  // x = 50 projects onto the start of the segment [110, 160].
  std::tie(s, lat) = path.project({50.0, -1.6}, 120.0);
  EXPECT_NEAR(s, 110.0, 1e-9);
  EXPECT_NEAR(std::abs(lat), 60.0, 1e-9);
  // And with s_max = 60 the far end of the path is out of reach.
  std::tie(s, lat) = path.project(on, -1e300, 60.0);
  EXPECT_LE(s, 110.0 + 1e-9);
}

TEST(RoutePathSpeedLimit, IsTheLaneLimitWithinALanesOwnSegments) {
  const RoadMap map = two_edge_map();
  const RoutePath path = build_route_path(map, kRoute, Pose{5.0, -1.4, 0.0});
  ASSERT_EQ(path.points.size(), 5u);
  EXPECT_DOUBLE_EQ(path.speed_limit_at(0.0), kE0Limit);
  EXPECT_DOUBLE_EQ(path.speed_limit_at(50.0), kE0Limit);
  EXPECT_DOUBLE_EQ(path.speed_limit_at(180.0), kE1Limit);  // E1_0's second segment
  EXPECT_DOUBLE_EQ(path.speed_limit_at(250.0), kE1Limit);  // past the end: the last lane's
  EXPECT_DOUBLE_EQ(RoutePath{}.speed_limit_at(10.0), 13.89);
}

// Each segment has the limit of the lane it belongs to, also where a lane's first point is
// dropped as the previous lane's end (which once gave the junction E0's limit and E1_0's first
// segment the junction's): 8 at s = 105 and 20 at s = 130.
TEST(RoutePathSpeedLimit, FollowsTheLaneOfEachSegment) {
  const RoadMap map = two_edge_map();
  const RoutePath path = build_route_path(map, kRoute, Pose{5.0, -1.4, 0.0});
  EXPECT_DOUBLE_EQ(path.speed_limit_at(50.0), kE0Limit);
  EXPECT_DOUBLE_EQ(path.speed_limit_at(105.0), kJunctionLimit);  // on :J_0_0
  EXPECT_DOUBLE_EQ(path.speed_limit_at(130.0), kE1Limit);        // on E1_0's first segment
  EXPECT_DOUBLE_EQ(path.speed_limit_at(180.0), kE1Limit);
}

TEST(RouteFromPositions, MapsADrivenPathToItsEdges) {
  const RoadMap map = two_edge_map();
  const std::vector<Vec2> driven = {
      {10.0, -1.6},  {20.0, -1.5},  // E0, right lane
      {50.0, 30.0},                 // 25 m from any lane: skipped
      {60.0, 1.6},                  // E0, left lane: the same edge, no repeat
      {30.0, -4.5},                 // on the sidewalk, 2.9 m from E0_0: skipped, not "W"
      {105.0, -1.6},                // inside the junction, 5 m from E0 and E1: skipped
      {130.0, -1.6}, {150.0, -1.7}, {185.0, 14.0},  // E1
  };
  EXPECT_EQ(route_from_positions(map, driven), (std::vector<std::string>{"E0", "E1"}));
}

TEST(RouteFromPositions, RemovesOnlyConsecutiveRepeats) {
  const RoadMap map = two_edge_map();
  EXPECT_EQ(route_from_positions(map, {{10.0, -1.6}, {130.0, -1.6}, {50.0, 4.8}, {40.0, 4.8}}),
            (std::vector<std::string>{"E0", "E1", "E0r"}));
  EXPECT_EQ(route_from_positions(map, {{10.0, -1.6}, {130.0, -1.6}, {20.0, -1.6}}),
            (std::vector<std::string>{"E0", "E1", "E0"}));
  EXPECT_TRUE(route_from_positions(map, {}).empty());
  EXPECT_TRUE(route_from_positions(map, {{500.0, 500.0}}).empty());
}

// The path of the map above from E0_0's start: E0 (13.89 m/s) to s = 100, the junction
// (8 m/s) to 110, E1 (20 m/s) on.
// A junction with three ways on from N0 (heading +x): left (L), straight (S) and right (R),
// through internal lanes; S continues into S2, which ends.
RoadMap three_way_map() {
  RoadMap map;
  map.lanes.push_back(make_lane("N0_0", "N0", {{0.0, 0.0}, {100.0, 0.0}}, kE0Limit, {":J_0_0", ":J_1_0", ":J_2_0"}));
  map.lanes.push_back(make_lane(":J_0_0", ":J", {{100.0, 0.0}, {105.0, 5.0}}, kJunctionLimit, {"L_0"}));
  map.lanes.push_back(make_lane(":J_1_0", ":J", {{100.0, 0.0}, {110.0, 0.0}}, kJunctionLimit, {"S_0"}));
  map.lanes.push_back(make_lane(":J_2_0", ":J", {{100.0, 0.0}, {105.0, -5.0}}, kJunctionLimit, {"R_0"}));
  map.lanes.push_back(make_lane("L_0", "L", {{105.0, 5.0}, {105.0, 100.0}}, kE0Limit));
  map.lanes.push_back(make_lane("S_0", "S", {{110.0, 0.0}, {160.0, 1.0}}, kE0Limit, {"S2_0"}));
  map.lanes.push_back(make_lane("S2_0", "S2", {{160.0, 1.0}, {260.0, 3.0}}, kE0Limit));
  map.lanes.push_back(make_lane("R_0", "R", {{105.0, -5.0}, {105.0, -100.0}}, kE0Limit));
  map.finalize();
  return map;
}

TEST(ExtendRouteStraight, TakesTheStraightestWayOnUntilFarEnoughOrTheEnd) {
  const RoadMap map = three_way_map();
  EXPECT_EQ(extend_route_straight(map, {"N0"}, 30.0), (std::vector<std::string>{"N0", "S"}));
  EXPECT_EQ(extend_route_straight(map, {"N0"}, 60.0), (std::vector<std::string>{"N0", "S", "S2"}));
  EXPECT_EQ(extend_route_straight(map, {"N0"}, 1000.0), (std::vector<std::string>{"N0", "S", "S2"}))
      << "S2 is a dead end";
  EXPECT_EQ(extend_route_straight(map, {"N0"}, 0.0), (std::vector<std::string>{"N0"}));
  EXPECT_EQ(extend_route_straight(map, {"L"}, 100.0), (std::vector<std::string>{"L"})) << "nothing follows L";
  EXPECT_TRUE(extend_route_straight(map, {}, 100.0).empty());
  EXPECT_EQ(extend_route_straight(map, {"nope"}, 100.0), (std::vector<std::string>{"nope"}));
}

TEST(SpeedLimitAhead, BrakesForALowerLimitAheadAtTheGivenDecel) {
  const RoutePath path = build_route_path(two_edge_map(), {"E0", "E1"}, Pose{0.0, -1.6, 0.0});
  const double decel = 2.0;
  EXPECT_DOUBLE_EQ(path.speed_limit_ahead(0.0, decel), kE0Limit) << "100 m is far enough to brake to 8";
  for (double d : {5.0, 10.0, 20.0}) {
    const double want = std::min(kE0Limit, std::sqrt(kJunctionLimit * kJunctionLimit + 2.0 * decel * d));
    EXPECT_NEAR(path.speed_limit_ahead(100.0 - d, decel), want, 1e-9) << d << " m before the junction";
  }
  EXPECT_DOUBLE_EQ(path.speed_limit_ahead(105.0, decel), kJunctionLimit) << "in the junction";
  EXPECT_DOUBLE_EQ(path.speed_limit_ahead(120.0, decel), kE1Limit) << "a higher limit ahead does not count";
}

TEST(CurveSpeedLimits, AreTheSpeedOfTheLateralAccelerationInABendAndNoneOnStraights) {
  // 20 m straight, a quarter circle of radius 10 m in 1 m steps, 20 m straight.
  RoutePath path;
  auto add = [&](const Vec2& p) {
    path.arc.push_back(path.points.empty() ? 0.0 : path.arc.back() + (p - path.points.back()).norm());
    path.points.push_back(p);
  };
  for (int i = 0; i <= 20; ++i) add(Vec2(i, 0.0));
  for (int k = 1; k <= 15; ++k) {
    const double a = -M_PI / 2 + k * (M_PI / 2) / 15;
    add(Vec2(20.0 + 10.0 * std::cos(a), 10.0 + 10.0 * std::sin(a)));
  }
  for (int i = 1; i <= 20; ++i) add(Vec2(30.0, 10.0 + i));
  const std::vector<double> v = curve_speed_limits(path, 4.0);
  ASSERT_EQ(v.size(), path.points.size());
  EXPECT_TRUE(std::isinf(v[5]));             // straight
  EXPECT_TRUE(std::isinf(v.back()));         // straight, and the end of the path
  EXPECT_NEAR(v[28], std::sqrt(40.0), 0.1);  // the middle of the bend: sqrt(a R)
  // What is ahead is met braking at 2 m/s^2: from 10 m along, the bend's middle is reached at
  // sqrt(40) by braking from at most sqrt(40 + 2 * 2 * d).
  const double ahead = limit_ahead(path, v, 10.0, 2.0);
  EXPECT_LE(ahead, std::sqrt(40.0 + 4.0 * (path.arc[28] - 10.0)) + 1e-9);
  EXPECT_GT(ahead, std::sqrt(40.0) + 1.0);
  EXPECT_TRUE(std::isinf(limit_ahead(path, v, path.length(), 2.0)));
}

TEST(SmoothCorners, RoundsEveryCornerAndKeepsTheEndsLanesAndLaneEnds) {
  const RoadMap map = two_edge_map();
  const RoutePath path = build_route_path(map, {"E0", "E1"}, Pose{0.0, -1.6, 0.0});
  const RoutePath smooth = smooth_corners(path);
  ASSERT_GT(smooth.points.size(), path.points.size());
  EXPECT_EQ(smooth.points.front(), path.points.front());
  EXPECT_EQ(smooth.points.back(), path.points.back());
  ASSERT_EQ(smooth.arc.size(), smooth.points.size());
  ASSERT_EQ(smooth.lane_of_point.size(), smooth.points.size());
  ASSERT_EQ(smooth.limits.size(), smooth.points.size());
  // The 30 degree bend at (160, -1.6) becomes four turns (each pass splits every corner in
  // two), each well under half of it, that stay near the original.
  double sharpest = 0.0;
  for (std::size_t i = 1; i + 1 < smooth.points.size(); ++i) {
    const Vec2 a = smooth.points[i] - smooth.points[i - 1], b = smooth.points[i + 1] - smooth.points[i];
    sharpest = std::max(sharpest, std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b))));
  }
  EXPECT_LT(sharpest, M_PI / 6 / 2);
  EXPECT_GT(sharpest, 0.0);
  int turns = 0;
  for (std::size_t i = 1; i + 1 < smooth.points.size(); ++i) {
    const Vec2 a = smooth.points[i] - smooth.points[i - 1], b = smooth.points[i + 1] - smooth.points[i];
    turns += std::abs(a.x() * b.y() - a.y() * b.x()) > 1e-9 * a.norm() * b.norm();
  }
  EXPECT_EQ(turns, 4);
  for (const Vec2& p : smooth.points) EXPECT_LT(std::abs(path.project(p).second), 0.5);
  // Where the bend was rounded, the smooth path runs inside it (shorter), by centimetres.
  EXPECT_LT(smooth.length(), path.length());
  EXPECT_GT(smooth.length(), path.length() - 0.5);
  // Lanes and limits follow the points: a point on E1 has E1's limit.
  for (std::size_t i = 0; i < smooth.points.size(); ++i)
    if (smooth.lane_of_point[i] == "E1_0") {
      EXPECT_DOUBLE_EQ(smooth.limits[i], kE1Limit);
    }
  ASSERT_EQ(smooth.lane_ends.size(), path.lane_ends.size());
  for (std::size_t i = 0; i < path.lane_ends.size(); ++i) {
    EXPECT_EQ(smooth.lane_ends[i].first, path.lane_ends[i].first);
    EXPECT_NEAR(smooth.lane_ends[i].second, path.lane_ends[i].second, 0.5);
  }
  // A straight path has no corner to cut.
  const RoutePath straight = build_route_path(map, {"E0"}, Pose{0.0, -1.6, 0.0});
  EXPECT_EQ(smooth_corners(straight).length(), straight.length());
}

}  // namespace
}  // namespace bevsim
