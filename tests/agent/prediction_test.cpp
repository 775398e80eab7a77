// Long-horizon prediction (agent/prediction.hpp): the scores on hand-made rasters with known
// answers, the constant-velocity baseline on a moving box, and the rollout's contract: it reads
// no ground truth after t0, feeds its own predictions back, and rejects a model's NaN.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "agent/dataset.hpp"
#include "agent/prediction.hpp"
#include "sim/world/error.hpp"
#include "tests/support/demo_intersection.hpp"

namespace bevsim::agent {
namespace {

using ::testing::HasSubstr;

TEST(PredictionScores, MseAndIouOfHandMadeRasters) {
  // 4 x 4 planes: a has a 2 x 2 block at the top left, b the same block moved one column right.
  std::vector<float> a(16, 0.0f), b(16, 0.0f);
  for (int v : {0, 1})
    for (int u : {0, 1}) a[v * 4 + u] = 1.0f;
  for (int v : {0, 1})
    for (int u : {1, 2}) b[v * 4 + u] = 1.0f;
  // Overlap 2 pixels, union 6.
  EXPECT_DOUBLE_EQ(mask_iou(a.data(), b.data(), 16, 0.25f), 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(mask_iou(a.data(), a.data(), 16, 0.25f), 1.0);
  // 4 pixels differ by 1: MSE 4/16.
  EXPECT_DOUBLE_EQ(mean_squared_error(a.data(), b.data(), 16), 0.25);
  // The threshold is strict: 0.25 itself is empty, so two such planes are both empty (IoU 1).
  std::vector<float> faint(16, 0.25f), zero(16, 0.0f);
  EXPECT_DOUBLE_EQ(mask_iou(faint.data(), zero.data(), 16, 0.25f), 1.0);
  faint[3] = 0.26f;
  EXPECT_DOUBLE_EQ(mask_iou(faint.data(), zero.data(), 16, 0.25f), 0.0);

  // score_dyn: channel 0 actors, channel 1 signals, MSE over both.
  std::vector<float> pred(32, 0.0f), truth(32, 0.0f);
  std::copy(a.begin(), a.end(), pred.begin());
  std::copy(b.begin(), b.end(), truth.begin());
  truth[16 + 5] = 0.3f;  // a green signal pixel the prediction misses
  const PredictionScore s = score_dyn(pred.data(), truth.data(), 4, 4);
  EXPECT_DOUBLE_EQ(s.actor_iou, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(s.signal_iou, 0.0);
  EXPECT_NEAR(s.dyn_mse, (4.0 + 0.09) / 32.0, 1e-7);
}

TEST(PredictionBaselines, ConstantVelocityMovesEachActorAlongItsHeadingAtItsSpeed) {
  Frame t0;
  t0.t = 3.0;
  t0.ego.id = "ego";
  Actor box;
  box.id = "box";
  box.pose = {10.0, 5.0, std::atan2(3.0, 4.0)};  // heading (0.8, 0.6)
  box.speed = 5.0;
  box.accel = 1.0;
  t0.actors = {box};
  t0.signals = {{"lane_0", SignalColor::red}};
  Actor ego_later = t0.ego;
  ego_later.pose = {1.0, 2.0, 0.5};
  const Frame f = constant_velocity_frame(t0, ego_later, 2.0);
  EXPECT_DOUBLE_EQ(f.t, 5.0);
  ASSERT_EQ(f.actors.size(), 1u);
  EXPECT_NEAR(f.actors[0].pose.x, 10.0 + 5.0 * 2.0 * 0.8, 1e-12);
  EXPECT_NEAR(f.actors[0].pose.y, 5.0 + 5.0 * 2.0 * 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(f.actors[0].pose.yaw, box.pose.yaw);
  EXPECT_DOUBLE_EQ(f.actors[0].speed, 5.0);
  EXPECT_EQ(f.ego.pose.x, 1.0);
  ASSERT_EQ(f.signals.size(), 1u);
  EXPECT_EQ(f.signals[0].color, SignalColor::red);
}

TEST(PredictionBaselines, ConstantVelocityRasterOfAMovingBoxMatchesTheBoxDrawnWhereItGoes) {
  BevDemoScene scene = make_demo_intersection(3, 0);
  Frame& t0 = scene.frame;
  Actor box;
  box.id = "box";
  box.pose = {t0.ego.pose.x + 10.0, t0.ego.pose.y, 0.0};  // 10 m ahead, same heading (east)
  box.speed = 8.0;
  t0.actors = {box};
  BevRasterizer raster(scene.map, bev_config_for_size(64));
  const Bev moved = raster.dyn(constant_velocity_frame(t0, t0.ego, 1.5), t0.ego.pose);
  Frame expected = t0;
  expected.actors[0].pose.x += 12.0;
  const Bev want = raster.dyn(expected, t0.ego.pose);
  EXPECT_EQ(moved.data, want.data);
  // And it is not where it started.
  EXPECT_NE(moved.data, raster.dyn(t0, t0.ego.pose).data);
}

// A run over the demo intersection: the ego drives east at 10 m/s, the other actors at their
// own speeds along their headings, the signals as the scene has them.
std::vector<Frame> demo_run(const BevDemoScene& scene, int frames) {
  std::vector<Frame> run;
  for (int i = 0; i < frames; ++i) {
    Actor ego = scene.frame.ego;
    ego.speed = 10.0;
    ego.pose.x += 1.0 * i;
    run.push_back(constant_velocity_frame(scene.frame, ego, 0.1 * i));
    run.back().t = 0.1 * i;
  }
  return run;
}

// A deterministic stand-in for the network that depends on everything it is given: the next
// dynamics are the last step's dynamics shifted one column back per metre of forward motion,
// plus a trace of the earlier steps, and the decision is straight ahead at the speed of the
// previous action.
ModelStep fake_model(const float* bev, const float* motion, int steps, int px) {
  const std::size_t plane = static_cast<std::size_t>(px) * px;
  ModelStep out;
  out.next_dyn.assign(2 * plane, 0.0f);
  const float* last = bev + static_cast<std::size_t>(steps - 1) * 3 * plane;
  const int shift = static_cast<int>(std::lround(motion[(steps - 1) * kGptMotionDim] / 1.75));
  for (int c = 0; c < 2; ++c)
    for (int v = 0; v < px; ++v)
      for (int u = 0; u < px; ++u) {
        const int from = u + shift;
        float value = from < px ? last[(c + 1) * plane + v * px + from] : 0.0f;
        for (int k = 0; k + 1 < steps; ++k) value += 0.01f * bev[(k * 3 + c + 1) * plane + v * px + u];
        out.next_dyn[c * plane + v * px + u] = std::min(value, 1.0f);
      }
  // Causal like the network: the decision at the last step reads the actions before it only.
  const float speed = steps >= 2 ? motion[(steps - 2) * kGptMotionDim + 3] : 0.0f;
  for (int i = 0; i < kGptWaypoints; ++i) out.waypoints[2 * i] = speed * 0.1f * (i + 1);
  return out;
}

class RolloutTest : public ::testing::Test {
 protected:
  RolloutTest() : scene_(make_demo_intersection(3, 40)), raster_(scene_.map, bev_config_for_size(kPx)) {}

  Rollout roll(const std::vector<Frame>& frames, bool model_actions = false) {
    const PredictionInputs in = prediction_inputs(frames, kT0, kK, kSteps);
    RolloutOptions options;
    options.context_steps = kK;
    options.steps = kSteps;
    options.needs_decision = model_actions;
    EgoStep ego_step = [&](int h, const Actor& now, const std::array<float, 2 * kGptWaypoints>& d) {
      if (!model_actions) return in.logged_ego[static_cast<std::size_t>(h - 1)];
      Actor next = now;
      next.pose.x += d[0];  // the decision's first waypoint, straight east
      return next;
    };
    StepModel model = [&](const float* bev, const float* motion, int steps) {
      ++model_calls_;
      return fake_model(bev, motion, steps, kPx);
    };
    return predict_rollout(in.history, raster_, model, ego_step, options);
  }

  static constexpr int kPx = 64, kK = 4, kSteps = 20;
  static constexpr std::size_t kT0 = 5;
  BevDemoScene scene_;
  BevRasterizer raster_;
  int model_calls_ = 0;
};

TEST_F(RolloutTest, UsesNoGroundTruthAfterT0) {
  const std::vector<Frame> frames = demo_run(scene_, 40);
  const Rollout base = roll(frames);
  ASSERT_EQ(base.ego.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(model_calls_, kSteps);
  // Every frame after t0 perturbed, except the ego's own motion (the logged action): other
  // actors moved, one added, every signal flipped.
  std::vector<Frame> perturbed = frames;
  for (std::size_t i = kT0 + 1; i < perturbed.size(); ++i) {
    for (Actor& a : perturbed[i].actors) {
      a.pose.x += 7.0;
      a.pose.yaw += 1.0;
    }
    Actor extra = perturbed[i].ego;
    extra.id = "intruder";
    extra.pose.x += 5.0;
    perturbed[i].actors.push_back(extra);
    for (SignalState& s : perturbed[i].signals)
      s.color = s.color == SignalColor::red ? SignalColor::green : SignalColor::red;
  }
  const Rollout again = roll(perturbed);
  EXPECT_EQ(again.dyn, base.dyn) << "a frame after t0 reached the prediction";
  // The test can fail: the same perturbation of a history frame changes the prediction.
  std::vector<Frame> history_changed = frames;
  for (Actor& a : history_changed[kT0].actors) a.pose.x += 7.0;
  EXPECT_NE(roll(history_changed).dyn, base.dyn);
}

TEST_F(RolloutTest, FeedsItsOwnPredictionBackWithTheMapAtTheNewPose) {
  const std::vector<Frame> frames = demo_run(scene_, 40);
  const Rollout r = roll(frames);
  const std::size_t plane = static_cast<std::size_t>(kPx) * kPx;
  // Step 2 from the model's own step-1 output: the fake model shifts the last dynamics by the
  // 1 m motion (1.75 m/px rounds to 1 px) plus 0.01 of the earlier steps. Rebuild its input.
  const PredictionInputs in = prediction_inputs(frames, kT0, kK, kSteps);
  std::vector<float> bev, motion;
  Bev b;
  for (std::size_t i = in.history.size() - (kK - 1); i < in.history.size(); ++i) {
    raster_.full(in.history[i], in.history[i].ego.pose, b);
    bev.insert(bev.end(), b.data.begin(), b.data.end());
    const Actor& next = i + 1 < in.history.size() ? in.history[i + 1].ego : in.logged_ego[0];
    const auto m = ego_motion(in.history[i].ego, next);
    motion.insert(motion.end(), m.begin(), m.end());
  }
  raster_.env(in.logged_ego[0].pose, b);
  std::copy(r.dyn_at(1), r.dyn_at(1) + 2 * plane, b.data.begin() + static_cast<std::ptrdiff_t>(plane));
  bev.insert(bev.end(), b.data.begin(), b.data.end());
  const auto m = ego_motion(in.logged_ego[0], in.logged_ego[1]);
  motion.insert(motion.end(), m.begin(), m.end());
  const ModelStep want = fake_model(bev.data(), motion.data(), kK, kPx);
  EXPECT_EQ(std::vector<float>(r.dyn_at(2), r.dyn_at(2) + 2 * plane), want.next_dyn);
}

TEST_F(RolloutTest, ModelActionsMoveTheEgoByItsDecisions) {
  const std::vector<Frame> frames = demo_run(scene_, 40);
  const Rollout r = roll(frames, /*model_actions=*/true);
  EXPECT_EQ(model_calls_, 2 * kSteps);  // a decision and a prediction per step
  // The fake decision's first waypoint is speed * 0.1 ahead: 1 m per step at 10 m/s, and the
  // motion token keeps the speed field of the last actor state (the ego's 10 m/s, unchanged).
  for (int h = 1; h <= kSteps; ++h)
    EXPECT_NEAR(r.ego[static_cast<std::size_t>(h - 1)].pose.x, frames[kT0].ego.pose.x + 1.0 * h, 1e-4) << h;
}

TEST_F(RolloutTest, RejectsANonFiniteModelOutputNamingTheStep) {
  const std::vector<Frame> frames = demo_run(scene_, 40);
  const PredictionInputs in = prediction_inputs(frames, kT0, kK, kSteps);
  int calls = 0;
  StepModel nan_at_3 = [&](const float* bev, const float* motion, int steps) {
    ModelStep s = fake_model(bev, motion, steps, kPx);
    if (++calls == 3) s.next_dyn[17] = std::nanf("");
    return s;
  };
  EgoStep logged = [&](int h, const Actor&, const std::array<float, 2 * kGptWaypoints>&) {
    return in.logged_ego[static_cast<std::size_t>(h - 1)];
  };
  RolloutOptions options;
  options.context_steps = kK;
  options.steps = kSteps;
  try {
    predict_rollout(in.history, raster_, nan_at_3, logged, options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("prediction step 3"));
    EXPECT_THAT(e.what(), HasSubstr("not finite"));
  }
}

TEST(PredictionInputs, HoldTheHistoryAndTheLoggedEgoOnly) {
  std::vector<Frame> frames(30);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].t = 0.1 * i;
    frames[i].ego.pose.x = static_cast<double>(i);
  }
  const PredictionInputs in = prediction_inputs(frames, 10, 8, 12);
  ASSERT_EQ(in.history.size(), 8u);
  EXPECT_EQ(in.history.front().ego.pose.x, 3.0);
  EXPECT_EQ(in.history.back().ego.pose.x, 10.0);
  ASSERT_EQ(in.logged_ego.size(), 12u);
  EXPECT_EQ(in.logged_ego.front().pose.x, 11.0);
  EXPECT_EQ(in.logged_ego.back().pose.x, 22.0);
  // Fewer frames than K before t0: the history starts at frame 0.
  EXPECT_EQ(prediction_inputs(frames, 2, 8, 5).history.size(), 3u);
  EXPECT_THROW(prediction_inputs(frames, 20, 8, 10), Error);  // 20 + 10 = frame 30: past the end
}

}  // namespace
}  // namespace bevsim::agent
