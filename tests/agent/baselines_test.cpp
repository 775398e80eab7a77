// Tests of the baseline policies (agent/baselines.hpp): track, expert replay, constant velocity,
// and the structural rule that only a ReferencePolicy sees the reference pass.
//
// The reference is a hand-built log: the ego drives a circle of radius 30 m about the origin,
// counter-clockwise, 0.02 rad per tick, so each waypoint's world position is known exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "agent/baselines.hpp"
#include "sim/world/policy.hpp"
#include "sim/world/world.hpp"
#include "tests/support/policy_scene.hpp"

namespace bevsim::agent {
namespace {

// ---- the reference stays out of PolicyInput (issue 12, item 7) ----

// Detection idiom: true when T has a data member (or member function) named `reference`.
template <typename T, typename = void>
struct has_member_reference : std::false_type {};
template <typename T>
struct has_member_reference<T, std::void_t<decltype(&T::reference)>> : std::true_type {};

// True when T declares decide_on_reference (the only way the reference pass reaches a policy).
template <typename T, typename = void>
struct has_decide_on_reference : std::false_type {};
template <typename T>
struct has_decide_on_reference<T, std::void_t<decltype(&T::decide_on_reference)>> : std::true_type {
};

struct WithReference {  // the trait's positive control: the old PolicyInput had this field
  const std::vector<Frame>* reference = nullptr;
};
static_assert(has_member_reference<WithReference>::value,
              "the trait must detect a `reference` member");
static_assert(!has_member_reference<PolicyInput>::value,
              "PolicyInput must not carry the reference pass: only a ReferencePolicy may see it");
static_assert(!has_decide_on_reference<Policy>::value &&
                  !has_decide_on_reference<ConstantVelocityPolicy>::value,
              "a plain Policy has no way to receive the reference pass");
static_assert(has_decide_on_reference<ReferencePolicy>::value);
static_assert(std::is_base_of_v<ReferencePolicy, TrackPolicy> &&
              std::is_base_of_v<ReferencePolicy, ExpertReplayPolicy>);
static_assert(!std::is_base_of_v<ReferencePolicy, ConstantVelocityPolicy>);

// ---- fixtures ----

constexpr double kRadius = 30.0;   // m
constexpr double kStepRad = 0.02;  // rad per tick: 0.6 m per tick, 6 m/s
constexpr int kReferenceTicks = 60;

Pose reference_pose(int k) {
  const double a = kStepRad * k;
  return {kRadius * std::cos(a), kRadius * std::sin(a), wrap_angle(a + M_PI / 2)};
}

std::vector<Frame> reference_log() {
  std::vector<Frame> frames(kReferenceTicks);
  for (int k = 0; k < kReferenceTicks; ++k) {
    frames[k].t = k * kDecisionDt;
    frames[k].ego.id = "ego";
    frames[k].ego.pose = reference_pose(k);
    frames[k].ego.speed = kRadius * kStepRad / kDecisionDt;
  }
  return frames;
}

// The closed-loop ego, which has drifted from the reference: 1.5 m to one side, 0.8 m behind
// and turned by 0.3 rad.
Pose drifted(const Pose& p) {
  const Vec2 q = world_from_body(p, {-0.8, 1.5});
  return {q.x(), q.y(), wrap_angle(p.yaw + 0.3)};
}

using LoopState = test::PolicyScene;

LoopState loop_with_ego(const Pose& ego_pose, double speed = 6.0) {
  LoopState s;
  Frame f;
  f.ego.id = "ego";
  f.ego.pose = ego_pose;
  f.ego.speed = speed;
  s.history.push_back(f);
  return s;
}

// Waypoint i (0-based) of a decision at tick k is the reference ego at tick min(k + i + 1, last).
Vec2 reference_target(const std::vector<Frame>& ref, long k, int i) {
  const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(k) + i + 1, ref.size() - 1);
  return ref[j].ego.pose.position();
}

// ---- track ----

TEST(TrackPolicy, WaypointsAreTheNextFortyReferencePositions) {
  const std::vector<Frame> ref = reference_log();
  TrackPolicy track;
  const long k = 5;
  LoopState loop = loop_with_ego(ref[k].ego.pose);  // on the reference
  Decision d = track.decide_on_reference(loop.input(k), ref);
  check_decision(d);
  ASSERT_TRUE(d.valid) << d.error;
  ASSERT_EQ(d.waypoints_ego.size(), static_cast<std::size_t>(kDecisionSteps));
  for (int i = 0; i < kDecisionSteps; ++i) {
    const Vec2 world = world_from_body(ref[k].ego.pose, d.waypoints_ego[i]);
    EXPECT_NEAR((world - reference_target(ref, k, i)).norm(), 0.0, 1e-9) << "waypoint " << i;
  }
  // In the ego frame: the first waypoint is 0.6 m ahead and curving left (the circle's inside).
  EXPECT_NEAR(d.waypoints_ego[0].norm(), 2.0 * kRadius * std::sin(kStepRad / 2), 1e-9);
  EXPECT_GT(d.waypoints_ego[0].x(), 0.5);
  EXPECT_GT(d.waypoints_ego[39].y(), 0.0);
}

TEST(TrackPolicy, UsesTheClosedLoopEgosFrameNotTheReferences) {
  const std::vector<Frame> ref = reference_log();
  TrackPolicy track;
  const long k = 10;
  const Pose ego = drifted(ref[k].ego.pose);
  LoopState loop = loop_with_ego(ego);
  Decision d = track.decide_on_reference(loop.input(k), ref);
  check_decision(d);
  ASSERT_TRUE(d.valid) << d.error;
  for (int i = 0; i < kDecisionSteps; ++i) {
    // Mapped back with the current ego pose, the waypoints are the reference positions...
    EXPECT_NEAR((world_from_body(ego, d.waypoints_ego[i]) - reference_target(ref, k, i)).norm(),
                0.0, 1e-9)
        << "waypoint " << i;
    // ...and mapped with the reference ego's pose they are not (the frames differ by 0.3 rad
    // and 1.7 m).
    EXPECT_GT(
        (world_from_body(ref[k].ego.pose, d.waypoints_ego[i]) - reference_target(ref, k, i)).norm(),
        1.0);
  }
}

TEST(TrackPolicy, GoesOnAtTheLastVelocityPastTheEnd) {
  const std::vector<Frame> ref = reference_log();
  TrackPolicy track;
  const long k = 45;  // 14 ticks left in the log: waypoints 14..39 extrapolate
  const Pose ego = drifted(ref[k].ego.pose);
  LoopState loop = loop_with_ego(ego);
  const Decision d = track.decide_on_reference(loop.input(k), ref);
  ASSERT_TRUE(d.valid) << d.error;
  ASSERT_EQ(d.waypoints_ego.size(), static_cast<std::size_t>(kDecisionSteps));
  const Vec2 last = ref.back().ego.pose.position();
  const Vec2 step = last - ref[ref.size() - 2].ego.pose.position();
  ASSERT_GT(step.norm(), 0.1);  // the log ends moving
  for (int i = 0; i < kDecisionSteps; ++i) {
    const long j = k + 1 + i;
    const Vec2 want = j < kReferenceTicks ? ref[static_cast<std::size_t>(j)].ego.pose.position()
                                          : Vec2(last + static_cast<double>(j - (kReferenceTicks - 1)) * step);
    EXPECT_NEAR((world_from_body(ego, d.waypoints_ego[i]) - want).norm(), 0.0, 1e-9) << "waypoint " << i;
  }
  // A decision tick past the log's end extrapolates from the end too.
  const long late_tick = kReferenceTicks + 5;
  const Vec2 late_spot = last + static_cast<double>(late_tick - (kReferenceTicks - 1)) * step;
  const Pose late_ego{late_spot.x(), late_spot.y(), ref.back().ego.pose.yaw};
  LoopState late_loop = loop_with_ego(late_ego);
  const Decision late = track.decide_on_reference(late_loop.input(late_tick), ref);
  ASSERT_TRUE(late.valid) << late.error;
  for (int i = 0; i < kDecisionSteps; ++i) {
    const Vec2 want = last + static_cast<double>(late_tick + 1 + i - (kReferenceTicks - 1)) * step;
    EXPECT_NEAR((world_from_body(late_ego, late.waypoints_ego[i]) - want).norm(), 0.0, 1e-9);
  }
}

TEST(TrackPolicy, AnEgoThatFellBehindDepartsAlongThePathFromWhereItIs) {
  const std::vector<Frame> ref = reference_log();
  TrackPolicy track;
  // Stopped where the reference was at tick 10, while the reference is at tick 30 (12 m on).
  const Pose ego = ref[10].ego.pose;
  LoopState loop = loop_with_ego(ego);
  loop.history.back().ego.speed = 0.0;
  const Decision d = track.decide_on_reference(loop.input(30), ref);
  ASSERT_TRUE(d.valid) << d.error;
  EXPECT_EQ(track.matched_tick(), 10u);
  Vec2 before = ego.position();
  double previous_speed = 0.0;
  for (int i = 0; i < kDecisionSteps; ++i) {
    const Vec2 w = world_from_body(ego, d.waypoints_ego[i]);
    EXPECT_NEAR(w.norm(), kRadius, 0.01) << "on the reference's circle, waypoint " << i;
    const double speed = (w - before).norm() / kDecisionDt;
    // From rest at 1.5 m/s^2 up to the reference's 6 m/s: 0.15 m/s more per tick.
    EXPECT_NEAR(speed, std::min(6.0, 0.15 * (i + 1)), 0.01) << "waypoint " << i;
    EXPECT_GE(speed, previous_speed - 1e-9);
    previous_speed = speed;
    before = w;
  }
  // Waypoint 39 is 0.15 * (1 + ... + 40) * 0.1 = 12.3 m along the path: short of tick 30.
  EXPECT_LT((world_from_body(ego, d.waypoints_ego[39]) - ref[30].ego.pose.position()).norm(), 2.0);
}

// SUMO's continuous lane change goes on while the car stands: this reference drives along +x,
// stands at (100, 0) from tick 20, slides 3.2 m to the left while standing (ticks 31..40,
// SUMO speed 0), stands again, and drives on from tick 51 in the new lane.
std::vector<Frame> sliding_reference() {
  std::vector<Frame> frames(140);
  double x = 100.0, v = 0.0;
  for (int k = 0; k < 140; ++k) {
    Frame& f = frames[static_cast<std::size_t>(k)];
    f.t = k * kDecisionDt;
    f.ego.id = "ego";
    double y = 0.0;
    if (k < 20) {
      v = 5.0;
      x = 100.0 - 5.0 * kDecisionDt * (20 - k);
    } else if (k <= 50) {
      v = 0.0;
      x = 100.0;
      y = 0.32 * std::clamp(k - 30, 0, 10);
    } else {
      v = std::min(5.0, v + 0.2);
      x += v * kDecisionDt;
      y = 3.2;
    }
    if (k > 40) y = 3.2;
    f.ego.pose = {x, y, 0.0};
    f.ego.speed = v;
  }
  return frames;
}

TEST(TrackPolicy, AReferenceThatSlidesWhileStandingIsFollowedByDriving) {
  const std::vector<Frame> ref = sliding_reference();
  // Standing where the reference stands, on its timetable, with the slide 6 ticks ahead.
  {
    TrackPolicy track;
    const Pose ego{100.0, 0.0, 0.0};
    LoopState loop = loop_with_ego(ego, 0.0);
    const Decision d = track.decide_on_reference(loop.input(25), ref);
    ASSERT_TRUE(d.valid) << d.error;
    // While the reference stands or slides (ticks 26..50) the ego stands: it does not slide.
    for (int i = 0; i < 25; ++i) EXPECT_LT(d.waypoints_ego[i].norm(), 1e-9) << "waypoint " << i;
    // Then it drives off along its heading, towards the new lane but not onto it yet.
    Vec2 before = d.waypoints_ego[24];
    for (int i = 25; i < kDecisionSteps; ++i) {
      const Vec2 step = d.waypoints_ego[i] - before;
      EXPECT_GT(step.x(), 0.0) << "waypoint " << i;
      EXPECT_LE(std::abs(step.y()), 0.2 * step.x() + 1e-9) << "waypoint " << i;
      before = d.waypoints_ego[i];
    }
    EXPECT_GT(d.waypoints_ego[39].x(), 0.1);
    EXPECT_LT(d.waypoints_ego[39].y(), 3.2);
  }
  // Still standing in the old lane when the reference drives off from the new one (3.2 m to
  // the left): the reference tick matched is the last one level with the ego, and the ego
  // joins the new lane by driving forwards.
  {
    TrackPolicy track;
    const Pose ego{100.0, 0.0, 0.0};
    LoopState loop = loop_with_ego(ego, 0.0);
    const Decision d = track.decide_on_reference(loop.input(50), ref);
    ASSERT_TRUE(d.valid) << d.error;
    EXPECT_EQ(track.matched_tick(), 50u);
    Vec2 before(0.0, 0.0);
    double along = 0.0;
    for (int i = 0; i < kDecisionSteps; ++i) {
      const Vec2 step = d.waypoints_ego[i] - before;
      along += step.norm();
      EXPECT_GT(step.x(), 0.0) << "waypoint " << i;
      if (i < 5) {
        EXPECT_LE(std::abs(d.waypoints_ego[i].y()), 0.1 * d.waypoints_ego[i].x()) << i;
      }
      before = d.waypoints_ego[i];
    }
    // From rest at 1.5 m/s^2 up to the reference's speed (5 m/s from tick 33 on): 11.9 m
    // along the join, most of the way across.
    double expected = 0.0;
    for (int i = 1; i <= kDecisionSteps; ++i) expected += std::min(0.15 * i, 5.0) * kDecisionDt;
    EXPECT_NEAR(along, expected, 0.05);
    EXPECT_GT(d.waypoints_ego[39].y(), 2.0);
    EXPECT_LE(d.waypoints_ego[39].y(), 3.2 + 1e-9);
  }
}

TEST(TrackPolicy, WithoutAReferenceOrAFrameItIsInvalid) {
  const std::vector<Frame> ref = reference_log();
  TrackPolicy track;
  LoopState loop = loop_with_ego(ref[0].ego.pose);
  Decision no_ref = track.decide_on_reference(loop.input(0), {});
  EXPECT_FALSE(no_ref.valid);
  EXPECT_FALSE(no_ref.error.empty());
  LoopState empty;
  const Decision no_frame = track.decide_on_reference(empty.input(0), ref);
  EXPECT_FALSE(no_frame.valid);
  EXPECT_FALSE(no_frame.error.empty());
  EXPECT_FALSE(track.decide_on_reference(loop.input(-1), ref).valid);
  EXPECT_FALSE(track.replays_reference());  // it goes through the planner like any policy
  EXPECT_EQ(track.name(), "track");
}

// ---- expert ----

TEST(ExpertReplayPolicy, UsesTheReferenceEgosFrame) {
  const std::vector<Frame> ref = reference_log();
  ExpertReplayPolicy expert;
  const long k = 10;
  const Pose ego = drifted(ref[k].ego.pose);
  LoopState loop = loop_with_ego(ego);
  Decision d = expert.decide_on_reference(loop.input(k), ref);
  check_decision(d);
  ASSERT_TRUE(d.valid) << d.error;
  for (int i = 0; i < kDecisionSteps; ++i)
    EXPECT_NEAR(
        (world_from_body(ref[k].ego.pose, d.waypoints_ego[i]) - reference_target(ref, k, i)).norm(),
        0.0, 1e-9)
        << "waypoint " << i;
  // The same as the dataset's labels: the logged future in the logged ego's frame.
  const std::vector<Vec2> labels = logged_future_ego(ref, k);
  for (int i = 0; i < kDecisionSteps; ++i)
    EXPECT_NEAR((d.waypoints_ego[i] - labels[i]).norm(), 0.0, 1e-12);
  EXPECT_TRUE(expert.replays_reference());
  EXPECT_EQ(expert.name(), "expert");
  EXPECT_FALSE(expert.decide_on_reference(loop.input(0), {}).valid);
}

TEST(ReferencePolicies, PlainDecideIsInvalid) {
  const std::vector<Frame> ref = reference_log();
  LoopState loop = loop_with_ego(ref[3].ego.pose);
  TrackPolicy track;
  ExpertReplayPolicy expert;
  for (Policy* policy : {static_cast<Policy*>(&track), static_cast<Policy*>(&expert)}) {
    const Decision d = policy->decide(loop.input(3));
    EXPECT_FALSE(d.valid) << policy->name();
    EXPECT_TRUE(d.waypoints_ego.empty()) << policy->name();
    EXPECT_NE(d.error.find(policy->name()), std::string::npos) << d.error;
  }
}

TEST(LoggedFutureEgo, IsInTheFrameOfTheLoggedEgoOfTickK) {
  const std::vector<Frame> ref = reference_log();
  const std::vector<Vec2> a = logged_future_ego(ref, 7);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(kDecisionSteps));
  // Exact geometry of a chord: waypoint i is 2 R sin(θ/2) from the ego, at angle θ/2 to its
  // heading, with θ = (i + 1) · 0.02 rad.
  for (int i = 0; i < kDecisionSteps; ++i) {
    const double theta = kStepRad * (i + 1);
    EXPECT_NEAR(a[i].norm(), 2.0 * kRadius * std::sin(theta / 2), 1e-9);
    EXPECT_NEAR(std::atan2(a[i].y(), a[i].x()), theta / 2, 1e-9);
  }
}

