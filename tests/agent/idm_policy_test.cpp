// Tests of the IDM policy (agent/idm_policy.hpp) on a hand-built straight road running north:
//
//   A_0 (100, 0) -> (100, 200) | stop line | :J_0_0 (100, 200) -> (100, 210) | B_0 -> (100, 500)
//
// one lane per edge, speed limit 10 m/s everywhere, route {A, B}. The ego faces north (yaw π/2),
// so a waypoint straight ahead in the ego frame is (+x, 0) while it is (0, +y) in the world:
// a policy that forgot the ego frame fails every test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "agent/idm_policy.hpp"
#include "sim/world/error.hpp"
#include "sim/world/policy.hpp"
#include "sim/world/world.hpp"
#include "tests/support/policy_scene.hpp"

namespace bevsim::agent {
namespace {

constexpr double kLimit = 10.0;       // m/s on every lane
constexpr double kRoadX = 100.0;      // m, the road's world x
constexpr double kStopLineY = 200.0;  // m, the end of A_0
constexpr double kEgoLength = 5.0;    // m

Lane straight_lane(const std::string& id, const std::string& edge, double y0, double y1,
                   std::vector<std::string> successors) {
  Lane lane;
  lane.id = id;
  lane.edge_id = edge;
  lane.centreline = {{kRoadX, y0}, {kRoadX, y1}};
  lane.max_speed = kLimit;
  lane.successors = std::move(successors);
  lane.internal = id[0] == ':';
  return lane;
}

RoadMap straight_road() {
  RoadMap map;
  map.lanes.push_back(straight_lane("A_0", "A", 0.0, kStopLineY, {":J_0_0"}));
  map.lanes.push_back(straight_lane(":J_0_0", ":J", kStopLineY, 210.0, {"B_0"}));
  map.lanes.push_back(straight_lane("B_0", "B", 210.0, 500.0, {}));
  StopLine line;
  line.lane_id = "A_0";
  line.left = {kRoadX - 1.6, kStopLineY};
  line.right = {kRoadX + 1.6, kStopLineY};
  line.signalized = true;
  map.stop_lines.push_back(line);
  map.finalize();
  return map;
}

Actor ego_at(double y, double speed) {
  Actor ego;
  ego.id = "ego";
  ego.pose = {kRoadX, y, M_PI / 2};
  ego.length = kEgoLength;
  ego.speed = speed;
  return ego;
}

// A world to decide in: the map, the route, and a one-frame history.
struct Scene : test::PolicyScene {
  explicit Scene(const Actor& ego) {
    map = straight_road();
    route = {"A", "B"};
    Frame f;
    f.ego = ego;
    history.push_back(f);
  }
  Frame& now() { return history.back(); }
};

Decision decide_once(Scene& scene, IdmParams params = {}) {
  IdmPolicy policy(params);
  policy.begin_run(scene.map);
  Decision d = policy.decide(scene.input());
  check_decision(d);  // the boundary check the runner applies: 40 finite waypoints
  return d;
}

// Speeds implied by the waypoints: |w_k − w_{k−1}| / dt, with w_{−1} the ego (the origin).
std::vector<double> implied_speeds(const Decision& d) {
  std::vector<double> v;
  Vec2 prev(0.0, 0.0);
  for (const Vec2& w : d.waypoints_ego) {
    v.push_back((w - prev).norm() / kDecisionDt);
    prev = w;
  }
  return v;
}

void expect_well_formed(const Decision& d) {
  ASSERT_TRUE(d.valid) << d.error;
  ASSERT_EQ(d.waypoints_ego.size(), static_cast<std::size_t>(kDecisionSteps));
  for (const Vec2& w : d.waypoints_ego) {
    ASSERT_TRUE(std::isfinite(w.x()) && std::isfinite(w.y()));
    // Straight ahead in the ego frame: the road is the ego's +x axis.
    EXPECT_NEAR(w.y(), 0.0, 1e-9);
    EXPECT_GE(w.x(), -1e-9);
  }
}

// Drives the ego along its own decisions for `ticks` ticks: each tick it moves to the first
// waypoint and faces the way it moved, and its speed follows the IDM's trapezoidal step
// (ds = (v + v') / 2 · dt).
// Returns the ego's final state.
Actor closed_loop(Scene& scene, int ticks, IdmParams params = {},
                  const std::function<void(const Actor&)>& each = {}) {
  IdmPolicy policy(params);
  policy.begin_run(scene.map);
  for (int k = 0; k < ticks; ++k) {
    Decision d = policy.decide(scene.input(k));
    check_decision(d);
    EXPECT_TRUE(d.valid) << "tick " << k << ": " << d.error;
    if (!d.valid) break;
    Actor& ego = scene.now().ego;
    const double ds = d.waypoints_ego[0].norm();
    const Vec2 p = world_from_body(ego.pose, d.waypoints_ego[0]);
    if (ds > 1e-6) ego.pose.yaw = std::atan2(p.y() - ego.pose.y, p.x() - ego.pose.x);  // it faces where it went
    ego.pose.x = p.x();
    ego.pose.y = p.y();
    ego.speed = std::max(0.0, 2.0 * ds / kDecisionDt - ego.speed);
    scene.now().t += kDecisionDt;
    if (each) each(ego);
  }
  return scene.now().ego;
}

double front_y(const Actor& ego) { return ego.pose.y + 0.5 * ego.length; }

// ---- free road ----

TEST(IdmPolicy, FreeRoadFromRestAcceleratesWithinTheLimit) {
  Scene scene(ego_at(20.0, 0.0));
  const Decision d = decide_once(scene);
  expect_well_formed(d);
  const std::vector<double> v = implied_speeds(d);
  EXPECT_GT(v.front(), 0.0);
  for (std::size_t k = 1; k < v.size(); ++k) EXPECT_GT(v[k], v[k - 1]) << "waypoint " << k;
  // a_max = 1.5 m/s² from rest: about 6 m/s after 4 s (less, as the IDM tapers off).
  EXPECT_GT(v.back(), 4.0);
  EXPECT_LE(v.back(), 1.5 * kDecisionHorizon + 1e-9);
}

TEST(IdmPolicy, FreeRoadNeverExceedsTheSpeedLimit) {
  for (double v_start : {0.0, 8.0, 9.9, kLimit}) {
    Scene scene(ego_at(20.0, v_start));
    const Decision d = decide_once(scene);
    expect_well_formed(d);
    for (double v : implied_speeds(d)) EXPECT_LE(v, kLimit + 0.05) << "from " << v_start << " m/s";
  }
  // Over a long closed loop, too: the ego settles at the limit, never above it.
  Scene scene(ego_at(0.0, 0.0));
  double v_max = 0.0;
  const Actor end =
      closed_loop(scene, 150, {}, [&](const Actor& ego) { v_max = std::max(v_max, ego.speed); });
  EXPECT_LE(v_max, kLimit + 0.05);
  EXPECT_GT(end.speed, kLimit - 0.5);
}

TEST(IdmPolicy, AboveTheLimitItSlowsDown) {
  Scene scene(ego_at(20.0, 14.0));
  const Decision d = decide_once(scene);
  expect_well_formed(d);
  const std::vector<double> v = implied_speeds(d);
  for (std::size_t k = 1; k < v.size(); ++k) EXPECT_LT(v[k], v[k - 1] + 1e-9);
  EXPECT_LT(v.back(), 12.0);
}

TEST(IdmPolicy, DesiredSpeedOverridesTheLaneLimit) {
  IdmParams params;
  params.desired_speed_mps = 5.0;
  Scene scene(ego_at(20.0, 8.0));
  const Decision d = decide_once(scene, params);
  expect_well_formed(d);
  EXPECT_LT(implied_speeds(d).back(), 7.0);  // heading for 5 m/s; at the lane's 10 it would hold 8
}

// ---- curves, joins and the end of the route ----

// One lane, T_0: north from (100, 0) to (100, 100), a right turn of radius 10 m (centre
// (110, 100)) drawn with 16 points, then east to (300, 110). Limit 20 m/s.
RoadMap curved_road() {
  RoadMap map;
  Lane lane;
  lane.id = "T_0";
  lane.edge_id = "T";
  lane.max_speed = 20.0;
  lane.centreline = {{kRoadX, 0.0}};
  for (int k = 0; k <= 16; ++k) {
    const double angle = M_PI - k * (M_PI / 2) / 16;
    lane.centreline.push_back({110.0 + 10.0 * std::cos(angle), 100.0 + 10.0 * std::sin(angle)});
  }
  lane.centreline.push_back({300.0, 110.0});
  map.lanes.push_back(lane);
  map.finalize();
  return map;
}

TEST(IdmPolicy, TakesACurveAtItsLateralAccelerationAndNoFaster) {
  // The lane's limit is 20 m/s, but a 10 m radius at max_lat_accel_mps2 = 4 is sqrt(40) = 6.3
  // m/s: the ego slows before the turn and takes it at that speed at most. Without the curve
  // cap (a lateral acceleration of 100), it enters the turn at speed.
  for (double lat_accel : {4.0, 100.0}) {
    Scene scene(ego_at(40.0, 13.0));
    scene.map = curved_road();
    scene.route = {"T"};
    IdmParams params;
    params.max_lat_accel_mps2 = lat_accel;
    double in_turn = 0.0;
    closed_loop(scene, 150, params, [&](const Actor& ego) {
      // The middle of the turn: the curvature is measured over 3 m each way, so it ramps up
      // over the turn's first metres.
      if (ego.pose.y > 102.0 && ego.pose.x > 102.0 && ego.pose.x < 108.0) in_turn = std::max(in_turn, ego.speed);
    });
    ASSERT_GT(in_turn, 0.0) << "the ego never reached the turn";
    if (lat_accel == 4.0)
      EXPECT_LE(in_turn, std::sqrt(4.0 * 10.0) + 0.3);
    else
      EXPECT_GT(in_turn, 10.0);
  }
}

TEST(IdmPolicy, AnEgoBesideItsPathJoinsItFromWhereItIs) {
  // 1.5 m beside the lane (to its right, so the lane is on the ego's left): the first waypoint
  // is next to the ego, not on the lane, and the waypoints move over to the lane smoothly.
  Actor ego = ego_at(20.0, 8.0);
  ego.pose.x = kRoadX + 1.5;
  Scene scene(ego);
  const Decision d = decide_once(scene);
  ASSERT_TRUE(d.valid) << d.error;
  EXPECT_LT(std::abs(d.waypoints_ego.front().y()), 0.05);
  EXPECT_NEAR(d.waypoints_ego.back().y(), 1.5, 1e-6);
  for (std::size_t k = 1; k < d.waypoints_ego.size(); ++k)
    EXPECT_GE(d.waypoints_ego[k].y(), d.waypoints_ego[k - 1].y() - 1e-12) << "waypoint " << k;
}

TEST(IdmPolicy, AnEgoStoppedAskewLeavesAlongItsHeading) {
  // Stopped on the lane but turned 1 rad to the left of it (after a braking fallback in a turn):
  // the waypoints leave along the ego's heading, which is the only way a car can start, and end
  // on the lane. Without the heading part of the join they would start along the lane, 1 rad
  // sideways to the car.
  Actor ego = ego_at(20.0, 0.0);
  ego.pose.yaw = M_PI / 2 + 1.0;
  Scene scene(ego);
  const Decision d = decide_once(scene);
  ASSERT_TRUE(d.valid) << d.error;
  const Vec2 first = d.waypoints_ego.front();
  EXPECT_LT(std::abs(std::atan2(first.y(), first.x())), 0.05);
  EXPECT_NEAR(world_from_body(ego.pose, d.waypoints_ego.back()).x(), kRoadX, 0.05);  // about on the lane
}

TEST(IdmPolicy, StopsAtTheEndOfItsRoute) {
  // B_0 ends at y = 500, and so does the route: the ego stops with its front there instead of
  // driving on past the last lane.
  Scene scene(ego_at(430.0, kLimit));
  const Actor end = closed_loop(scene, 300);
  EXPECT_LT(end.speed, 0.05);
  EXPECT_LE(front_y(end), 500.0 + 0.05);
  EXPECT_GT(front_y(end), 500.0 - 1.0);
}

// ---- leaders ----

TEST(IdmPolicy, StopsBehindAStoppedLeaderWithTheMinGap) {
  const IdmParams params;
  Scene scene(ego_at(20.0, 5.0));
  Actor leader;
  leader.id = "lead";
  leader.pose = {kRoadX, 45.0, M_PI / 2};
  leader.length = 5.0;
  scene.now().actors.push_back(leader);
  const double leader_rear = 45.0 - 0.5 * leader.length;

  // One decision: no waypoint puts the ego's front past the leader's rear minus the min gap.
  const Decision d = decide_once(scene, params);
  expect_well_formed(d);
  const double limit_x = leader_rear - params.min_gap_m - 20.0 - 0.5 * kEgoLength;  // ego frame
  for (const Vec2& w : d.waypoints_ego) EXPECT_LE(w.x(), limit_x + 0.05);
  // Without the leader the same ego goes well past that point.
  Scene free_scene(ego_at(20.0, 5.0));
  EXPECT_GT(decide_once(free_scene, params).waypoints_ego.back().x(), limit_x + 10.0);

  // Driven on its own decisions, it comes to rest just behind that point and never passes it.
  double max_front = -1e9;
  const Actor end = closed_loop(
      scene, 300, params, [&](const Actor& ego) { max_front = std::max(max_front, front_y(ego)); });
  EXPECT_LT(end.speed, 0.05);
  EXPECT_LE(max_front, leader_rear - params.min_gap_m + 0.05);
  EXPECT_GE(front_y(end), leader_rear - params.min_gap_m - 1.0);
}

TEST(IdmPolicy, AMovingLeaderIsFollowedNotStoppedFor) {
  // The leader drives at the ego's 8 m/s, 22.5 m ahead bumper to bumper: more than the IDM's
  // desired gap s* = 2.5 + 8 · 1.5 = 14.5 m, so the ego keeps its speed. Were the leader taken
  // as standing (closing speed 8 m/s, s* = 33 m), it would brake.
  Scene scene(ego_at(20.0, 8.0));
  Actor leader;
  leader.id = "lead";
  leader.pose = {kRoadX, 50.0, M_PI / 2};
  leader.speed = 8.0;
  scene.now().actors.push_back(leader);
  const Decision d = decide_once(scene);
  expect_well_formed(d);
  for (double v : implied_speeds(d)) EXPECT_GT(v, 7.9);
  // And it does not run into it: the leader's rear is at y = 47.5 + 8 t.
  for (int k = 0; k < kDecisionSteps; ++k)
    EXPECT_LT(20.0 + d.waypoints_ego[k].x() + 0.5 * kEgoLength,
              47.5 + 8.0 * kDecisionDt * (k + 1) - 2.5);
}

TEST(IdmPolicy, IgnoresAnActorBesideTheRoadAndOneBehind) {
  Scene free_scene(ego_at(20.0, 8.0));
  const Decision free = decide_once(free_scene);
  Scene scene(ego_at(20.0, 8.0));
  Actor parked;  // 4 m to the right of the centreline, standing still, parallel to the road
  parked.id = "parked";
  parked.pose = {kRoadX + 4.0, 35.0, M_PI / 2};
  scene.now().actors.push_back(parked);
  Actor behind;
  behind.id = "behind";
  behind.pose = {kRoadX, 8.0, M_PI / 2};
  scene.now().actors.push_back(behind);
  const Decision d = decide_once(scene);
  expect_well_formed(d);
  for (int k = 0; k < kDecisionSteps; ++k)
    EXPECT_NEAR(d.waypoints_ego[k].x(), free.waypoints_ego[k].x(), 1e-12);
}

// ---- signals ----

Scene scene_before_the_line(double y, double speed, SignalColor color,
                            const std::string& lane = "A_0") {
  Scene scene(ego_at(y, speed));
  scene.now().signals.push_back({lane, color});
  return scene;
}

TEST(IdmPolicy, StopsBeforeARedLine) {
  Scene scene = scene_before_the_line(150.0, 8.0, SignalColor::red);
  const Decision d = decide_once(scene);
  expect_well_formed(d);
  for (const Vec2& w : d.waypoints_ego)
    EXPECT_LE(150.0 + w.x() + 0.5 * kEgoLength, kStopLineY + 1e-9);
  double max_front = -1e9;
  const Actor end = closed_loop(
      scene, 300, {}, [&](const Actor& ego) { max_front = std::max(max_front, front_y(ego)); });
  EXPECT_LT(end.speed, 0.05);
  EXPECT_LE(max_front, kStopLineY + 0.05);
  EXPECT_GE(front_y(end), kStopLineY - 1.5);  // at the line, not somewhere before it
}

TEST(IdmPolicy, DrivesThroughAGreenLine) {
  Scene scene = scene_before_the_line(150.0, 8.0, SignalColor::green);
  const Decision d = decide_once(scene);
  expect_well_formed(d);
  const std::vector<double> v = implied_speeds(d);
  EXPECT_GT(v.back(), 8.0);  // no braking at all
  const Actor end = closed_loop(scene, 100);
  EXPECT_GT(front_y(end), kStopLineY + 30.0);
}

TEST(IdmPolicy, ARedOnALaneOffThePathDoesNotStopIt) {
  Scene free_scene(ego_at(150.0, 8.0));
  const Decision free = decide_once(free_scene);
  Scene scene = scene_before_the_line(150.0, 8.0, SignalColor::red, "C_0");
  const Decision d = decide_once(scene);
  expect_well_formed(d);
  for (int k = 0; k < kDecisionSteps; ++k)
    EXPECT_NEAR(d.waypoints_ego[k].x(), free.waypoints_ego[k].x(), 1e-12);
}

TEST(IdmPolicy, YellowStopsWhenItCanAndClearsWhenItCannot) {
  // 47.5 m from the line at 8 m/s: stopping comfortably takes 16 m, so it stops.
  Scene far = scene_before_the_line(150.0, 8.0, SignalColor::yellow);
  const Decision d_far = decide_once(far);
  expect_well_formed(d_far);
  for (const Vec2& w : d_far.waypoints_ego)
    EXPECT_LE(150.0 + w.x() + 0.5 * kEgoLength, kStopLineY + 1e-9);
  EXPECT_LT(implied_speeds(d_far).back(), 8.0);
  // 2.5 m from the line at 10 m/s (25 m to stop): it goes on through.
  Scene close = scene_before_the_line(195.0, 10.0, SignalColor::yellow);
  const Decision d_close = decide_once(close);
  expect_well_formed(d_close);
  EXPECT_GT(195.0 + d_close.waypoints_ego.back().x() + 0.5 * kEgoLength, kStopLineY + 30.0);
}

// ---- crossing actors ----

Actor pedestrian(double x, double y, double yaw, double speed) {
  Actor p;
  p.id = "ped";
  p.kind = ActorKind::pedestrian;
  p.pose = {x, y, yaw};
  p.length = 0.5;
  p.width = 0.5;
  p.speed = speed;
  return p;
}

TEST(IdmPolicy, APedestrianAboutToCrossIsAnObstacle) {
  const IdmParams params;
  Scene free_scene(ego_at(20.0, 8.0));
  const Decision free = decide_once(free_scene, params);
  // 6 m right of the road, 20 m ahead, walking west (towards the road) at 1.5 m/s: within 3 s
  // it is 1.5 m from the centreline, inside the path.
  Scene scene(ego_at(20.0, 8.0));
  scene.now().actors.push_back(pedestrian(kRoadX + 6.0, 40.0, M_PI, 1.5));
  const Decision d = decide_once(scene, params);
  expect_well_formed(d);
  // The obstacle is where it meets the path, less its half width and a metre: y = 38.75.
  const double obstacle_y = 40.0 - 0.25 - 1.0;
  for (const Vec2& w : d.waypoints_ego)
    EXPECT_LE(20.0 + w.x() + 0.5 * kEgoLength, obstacle_y - params.min_gap_m + 0.05);
  EXPECT_LT(d.waypoints_ego.back().x(), free.waypoints_ego.back().x() - 10.0);
}

TEST(IdmPolicy, APedestrianWalkingAwayOrTooSlowIsNoObstacle) {
  Scene free_scene(ego_at(20.0, 8.0));
  const Decision free = decide_once(free_scene);
  for (const Actor& ped : {pedestrian(kRoadX + 6.0, 40.0, 0.0, 1.5),   // walking away, east
                           pedestrian(kRoadX + 6.0, 40.0, M_PI, 1.0),  // reaches the path after 3 s
                           pedestrian(kRoadX + 6.0, 10.0, M_PI, 1.5)}) {  // crosses behind the ego
    Scene scene(ego_at(20.0, 8.0));
    scene.now().actors.push_back(ped);
    const Decision d = decide_once(scene);
    expect_well_formed(d);
    for (int k = 0; k < kDecisionSteps; ++k)
      EXPECT_NEAR(d.waypoints_ego[k].x(), free.waypoints_ego[k].x(), 1e-12)
          << "pedestrian at (" << ped.pose.x << ", " << ped.pose.y << ") yaw " << ped.pose.yaw;
  }
}

// ---- no route ----

TEST(IdmPolicy, NoRouteGivesAnInvalidDecisionWithAnError) {
  for (const std::vector<std::string>& route :
       {std::vector<std::string>{}, std::vector<std::string>{"not_an_edge"}}) {
    Scene scene(ego_at(20.0, 5.0));
    scene.route = route;
    IdmPolicy policy;
    const Decision d = policy.decide(scene.input());
    EXPECT_FALSE(d.valid);
    EXPECT_NE(d.error.find("no route"), std::string::npos) << d.error;
  }
}

// An ego far from its route (300 m east of the road) gets no decision: build_route_path takes
// the closest lane of the route however far it is, and following it would mean a first
// waypoint ~300 m away.
TEST(IdmPolicy, ARouteFarFromTheEgoGivesAnInvalidDecision) {
  Actor far = ego_at(20.0, 5.0);
  far.pose.x = kRoadX + 300.0;
  Scene scene(far);
  IdmPolicy policy;
  const Decision d = policy.decide(scene.input());
  EXPECT_FALSE(d.valid) << "first waypoint " << d.waypoints_ego.front().transpose();
  EXPECT_FALSE(d.error.empty());
}

// ---- parameters ----

TEST(IdmParams, DefaultsAreValid) {
  EXPECT_NO_THROW(IdmParams{}.validate());
  IdmParams lane_limit;
  lane_limit.desired_speed_mps = 0.0;  // 0 means "each lane's limit", not an error
  EXPECT_NO_THROW(lane_limit.validate());
}

TEST(IdmParams, ValidateRejectsBadFieldsNamingThem) {
  struct Field {
    const char* name;
    double IdmParams::*member;
  };
  const Field fields[] = {
      {"desired_speed_mps", &IdmParams::desired_speed_mps},
      {"max_accel_mps2", &IdmParams::max_accel_mps2},
      {"comfort_decel_mps2", &IdmParams::comfort_decel_mps2},
      {"time_headway_s", &IdmParams::time_headway_s},
      {"min_gap_m", &IdmParams::min_gap_m},
      {"exponent", &IdmParams::exponent},
      {"max_decel_mps2", &IdmParams::max_decel_mps2},
      {"lookahead_m", &IdmParams::lookahead_m},
      {"path_half_width_m", &IdmParams::path_half_width_m},
      {"crossing_horizon_s", &IdmParams::crossing_horizon_s},
      {"max_lat_accel_mps2", &IdmParams::max_lat_accel_mps2},
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(),
               inf = std::numeric_limits<double>::infinity();
  for (const Field& f : fields) {
    std::vector<double> bad = {-1.0, nan, inf};
    if (std::string(f.name) != "desired_speed_mps") bad.push_back(0.0);
    for (double value : bad) {
      IdmParams p;
      p.*f.member = value;
      try {
        p.validate();
        ADD_FAILURE() << f.name << " = " << value << " was accepted";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("idm.") + f.name), std::string::npos)
            << f.name << " = " << value << ": " << e.what();
      }
      EXPECT_THROW(IdmPolicy{p}, Error) << f.name << " = " << value;
    }
  }
}

}  // namespace
}  // namespace bevsim::agent
