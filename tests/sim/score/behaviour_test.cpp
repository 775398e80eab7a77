// The behaviour metrics behind the paper4 checks (sim/score/behaviour.hpp) on constructed ego
// trajectories through the demo intersection, each passing and failing, and the checks' verdicts
// (evaluate_checks, validate_checks).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/score/behaviour.hpp"
#include "sim/score/metrics.hpp"
#include "sim/world/error.hpp"
#include "tests/support/demo_intersection.hpp"

namespace bevsim {
namespace {

using ::testing::HasSubstr;

// The demo intersection (3 lanes a way): the ego eastbound in lane W_in_1, whose stop line is at
// the junction's west edge, x = 483.4; the junction spans x in [483.4, 516.6].
class BehaviourTest : public ::testing::Test {
 protected:
  BehaviourTest() : scene_(make_demo_intersection(3, 0)) {}

  std::shared_ptr<const BehaviourMap> map() const { return std::make_shared<const BehaviourMap>(scene_.map); }

  // The ego at x (y of its lane), heading east, at `speed`, with the W_in_1 signal `colour`.
  Frame at(double t, double x, double speed, SignalColor colour = SignalColor::green) const {
    Frame f = scene_.frame;
    f.t = t;
    f.ego.pose.x = x;
    f.ego.speed = speed;
    for (SignalState& s : f.signals)
      if (s.lane_id == "W_in_1") s.color = colour;
    return f;
  }

  BevDemoScene scene_;
};

TEST_F(BehaviourTest, JunctionCrossedIsTheTimeTheEgoLeavesTheSignalizedJunction) {
  BehaviourTracker drive(map());
  for (int k = 0; k <= 80; ++k) drive.add(at(10.0 + 0.1 * k, 458.4 + k, 10.0));
  // First tick past x = 516.6: k = 59 (x = 517.4), 5.9 s after the first tick.
  EXPECT_NEAR(drive.finish().junction_crossed_s, 5.9, 1e-9);

  BehaviourTracker stops(map());
  for (int k = 0; k <= 80; ++k) stops.add(at(0.1 * k, std::min(458.4 + k, 480.0), 0.0));
  EXPECT_TRUE(std::isnan(stops.finish().junction_crossed_s)) << "it never entered";

  // A junction with no signalized stop line is not one the check is about.
  BevDemoScene plain = make_demo_intersection(3, 0);
  for (StopLine& s : plain.map.stop_lines) s.signalized = false;
  BehaviourTracker unsignalized(std::make_shared<const BehaviourMap>(plain.map));
  for (int k = 0; k <= 80; ++k) unsignalized.add(at(0.1 * k, 458.4 + k, 10.0));
  EXPECT_TRUE(std::isnan(unsignalized.finish().junction_crossed_s));
}

TEST_F(BehaviourTest, MeanSpeedRatioIsTheSpeedOverTheLaneLimitOutsideJunctions) {
  const double limit = scene_.map.lanes[*scene_.map.lane_index("W_in_1")].max_speed;
  BehaviourTracker half(map());
  // 20 ticks on the approach at half the limit, then 30 inside the junction at the limit (left
  // out of the mean).
  for (int k = 0; k < 20; ++k) half.add(at(0.1 * k, 440.0 + 0.5 * k, 0.5 * limit));
  for (int k = 0; k < 30; ++k) half.add(at(2.0 + 0.1 * k, 490.0 + 0.5 * k, limit));
  EXPECT_NEAR(half.finish().mean_speed_ratio, 0.5, 1e-12);

  // Facing the other way, the eastbound lane is not the ego's: no lane, no ratio.
  BehaviourTracker wrong_way(map());
  Frame f = at(0.0, 440.0, 5.0);
  f.ego.pose.yaw = M_PI;
  wrong_way.add(f);
  EXPECT_TRUE(std::isnan(wrong_way.finish().mean_speed_ratio));
}

TEST_F(BehaviourTest, StartDelayRunsFromTheGreenToMovingFaster1MetrePerSecond) {
  BehaviourTracker prompt(map());
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.1 * k;
    const SignalColor colour = t < 2.0 - 1e-9 ? SignalColor::red : SignalColor::green;
    prompt.add(at(t, 480.0, t < 3.5 - 1e-9 ? 0.0 : 2.0, colour));
  }
  EXPECT_NEAR(prompt.finish().start_delay_s, 1.5, 1e-9);

  BehaviourTracker never(map());
  for (int k = 0; k <= 60; ++k)
    never.add(at(0.1 * k, 480.0, 0.0, k < 20 ? SignalColor::red : SignalColor::green));
  EXPECT_TRUE(std::isnan(never.finish().start_delay_s)) << "the ego never started";

  // A green while the ego is moving is not a start.
  BehaviourTracker rolling(map());
  for (int k = 0; k <= 20; ++k)
    rolling.add(at(0.1 * k, 460.0 + 0.5 * k, 5.0, k < 10 ? SignalColor::red : SignalColor::green));
  EXPECT_TRUE(std::isnan(rolling.finish().start_delay_s));
}

TEST(BehaviourChecks, EvaluateMarksEachBoundAndAMissingMetric) {
  std::vector<ScenarioCheck> checks(4);
  checks[0] = {"red_light@full", std::nullopt, 0.0, 3};
  checks[1] = {"start_delay_s@full", std::nullopt, 3.0, 4};
  checks[2] = {"mean_speed_ratio@full", 0.6, std::nullopt, 5};
  checks[3] = {"junction_crossed_s@full", std::nullopt, 20.0, 6};
  const std::map<std::string, double> metrics = {
      {"red_light@full", 1.0}, {"start_delay_s@full", 0.4}, {"mean_speed_ratio@full", 0.6}};
  const std::vector<CheckResult> r = evaluate_checks(checks, metrics);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_FALSE(r[0].passed);  // 1 red light, max 0
  EXPECT_EQ(*r[0].value, 1.0);
  EXPECT_TRUE(r[1].passed);
  EXPECT_TRUE(r[2].passed);  // the bound itself passes
  EXPECT_FALSE(r[3].passed);  // not valid in the run: it never crossed
  EXPECT_FALSE(r[3].value.has_value());
}

TEST(BehaviourChecks, ValidateNamesTheFileLineAndKeyOfAnUnknownMetric) {
  Scenario s;
  s.file = "/x/a.yaml";
  s.checks = {{"red_light@full", std::nullopt, 0.0, 3}, {"wobble@full", std::nullopt, 1.0, 7}};
  try {
    validate_checks(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/x/a.yaml:7: checks.wobble@full"));
  }
  s.checks = {{"ADE@1s", std::nullopt, 1.0, 4}};
  EXPECT_THROW(validate_checks(s), Error);  // open loop
  s.checks = {{"CR@4s", std::nullopt, 0.0, 4}, {"progress@full", 10.0, std::nullopt, 5}};
  EXPECT_NO_THROW(validate_checks(s));
}

}  // namespace
}  // namespace bevsim