// ---- constant velocity ----

TEST(ConstantVelocityPolicy, KeepsSpeedAndHeading) {
  const Pose ego{12.0, -3.0, 0.6};
  LoopState loop = loop_with_ego(ego, 7.0);
  ConstantVelocityPolicy cv;
  Decision d = cv.decide(loop.input(0));
  check_decision(d);
  ASSERT_TRUE(d.valid) << d.error;
  for (int i = 0; i < kDecisionSteps; ++i) {
    // Straight ahead in the ego frame, 0.7 m per step...
    EXPECT_NEAR(d.waypoints_ego[i].x(), 0.7 * (i + 1), 1e-12);
    EXPECT_NEAR(d.waypoints_ego[i].y(), 0.0, 1e-12);
    // ...which in the world is along the heading.
    const Vec2 world = world_from_body(ego, d.waypoints_ego[i]);
    EXPECT_NEAR((world - (ego.position() + 0.7 * (i + 1) * ego.heading())).norm(), 0.0, 1e-9);
  }
  LoopState stopped = loop_with_ego(ego, 0.0);
  const Decision still = cv.decide(stopped.input(0));
  ASSERT_TRUE(still.valid);
  for (const Vec2& w : still.waypoints_ego) EXPECT_EQ(w.norm(), 0.0);
  EXPECT_EQ(cv.name(), "cv");
  EXPECT_FALSE(cv.replays_reference());
}

}  // namespace
}  // namespace bevsim::agent
