// plan(): the fallback ladder (one test per rung), the vType limits at the knots, the low-speed
// cases (start from rest, creep, wait, stop), degenerate and bad inputs, and what a reused
// Planner allocates.
#include "planner/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

// Counts the heap allocations of the code between start_counting() and stop_counting(): this
// test is its own executable, so replacing the global operator new affects nothing else.
namespace {
bool g_counting = false;
long g_allocations = 0;
void start_counting() {
  g_allocations = 0;
  g_counting = true;
}
long stop_counting() {
  g_counting = false;
  return g_allocations;
}
}  // namespace

// GCC takes the free() of a replaced operator delete for a mismatch; here it is the match.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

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

// SUMO's Euler step: the position advances by the new speed times dt.
struct EulerDriver {
  Vector2d position;
  Vector2d heading;
  double speed;
  Vector2d step(double accel) {
    speed = std::max(0.0, speed + accel * 0.1);
    position += heading * (speed * 0.1);
    return position;
  }
};

void expect_no_nan(const PlanResult& result) {
  for (const FlatState& s : result.trajectory.sample(0.05)) {
    for (double value : {s.t, s.x, s.y, s.theta, s.v, s.a, s.phi, s.jerk}) {
      ASSERT_TRUE(std::isfinite(value)) << "t=" << s.t;
    }
  }
}

// The largest |theta - theta0| and the most negative speed along `heading` over the trajectory.
struct HeadingStats {
  double max_turn = 0.0;
  double min_forward_speed = 0.0;
};
HeadingStats heading_stats(const Trajectory& traj, double theta0, double until_s) {
  HeadingStats stats;
  const Vector2d h(std::cos(theta0), std::sin(theta0));
  for (const FlatState& s : traj.sample(0.01)) {
    if (s.t > until_s) break;
    stats.max_turn = std::max(stats.max_turn, std::abs(std::remainder(s.theta - theta0, 2 * M_PI)));
    stats.min_forward_speed = std::min(stats.min_forward_speed, h.dot(traj.derivative(1, s.t)));
  }
  return stats;
}

// ---- The rungs of the ladder, one test each ----

TEST(Plan, RungHardOkStraightLineHasZeroJerk) {
  const PlanResult result = plan(straight_request(Vector2d(5.0, 1.0), Vector2d(8.0, -6.0)));
  ASSERT_EQ(result.status, PlanStatus::ok) << result.error;
  EXPECT_EQ(result.solves, 1);
  EXPECT_EQ(result.soft_weight, 0.0);
  EXPECT_LT(result.max_deviation, 1e-9);
  EXPECT_LT(result.cost, 1e-16);
  EXPECT_NEAR(result.trajectory.duration(), 4.0, 1e-12);
  const FlatState end = result.trajectory.evaluate(4.0);
  EXPECT_NEAR(end.v, 10.0, 1e-9);  // v_final estimated from the waypoints
  EXPECT_NEAR(end.x, 5.0 + 32.0, 1e-9);
}

// Positions at 0.1 s of a drive at `speed` along a polyline (SUMO moves cars along lane
// polylines), starting at its first vertex.
std::vector<Vector2d> along_polyline(const std::vector<Vector2d>& vertices, double speed, int n) {
  std::vector<Vector2d> positions;
  size_t segment = 0;
  double into = 0.0;  // m along the current segment
  for (int i = 1; i <= n; ++i) {
    into += speed * 0.1;
    while (segment + 1 < vertices.size() - 1 &&
           into > (vertices[segment + 1] - vertices[segment]).norm()) {
      into -= (vertices[segment + 1] - vertices[segment]).norm();
      ++segment;
    }
    const Vector2d dir = (vertices[segment + 1] - vertices[segment]).normalized();
    positions.push_back(vertices[segment] + into * dir);
  }
  return positions;
}

