// The closed-loop runner on real SUMO scenarios: what each policy sees, the decide -> plan ->
// brake sequence and the planner's record, `track` reproducing the expert, and a replayed
// background that matches the reference pass frame by frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

#include "agent/baselines.hpp"
#include "sim/loop/runner.hpp"
#include "sim/world/scenario.hpp"

namespace bevsim {
namespace {

const std::string kScenarios = std::string(BEVSIM_SOURCE_DIR) + "/scenarios/";

class RunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("SUMO_HOME", "/usr/share/sumo", 0); }

  static Scenario scenario(const std::string& name, double duration_s,
                           Background background = Background::reactive) {
    Scenario s = load_scenario(kScenarios + name + "/" + name + ".yaml");
    s.duration_s = duration_s;
    s.background = background;
    return s;
  }
};

double metric(const ScenarioResult& r, const std::string& key) {
  const auto it = r.metrics.find(key);
  return it == r.metrics.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

// A policy that always fails: every decision must become braking.
class FailingPolicy final : public Policy {
 public:
  std::string name() const override { return "failing"; }
  Decision decide(const PolicyInput& /*input*/) override {
    ++calls;
    Decision d;
    d.error = "on purpose";
    return d;
  }
  int calls = 0;
};

// Records what a reference follower is handed, and follows it like `track`.
class SpyReferencePolicy final : public ReferencePolicy {
 public:
  std::string name() const override { return "spy"; }
  Decision decide_on_reference(const PolicyInput& input, const std::vector<Frame>& reference) override {
    reference_size = reference.size();
    if (!reference.empty()) first_reference_ego = reference.front().ego.pose;
    ticks.push_back(input.tick);
    return track.decide_on_reference(input, reference);
  }
  agent::TrackPolicy track;
  std::size_t reference_size = 0;
  Pose first_reference_ego;
  std::vector<long> ticks;
};

TEST_F(RunnerTest, AFailingPolicyBrakesAtEveryDecisionAndTheRecordSaysSo) {
  FailingPolicy policy;
  const ScenarioResult r = run_scenario(scenario("highway", 8.0), 1, policy, RunOptions{});
  ASSERT_EQ(r.status, "ok") << r.error;
  // Every tick but the last decides; each decision fails and the ego brakes.
  EXPECT_EQ(policy.calls, r.ticks);
  EXPECT_EQ(r.counters.at("policy_failures"), r.ticks);
  EXPECT_DOUBLE_EQ(metric(r, "policy_failure_share@full"), 1.0);
  EXPECT_DOUBLE_EQ(metric(r, "planner_ok_share@full"), 0.0);
  EXPECT_NEAR(metric(r, "brake_run_max@full"), 0.1 * r.ticks, 1e-9);
  int failure_events = 0;
  for (const RunEvent& e : r.events) failure_events += e.type == "policy_failure";
  EXPECT_EQ(failure_events, r.ticks);
  // Braking at the vType's decel (4.5 m/s^2) from highway speed stops well short of the expert.
  RunOptions options;
  agent::ExpertReplayPolicy expert;
  const ScenarioResult reference = run_scenario(scenario("highway", 8.0), 1, expert, options);
  EXPECT_LT(metric(r, "progress@full"), 0.8 * metric(reference, "progress@full"));
}

TEST_F(RunnerTest, DecidesEveryNthTickAndOnlyAReferencePolicySeesTheReference) {
  SpyReferencePolicy spy;
  RunOptions options;
  options.decide_every = 5;
  const ScenarioResult r = run_scenario(scenario("highway", 6.0), 1, spy, options);
  ASSERT_EQ(r.status, "ok") << r.error;
  // Decisions at ticks 0, 5, 10, ... before the last tick.
  ASSERT_FALSE(spy.ticks.empty());
  for (std::size_t i = 0; i < spy.ticks.size(); ++i) EXPECT_EQ(spy.ticks[i], static_cast<long>(5 * i));
  EXPECT_EQ(static_cast<long>(spy.ticks.size()), (r.ticks + 4) / 5);
  // It was handed the whole reference pass: one frame per tick, t = 0 included.
  const ReferenceRun reference = run_reference(scenario("highway", 6.0), 1, options);
  EXPECT_EQ(spy.reference_size, reference.frames.size());
  EXPECT_DOUBLE_EQ(spy.first_reference_ego.x, reference.frames.front().ego.pose.x);
  EXPECT_DOUBLE_EQ(spy.first_reference_ego.y, reference.frames.front().ego.pose.y);
  // A plain decide() of a reference follower is refused.
  PolicyInput input;
  EXPECT_FALSE(spy.track.decide(input).valid);
}

// `track` with a replayed background on a scenario with a junction, pedestrians and signals.
TEST_F(RunnerTest, TrackWithAReplayedBackgroundReproducesTheExpert) {
  agent::TrackPolicy track;
  RunOptions options;
  const ScenarioResult r =
      run_scenario(scenario("intersection", 20.0, Background::replay), 1, track, options);
  ASSERT_EQ(r.status, "ok") << r.error;
  EXPECT_LE(metric(r, "L2@4s"), 0.10);
  EXPECT_LE(metric(r, "L2@full"), 0.5);
  EXPECT_EQ(metric(r, "CR@full"), 0.0);
  EXPECT_EQ(metric(r, "OR@full"), 0.0);
  EXPECT_EQ(metric(r, "ORda@full"), 0.0);
  EXPECT_GE(metric(r, "planner_ok_share@full"), 0.99);
}

TEST_F(RunnerTest, AReplayedBackgroundMatchesTheReferenceFrameByFrame) {
  const Scenario s = scenario("intersection", 15.0, Background::replay);
  RunOptions options;
  const ReferenceRun reference = run_reference(s, 1, options);
  std::vector<Frame> closed_loop;
  options.on_frame = [&](const Frame& f, const RoadMap&) { closed_loop.push_back(f); };
  agent::TrackPolicy track;
  const ScenarioResult r = run_scenario(s, 1, track, options);
  ASSERT_EQ(r.status, "ok") << r.error;
  EXPECT_EQ(r.counters.count("replay_missing_actors"), 0u);
  ASSERT_EQ(closed_loop.size(), reference.frames.size());
  int pedestrians = 0;
  double worst = 0.0;
  // Frame 0 is before the first replayed step; from frame 1 on every background actor is where
  // the reference had it, and no other actor is there.
  for (std::size_t k = 1; k < closed_loop.size(); ++k) {
    std::map<std::string, Pose> want;
    for (const Actor& a : reference.frames[k].actors) want[a.id] = a.pose;
    ASSERT_EQ(closed_loop[k].actors.size(), want.size()) << "tick " << k;
    for (const Actor& a : closed_loop[k].actors) {
      const auto it = want.find(a.id);
      ASSERT_NE(it, want.end()) << "tick " << k << ": " << a.id << " is not in the reference";
      worst = std::max(worst, (a.pose.position() - it->second.position()).norm());
      pedestrians += a.kind == ActorKind::pedestrian;
    }
  }
  EXPECT_GT(pedestrians, 0);  // the scenario has walkers, and they are replayed too
  EXPECT_LT(worst, 0.01);     // m
}

// The ego's speed in a closed-loop frame is the speed it was driven with. SUMO's own figure for
// a placed car lags on a junction's lanes (by up to 3 m/s, for several ticks), and a policy that
// plans from it asks for a jump. Through the turns of a generated network (ctest's fixture
// family_set), the speed matches the displacement of each tick to within what the acceleration
// changes over a tick.
TEST_F(RunnerTest, TheEgosSpeedInAFrameIsTheSpeedItWasDrivenWith) {
  RunOptions options;
  std::vector<Frame> frames;
  options.on_frame = [&](const Frame& f, const RoadMap&) { frames.push_back(f); };
  agent::TrackPolicy track;
  Scenario s = load_scenario(std::string(BEVSIM_FAMILY_SET) + "/family13-000/family13-000.yaml");
  s.duration_s = 60.0;
  const ScenarioResult r = run_scenario(s, 1, track, options);
  ASSERT_EQ(r.status, "ok") << r.error;
  ASSERT_GT(frames.size(), 200u);
  double worst = 0.0, turned = 0.0;
  for (std::size_t k = 2; k < frames.size(); ++k) {
    const Actor& now = frames[k].ego;
    const Actor& before = frames[k - 1].ego;
    const double stepped = (now.pose.position() - before.pose.position()).norm() / 0.1;
    // The mean speed over the tick is the frame's speed, less half a tick of acceleration.
    const double expected = now.speed - 0.05 * now.accel;
    worst = std::max(worst, std::abs(stepped - expected));
    turned += std::abs(std::remainder(now.pose.yaw - before.pose.yaw, 2.0 * M_PI));
  }
  EXPECT_GT(turned, 1.5);   // rad: the route turns at junctions
  // m/s: a new plan may change the acceleration within the tick; SUMO's own figure is off by
  // 1.7 m/s here.
  EXPECT_LT(worst, 0.5);
}

}  // namespace
}  // namespace bevsim
