// Tests of the Box2D scorer on hand-built fixtures. The collision cases mirror L5Kit's own unit
// tests (l5kit/tests/planning/test_utils.py, test_metrics.py).
#include "sim/score/scorer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "sim/world/error.hpp"

namespace bevsim {
namespace {

Actor box(const std::string& id, double x, double y, double yaw, double length, double width,
          double speed = 0.0) {
  Actor a;
  a.id = id;
  a.pose = {x, y, yaw};
  a.length = length;
  a.width = width;
  a.speed = speed;
  return a;
}

// A straight road along +x: one drivable lane (0,0)->(100,0), 3.5 m wide (|y| <= 1.75), a
// sidewalk beside it (not drivable), and a junction square beyond its end (x in [100, 120]).
// The lane's stop line at x = 100 is signalized.
RoadMap straight_road() {
  RoadMap map;
  Lane lane;
  lane.id = "in_0";
  lane.edge_id = "in";
  lane.centreline = {{0.0, 0.0}, {50.0, 0.0}, {100.0, 0.0}};
  lane.width = 3.5;
  map.lanes.push_back(lane);
  Lane sidewalk;
  sidewalk.id = "in_sidewalk";
  sidewalk.edge_id = "in";
  sidewalk.centreline = {{0.0, 3.0}, {100.0, 3.0}};
  sidewalk.width = 2.5;
  sidewalk.drivable = false;
  map.lanes.push_back(sidewalk);
  Junction j;
  j.id = "J";
  j.polygon = {{100.0, -1.75}, {120.0, -1.75}, {120.0, 1.75}, {100.0, 1.75}};
  map.junctions.push_back(j);
  StopLine stop;
  stop.lane_id = "in_0";
  stop.left = {100.0, 1.75};
  stop.right = {100.0, -1.75};
  stop.signalized = true;
  map.stop_lines.push_back(stop);
  map.finalize();
  return map;
}

Polyline straight_reference() { return {{0.0, 0.0}, {100.0, 0.0}, {120.0, 0.0}}; }

Frame frame_at(double t, const Actor& ego, std::vector<Actor> actors = {},
               SignalColor signal = SignalColor::green) {
  Frame f;
  f.t = t;
  f.ego = ego;
  f.ego.id = "ego";
  f.actors = std::move(actors);
  f.signals = {{"in_0", signal}};
  return f;
}

// ---- L5Kit's collision cases ----------------------------------------------------------------

TEST(Collision, L5KitCaseSameBoxAtYawOneIsSide) {
  // L5Kit test_detect_collision: ego 5x2 at (0,0), yaw 1 rad; agents far away, identical and at
  // (0,10).
  const Actor ego = box("ego", 0.0, 0.0, 1.0, 5.0, 2.0);
  const Actor far = box("1", 1000.0, 1000.0, 1.0, 5.0, 2.0);
  const Actor same = box("2", 0.0, 0.0, 1.0, 5.0, 2.0);
  const Actor off = box("3", 0.0, 10.0, 1.0, 5.0, 2.0);
  EXPECT_FALSE(footprints_overlap(ego, far));
  EXPECT_TRUE(footprints_overlap(ego, same));
  EXPECT_FALSE(footprints_overlap(ego, off));
  EXPECT_EQ(classify_collision(ego, same), CollisionType::side);

  Scorer scorer(straight_road(), straight_reference());
  const TickScore s = scorer.score(frame_at(0.0, ego, {far, same, off}));
  ASSERT_EQ(s.collisions.size(), 1u);
  EXPECT_EQ(s.collisions[0].actor_id, "2");
  EXPECT_EQ(s.collisions[0].type, CollisionType::side);
  EXPECT_TRUE(s.collided);
}

TEST(Collision, AgentTouchingFrontIsFrontAndBehindIsRear) {
  const Actor ego = box("ego", 0.0, 0.0, 0.0, 5.0, 2.0);
  // 4 m long agents whose rear/front edge lies exactly on the ego's front/rear edge.
  const Actor ahead = box("a", 4.5, 0.0, 0.0, 4.0, 2.0);
  const Actor behind = box("b", -4.5, 0.0, 0.0, 4.0, 2.0);
  EXPECT_TRUE(footprints_overlap(ego, ahead));
  EXPECT_TRUE(footprints_overlap(ego, behind));
  EXPECT_EQ(classify_collision(ego, ahead), CollisionType::front);
  EXPECT_EQ(classify_collision(ego, behind), CollisionType::rear);
  // Overlapping by 0.4 m, and offset sideways by half a width: still the front/rear edge.
  EXPECT_EQ(classify_collision(ego, box("c", 4.1, 0.8, 0.0, 4.0, 2.0)), CollisionType::front);
  EXPECT_EQ(classify_collision(ego, box("d", -4.1, -0.8, 0.0, 4.0, 2.0)), CollisionType::rear);
  // Beside the ego, touching its left edge.
  const Actor beside = box("e", 0.5, 2.0, 0.0, 4.0, 2.0);
  EXPECT_TRUE(footprints_overlap(ego, beside));
  EXPECT_EQ(classify_collision(ego, beside), CollisionType::side);
}

TEST(Collision, TypesHoldInAnyWorldFrame) {
  // The same front/rear/side scenes, turned by 2.2 rad and moved to SUMO-like coordinates of
  // several km, where float maths alone would blur centimetres.
  const Pose ego_pose{5231.7, -3107.2, 2.2};
  auto place = [&](const std::string& id, double bx, double by, double dyaw, double l, double w) {
    const Vec2 p = world_from_body(ego_pose, {bx, by});
    return box(id, p.x(), p.y(), ego_pose.yaw + dyaw, l, w);
  };
  const Actor ego = box("ego", ego_pose.x, ego_pose.y, ego_pose.yaw, 5.0, 2.0);
  EXPECT_EQ(classify_collision(ego, place("a", 4.4, 0.3, 0.0, 4.0, 2.0)), CollisionType::front);
  EXPECT_EQ(classify_collision(ego, place("b", -4.4, 0.3, 0.1, 4.0, 2.0)), CollisionType::rear);
  EXPECT_EQ(classify_collision(ego, place("c", 0.0, 1.9, 0.0, 4.0, 2.0)), CollisionType::side);
  EXPECT_EQ(classify_collision(ego, place("d", 1.0, -1.5, 1.57, 1.0, 1.0)), CollisionType::side);
  // 5 cm apart: no overlap, and b2Distance gives the gap to a fraction of a millimetre.
  const Actor gap = place("e", 4.55, 0.0, 0.0, 4.0, 2.0);
  EXPECT_FALSE(footprints_overlap(ego, gap));
  EXPECT_NEAR(footprint_distance(ego, gap), 0.05, 1e-4);
}

TEST(Collision, FarAgentGivesNoCollisionAndItsDistance) {
  const Actor ego = box("ego", 0.0, 0.0, 0.0, 5.0, 2.0);
  const Actor far = box("far", 10.0, 0.0, 0.0, 4.0, 2.0);
  EXPECT_FALSE(footprints_overlap(ego, far));
  EXPECT_NEAR(footprint_distance(ego, far), 10.0 - 2.5 - 2.0, 1e-5);
  EXPECT_DOUBLE_EQ(footprint_distance(ego, box("in", 1.0, 0.0, 0.3, 4.0, 2.0)), 0.0);

  Scorer scorer(straight_road(), straight_reference());
  const TickScore s = scorer.score(frame_at(0.0, ego, {far}));
  EXPECT_FALSE(s.collided);
  EXPECT_TRUE(s.collisions.empty());
  EXPECT_NEAR(s.min_distance_m, 5.5, 1e-5);
  EXPECT_TRUE(scorer.finish().collisions.empty());
}

TEST(Collision, ActorInsideTheEgoIsTypedByItsCentre) {
  const Actor ego = box("ego", 0.0, 0.0, 0.0, 5.0, 2.0);
  EXPECT_EQ(classify_collision(ego, box("p", 2.0, 0.0, 0.0, 0.4, 0.4)), CollisionType::front);
  EXPECT_EQ(classify_collision(ego, box("p", -2.0, 0.1, 0.0, 0.4, 0.4)), CollisionType::rear);
  EXPECT_EQ(classify_collision(ego, box("p", 0.0, 0.7, 0.0, 0.4, 0.4)), CollisionType::side);
}

// ---- time to collision ----------------------------------------------------------------------

TEST(TimeToCollision, ConstantVelocityCases) {
  const Actor ego = box("ego", 0.0, 0.0, 0.0, 5.0, 2.0, 10.0);
  // Stopped car 20 m ahead of the ego's front: 2 s at 10 m/s.
  EXPECT_NEAR(constant_velocity_ttc(ego, box("a", 24.5, 0.0, 0.0, 4.0, 2.0), 5.0), 2.0, 1e-12);
  // Head-on at 10 m/s each: 1 s.
  EXPECT_NEAR(constant_velocity_ttc(ego, box("b", 24.5, 0.0, M_PI, 4.0, 2.0, 10.0), 5.0), 1.0,
              1e-12);
  // Same speed, same direction: never.
  EXPECT_TRUE(
      std::isinf(constant_velocity_ttc(ego, box("c", 24.5, 0.0, 0.0, 4.0, 2.0, 10.0), 5.0)));
  // Next lane, passing by: never.
  EXPECT_TRUE(std::isinf(constant_velocity_ttc(ego, box("d", 24.5, 3.5, 0.0, 4.0, 2.0), 5.0)));
  // Beyond the horizon.
  EXPECT_TRUE(std::isinf(constant_velocity_ttc(ego, box("e", 24.5, 0.0, 0.0, 4.0, 2.0), 1.5)));
  // Overlapping now.
  EXPECT_EQ(constant_velocity_ttc(ego, box("f", 1.0, 0.0, 0.0, 4.0, 2.0), 5.0), 0.0);
  // A crossing car from the right, timed to meet the ego: it reaches the ego's right side
  // (y = -1) with its front when the ego has covered the gap.
  const Actor crossing = box("g", 10.0, -11.0 - 2.0, M_PI / 2, 4.0, 2.0, 10.0);
  const double ttc = constant_velocity_ttc(ego, crossing, 5.0);
  // Ego front reaches x = 9 (crossing's left edge) at t = 0.65; the crossing front reaches
  // y = -1 at t = 1.0; the later one is the first touch.
  EXPECT_NEAR(ttc, 1.0, 1e-9);
}

TEST(TimeToCollision, ScorerReportsTheSmallest) {
  Scorer scorer(straight_road(), straight_reference());
  const Actor ego = box("ego", 10.0, 0.0, 0.0, 5.0, 2.0, 10.0);
  const TickScore s = scorer.score(
      frame_at(0.0, ego, {box("a", 34.5, 0.0, 0.0, 4.0, 2.0), box("b", 44.5, 0.0, 0.0, 4.0, 2.0)}));
  EXPECT_NEAR(s.min_ttc_s, 2.0, 1e-12);
  EXPECT_NEAR(scorer.finish().extras.min_ttc_s, 2.0, 1e-12);
}

// ---- events ---------------------------------------------------------------------------------

TEST(Events, OneCollisionEventPerContiguousOverlap) {
  Scorer scorer(straight_road(), straight_reference());
  const Actor ego = box("ego", 10.0, 0.0, 0.0, 5.0, 2.0);
  // Actor "a" overlaps at ticks 0-2, leaves at 3, overlaps again at 4; "b" overlaps at 1-2.
  const double a_x[] = {14.0, 14.0, 14.0, 30.0, 14.2};
  for (int i = 0; i < 5; ++i) {
    std::vector<Actor> actors = {box("a", a_x[i], 0.0, 0.0, 4.0, 2.0)};
    if (i == 1 || i == 2) actors.push_back(box("b", 10.0, -1.5, 0.0, 4.0, 2.0));
    scorer.score(frame_at(0.1 * i, ego, actors));
  }
  const ScenarioScore r = scorer.finish();
  ASSERT_EQ(r.collisions.size(), 3u);
  EXPECT_EQ(r.collisions[0].actor_id, "a");
  EXPECT_DOUBLE_EQ(r.collisions[0].t_s, 0.0);
  EXPECT_EQ(r.collisions[0].type, CollisionType::front);
  EXPECT_EQ(r.collisions[1].actor_id, "b");
  EXPECT_DOUBLE_EQ(r.collisions[1].t_s, 0.1);
  EXPECT_EQ(r.collisions[1].type, CollisionType::side);
  EXPECT_EQ(r.collisions[2].actor_id, "a");
  EXPECT_DOUBLE_EQ(r.collisions[2].t_s, 0.4);
  EXPECT_NEAR(r.collisions[2].actor_position.x(), 14.2, 1e-12);
  EXPECT_EQ(r.extras.collisions, 3);
  EXPECT_EQ(r.extras.near_misses, 0);  // the episodes that came close also touched

  const nlohmann::json j = r.collisions;
  EXPECT_EQ(j[1]["type"], "side");
  EXPECT_EQ(j[1]["actor_id"], "b");
  EXPECT_DOUBLE_EQ(j[0]["ego"]["x"].get<double>(), 10.0);
}

TEST(Events, NearMissIsAProximityEpisodeThatNeverTouched) {
  Scorer scorer(straight_road(), straight_reference());
  const Actor ego = box("ego", 10.0, 0.0, 0.0, 5.0, 2.0);
  // "a" passes 0.5 m beside the ego for three ticks, then leaves; "b" comes within 0.5 m at the
  // last tick (an episode still open at the end).
  const double a_y[] = {5.0, 2.5, 2.5, 2.5, 5.0};
  for (int i = 0; i < 5; ++i) {
    std::vector<Actor> actors = {box("a", 10.0, a_y[i], 0.0, 4.0, 2.0)};
    actors.push_back(box("b", 10.0, i == 4 ? -2.5 : -6.0, 0.0, 4.0, 2.0));
    const TickScore s = scorer.score(frame_at(0.1 * i, ego, actors));
    if (i == 1) {
      EXPECT_NEAR(s.min_distance_m, 0.5, 1e-5);
    }
    EXPECT_FALSE(s.collided);
  }
  EXPECT_EQ(scorer.finish().extras.near_misses, 2);
}

// ---- off-road -------------------------------------------------------------------------------

TEST(Offroad, ReferenceVariantIsTwoMetresFromTheReference) {
  Scorer scorer(straight_road(), straight_reference());
  EXPECT_FALSE(scorer.score(frame_at(0.0, box("ego", 10.0, 1.9, 0.0, 4.0, 2.0))).offroad_reference);
  const TickScore s = scorer.score(frame_at(0.1, box("ego", 11.0, -2.1, 0.0, 4.0, 2.0)));
  EXPECT_TRUE(s.offroad_reference);
  EXPECT_NEAR(s.reference_distance_m, 2.1, 1e-12);
  EXPECT_NEAR(s.progress_m, 11.0, 1e-12);
}

TEST(Offroad, DrivableAreaDistances) {
  const RoadMap map = straight_road();
  const DrivableArea area(map, 5.0, 0.3);
  EXPECT_EQ(area.distance_m({50.0, 0.0}), 0.0);
  EXPECT_EQ(area.distance_m({50.0, 1.7}), 0.0);
  EXPECT_NEAR(area.distance_m({50.0, 1.9}), 0.15, 1e-12);
  EXPECT_NEAR(area.distance_m({-0.2, 0.0}), 0.2, 1e-12);
  EXPECT_TRUE(std::isinf(area.distance_m({50.0, 2.1})));  // beyond the 0.3 m reach
  EXPECT_TRUE(std::isinf(area.distance_m({50.0, 3.0})));  // on the sidewalk, not drivable
  EXPECT_EQ(area.distance_m({110.0, 1.0}), 0.0);          // in the junction
  EXPECT_NEAR(area.distance_m({121.0 - 0.9, 0.0}), 0.1, 1e-12);
  EXPECT_TRUE(std::isinf(area.distance_m({-1e6, 0.0})));  // off the grid
}

TEST(Offroad, DrivableAreaVariantUsesTheFootprintCorners) {
  Scorer scorer(straight_road(), straight_reference());
  // 4 x 2 m ego: corners at y + 1. At y = 0.9 they are 0.15 m out (tolerated), at 1.2 0.45 m.
  const TickScore inside = scorer.score(frame_at(0.0, box("ego", 50.0, 0.9, 0.0, 4.0, 2.0)));
  EXPECT_FALSE(inside.offroad_drivable);
  EXPECT_NEAR(inside.drivable_excess_m, 0.15, 1e-9);
  const TickScore out = scorer.score(frame_at(0.1, box("ego", 50.5, 1.2, 0.0, 4.0, 2.0)));
  EXPECT_TRUE(out.offroad_drivable);
  EXPECT_FALSE(out.offroad_reference);  // 1.2 m from the reference: variant (a) disagrees
  // Crossing into the junction stays on-road; turning across the lane edge does not.
  EXPECT_FALSE(scorer.score(frame_at(0.2, box("ego", 100.0, 0.0, 0.0, 4.0, 2.0))).offroad_drivable);
  EXPECT_TRUE(scorer.score(frame_at(0.3, box("ego", 100.5, 0.0, 1.2, 4.0, 2.0))).offroad_drivable);
}

// ---- red light, progress --------------------------------------------------------------------

TEST(RedLight, CrossingTheStopLineOnRedIsAViolation) {
  auto run = [](SignalColor color, double x0, double x1, double yaw) {
    Scorer scorer(straight_road(), straight_reference());
    scorer.score(frame_at(0.0, box("ego", x0, 0.0, yaw, 4.0, 2.0), {}, color));
    const TickScore s = scorer.score(frame_at(0.1, box("ego", x1, 0.0, yaw, 4.0, 2.0), {}, color));
    EXPECT_EQ(s.red_light_violation, scorer.finish().extras.red_light_violations == 1);
    return scorer.finish();
  };
  const ScenarioScore red = run(SignalColor::red, 99.5, 100.5, 0.0);
  ASSERT_EQ(red.red_lights.size(), 1u);
  EXPECT_EQ(red.red_lights[0].lane_id, "in_0");
  EXPECT_DOUBLE_EQ(red.red_lights[0].t_s, 0.1);
  EXPECT_EQ(run(SignalColor::red, 99.0, 100.0, 0.0).extras.red_light_violations,
            1);  // reaching it counts
  EXPECT_EQ(run(SignalColor::green, 99.5, 100.5, 0.0).extras.red_light_violations, 0);
  EXPECT_EQ(run(SignalColor::yellow, 99.5, 100.5, 0.0).extras.red_light_violations, 0);
  EXPECT_EQ(run(SignalColor::red, 98.0, 99.9, 0.0).extras.red_light_violations,
            0);  // stopped before it
  EXPECT_EQ(run(SignalColor::red, 100.5, 99.5, 0.0).extras.red_light_violations, 0);  // reversing
  EXPECT_EQ(run(SignalColor::red, 100.0, 101.0, 0.0).extras.red_light_violations,
            0);  // already on it
}

TEST(Progress, ArcLengthAlongTheReference) {
  Scorer scorer(straight_road(), straight_reference());
  for (int i = 0; i <= 20; ++i) {
    const double x = 5.0 + 0.5 * i * i * 0.01 * 2.0;  // accelerating from x = 5
    scorer.score(frame_at(0.1 * i, box("ego", x, 0.3, 0.0, 4.0, 2.0, 0.0)));
  }
  const ScenarioScore r = scorer.finish();
  EXPECT_NEAR(r.extras.progress_m, 0.5 * 400 * 0.01 * 2.0, 1e-9);
  // x = 5 + 0.01 i^2 -> x(t) = 5 + t^2: acceleration 2, no jerk, no lateral acceleration.
  EXPECT_NEAR(r.extras.max_jerk_mps3, 0.0, 1e-6);
  EXPECT_NEAR(r.extras.max_lat_accel_mps2, 0.0, 1e-9);
}

// ---- the broadphase against brute force -----------------------------------------------------

TEST(ActorContacts, BroadphaseMatchesBruteForceAsActorsComeAndGo) {
  ScoreConfig config;
  ActorContacts contacts(config);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-30.0, 30.0), yaw(-M_PI, M_PI), speed(0.0, 15.0);
  std::bernoulli_distribution present(0.8);
  std::vector<Actor> pool;
  for (int i = 0; i < 60; ++i) {
    char id[8];
    std::snprintf(id, sizeof id, "v%03d", i);
    pool.push_back(box(id, pos(rng), pos(rng), yaw(rng), 4.5, 1.9, speed(rng)));
  }
  std::vector<ActorContact> out;
  int total_overlaps = 0, total_ttcs = 0;
  for (int tick = 0; tick < 50; ++tick) {
    Frame f;
    f.t = 0.1 * tick;
    f.ego = box("ego", 0.0, 0.0, 0.3, 5.0, 2.0, 8.0);
    for (Actor& a : pool) {
      a.pose.x += 0.1 * a.speed * std::cos(a.pose.yaw);
      a.pose.y += 0.1 * a.speed * std::sin(a.pose.yaw);
      if (present(rng)) f.actors.push_back(a);
    }
    contacts.find(f, out);
    std::size_t expected_overlaps = 0, found_overlaps = 0;
    double brute_min = std::numeric_limits<double>::infinity();
    double brute_ttc = std::numeric_limits<double>::infinity();
    for (const Actor& a : f.actors) {
      expected_overlaps += footprints_overlap(f.ego, a) ? 1 : 0;
      brute_min = std::min(brute_min, footprint_distance(f.ego, a));
      brute_ttc = std::min(brute_ttc, constant_velocity_ttc(f.ego, a, config.ttc_horizon_s));
    }
    double found_min = std::numeric_limits<double>::infinity();
    double found_ttc = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (i > 0) {
        EXPECT_LT(out[i - 1].actor_index, out[i].actor_index);
      }
      found_overlaps += out[i].overlapping ? 1 : 0;
      EXPECT_EQ(out[i].overlapping, footprints_overlap(f.ego, f.actors[out[i].actor_index]));
      found_min = std::min(found_min, out[i].distance_m);
      found_ttc = std::min(found_ttc, out[i].ttc_s);
    }
    EXPECT_EQ(found_overlaps, expected_overlaps) << "tick " << tick;
    total_overlaps += static_cast<int>(found_overlaps);
    total_ttcs += std::isfinite(found_ttc) ? 1 : 0;
    if (brute_min <= config.search_radius_m) {
      EXPECT_NEAR(found_min, brute_min, 1e-6) << "tick " << tick;
    }
    EXPECT_EQ(found_ttc, brute_ttc) << "tick " << tick;
  }
  // The scene is dense enough to exercise every path.
  EXPECT_GT(total_overlaps, 5);
  EXPECT_GT(total_ttcs, 5);
}