TEST(Plan, RungSmoothedOkJunctionTurnDrawnAsAPolyline) {
  // A left turn of radius 8 m at 7 m/s (6.1 m/s^2), drawn as SUMO draws a junction's lane: 5
  // points on the arc, so the direction jumps by 22.5 degrees at each vertex. The quintic
  // through the positions swings sideways at every vertex; a path that cuts the corners by a
  // few centimetres meets the limits, and that is still `ok`.
  std::vector<Vector2d> vertices = {Vector2d(-20.0, -8.0)};
  for (int k = 0; k <= 4; ++k) {
    const double angle = -M_PI / 2 + k * M_PI / 8;
    vertices.push_back(Vector2d(8.0 * std::cos(angle), 8.0 * std::sin(angle)));
  }
  vertices.push_back(Vector2d(8.0, 40.0));
  PlanRequest r;
  r.p0 = vertices[0];
  r.v0 = Vector2d(7.0, 0.0);
  r.waypoints = along_polyline(vertices, 7.0, 40);
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok);
  EXPECT_FALSE(result.hard_knots.within(r.limits));
  EXPECT_NE(result.hard_knots.violations(r.limits).find("lat_accel"), std::string::npos);
  EXPECT_GT(result.soft_weight, 0.0);
  EXPECT_GT(result.max_deviation, 0.01);
  EXPECT_LE(result.max_deviation, r.fallback.waypoint_tolerance);
  EXPECT_TRUE(check_knots(result.trajectory, r.limits).within(r.limits));
  // With no tolerance the same smoothing is reported as soft.
  r.fallback.waypoint_tolerance = 0.0;
  const PlanResult strict = plan(r);
  EXPECT_EQ(strict.status, PlanStatus::soft);
  EXPECT_EQ(strict.soft_weight, result.soft_weight);
}

TEST(Plan, RungInfeasibleBrakesHarderWhenTheWaypointsStopSooner) {
  // At 15 m/s with v_max = 10 no plan meets the limits. The waypoints stop after 15 m, which
  // needs 7.5 m/s^2: the fallback stops there instead of braking at decel (4.5, 25 m).
  PlanRequest r;
  r.v0 = Vector2d(15.0, 0.0);
  r.limits.v_max = 10.0;
  for (int i = 1; i <= 40; ++i) {
    const double t = std::min(0.1 * i, 2.0);
    r.waypoints.push_back(Vector2d(15.0 * t - 3.75 * t * t, 0.0));
  }
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::infeasible);
  const double end = result.trajectory.duration();
  EXPECT_NEAR(result.trajectory.position(end).x(), 15.0, 1e-6);
  EXPECT_NEAR(result.trajectory.derivative(2, 0.5).norm(), 7.5, 1e-9);
  // A stop beyond what decel needs brakes at decel; one that would need more than
  // emergency_decel brakes at emergency_decel.
  for (auto [stop_m, decel] : {std::pair{40.0, r.limits.decel}, std::pair{5.0, r.limits.emergency_decel}}) {
    r.waypoints.assign(40, Vector2d(stop_m, 0.0));
    for (int i = 0; i < 5; ++i) r.waypoints[i] = Vector2d(stop_m * (i + 1) / 6.0, 0.0);
    const PlanResult other = plan(r);
    ASSERT_EQ(other.status, PlanStatus::infeasible) << stop_m;
    EXPECT_NEAR(other.trajectory.derivative(2, 0.5).norm(), decel, 1e-9) << stop_m;
  }
}

TEST(Plan, SumoDriverThatDawdlesIsOkWithinTheKnotAccelOfItsVtype) {
  // A Krauss driver accelerating at up to SUMO's accel (2.6) with sigma = 0.5: each step takes
  // up to sigma * accel * dt off. The quintic through those positions reaches more than 2.6 at
  // its knots, within the 2.6 * (1 + 0.75 * 0.5) of from_vtype.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PlanRequest r;
  r.p0 = Vector2d(100.0, 50.0);
  r.theta0 = 0.3;
  r.limits = Limits::from_vtype(2.6, 4.5, 9.0, 5.0, 55.55, 0.5);
  const Vector2d h(std::cos(0.3), std::sin(0.3));
  EulerDriver driver{r.p0, h, 8.0};
  r.v0 = h * driver.speed;
  for (int i = 1; i <= 40; ++i) r.waypoints.push_back(driver.step(2.6 * (1.0 - 0.5 * u(rng))));
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok);
  EXPECT_EQ(result.solves, 1);
  EXPECT_GT(result.hard_knots.max_accel, 2.6);
  // With the vType's accel as the bound, the hard solution breaks it.
  r.limits.accel = 2.6;
  EXPECT_NE(plan(r).hard_knots.violations(r.limits).find("accel"), std::string::npos);
}

