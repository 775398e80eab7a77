// plan(): the fallback ladder, the limits at the knots, degenerate inputs and bad inputs.
#include "planner/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bevsim::planner {
namespace {

using Eigen::Vector2d;

// 40 waypoints of a drive from p0 at constant velocity v.
PlanRequest straight_request(const Vector2d& p0, const Vector2d& v) {
  PlanRequest r;
  r.p0 = p0;
  r.v0 = v;
  for (int i = 1; i <= 40; ++i) r.waypoints.push_back(p0 + v * (0.1 * i));
  return r;
}

void expect_no_nan(const PlanResult& result) {
  for (const FlatState& s : result.trajectory.sample(0.05)) {
    for (double value : {s.t, s.x, s.y, s.theta, s.v, s.a, s.phi, s.jerk}) {
      ASSERT_TRUE(std::isfinite(value)) << "t=" << s.t;
    }
  }
}

TEST(Plan, StraightLineIsOkWithZeroJerk) {
  const PlanResult result = plan(straight_request(Vector2d(5.0, 1.0), Vector2d(8.0, -6.0)));
  ASSERT_EQ(result.status, PlanStatus::ok) << result.error;
  EXPECT_EQ(result.solves, 1);
  EXPECT_LT(result.cost, 1e-16);
  EXPECT_NEAR(result.trajectory.duration(), 4.0, 1e-12);
  const FlatState end = result.trajectory.evaluate(4.0);
  EXPECT_NEAR(end.v, 10.0, 1e-9);  // v_final estimated from the waypoints
  EXPECT_NEAR(end.x, 5.0 + 32.0, 1e-9);
}

TEST(Plan, RestToRestThroughThePublicApi) {
  PlanRequest r;
  r.waypoints = {Vector2d(1.0, 0.0)};
  r.durations = {1.0};
  r.v_final = Vector2d::Zero();
  r.limits.a_max = 20.0;  // the quintic starts at 5 m/s^2
  PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok);
  EXPECT_NEAR(result.trajectory.piece(0).coeffs(0, 2), 2.5, 1e-12);
  EXPECT_NEAR(result.trajectory.piece(0).coeffs(0, 4), -2.5, 1e-12);
  r.a0 = Vector2d::Zero();  // replanning fixes the start acceleration
  r.a_final = Vector2d::Zero();
  result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok);
  EXPECT_NEAR(result.trajectory.piece(0).coeffs(0, 3), 10.0, 1e-12);
  EXPECT_NEAR(result.cost, 720.0, 1e-9);
}

TEST(Plan, FinalVelocityEstimateIsExactForConstantAcceleration) {
  PlanRequest r;
  r.v0 = Vector2d(2.0, 1.0);
  const Vector2d a(1.0, -0.5);
  r.durations = {0.1, 0.2, 0.15, 0.3};
  double t = 0.0;
  for (double T : r.durations) {
    t += T;
    r.waypoints.push_back(r.v0 * t + 0.5 * a * t * t);
  }
  const MinJerkProblem problem = make_problem(r);
  EXPECT_LT((problem.v_final - (r.v0 + a * t)).norm(), 1e-12);
  // One and two waypoints use p0 as the earlier node.
  r.waypoints.resize(1);
  r.durations.resize(1);
  EXPECT_LT((make_problem(r).v_final - r.waypoints[0] / 0.1).norm(), 1e-12);
}