// ---- bad input ------------------------------------------------------------------------------

TEST(BadInput, IsAnErrorNotAnAbort) {
  ScoreConfig config;
  config.near_miss_m = -1.0;
  EXPECT_THROW(config.validate(), Error);
  EXPECT_THROW(Scorer(straight_road(), {}), Error);  // no reference
  Scorer scorer(straight_road(), straight_reference());
  Actor ego = box("ego", 0.0, 0.0, 0.0, 5.0, 2.0);
  ego.pose.x = std::nan("");
  EXPECT_THROW(scorer.score(frame_at(0.0, ego)), Error);
  EXPECT_THROW(
      scorer.score(frame_at(0.0, box("ego", 0, 0, 0, 5, 2), {box("a", 10, 0, 0, 0.0, 2.0)})),
      Error);
  scorer.score(frame_at(1.0, box("ego", 0, 0, 0, 5, 2)));
  EXPECT_THROW(scorer.score(frame_at(1.0, box("ego", 0, 0, 0, 5, 2))), Error);  // time must advance
  try {
    scorer.score(frame_at(2.0, box("ego", 0, 0, 0, 5, 2),
                          {box("a", 1, 0, 0, 4, 2), box("a", 9, 0, 0, 4, 2)}));
    FAIL() << "duplicate ids accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'a'"), std::string::npos);
  }
}

}  // namespace
}  // namespace bevsim