TEST(Plan, RungSoftZigZagWaypointsMeetTheLimitsFartherThanTheTolerance) {
  PlanRequest r = straight_request(Vector2d::Zero(), Vector2d(10.0, 0.0));
  // Lateral noise of +-0.3 m every 0.1 s (the last three waypoints, from which v_final is
  // estimated, stay clean).
  for (size_t i = 0; i + 3 < r.waypoints.size(); ++i) r.waypoints[i].y() += (i % 2 ? 0.3 : -0.3);
  const PlanResult result = plan(r);
  EXPECT_EQ(result.status, PlanStatus::soft);
  EXPECT_GT(result.soft_weight, 0.0);
  EXPECT_GT(result.max_deviation, r.fallback.waypoint_tolerance);
  EXPECT_EQ(result.time_scale, 1.0);
  const KnotReport knots = check_knots(result.trajectory, r.limits);
  EXPECT_TRUE(knots.within(r.limits)) << knots.violations(r.limits);
  // The knots the check reads are the trajectory's own piece ends.
  for (int i = 0; i < result.trajectory.num_pieces(); ++i) {
    const FlatState s = result.trajectory.evaluate(result.trajectory.start_time(i + 1));
    EXPECT_LE(s.v, r.limits.v_max * (1 + 1e-9));
    EXPECT_LE(std::abs(s.phi), r.limits.steer_max * (1 + 1e-9));
  }
  // The hard solution really did break a limit, and the report says which.
  EXPECT_FALSE(result.hard_knots.within(r.limits));
  EXPECT_NE(result.hard_knots.violations(r.limits).find("lat_accel"), std::string::npos);
  // And the end stays hard.
  EXPECT_LT((result.trajectory.position(4.0) - r.waypoints.back()).norm(), 1e-9);
}

TEST(Plan, RungSoftWithAFreeEndForAHorizonThatEndsInsideATooTightTurn) {
  // idm's request at 9.0 s of family777-000 (`make-scenarios.sh family 777 8`), in its own frame:
  // braking from 11.4 m/s into a right turn whose smoothed lane centre bends at a radius of about
  // 4 m, tighter than a passenger that steers 0.6 rad (3 m / tan(0.6): 4.4 m), and the horizon ends
  // inside it. With the estimated end velocity the end pose is one that no path within the
  // steering bound reaches, however soft the waypoints or slow the timing; with the end velocity
  // free, a path that ends a little wider meets every limit.
  PlanRequest r;
  r.limits.steer_max = 0.6;
  r.v0 = Vector2d(11.358, 0.058);
  r.a0 = Vector2d(-2.312, 0.222);
  r.theta0 = 0.00511;
  r.waypoints = {
      {1.127, -0.000}, {2.234, -0.000}, {3.321, -0.000}, {4.388, -0.001}, {5.434, -0.001},
      {6.460, -0.002}, {7.466, -0.002}, {8.451, -0.002}, {9.415, -0.003}, {10.360, -0.003},
      {11.283, -0.004}, {12.187, -0.004}, {13.070, -0.005}, {13.932, -0.005}, {14.774, -0.006},
      {15.596, -0.006}, {16.396, -0.006}, {17.177, -0.007}, {17.937, -0.007}, {18.676, -0.007},
      {19.395, -0.009}, {20.093, -0.015}, {20.771, -0.021}, {21.428, -0.026}, {22.064, -0.037},
      {22.679, -0.057}, {23.274, -0.081}, {23.847, -0.120}, {24.397, -0.179}, {24.921, -0.270},
      {25.417, -0.397}, {25.881, -0.558}, {26.309, -0.753}, {26.695, -0.985}, {27.042, -1.246},
      {27.355, -1.538}, {27.632, -1.857}, {27.875, -2.199}, {28.085, -2.564}, {28.260, -2.949}};
  const PlanResult result = plan(r);
  ASSERT_TRUE(result.status == PlanStatus::ok || result.status == PlanStatus::soft) << to_string(result.status);
  EXPECT_TRUE(result.free_end);
  EXPECT_GT(result.soft_weight, 0.0);
  EXPECT_NE(result.hard_knots.violations(r.limits).find("steer"), std::string::npos);
  EXPECT_TRUE(check_knots(result.trajectory, r.limits).within(r.limits));
  EXPECT_LT((result.trajectory.position(4.0) - r.waypoints.back()).norm(), 1e-9);  // the end stays
  // The same end velocity, given: nothing meets the limits at the requested timing.
  r.v_final = make_problem(r).v_final;
  const PlanResult fixed = plan(r);
  EXPECT_FALSE(fixed.free_end);
  EXPECT_TRUE(fixed.status == PlanStatus::stretched || fixed.status == PlanStatus::infeasible)
      << to_string(fixed.status);
}

TEST(Plan, RungStretchedTooFastWaypoints) {
  // 120 m in 4 s from rest needs 30 m/s on average; v_max is 20.
  PlanRequest r;
  for (int i = 1; i <= 40; ++i) r.waypoints.push_back(Vector2d(120.0 * i / 40.0, 0.0));
  r.v_final = Vector2d(15.0, 0.0);
  r.limits.v_max = 20.0;
  r.limits.accel = 6.0;
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::stretched);
  EXPECT_GT(result.time_scale, 1.0);
  EXPECT_NEAR(result.trajectory.duration(), 4.0 * result.time_scale, 1e-9);
  EXPECT_TRUE(check_knots(result.trajectory, r.limits).within(r.limits));
  EXPECT_LT((result.trajectory.position(result.trajectory.duration()) - r.waypoints.back()).norm(),
            1e-9);
  expect_no_nan(result);
}

