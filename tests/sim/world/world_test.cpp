// Golden tests of the world frame conventions: ego-frame transforms, angle wrapping, footprints
// and the road map.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/io.hpp"
#include "sim/world/world.hpp"

namespace bevsim {
namespace {

// A checkpoint's file hash is its body's hash carried on over the checksum (agent/checkpoint.cpp).
TEST(Fnv1a, HashingPartsInOrderGivesTheWholeHash) {
  const std::string a = "network body", b = "0123456789abcdef";
  EXPECT_EQ(hex16(fnv1a(b, fnv1a(a))), fnv1a_hex(a + b));
  EXPECT_NE(hex16(fnv1a(a, fnv1a(b))), fnv1a_hex(a + b));  // order matters
  EXPECT_EQ(fnv1a_hex(""), hex16(kFnv1aOffsetBasis));
  EXPECT_EQ(fnv1a_hex("a"), "44bd8ad473cd9906");  // the value every stored hash was made with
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
