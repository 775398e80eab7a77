// Golden tests of the frame conventions: SUMO's angle and front bumper, ego-frame transforms.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sumo_world.hpp"
#include "sim/world.hpp"

namespace bevsim {
namespace {

TEST(SumoConvention, AngleClockwiseFromNorthBecomesYawCounterClockwiseFromEast) {
  EXPECT_NEAR(yaw_from_sumo_angle(0.0), M_PI / 2, 1e-12);     // north
  EXPECT_NEAR(yaw_from_sumo_angle(90.0), 0.0, 1e-12);         // east
  EXPECT_NEAR(yaw_from_sumo_angle(180.0), -M_PI / 2, 1e-12);  // south
  EXPECT_NEAR(std::abs(yaw_from_sumo_angle(270.0)), M_PI, 1e-12);  // west
  EXPECT_NEAR(yaw_from_sumo_angle(45.0), M_PI / 4, 1e-12);    // north-east
}

TEST(SumoConvention, AngleRoundTrips) {
  for (double deg = 0.0; deg < 360.0; deg += 7.5)
    EXPECT_NEAR(sumo_angle_from_yaw(yaw_from_sumo_angle(deg)), deg, 1e-9) << deg;
}

TEST(SumoConvention, FrontBumperBecomesBoxCentre) {
  // A 4 m car heading east with its front bumper at (10, 0): centre 2 m behind, at (8, 0).
  const Pose east = pose_from_sumo(10.0, 0.0, 90.0, 4.0);
  EXPECT_NEAR(east.x, 8.0, 1e-12);
  EXPECT_NEAR(east.y, 0.0, 1e-12);
  EXPECT_NEAR(east.yaw, 0.0, 1e-12);
  // Heading north (SUMO angle 0): the centre is south of the bumper.
  const Pose north = pose_from_sumo(5.0, 20.0, 0.0, 5.0);
  EXPECT_NEAR(north.x, 5.0, 1e-12);
  EXPECT_NEAR(north.y, 17.5, 1e-12);
  // And back: moveToXY takes the front bumper.
  const Vec2 front = sumo_front_from_pose(north, 5.0);
  EXPECT_NEAR(front.x(), 5.0, 1e-12);
  EXPECT_NEAR(front.y(), 20.0, 1e-12);
}

TEST(EgoFrame, PointAheadAndLeft) {
  const Pose ego{100.0, 50.0, M_PI / 2};  // facing north
  // 10 m ahead of a north-facing ego is 10 m north; 5 m to its left is 5 m west.
  const Vec2 ahead = world_from_body(ego, {10.0, 0.0});
  EXPECT_NEAR(ahead.x(), 100.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 60.0, 1e-12);
  const Vec2 left = world_from_body(ego, {0.0, 5.0});
  EXPECT_NEAR(left.x(), 95.0, 1e-12);
  EXPECT_NEAR(left.y(), 50.0, 1e-12);
  const Vec2 back = body_from_world(ego, Vec2(95.0, 60.0));
  EXPECT_NEAR(back.x(), 10.0, 1e-12);
  EXPECT_NEAR(back.y(), 5.0, 1e-12);
  const Pose rel = body_from_world(ego, Pose{100.0, 60.0, M_PI});
  EXPECT_NEAR(rel.yaw, M_PI / 2, 1e-12);
}

TEST(WrapAngle, StaysInHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(2 * M_PI + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.25), -0.25, 1e-12);
}

TEST(Actor, CornersAreCounterClockwiseFromFrontLeft) {
  Actor a;
  a.pose = {0.0, 0.0, 0.0};
  a.length = 4.0;
  a.width = 2.0;
  const auto c = a.corners();
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0].x(), 2.0, 1e-12);   // front-left
  EXPECT_NEAR(c[0].y(), 1.0, 1e-12);
  EXPECT_NEAR(c[1].x(), -2.0, 1e-12);  // rear-left
  EXPECT_NEAR(c[2].y(), -1.0, 1e-12);  // rear-right
  EXPECT_NEAR(c[3].x(), 2.0, 1e-12);   // front-right
  EXPECT_NEAR(c[3].y(), -1.0, 1e-12);
}

TEST(RoadMap, FinalizeBuildsBoundariesAndIndex) {
  RoadMap map;
  Lane lane;
  lane.id = "e_0";
  lane.centreline = {{0.0, 0.0}, {100.0, 0.0}};
  lane.width = 4.0;
  map.lanes.push_back(lane);
  map.finalize();
  ASSERT_TRUE(map.lane_index("e_0").has_value());
  EXPECT_FALSE(map.lane_index("nope").has_value());
  const Lane& l = map.lanes[0];
  EXPECT_NEAR(l.left_boundary[0].y(), 2.0, 1e-12);
  EXPECT_NEAR(l.right_boundary[1].y(), -2.0, 1e-12);
  EXPECT_EQ(l.polygon.size(), 4u);
  EXPECT_NEAR(l.length(), 100.0, 1e-12);
  EXPECT_NEAR(map.min_corner.y(), -2.0, 1e-12);
  EXPECT_NEAR(map.max_corner.x(), 100.0, 1e-12);
}

}  // namespace
}  // namespace bevsim