TEST(Plan, RungInfeasibleBrakesStraightAtDecel) {
  // Already at 30 m/s with v_max = 20: no plan can meet the limit at t = 0.1 s.
  PlanRequest r = straight_request(Vector2d(0.0, 0.0), Vector2d(0.0, 30.0));
  r.limits.v_max = 20.0;
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::infeasible);
  EXPECT_TRUE(std::isinf(result.max_deviation));
  EXPECT_NE(result.hard_knots.violations(r.limits).find("speed"), std::string::npos);
  const Trajectory& traj = result.trajectory;
  EXPECT_GE(traj.duration(), 4.0);
  double previous_speed = 30.0 + 1e-9;
  for (const FlatState& s : traj.sample(0.1)) {
    EXPECT_LE(s.v, previous_speed);
    previous_speed = s.v;
    // The fallback brakes at decel (4.5), the rate SUMO's followers expect, not at
    // emergency_decel (9), the bound of the check.
    EXPECT_LE(traj.derivative(2, s.t).norm(), r.limits.decel * (1 + 1e-12));
    EXPECT_NEAR(s.x, 0.0, 1e-12);  // straight along the initial velocity
    EXPECT_NEAR(s.theta, M_PI / 2, 1e-12);
  }
  EXPECT_NEAR(traj.evaluate(traj.duration()).v, 0.0, 1e-9);
  EXPECT_NEAR(traj.evaluate(traj.duration()).y, 30.0 * 30.0 / (2.0 * r.limits.decel), 1e-9);
  expect_no_nan(result);
}

// ---- The limits of a vType ----

TEST(Limits, FromVtypeMirrorsSumosPassenger) {
  const Limits sumo = Limits::from_vtype(2.6, 4.5, 9.0, 5.0, 55.55);
  EXPECT_EQ(sumo.validate(), "");
  EXPECT_DOUBLE_EQ(sumo.v_max, 55.55);
  EXPECT_DOUBLE_EQ(sumo.accel, 2.6 * 1.375);  // accel * (1 + 0.75 sigma), sigma = 0.5
  EXPECT_DOUBLE_EQ(sumo.decel, 4.5);
  EXPECT_DOUBLE_EQ(sumo.emergency_decel, 9.0);
  EXPECT_DOUBLE_EQ(sumo.lat_accel, 9.0);
  EXPECT_DOUBLE_EQ(sumo.wheelbase, 3.0);  // 0.6 * length
  EXPECT_NEAR(sumo.max_curvature(), std::tan(0.7) / 3.0, 1e-15);  // a turn of 3.6 m
  // The defaults are that vType.
  const Limits defaults;
  EXPECT_DOUBLE_EQ(defaults.accel, sumo.accel);
  EXPECT_DOUBLE_EQ(defaults.decel, sumo.decel);
  EXPECT_DOUBLE_EQ(defaults.emergency_decel, sumo.emergency_decel);
  EXPECT_DOUBLE_EQ(defaults.lat_accel, sumo.lat_accel);
  EXPECT_DOUBLE_EQ(defaults.wheelbase, sumo.wheelbase);
  EXPECT_DOUBLE_EQ(defaults.v_max, sumo.v_max);
  // A driver without imperfection needs no headroom; an emergencyDecel below decel is raised.
  EXPECT_DOUBLE_EQ(Limits::from_vtype(2.6, 4.5, 9.0, 5.0, 55.55, 0.0).accel, 2.6);
  const Limits truck = Limits::from_vtype(1.3, 4.0, 3.0, 12.0, 25.0, 0.5);
  EXPECT_DOUBLE_EQ(truck.emergency_decel, 4.0);
  EXPECT_DOUBLE_EQ(truck.wheelbase, 7.2);
  EXPECT_EQ(truck.validate(), "");
  EXPECT_EQ(Limits::from_vtype(0.0, 4.5, 9.0, 5.0, 55.55).validate(),
            "limits.accel: must be in (0, 1e4] m/s^2");
}