TEST(Plan, ZigZagWaypointsFallBackToSoftAndMeetTheLimits) {
  PlanRequest r = straight_request(Vector2d::Zero(), Vector2d(10.0, 0.0));
  // Lateral noise of +-0.3 m every 0.1 s (the last three waypoints, from which v_final is
  // estimated, stay clean).
  for (size_t i = 0; i + 3 < r.waypoints.size(); ++i) r.waypoints[i].y() += (i % 2 ? 0.3 : -0.3);
  const PlanResult result = plan(r);
  EXPECT_EQ(result.status, PlanStatus::soft);
  EXPECT_GT(result.soft_weight, 0.0);
  EXPECT_EQ(result.time_scale, 1.0);
  const KnotReport knots = check_knots(result.trajectory);
  EXPECT_LE(knots.max_speed, r.limits.v_max * (1 + 1e-9));
  EXPECT_LE(knots.max_accel, r.limits.a_max * (1 + 1e-9));
  EXPECT_LE(knots.max_steer, r.limits.steer_max * (1 + 1e-9));
  // The knots the test checks are the trajectory's own piece ends.
  for (int i = 0; i < result.trajectory.num_pieces(); ++i) {
    const FlatState s = result.trajectory.evaluate(result.trajectory.start_time(i + 1));
    EXPECT_LE(s.v, r.limits.v_max * (1 + 1e-9));
    EXPECT_LE(result.trajectory.derivative(2, s.t).norm(), r.limits.a_max * (1 + 1e-9));
    EXPECT_LE(std::abs(s.phi), r.limits.steer_max * (1 + 1e-9));
  }
  // The hard solution really did break a limit.
  MinJerkSolver hard;
  ASSERT_TRUE(hard.solve(make_problem(r)));
  EXPECT_FALSE(check_knots(hard.trajectory(0.0, 2.7)).within(r.limits));
  // And the end stays hard.
  EXPECT_LT((result.trajectory.position(4.0) - r.waypoints.back()).norm(), 1e-9);
}

TEST(Plan, TooFastWaypointsAreStretchedInTime) {
  // 120 m in 4 s from rest needs 30 m/s on average; v_max is 20.
  PlanRequest r;
  for (int i = 1; i <= 40; ++i) r.waypoints.push_back(Vector2d(120.0 * i / 40.0, 0.0));
  r.v_final = Vector2d(15.0, 0.0);
  r.limits.a_max = 6.0;
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::stretched);
  EXPECT_GT(result.time_scale, 1.0);
  EXPECT_NEAR(result.trajectory.duration(), 4.0 * result.time_scale, 1e-9);
  EXPECT_TRUE(check_knots(result.trajectory).within(r.limits));
  EXPECT_LT((result.trajectory.position(result.trajectory.duration()) - r.waypoints.back()).norm(),
            1e-9);
  expect_no_nan(result);
}

TEST(Plan, UnreachableLimitsGiveABrakingTrajectoryFlaggedInfeasible) {
  // Already at 30 m/s with v_max = 20: no plan can meet the limit at t = 0.1 s.
  PlanRequest r = straight_request(Vector2d(0.0, 0.0), Vector2d(0.0, 30.0));
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::infeasible);
  const Trajectory& traj = result.trajectory;
  EXPECT_GE(traj.duration(), 4.0);
  double previous_speed = 30.0 + 1e-9;
  for (const FlatState& s : traj.sample(0.1)) {
    EXPECT_LE(s.v, previous_speed);
    previous_speed = s.v;
    EXPECT_LE(traj.derivative(2, s.t).norm(), r.limits.a_max * (1 + 1e-12));
    EXPECT_NEAR(s.x, 0.0, 1e-12);  // straight along the initial velocity
    EXPECT_NEAR(s.theta, M_PI / 2, 1e-12);
  }
  EXPECT_NEAR(traj.evaluate(traj.duration()).v, 0.0, 1e-9);
  EXPECT_NEAR(traj.evaluate(traj.duration()).y, 30.0 * 30.0 / (2.0 * r.limits.a_max), 1e-9);
  expect_no_nan(result);
}

