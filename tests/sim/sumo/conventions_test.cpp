// Golden tests of SUMO's conventions as the bridge converts them: the angle (degrees clockwise
// from north) and the front bumper.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/sumo/sumo_world.hpp"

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

// A pose that SUMO drives follows its front bumper (centre_trailing_front).
Pose pose_at(double x, double y, double yaw) {
  Pose p;
  p.x = x;
  p.y = y;
  p.yaw = yaw;
  return p;
}

TEST(FollowedPose, OnAStraightTheCentreKeepsHalfTheLengthBehindTheFront) {
  const auto next = centre_trailing_front(pose_at(0, 0, 0), Vec2(3.0, 0.0), 1.0, 4.0);  // front was at (2, 0)
  ASSERT_TRUE(next.has_value());
  EXPECT_NEAR(next->x, 1.0, 1e-12);
  EXPECT_NEAR(next->y, 0.0, 1e-12);
  EXPECT_NEAR(next->yaw, 0.0, 1e-12);
}

TEST(FollowedPose, ASidewaysShiftThatTheLaneDoesNotExplainMovesTheCarWithoutTurningIt) {
  // SUMO's lane change goes on while the car stands: the front moves 8 cm to the left.
  const auto standing = centre_trailing_front(pose_at(0, 0, 0), Vec2(2.0, 0.08), 0.0, 4.0);
  ASSERT_TRUE(standing.has_value());
  EXPECT_NEAR(standing->yaw, 0.0, 1e-12);
  EXPECT_NEAR(standing->y, 0.08, 1e-12);
  // At 10 m/s, 1 m along the lane and 10 cm across it: the 10 cm are the lane change.
  const auto driving = centre_trailing_front(pose_at(0, 0, 0), Vec2(3.0, 0.1), 1.0, 4.0);
  ASSERT_TRUE(driving.has_value());
  EXPECT_NEAR(driving->yaw, 0.0, 1e-12);
  EXPECT_NEAR(driving->y, 0.1, 1e-12);
  // Were it all driving, the car would have turned towards the new front.
  const auto turned = centre_trailing_front(pose_at(0, 0, 0), Vec2(3.0, 0.1), 1.01, 4.0);
  ASSERT_TRUE(turned.has_value());
  EXPECT_GT(turned->yaw, 0.02);
}

TEST(FollowedPose, ThroughATurnTheHeadingTurnsSmoothlyAndCutsInsideTheFrontsPath) {
  // The front drives a quarter circle of radius 10 m at 1 m/s (0.1 m per tick); the car is 4 m long.
  const double r = 10.0, length = 4.0, step = 0.1;
  Pose pose = pose_at(-2.0, -r, 0.0);  // front at (0, -r), heading east, turning left round (0, 0)
  double worst_turn = 0.0;
  for (int k = 1; k <= 150; ++k) {
    const double a = -M_PI / 2 + k * step / r;
    const auto next = centre_trailing_front(pose, Vec2(r * std::cos(a), r * std::sin(a)), step, length);
    ASSERT_TRUE(next.has_value()) << k;
    worst_turn = std::max(worst_turn, std::abs(wrap_angle(next->yaw - pose.yaw)));
    EXPECT_NEAR((sumo_front_from_pose(*next, length) - Vec2(r * std::cos(a), r * std::sin(a))).norm(), 0.0, 1e-9);
    pose = *next;
  }
  EXPECT_LT(worst_turn, 1.5 * step / r);  // the front's path turns by step / r per tick
  // Settled, the heading points inside the front's tangent by asin(half length / r): the
  // centre rides on the circle of radius sqrt(r^2 - (length/2)^2), as a car's body does.
  const double a = -M_PI / 2 + 150 * step / r;
  EXPECT_NEAR(wrap_angle((a + M_PI / 2) - pose.yaw), std::asin(0.5 * length / r), 0.02);
}

TEST(FollowedPose, AJumpBeyondAnyTickIsLeftToSumosAngle) {
  EXPECT_FALSE(centre_trailing_front(pose_at(0, 0, 0), Vec2(2.0 + kTrailingJumpM + 1.0, 0.0), 0.0, 4.0).has_value());
}

}  // namespace
}  // namespace bevsim