TEST(Limits, EveryBoundIsCheckedAtTheKnots) {
  const Limits limits;  // accel 3.575, emergency_decel 9, lat_accel 9, kappa_max ~0.228
  auto knot = [&](const Vector2d& v, const Vector2d& a, double heading = 0.0) {
    KnotReport report;
    report.add(v, a, heading, limits);
    return report.violations(limits);
  };
  const Vector2d x(1.0, 0.0), y(0.0, 1.0);
  EXPECT_EQ(knot(20.0 * x, Vector2d::Zero()), "");
  EXPECT_EQ(knot(56.0 * x, Vector2d::Zero()).rfind("speed ", 0), 0u);
  EXPECT_EQ(knot(10.0 * x, 3.5 * x), "");
  EXPECT_EQ(knot(10.0 * x, 4.0 * x).rfind("accel ", 0), 0u);
  // Braking is bounded by emergency_decel, not decel.
  EXPECT_EQ(knot(10.0 * x, -6.0 * x), "");
  EXPECT_EQ(knot(10.0 * x, -10.0 * x).rfind("decel ", 0), 0u);
  // 9.5 m/s^2 sideways at 10 m/s: kappa 0.095 is steerable, the grip is not.
  EXPECT_EQ(knot(10.0 * x, 9.5 * y).rfind("lat_accel ", 0), 0u);
  // 7.5 m/s^2 at 5 m/s: kappa 0.3 > 0.228, within the grip.
  EXPECT_EQ(knot(5.0 * x, 7.5 * y).rfind("steer ", 0), 0u);
  // Below creep_speed (1 m/s) the heading may turn at kappa_max * 1 m/s = 0.228 rad/s: at
  // 0.5 m/s a path of kappa 0.4 (0.1 m/s^2, 0.2 rad/s) passes, kappa 0.6 (0.3 rad/s) does not.
  EXPECT_EQ(knot(0.5 * x, 0.1 * y), "");
  EXPECT_EQ(knot(0.5 * x, 0.15 * y).rfind("steer ", 0), 0u);
  EXPECT_EQ(knot(0.05 * x, 0.02 * y).rfind("steer ", 0), 0u);  // 0.4 rad/s: turning on the spot
  // Moving backwards against the previous knot's heading.
  EXPECT_EQ(knot(-0.5 * x, Vector2d::Zero(), 0.0).rfind("reverse ", 0), 0u);
  EXPECT_EQ(knot(-0.5 * x, Vector2d::Zero(), M_PI), "");
  // At a standstill the acceleration is longitudinal along the held heading.
  EXPECT_EQ(knot(Vector2d::Zero(), 4.0 * y, M_PI / 2).rfind("accel ", 0), 0u);
  EXPECT_EQ(knot(Vector2d::Zero(), -4.0 * y, M_PI / 2), "");
}

// ---- Low speed ----

TEST(Plan, StartFromRestWithLateralNoiseLeavesAlongTheHeading) {
  // The ego stands at heading 0.4 rad; the waypoints accelerate at 2 m/s^2 along it, with
  // +-5 mm of lateral noise (a policy's, or a rounded log's). The runner passes a0 = 0 at rest.
  const double theta0 = 0.4;
  const Vector2d h(std::cos(theta0), std::sin(theta0)), left(-h.y(), h.x());
  PlanRequest r;
  r.p0 = Vector2d(10.0, -3.0);
  r.theta0 = theta0;
  r.a0 = Vector2d::Zero();
  for (int i = 1; i <= 40; ++i) {
    const double t = 0.1 * i;
    r.waypoints.push_back(r.p0 + t * t * h + 0.005 * std::sin(2.3 * i) * left);
  }
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok) << result.hard_knots.violations(r.limits);
  EXPECT_LE(result.max_deviation, 0.01);
  // It leaves along the heading and keeps it, no turn on the spot, no roll back (the end turns
  // by the ~0.02 rad of the final velocity, which is estimated from the noisy last waypoints).
  EXPECT_LT(heading_stats(result.trajectory, theta0, 1.0).max_turn, 0.01);
  const HeadingStats stats = heading_stats(result.trajectory, theta0, 4.0);
  EXPECT_LT(stats.max_turn, 0.03);
  EXPECT_EQ(stats.min_forward_speed, 0.0);
  expect_no_nan(result);
  // The plain min-jerk solution (no departure) starts off along the jerk that the noisy first
  // waypoints ask for, sideways to the car; the hard one breaks the steering bound.
  EXPECT_NE(result.hard_knots.violations(r.limits).find("steer"), std::string::npos);
  MinJerkSolver plain;
  ASSERT_TRUE(plain.solve(make_problem(r)));
  const FlatState start = plain.trajectory(theta0, r.limits.wheelbase).evaluate(0.02);
  EXPECT_GT(std::abs(start.theta - theta0), 0.3);
}

