// Trajectory evaluation and the kinematic-bicycle flatness map on hand-built pieces.
#include "planner/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace bevsim::planner {
namespace {

using Eigen::Vector2d;

TEST(FlatState, CircleAtConstantSpeedGivesTheGeometricSteeringAngle) {
  // Speed 5 m/s on a circle of radius 20 m, counter-clockwise, heading 30 degrees.
  const double v = 5.0, R = 20.0, L = 2.7, heading = M_PI / 6;
  const Vector2d dir(std::cos(heading), std::sin(heading));
  const Vector2d left(-dir.y(), dir.x());
  FlatState s;
  flat_state(v * dir, (v * v / R) * left, Vector2d(0.0, 0.0), L, 0.0, &s);
  EXPECT_NEAR(s.theta, heading, 1e-12);
  EXPECT_NEAR(s.v, v, 1e-12);
  EXPECT_NEAR(s.a, 0.0, 1e-12);
  EXPECT_NEAR(s.phi, std::atan(L / R), 1e-12);
  // Clockwise gives the opposite angle; braking along the heading gives a < 0.
  flat_state(v * dir, -(v * v / R) * left - 2.0 * dir, Vector2d(0.0, 3.0), L, 0.0, &s);
  EXPECT_NEAR(s.phi, -std::atan(L / R), 1e-12);
  EXPECT_NEAR(s.a, -2.0, 1e-12);
  EXPECT_NEAR(s.jerk, 3.0, 1e-12);
}

TEST(FlatState, StandstillHoldsTheHeadingAndNeverGivesNan) {
  FlatState s;
  flat_state(Vector2d::Zero(), Vector2d(0.0, 1.0), Vector2d::Zero(), 2.7, 1.2, &s);
  EXPECT_EQ(s.theta, 1.2);
  EXPECT_EQ(s.phi, 0.0);
  EXPECT_EQ(s.v, 0.0);
  EXPECT_NEAR(s.a, std::sin(1.2), 1e-15);  // acceleration along the held heading
  flat_state(Vector2d(1e-12, -1e-12), Vector2d(1e3, 1e3), Vector2d::Zero(), 2.7, -0.5, &s);
  EXPECT_EQ(s.theta, -0.5);
  EXPECT_TRUE(std::isfinite(s.a) && std::isfinite(s.phi));
  // Just above the threshold phi is large but finite, bounded by pi/2.
  flat_state(Vector2d(2e-3, 0.0), Vector2d(0.0, 5.0), Vector2d::Zero(), 2.7, 0.0, &s);
  EXPECT_TRUE(std::isfinite(s.phi));
  EXPECT_LE(std::abs(s.phi), M_PI / 2);
}

// Drives along 45 degrees from 2 m/s, brakes to a stop at t = 1 s, then stands for 1 s.
Trajectory stop_and_stand() {
  const Vector2d dir = Vector2d(1.0, 1.0).normalized();
  Piece brake;
  brake.duration = 1.0;
  brake.coeffs.col(1) = 2.0 * dir;
  brake.coeffs.col(2) = -1.0 * dir;
  Piece rest;
  rest.duration = 1.0;
  rest.coeffs.col(0) = dir;  // where the brake ends: 2 - 1 = 1 m along dir
  return Trajectory({brake, rest}, /*initial_theta=*/0.0, 2.7);
}

TEST(Trajectory, EvaluateClampsTimeAndFindsPieces) {
  const Trajectory traj = stop_and_stand();
  EXPECT_DOUBLE_EQ(traj.duration(), 2.0);
  EXPECT_EQ(traj.num_pieces(), 2);
  const FlatState before = traj.evaluate(-1.0);
  EXPECT_EQ(before.t, 0.0);
  EXPECT_NEAR(before.v, 2.0, 1e-12);
  const FlatState after = traj.evaluate(5.0);
  EXPECT_EQ(after.t, 2.0);
  EXPECT_NEAR(after.x, std::sqrt(0.5), 1e-12);
  const FlatState nan_t = traj.evaluate(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(nan_t.t, 0.0);
  const FlatState mid = traj.evaluate(0.5);  // 2 t - t^2 along dir
  EXPECT_NEAR(mid.x, 0.75 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(mid.v, 1.0, 1e-12);
  EXPECT_NEAR(mid.a, -2.0, 1e-12);
}

TEST(Trajectory, HeadingIsHeldThroughAStop) {
  const Trajectory traj = stop_and_stand();
  for (double t : {1.0, 1.2, 1.999, 2.0}) {
    const FlatState s = traj.evaluate(t);
    EXPECT_NEAR(s.theta, M_PI / 4, 1e-9) << t;
    EXPECT_EQ(s.phi, 0.0);
    EXPECT_TRUE(std::isfinite(s.a));
  }
  // A trajectory that starts at rest uses initial_theta until it moves.
  Piece rest;
  rest.duration = 1.0;
  const Trajectory parked({rest}, 2.0, 2.7);
  for (const FlatState& s : parked.sample(0.1)) {
    EXPECT_EQ(s.theta, 2.0);
    EXPECT_EQ(s.v, 0.0);
  }
}

// A stop that overshoots its waypoint and rolls back slowly (what the planner makes of SUMO's
// last step, 0.5 m/s to rest within 6 mm): the heading stays that of the approach. Only a
// faster backward motion is a turn round.
TEST(Trajectory, ASlowRollBackAfterAStopKeepsTheHeading) {
  // Along +y: v(t) = 0.5 - t, so the ego stops at t = 0.5 and rolls back to 0.2 m/s at t = 0.7.
  Piece overshoot;
  overshoot.duration = 0.7;
  overshoot.coeffs(1, 1) = 0.5;
  overshoot.coeffs(1, 2) = -0.5;
  const Trajectory traj({overshoot}, M_PI / 2, 2.7);
  for (double t : {0.2, 0.49, 0.55, 0.6, 0.7}) {
    const FlatState s = traj.evaluate(t);
    EXPECT_NEAR(s.theta, M_PI / 2, 1e-9) << t;
    EXPECT_NEAR(s.v, std::abs(0.5 - t), 1e-9) << t;
    EXPECT_EQ(s.phi, 0.0) << t;
  }
  ASSERT_LT(traj.evaluate(0.7).v, kHeadingSpeed);  // the roll back stays below kHeadingSpeed
  // Backwards at 0.5 m/s (> kHeadingSpeed): the velocity's own direction, as before.
  Piece reverse = overshoot;
  reverse.duration = 1.0;
  const Trajectory turned({reverse}, M_PI / 2, 2.7);
  EXPECT_NEAR(turned.evaluate(1.0).theta, -M_PI / 2, 1e-9);
}

TEST(Trajectory, SampleCoversZeroToTheEndAndAgreesWithEvaluate) {
  const Trajectory traj = stop_and_stand();
  const std::vector<FlatState> states = traj.sample(0.3);
  ASSERT_EQ(states.size(), 8u);  // 0, 0.3, ..., 1.8, then the end 2.0
  EXPECT_EQ(states.front().t, 0.0);
  EXPECT_EQ(states.back().t, 2.0);
  for (const FlatState& s : states) {
    const FlatState e = traj.evaluate(s.t);
    EXPECT_EQ(s.x, e.x);
    EXPECT_NEAR(s.theta, e.theta, 1e-9);
    EXPECT_EQ(s.v, e.v);
  }
  EXPECT_EQ(traj.sample(0.5).size(), 5u);  // 2.0 is a multiple: no duplicate end sample
  EXPECT_TRUE(traj.sample(0.0).empty());
  EXPECT_TRUE(traj.sample(-1.0).empty());
  EXPECT_TRUE(Trajectory().sample(0.1).empty());
}

TEST(Piece, JerkCostMatchesQuadrature) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  Piece piece;
  piece.duration = 0.7;
  for (int k = 0; k < 6; ++k) piece.coeffs.col(k) = Vector2d(u(rng), u(rng));
  // 3-point Gauss-Legendre is exact for the degree-4 integrand.
  const double half = 0.5 * piece.duration;
  const double node = std::sqrt(0.6);
  const double sum = half * (5.0 / 9.0 * piece.jerk(half * (1.0 - node)).squaredNorm() +
                             8.0 / 9.0 * piece.jerk(half).squaredNorm() +
                             5.0 / 9.0 * piece.jerk(half * (1.0 + node)).squaredNorm());
  EXPECT_NEAR(piece.jerk_cost(), sum, 1e-12 * sum);
  // Derivatives by Horner against the explicit polynomial.
  const double s = 0.3;
  double p = 0.0;
  for (int k = 0; k < 6; ++k) p += piece.coeffs(0, k) * std::pow(s, k);
  EXPECT_NEAR(piece.position(s).x(), p, 1e-12);
  EXPECT_NEAR(piece.derivative(5, s).x(), 120.0 * piece.coeffs(0, 5), 1e-12);
  EXPECT_EQ(piece.derivative(6, s), Vector2d::Zero());
}

}  // namespace
}  // namespace bevsim::planner
