// The GPT policy's waypoint fit (fit_waypoints_cubic): the plan it hands to the planner starts at
// the ego with the ego's velocity, keeps a cubic plan as it is, and smooths jitter away.
#include "agent/gpt_policy.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <deque>

#include "agent/gpt.hpp"
#include "sim/world/error.hpp"
#include "tests/support/demo_intersection.hpp"
#include "tests/support/test_tmp.hpp"

namespace bevsim::agent {
namespace {

using Plan = std::array<float, 2 * kGptWaypoints>;

double time_of(int k) { return (k + 1) * kDecisionDt; }  // waypoint k, s

// x(t) = v0 t + bx t^2 + cx t^3, y(t) = by t^2 + cy t^3 at the waypoint times.
Plan cubic_plan(double v0, double bx, double cx, double by, double cy) {
  Plan plan{};
  for (int k = 0; k < kGptWaypoints; ++k) {
    const double t = time_of(k);
    plan[2 * k] = static_cast<float>(v0 * t + bx * t * t + cx * t * t * t);
    plan[2 * k + 1] = static_cast<float>(by * t * t + cy * t * t * t);
  }
  return plan;
}

// The coefficients (b, c) of b t^2 + c t^3 through the residual r at waypoints i and j.
Vec2 quadratic_cubic_through(double ri, int i, double rj, int j) {
  const double ti = time_of(i), tj = time_of(j);
  Eigen::Matrix2d a;
  a << ti * ti, ti * ti * ti, tj * tj, tj * tj * tj;
  return a.inverse() * Eigen::Vector2d(ri, rj);
}

TEST(FitWaypointsCubic, StartsAtTheEgoWithItsVelocity) {
  // A plan whose own start speed (12 m/s, and 1 m/s sideways) is not the ego's (8 m/s): the fit
  // is v0 t + b t^2 + c t^3 along x and b t^2 + c t^3 along y, with v0 the ego's speed. So after
  // removing v0 t, every fitted point lies on the one curve b t^2 + c t^3 through two of them,
  // and p(t) / t tends to (v0, 0) as t -> 0.
  const double v0 = 8.0;
  Plan plan = cubic_plan(12.0, -0.3, 0.02, 0.0, 0.05);
  for (int k = 0; k < kGptWaypoints; ++k) plan[2 * k + 1] += static_cast<float>(1.0 * time_of(k));
  const std::vector<Vec2> fit = fit_waypoints_cubic(plan, v0);
  ASSERT_EQ(fit.size(), static_cast<std::size_t>(kGptWaypoints));
  for (int axis = 0; axis < 2; ++axis) {
    const double lin = axis == 0 ? v0 : 0.0;
    auto residual = [&](int k) { return fit[k][axis] - lin * time_of(k); };
    const Vec2 bc = quadratic_cubic_through(residual(9), 9, residual(29), 29);
    for (int k = 0; k < kGptWaypoints; ++k) {
      const double t = time_of(k);
      EXPECT_NEAR(residual(k), bc[0] * t * t + bc[1] * t * t * t, 1e-9)
          << "axis " << axis << " k " << k;
    }
    // The velocity at t = 0 is the fixed linear term, whatever the plan's own start speed.
    EXPECT_NEAR(fit[0][axis] / time_of(0),
                lin + bc[0] * time_of(0) + bc[1] * time_of(0) * time_of(0), 1e-9);
  }
  // So the first waypoint is 0.8 m ahead (8 m/s for 0.1 s, plus the curvature terms), not the
  // plan's 1.2 m, and 0.1 m sideways would have been the plan's; the fit's is near 0.
  EXPECT_NEAR(fit[0].x(), 0.8, 0.05);
  EXPECT_LT(std::abs(fit[0].y()), 0.05);
}

TEST(FitWaypointsCubic, ReproducesAnExactCubic) {
  const double v0 = 10.0;
  const Plan plan = cubic_plan(v0, 0.8, -0.09, 0.25, -0.03);
  const std::vector<Vec2> fit = fit_waypoints_cubic(plan, v0);
  for (int k = 0; k < kGptWaypoints; ++k) {
    EXPECT_NEAR(fit[k].x(), plan[2 * k], 1e-5) << k;  // the plan is float: ~1e-6 m of rounding
    EXPECT_NEAR(fit[k].y(), plan[2 * k + 1], 1e-5) << k;
  }
  // A stopped ego with a plan that stays put stays put.
  const std::vector<Vec2> still = fit_waypoints_cubic(Plan{}, 0.0);
  for (const Vec2& p : still) EXPECT_EQ(p, Vec2(0.0, 0.0));
}

TEST(FitWaypointsCubic, SmoothsAJitteredCubic) {
  // +-5 cm of alternating jitter on a cubic: the fit lands within a fraction of it of the cubic,
  // and its second differences (acceleration times dt^2) are the cubic's, not the jitter's.
  const double v0 = 6.0;
  const Plan clean = cubic_plan(v0, 0.5, -0.04, 0.1, -0.01);
  Plan noisy = clean;
  for (int k = 0; k < kGptWaypoints; ++k) {
    const float jitter = (k % 2 == 0 ? 0.05f : -0.05f) * (k % 3 == 0 ? 1.0f : 0.6f);
    noisy[2 * k] += jitter;
    noisy[2 * k + 1] -= jitter;
  }
  const std::vector<Vec2> fit = fit_waypoints_cubic(noisy, v0);
  double worst_fit = 0.0, worst_noisy = 0.0, worst_accel = 0.0;
  for (int k = 0; k < kGptWaypoints; ++k) {
    const Vec2 truth(clean[2 * k], clean[2 * k + 1]);
    worst_fit = std::max(worst_fit, (fit[k] - truth).norm());
    worst_noisy = std::max(worst_noisy, (Vec2(noisy[2 * k], noisy[2 * k + 1]) - truth).norm());
    if (k >= 2) {
      const Vec2 second = fit[k] - 2.0 * fit[k - 1] + fit[k - 2];
      const Vec2 truth_second = truth - 2.0 * Vec2(clean[2 * k - 2], clean[2 * k - 1]) +
                                Vec2(clean[2 * k - 4], clean[2 * k - 3]);
      worst_accel =
          std::max(worst_accel, (second - truth_second).norm() / (kDecisionDt * kDecisionDt));
    }
  }
  EXPECT_GT(worst_noisy, 0.06);  // the jitter is there
  EXPECT_LT(worst_fit, 0.02);    // and mostly gone
  EXPECT_LT(worst_accel, 0.5);   // m/s^2 off the cubic's acceleration; the jitter alone is ~20
}

}  // namespace
// A model whose waypoints are not finite fails at every tick, and each failure names that cause.
// It once said "last_motion is null" from the second tick on: the first failure had left the
// policy without the ego it last saw while the model had taken its step.
TEST(GptPolicy, EveryFailedDecisionNamesItsOwnCause) {
  GptConfig config = GptConfig::preset("tiny");
  config.waypoint_scale_m = 1e300;  // finite, but the waypoints overflow float
  const std::string path = (test::test_tmp_dir("gpt_policy") / "overflow.pt").string();
  GptTrainer(config).save(path, /*with_training_state=*/false);
  GptPolicy policy(path);
  const BevDemoScene scene = make_demo_intersection();
  policy.begin_run(scene.map);
  std::deque<Frame> history;
  const std::vector<std::string> route;
  for (int tick = 0; tick < 3; ++tick) {
    Frame frame = scene.frame;
    frame.t = tick * 0.1;
    frame.ego.pose.x += tick * 0.5;
    history.push_back(frame);
    PolicyInput input;
    input.history = &history;
    input.map = &scene.map;
    input.ego_route = &route;
    input.tick = tick;
    try {
      policy.decide(input);
      ADD_FAILURE() << "tick " << tick << ": inf waypoints passed as a decision";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("output waypoints"), std::string::npos) << "tick " << tick << ": " << e.what();
    }
  }
}

}  // namespace bevsim::agent