TEST(Plan, StoppedEgoAndRepeatedWaypointsGiveNoNan) {
  PlanRequest parked;
  parked.p0 = Vector2d(3.0, 4.0);
  parked.theta0 = 1.0;
  parked.waypoints.assign(40, parked.p0);
  PlanResult result = plan(parked);
  ASSERT_EQ(result.status, PlanStatus::ok);
  EXPECT_LT(result.cost, 1e-20);
  for (const FlatState& s : result.trajectory.sample(0.1)) {
    EXPECT_EQ(s.theta, 1.0);
    EXPECT_EQ(s.phi, 0.0);
    EXPECT_NEAR(s.v, 0.0, 1e-12);
  }
  // Moving, then waypoints that repeat (a stop in the middle), then moving again.
  PlanRequest r;
  r.v0 = Vector2d(2.0, 0.0);
  for (int i = 1; i <= 40; ++i) {
    const double x = i < 15 ? 0.2 * i : (i < 25 ? 2.8 : 2.8 + 0.2 * (i - 24));
    r.waypoints.push_back(Vector2d(x, 0.0));
  }
  result = plan(r);
  EXPECT_TRUE(result.valid());
  expect_no_nan(result);
  // A stopped ego that must start moving.
  PlanRequest start = straight_request(Vector2d::Zero(), Vector2d(1.0, 1.0));
  start.v0 = Vector2d::Zero();
  result = plan(start);
  EXPECT_TRUE(result.valid());
  expect_no_nan(result);
}

TEST(Plan, UnequalDurationsInterpolate) {
  PlanRequest r;
  r.v0 = Vector2d(3.0, 0.0);
  r.durations = {0.1, 0.3, 0.05, 0.2, 0.4};
  double t = 0.0;
  for (double T : r.durations) {
    t += T;
    r.waypoints.push_back(Vector2d(3.0 * t, 0.2 * t * t));
  }
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok);
  for (int i = 0; i < 5; ++i) {
    EXPECT_LT(
        (result.trajectory.position(result.trajectory.start_time(i + 1)) - r.waypoints[i]).norm(),
        1e-9);
  }
}

TEST(Plan, BadInputsAreReportedNotUndefined) {
  const PlanRequest good = straight_request(Vector2d::Zero(), Vector2d(5.0, 0.0));
  ASSERT_EQ(validate(good), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expect_invalid = [](const PlanRequest& bad, const std::string& field) {
    const PlanResult result = plan(bad);
    EXPECT_EQ(result.status, PlanStatus::invalid_input) << field;
    EXPECT_FALSE(result.valid());
    EXPECT_TRUE(result.trajectory.empty());
    EXPECT_NE(result.error.find(field), std::string::npos) << result.error;
    EXPECT_STREQ(to_string(result.status), "invalid_input");
  };
  PlanRequest bad = good;
  bad.waypoints.clear();
  expect_invalid(bad, "waypoints");
  bad = good;
  bad.waypoints[7].x() = nan;
  expect_invalid(bad, "waypoints[7]");
  bad = good;
  bad.p0.y() = std::numeric_limits<double>::infinity();
  expect_invalid(bad, "p0");
  bad = good;
  bad.dt_s = 0.0;
  expect_invalid(bad, "dt_s");
  bad = good;
  bad.durations.assign(40, 0.1);
  bad.durations[3] = -0.1;
  expect_invalid(bad, "durations[3]");
  bad.durations[3] = 0.0;
  expect_invalid(bad, "durations[3]");
  bad.durations.resize(39);
  expect_invalid(bad, "durations");
  bad = good;
  bad.v_final = Vector2d(nan, 0.0);
  expect_invalid(bad, "v_final");
  bad = good;
  bad.a0 = Vector2d(0.0, nan);
  expect_invalid(bad, "a0");
  bad = good;
  bad.limits.a_max = -1.0;
  expect_invalid(bad, "limits.a_max");
  bad = good;
  bad.limits.steer_max = 2.0;
  expect_invalid(bad, "limits.steer_max");
  bad = good;
  bad.fallback.stretch_factors = {0.5};
  expect_invalid(bad, "fallback.stretch_factors[0]");
}

TEST(Plan, StatusNames) {
  EXPECT_STREQ(to_string(PlanStatus::ok), "ok");
  EXPECT_STREQ(to_string(PlanStatus::soft), "soft");
  EXPECT_STREQ(to_string(PlanStatus::stretched), "stretched");
  EXPECT_STREQ(to_string(PlanStatus::infeasible), "infeasible");
}

}  // namespace
}  // namespace bevsim::planner
