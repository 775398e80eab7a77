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

}  // namespace
}  // namespace bevsim