TEST(Plan, CreepInAQueueIsOk) {
  // 0.1 m/s in a queue with 1 mm of lateral wiggle, which the steering check reads as kappa ~ 100
  // 1/m: the plan smooths it within the tolerance and never rolls back. (Before the end velocity
  // was fitted over six points and could be left free, and before creep_speed, every plan here
  // was rejected, which left the ego braking for good.)
  const double theta0 = -1.2;
  const Vector2d h(std::cos(theta0), std::sin(theta0)), left(-h.y(), h.x());
  PlanRequest r;
  r.p0 = Vector2d(-4.0, 7.0);
  r.theta0 = theta0;
  r.v0 = 0.1 * h;
  r.a0 = Vector2d::Zero();
  for (int i = 1; i <= 40; ++i) {
    r.waypoints.push_back(r.p0 + (0.01 * i) * h + 0.001 * std::sin(2.3 * i) * left);
  }
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok) << result.hard_knots.violations(r.limits);
  EXPECT_LE(result.max_deviation, r.fallback.waypoint_tolerance);
  EXPECT_EQ(heading_stats(result.trajectory, theta0, 4.0).min_forward_speed, 0.0);
}

TEST(Plan, StopAtALineIsOkAndNeverRollsBack) {
  // SUMO's driver brakes from 8 m/s at 3 m/s^2 (Euler steps) to a stop at the line, then
  // stands: the positions repeat exactly for the rest of the window.
  const double theta0 = 2.0;
  const Vector2d h(std::cos(theta0), std::sin(theta0));
  PlanRequest r;
  r.p0 = Vector2d(3.0, 4.0);
  r.theta0 = theta0;
  EulerDriver driver{r.p0, h, 8.0};
  r.v0 = 8.0 * h;
  for (int i = 1; i <= 40; ++i) r.waypoints.push_back(driver.step(-3.0));
  const Vector2d line = r.waypoints.back();
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok) << result.hard_knots.violations(r.limits);
  EXPECT_EQ(result.solves, 1);
  const HeadingStats stats = heading_stats(result.trajectory, theta0, 4.0);
  EXPECT_EQ(stats.min_forward_speed, 0.0);  // a quintic through the repeated points rolls back
  EXPECT_LT(stats.max_turn, 1e-12);
  EXPECT_LT((result.trajectory.position(4.0) - line).norm(), 1e-12);
  EXPECT_LT(result.trajectory.evaluate(3.0).v, 1e-12);
  // Past the line at no time.
  for (const FlatState& s : result.trajectory.sample(0.01)) {
    EXPECT_LE(h.dot(Vector2d(s.x, s.y) - line), 1e-9) << s.t;
  }
}

TEST(Plan, WaitThenDepartIsOk) {
  // Standing at a red light for 1 s, then SUMO's start at 2.5 m/s^2.
  const double theta0 = 0.7;
  const Vector2d h(std::cos(theta0), std::sin(theta0));
  PlanRequest r;
  r.p0 = Vector2d(1.0, 2.0);
  r.theta0 = theta0;
  r.a0 = Vector2d::Zero();
  EulerDriver driver{r.p0, h, 0.0};
  for (int i = 1; i <= 40; ++i) r.waypoints.push_back(driver.step(i <= 10 ? 0.0 : 2.5));
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok) << result.hard_knots.violations(r.limits);
  EXPECT_EQ(heading_stats(result.trajectory, theta0, 4.0).min_forward_speed, 0.0);
  EXPECT_LT(heading_stats(result.trajectory, theta0, 4.0).max_turn, 1e-12);
  for (double t : {0.0, 0.5, 1.0}) {
    EXPECT_LT((result.trajectory.position(t) - r.p0).norm(), 1e-12) << t;  // it waits there
  }
  EXPECT_GT(result.trajectory.evaluate(1.2).v, 0.0);
  EXPECT_LT((result.trajectory.position(4.0) - r.waypoints.back()).norm(), 1e-9);
}

TEST(Plan, StoppedEgoAndRepeatedWaypointsGiveNoNan) {
  PlanRequest parked;
  parked.p0 = Vector2d(3.0, 4.0);
  parked.theta0 = 1.0;
  parked.waypoints.assign(40, parked.p0);
  PlanResult result = plan(parked);
  ASSERT_EQ(result.status, PlanStatus::ok);
  EXPECT_EQ(result.solves, 0);  // standing and asked to stand: nothing to solve
  EXPECT_EQ(result.cost, 0.0);
  for (const FlatState& s : result.trajectory.sample(0.1)) {
    EXPECT_EQ(s.theta, 1.0);
    EXPECT_EQ(s.phi, 0.0);
    EXPECT_EQ(s.v, 0.0);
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

// ---- The rest of the request ----

TEST(Plan, RestToRestThroughThePublicApi) {
  PlanRequest r;
  r.waypoints = {Vector2d(1.0, 0.0)};
  r.durations = {1.0};
  r.v_final = Vector2d::Zero();
  r.limits.accel = 20.0;  // the quintic starts at 5 m/s^2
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
  std::vector<Vector2d> nodes = {Vector2d::Zero(), r.v0 * 0.1 + 0.5 * a * 0.01,
                                 r.v0 * 0.3 + 0.5 * a * 0.09};
  EXPECT_LT((estimate_final_velocity(nodes, {0.1, 0.2}) - (r.v0 + a * 0.3)).norm(), 1e-12);
  // Over more nodes than the fit takes (six), too.
  std::vector<Vector2d> many = {Vector2d::Zero()};
  std::vector<double> gaps;
  t = 0.0;
  for (int i = 1; i <= 9; ++i) {
    gaps.push_back(0.05 + 0.02 * i);
    t += gaps.back();
    many.push_back(r.v0 * t + 0.5 * a * t * t);
  }
  EXPECT_LT((estimate_final_velocity(many, gaps) - (r.v0 + a * t)).norm(), 1e-9);
}

TEST(Plan, FinalVelocityEstimateIsNotSetByTheNoiseOfTheLastThreePoints) {
  // A drive at 10 m/s with +-1 cm of alternating lateral noise: the quadratic through the last
  // three points amplifies it into a sideways velocity of about 0.4 m/s, which the solution must
  // end with; the fit over six points is off by less than half of that.
  std::vector<Vector2d> nodes;
  const std::vector<double> gaps(9, 0.1);
  for (int i = 0; i < 10; ++i) nodes.push_back(Vector2d(i, i % 2 ? 0.01 : -0.01));
  const Vector2d truth(10.0, 0.0);
  const std::vector<Vector2d> last_three(nodes.end() - 3, nodes.end());
  const double three = (estimate_final_velocity(last_three, {0.1, 0.1}) - truth).norm();
  const double six = (estimate_final_velocity(nodes, gaps) - truth).norm();
  EXPECT_GT(three, 0.3);
  EXPECT_LT(six, 0.5 * three);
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

TEST(Plan, ReusedPlannerGivesBitIdenticalResults) {
  // A Planner keeps its factorisation between calls; the result must not depend on it.
  std::vector<PlanRequest> requests;
  requests.push_back(straight_request(Vector2d(1.0, 2.0), Vector2d(5.0, 1.0)));
  PlanRequest zigzag = straight_request(Vector2d::Zero(), Vector2d(10.0, 0.0));
  for (size_t i = 0; i + 3 < zigzag.waypoints.size(); ++i)
    zigzag.waypoints[i].y() += (i % 2 ? 0.3 : -0.3);
  requests.push_back(zigzag);
  PlanRequest moved = requests[0];
  for (Vector2d& w : moved.waypoints) w += Vector2d(0.5, -0.1);
  requests.push_back(moved);
  requests.push_back(requests[0]);
  Planner reused;
  for (size_t k = 0; k < requests.size(); ++k) {
    const PlanResult a = reused.plan(requests[k]);
    const PlanResult b = plan(requests[k]);
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.trajectory.num_pieces(), b.trajectory.num_pieces());
    for (int i = 0; i < a.trajectory.num_pieces(); ++i) {
      for (int j = 0; j < 12; ++j) {
        ASSERT_EQ(a.trajectory.piece(i).coeffs(j), b.trajectory.piece(i).coeffs(j)) << k;
      }
    }
    EXPECT_EQ(a.cost, b.cost);
  }
}

TEST(Plan, HaltStopsAtTheRestThenLeavesItWithinOneHorizon) {
  // SUMO's driver brakes from 4.6 m/s at 4.5 m/s^2 to a stop, stands for 1.6 s (a light turns
  // green, a queue moves on) and leaves at 2.5 m/s^2, all within the 4 s window. One quintic
  // through the repeated points rolls backwards and turns round (family777-000 at t = 95 s,
  // where track's plans were infeasible for 2 s); split at the rest, both halves are exact.
  const double theta0 = -2.3;
  const Vector2d h(std::cos(theta0), std::sin(theta0));
  PlanRequest r;
  r.p0 = Vector2d(806.0, 247.0);
  r.theta0 = theta0;
  r.v0 = 4.6 * h;
  r.a0 = -4.5 * h;
  EulerDriver driver{r.p0, h, 4.6};
  int standing = 0;
  for (int i = 1; i <= 40; ++i) {
    const bool stopped = driver.speed == 0.0 && standing < 16;
    if (stopped) ++standing;
    r.waypoints.push_back(driver.step(stopped ? 0.0 : standing == 0 ? -4.5 : 2.5));
  }
  ASSERT_EQ(standing, 16);
  const Vector2d rest = r.waypoints[12];
  ASSERT_EQ(r.waypoints[11], rest);  // the speed reached 0 at the 11th step
  const PlanResult result = plan(r);
  ASSERT_EQ(result.status, PlanStatus::ok) << result.hard_knots.violations(r.limits);
  EXPECT_EQ(result.solves, 2);
  const HeadingStats stats = heading_stats(result.trajectory, theta0, 4.0);
  EXPECT_EQ(stats.min_forward_speed, 0.0);
  EXPECT_LT(stats.max_turn, 1e-9);
  for (double t : {1.2, 1.8, 2.4}) EXPECT_LT((result.trajectory.position(t) - rest).norm(), 1e-9) << t;
  EXPECT_GT(result.trajectory.evaluate(3.5).v, 0.5);  // it left again
  EXPECT_NEAR(result.trajectory.duration(), 4.0, 1e-9);
  EXPECT_LT((result.trajectory.position(4.0) - r.waypoints.back()).norm(), 1e-9);
  EXPECT_LT(result.max_deviation, 1e-6);
}

TEST(Planner, ReuseAllocatesOnlyTheReturnedTrajectory) {
  // Per call, the solves and the knot checks allocate nothing: the two allocations are the
  // returned Trajectory's pieces and start times.
  PlanRequest ok = straight_request(Vector2d(1.0, 2.0), Vector2d(5.0, 1.0));
  PlanRequest zigzag = straight_request(Vector2d::Zero(), Vector2d(10.0, 0.0));
  for (size_t i = 0; i + 3 < zigzag.waypoints.size(); ++i)
    zigzag.waypoints[i].y() += (i % 2 ? 0.3 : -0.3);
  PlanRequest departure = straight_request(Vector2d::Zero(), Vector2d(1.0, 0.0));
  departure.v0 = Vector2d::Zero();  // from rest: the two-system departure
  PlanRequest stop = straight_request(Vector2d::Zero(), Vector2d(5.0, 0.0));
  for (size_t i = 20; i < stop.waypoints.size(); ++i) stop.waypoints[i] = stop.waypoints[19];
  Planner planner;
  planner.plan(zigzag);  // the first calls size the buffers
  planner.plan(departure);
  for (const PlanRequest* request : {&ok, &zigzag, &departure, &stop, &ok}) {
    start_counting();
    const PlanResult result = planner.plan(*request);
    const long allocations = stop_counting();
    EXPECT_TRUE(result.valid());
    EXPECT_EQ(allocations, 2) << to_string(result.status) << " after " << result.solves << " solves";
  }
  // The solver on its own, with the factorisation reused and without.
  MinJerkProblem a = make_problem(ok);
  MinJerkProblem b = a;
  b.durations.back() = 0.2;
  MinJerkSolver solver;
  solver.solve(a);
  for (const MinJerkProblem* problem : {&a, &b, &a}) {
    start_counting();
    const bool solved = solver.solve(*problem);
    EXPECT_EQ(stop_counting(), 0);
    EXPECT_TRUE(solved);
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
  bad.theta0 = nan;
  expect_invalid(bad, "theta0");
  bad = good;
  bad.limits.v_max = 0.0;
  expect_invalid(bad, "limits.v_max");
  bad = good;
  bad.limits.accel = -1.0;
  expect_invalid(bad, "limits.accel");
  bad = good;
  bad.limits.decel = nan;
  expect_invalid(bad, "limits.decel");
  bad = good;
  bad.limits.emergency_decel = 4.0;  // below decel
  expect_invalid(bad, "limits.emergency_decel");
  bad = good;
  bad.limits.lat_accel = 0.0;
  expect_invalid(bad, "limits.lat_accel");
  bad = good;
  bad.limits.steer_max = 2.0;
  expect_invalid(bad, "limits.steer_max");
  bad = good;
  bad.limits.wheelbase = -3.0;
  expect_invalid(bad, "limits.wheelbase");
  bad = good;
  bad.limits.creep_speed = -0.1;
  expect_invalid(bad, "limits.creep_speed");
  bad = good;
  bad.fallback.waypoint_tolerance = nan;
  expect_invalid(bad, "fallback.waypoint_tolerance");
  bad = good;
  bad.fallback.soft_weights = {1.0, 0.0};
  expect_invalid(bad, "fallback.soft_weights[1]");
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
