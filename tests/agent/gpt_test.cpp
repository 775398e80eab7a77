// Tests of the BEVGPT model on the tiny preset: shapes, the causal mask, the KV cache against the
// full recompute (inside the window and sliding), overfitting, checkpoints and their errors.
#include <gtest/gtest.h>

#include "tests/support/test_tmp.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "agent/gpt.hpp"
#include "sim/world/error.hpp"
#include "sim/world/io.hpp"

namespace bevsim::agent {
namespace {

namespace fs = std::filesystem;

std::string tmp_path(const std::string& name) {
  const fs::path dir = bevsim::test::test_tmp_dir("gpt_test");
  fs::create_directories(dir);
  return (dir / name).string();
}

// A sequence of random BEVs and motions (uniform in [0,1] and plausible ranges).
struct Sequence {
  std::vector<float> bev, motion;
};
Sequence random_sequence(const GptConfig& c, int steps, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Sequence s;
  s.bev.resize(c.input_floats() * steps);
  for (auto& v : s.bev) v = u(rng);
  s.motion.resize(static_cast<std::size_t>(kGptMotionDim) * steps);
  for (int t = 0; t < steps; ++t) {
    s.motion[4 * t + 0] = 1.0f + u(rng);
    s.motion[4 * t + 1] = 0.2f * (u(rng) - 0.5f);
    s.motion[4 * t + 2] = 0.05f * (u(rng) - 0.5f);
    s.motion[4 * t + 3] = 10.0f + 5.0f * u(rng);
  }
  return s;
}

// A structured training sequence: a straight road, one actor block moving with t, a signal
// block that switches, a constant-speed ego, and (for a model with the route channel) the road
// as its route. `id` varies position and speed between samples.
GptSample synthetic_sample(const GptConfig& c, int steps, int id) {
  const int H = c.bev_size;
  const std::size_t plane = static_cast<std::size_t>(H) * H;
  const std::size_t input = c.input_floats();
  auto frame = [&](int t, float* bev) {
    std::fill(bev, bev + 3 * plane, 0.0f);
    for (int v = H / 2 - 6; v < H / 2 + 6; ++v)
      for (int u = 0; u < H; ++u) bev[v * H + u] = 0.4f;  // road
    const int u0 = (5 * id + 2 * t) % (H - 4), v0 = H / 2 - 4 + (id % 3) * 2;
    for (int v = v0; v < v0 + 4; ++v)
      for (int u = u0; u < u0 + 4; ++u) bev[plane + v * H + u] = 1.0f;  // an actor
    if ((t / 3 + id) % 2 == 0)
      for (int v = 2; v < 8; ++v)
        for (int u = H - 8; u < H - 2; ++u) bev[2 * plane + v * H + u] = 0.3f;  // a signal
  };
  GptSample s;
  s.bev.resize(input * steps);
  s.next_bev.resize(3 * plane * steps);
  s.next_env.resize(plane * steps);
  s.motion.resize(4 * steps);
  s.waypoints.resize(2 * kGptWaypoints * steps);
  const float speed = 4.0f + 2.0f * id;
  for (int t = 0; t < steps; ++t) {
    float* in = s.bev.data() + input * t;
    frame(t, in);
    for (std::size_t i = 3 * plane; i < input; ++i) in[i] = in[i - 3 * plane] > 0.0f ? 1.0f : 0.0f;
    frame(t + 1, s.next_bev.data() + 3 * plane * t);
    std::copy_n(s.next_bev.data() + 3 * plane * t, plane, s.next_env.data() + plane * t);
    const float speed_t = speed + 0.1f * t;
    s.motion[4 * t + 0] = 0.1f * speed_t;
    s.motion[4 * t + 1] = 0.0f;
    s.motion[4 * t + 2] = 0.01f * id;
    s.motion[4 * t + 3] = speed_t;
    for (int k = 0; k < kGptWaypoints; ++k) {
      const float tau = 0.1f * (k + 1);
      s.waypoints[(t * kGptWaypoints + k) * 2 + 0] = speed_t * tau;
      s.waypoints[(t * kGptWaypoints + k) * 2 + 1] = 0.05f * id * tau * tau;
    }
  }
  return s;
}

std::vector<GptSample> synthetic_batch(const GptConfig& c, int n) {
  std::vector<GptSample> batch;
  for (int i = 0; i < n; ++i) batch.push_back(synthetic_sample(c, c.context_steps, i));
  return batch;
}

double max_abs_diff(const float* a, const float* b, std::size_t n) {
  double d = 0.0;
  for (std::size_t i = 0; i < n; ++i) d = std::max(d, std::abs(double(a[i]) - double(b[i])));
  return d;
}

constexpr std::size_t kPlan = 2 * kGptWaypoints;

TEST(GptModel, TinyShapesAndRanges) {
  const GptConfig c = GptConfig::preset("tiny");
  GptModel model = GptModel::create(c);
  EXPECT_GT(model.parameter_count(), 10000);
  const Sequence seq = random_sequence(c, c.context_steps, 1);
  const GptOutputs out = model.forward(seq.bev.data(), seq.motion.data(), c.context_steps);
  EXPECT_EQ(out.steps, c.context_steps);
  ASSERT_EQ(out.waypoints.size(), kPlan * c.context_steps);
  ASSERT_EQ(out.next_dyn.size(), c.dyn_floats() * c.context_steps);
  for (float v : out.next_dyn) ASSERT_TRUE(v > 0.0f && v < 1.0f);  // sigmoid output
  for (float v : out.waypoints) ASSERT_TRUE(std::isfinite(v));
}

TEST(GptModel, SmallShapes) {
  const GptConfig c = GptConfig::preset("small");
  EXPECT_EQ(c.bev_size, 224);
  GptModel model = GptModel::create(c);
  const Sequence seq = random_sequence(c, 2, 2);
  const GptOutputs out = model.forward(seq.bev.data(), seq.motion.data(), 2);
  EXPECT_EQ(out.waypoints.size(), kPlan * 2);
  EXPECT_EQ(out.next_dyn.size(), c.dyn_floats() * 2);
  const auto plan = model.decide(seq.bev.data(), nullptr);
  EXPECT_NEAR(plan[0], out.waypoints[0], 1e-4);
}

// The decision at s_t and the prediction at a_t must not depend on anything later: change every
// BEV after t and every motion from t on, and the outputs up to t stay; later ones move.
TEST(GptModel, CausalMaskHidesTheFuture) {
  const GptConfig c = GptConfig::preset("tiny");
  GptModel model = GptModel::create(c);
  const int T = c.context_steps, t0 = 3;
  const Sequence a = random_sequence(c, T, 3);
  Sequence b = a;
  const Sequence noise = random_sequence(c, T, 4);
  for (std::size_t i = c.input_floats() * (t0 + 1); i < b.bev.size(); ++i) b.bev[i] = noise.bev[i];
  for (std::size_t i = 4 * t0; i < b.motion.size(); ++i) b.motion[i] = noise.motion[i] * 3.0f;
  const GptOutputs oa = model.forward(a.bev.data(), a.motion.data(), T);
  const GptOutputs ob = model.forward(b.bev.data(), b.motion.data(), T);
  // decisions at t <= t0 see s_1..s_t, a_1..a_{t-1}: unchanged
  EXPECT_EQ(max_abs_diff(oa.waypoints.data(), ob.waypoints.data(), kPlan * (t0 + 1)), 0.0);
  // predictions at t < t0 see up to a_t: unchanged; at t0 a_t0 changed
  EXPECT_EQ(max_abs_diff(oa.next_dyn.data(), ob.next_dyn.data(), c.dyn_floats() * t0), 0.0);
  EXPECT_GT(max_abs_diff(oa.next_dyn.data() + c.dyn_floats() * t0,
                         ob.next_dyn.data() + c.dyn_floats() * t0, c.dyn_floats()),
            1e-7);
  // the changed future does reach the later decisions
  EXPECT_GT(max_abs_diff(oa.waypoints.data() + kPlan * (t0 + 1),
                         ob.waypoints.data() + kPlan * (t0 + 1), kPlan),
            1e-5);
}

// decide() over an episode equals the full recompute, step by step: inside the first K steps
// (plain causal mask) and far beyond them (the sliding window).
TEST(GptModel, KvCacheEqualsFullRecompute) {
  const GptConfig c = GptConfig::preset("tiny");
  GptModel model = GptModel::create(c);
  const int K = c.context_steps, T = 2 * K + 3;
  const Sequence seq = random_sequence(c, T, 5);
  const GptOutputs full = model.forward(seq.bev.data(), seq.motion.data(), T);
  double max_in_window = 0.0, max_sliding = 0.0, max_abs = 0.0;
  for (int t = 0; t < T; ++t) {
    const float* motion = t == 0 ? nullptr : seq.motion.data() + 4 * (t - 1);
    const auto plan = model.decide(seq.bev.data() + c.input_floats() * t, motion);
    EXPECT_EQ(model.cached_steps(), std::min(t + 1, K));
    const double d = max_abs_diff(plan.data(), full.waypoints.data() + kPlan * t, kPlan);
    double& worst = t < K ? max_in_window : max_sliding;
    worst = std::max(worst, d);
    for (float v : plan) max_abs = std::max(max_abs, double(std::abs(v)));
  }
  EXPECT_GT(max_abs, 0.05);  // the outputs are not trivially zero
  EXPECT_LT(max_in_window, 1e-5);
  EXPECT_LT(max_sliding, 1e-5);

  // The forward pass over only the first K steps is the same as the first K of the long one.
  const GptOutputs first = model.forward(seq.bev.data(), seq.motion.data(), K);
  EXPECT_LT(max_abs_diff(first.waypoints.data(), full.waypoints.data(), kPlan * K), 1e-5);

  // reset() starts a new episode: step 1 again.
  model.reset();
  EXPECT_EQ(model.cached_steps(), 0);
  const auto again = model.decide(seq.bev.data(), nullptr);
  EXPECT_LT(max_abs_diff(again.data(), full.waypoints.data(), kPlan), 1e-5);
}

// The window slides: a frame stops mattering once it is out of reach of every layer (each layer
// looks K-1 steps back), while it does matter while it is in reach.
TEST(GptModel, SlidingWindowForgetsOldFrames) {
  const GptConfig c = GptConfig::preset("tiny");
  GptModel model = GptModel::create(c);
  const int K = c.context_steps, reach = c.n_layer * (K - 1);
  const int T = reach + 2;
  const Sequence a = random_sequence(c, T, 6);
  Sequence b = a;
  const Sequence noise = random_sequence(c, 1, 7);
  std::copy(noise.bev.begin(), noise.bev.end(), b.bev.begin());  // only frame 0 differs

  auto run = [&](const Sequence& s) {
    std::vector<std::array<float, kPlan>> plans;
    model.reset();
    for (int t = 0; t < T; ++t)
      plans.push_back(model.decide(s.bev.data() + c.input_floats() * t,
                                   t == 0 ? nullptr : s.motion.data() + 4 * (t - 1)));
    return plans;
  };
  const auto pa = run(a), pb = run(b);
  EXPECT_GT(max_abs_diff(pa[1].data(), pb[1].data(), kPlan), 1e-5);         // in the window
  EXPECT_GT(max_abs_diff(pa[K].data(), pb[K].data(), kPlan), 1e-7);         // out of layer 1's
  EXPECT_EQ(max_abs_diff(pa[T - 1].data(), pb[T - 1].data(), kPlan), 0.0);  // out of reach
}

TEST(GptModel, DecideRejectsBadCalls) {
  const GptConfig c = GptConfig::preset("tiny");
  GptModel model = GptModel::create(c);
  const Sequence seq = random_sequence(c, 2, 8);
  EXPECT_THROW(model.decide(nullptr, nullptr), Error);
  EXPECT_THROW(model.decide(seq.bev.data(), seq.motion.data()), Error);  // a_0 does not exist
  model.decide(seq.bev.data(), nullptr);
  EXPECT_THROW(model.decide(seq.bev.data(), nullptr), Error);  // a_{t-1} is required
  std::vector<float> bad = seq.bev;
  bad[17] = std::nanf("");
  try {
    model.decide(bad.data(), seq.motion.data());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite value at index 17"), std::string::npos);
  }
  EXPECT_THROW(GptModel::create(c, GptRuntime{"tpu", 1}), Error);
}

TEST(GptTrainer, BatchValidationNamesTheField) {
  const GptConfig c = GptConfig::preset("tiny");
  GptTrainer trainer(c);
  auto batch = synthetic_batch(c, 2);
  batch[1].next_env.pop_back();
  try {
    trainer.train_step(batch);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1: next_env"), std::string::npos) << e.what();
  }
  EXPECT_EQ(trainer.step(), 0);
  EXPECT_THROW(trainer.train_step({}), Error);
}

// The MSE of predicting empty dyn channels: the loss of the trivial model that a collapsed
// decoder settles on.
double empty_dyn_mse(const std::vector<GptSample>& batch, const GptConfig& c) {
  const std::size_t plane = static_cast<std::size_t>(c.bev_size) * c.bev_size;
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& s : batch)
    for (std::size_t t = 0; t < static_cast<std::size_t>(s.steps()); ++t)
      for (std::size_t i = plane; i < 3 * plane; ++i)
        sum += std::pow(s.next_bev[3 * plane * t + i], 2);
  for (const auto& s : batch) n += s.next_bev.size();
  return sum / n;
}

// The tiny model memorizes a handful of samples: both loss terms fall to near zero, the
// prediction far below the empty-image plateau.
TEST(GptTrainer, TinyOverfitsAHandfulOfSamples) {
  GptConfig c = GptConfig::preset("tiny");
  c.lr = 3e-3;
  c.weight_decay = 0.0;
  c.adam_beta2 = 0.99;
  c.warmup_steps = 10;
  GptTrainer trainer(c);
  const auto batch = synthetic_batch(c, 3);
  const GptLosses first = trainer.evaluate(batch);
  for (int i = 0; i < 450; ++i) trainer.train_step(batch);
  const GptLosses last = trainer.evaluate(batch);
  EXPECT_EQ(trainer.step(), 450);
  EXPECT_LT(last.decision_mse, 2e-3) << "first " << first.decision_mse;
  EXPECT_LT(last.prediction_mse, 0.1 * empty_dyn_mse(batch, c)) << "first " << first.prediction_mse;
  EXPECT_LT(last.total, first.total / 40.0);  // 1/49.6 to 1/60 on the machines seen (BLAS kernels differ)
  // In metres: the plan of sample 2 at its last step is close to the label.
  const auto& s = batch[2];
  const GptOutputs out = trainer.model().forward(s.bev.data(), s.motion.data(), c.context_steps);
  const std::size_t last_plan = kPlan * (c.context_steps - 1);
  EXPECT_LT(max_abs_diff(out.waypoints.data() + last_plan, s.waypoints.data() + last_plan, kPlan),
            1.5);
}

TEST(GptTrainer, WarmupIsLinear) {
  GptConfig c = GptConfig::preset("tiny");
  c.lr = 1e-3;
  c.warmup_steps = 4;
  GptTrainer trainer(c);
  EXPECT_DOUBLE_EQ(trainer.learning_rate(), 0.25e-3);
  const auto batch = synthetic_batch(c, 1);
  trainer.train_step(batch);
  EXPECT_DOUBLE_EQ(trainer.learning_rate(), 0.5e-3);
  for (int i = 0; i < 5; ++i) trainer.train_step(batch);
  EXPECT_DOUBLE_EQ(trainer.learning_rate(), 1e-3);
}

// Train N steps, save, train k more; resuming from the file and training k more gives the same
// losses and the same weights, bit for bit (dropout on, so the RNG state matters too).
TEST(GptCheckpoint, ResumeIsBitExact) {
  GptConfig c = GptConfig::preset("tiny");
  c.dropout = 0.1;
  c.warmup_steps = 3;
  const auto batch = synthetic_batch(c, 2);
  const Sequence probe = random_sequence(c, c.context_steps, 9);
  const std::string path = tmp_path("resume.ckpt");

  GptTrainer a(c);
  for (int i = 0; i < 3; ++i) a.train_step(batch);
  a.save(path);
  const GptOutputs at_save =
      a.model().forward(probe.bev.data(), probe.motion.data(), c.context_steps);
  std::vector<GptLosses> la;
  for (int i = 0; i < 2; ++i) la.push_back(a.train_step(batch));
  const GptOutputs oa = a.model().forward(probe.bev.data(), probe.motion.data(), c.context_steps);

  GptTrainer b = GptTrainer::resume(path, c);
  EXPECT_EQ(b.step(), 3);
  EXPECT_DOUBLE_EQ(b.learning_rate(), a.config().lr);  // step 3 of 3 warm-up steps
  const GptOutputs loaded =
      b.model().forward(probe.bev.data(), probe.motion.data(), c.context_steps);
  EXPECT_EQ(
      max_abs_diff(loaded.waypoints.data(), at_save.waypoints.data(), loaded.waypoints.size()),
      0.0);
  for (int i = 0; i < 2; ++i) {
    const GptLosses lb = b.train_step(batch);
    EXPECT_EQ(lb.total, la[i].total) << "step " << i;
    EXPECT_EQ(lb.decision_mse, la[i].decision_mse);
    EXPECT_EQ(lb.prediction_mse, la[i].prediction_mse);
  }
  const GptOutputs ob = b.model().forward(probe.bev.data(), probe.motion.data(), c.context_steps);
  EXPECT_EQ(max_abs_diff(oa.waypoints.data(), ob.waypoints.data(), oa.waypoints.size()), 0.0);
  EXPECT_EQ(max_abs_diff(oa.next_dyn.data(), ob.next_dyn.data(), oa.next_dyn.size()), 0.0);
  EXPECT_GT(max_abs_diff(oa.waypoints.data(), at_save.waypoints.data(), oa.waypoints.size()), 0.0);
}

TEST(GptCheckpoint, ModelLoadRoundTrip) {
  GptConfig c = GptConfig::preset("tiny");
  c.seed = 42;
  GptTrainer trainer(c);
  trainer.train_step(synthetic_batch(c, 1));
  const std::string path = tmp_path("model.ckpt");
  trainer.save(path);
  GptModel loaded = GptModel::load(path);
  EXPECT_FALSE(loaded.config().architecture_mismatch(c).has_value());
  EXPECT_EQ(loaded.config().seed, 42u);
  const Sequence probe = random_sequence(c, 3, 10);
  const GptOutputs x = trainer.model().forward(probe.bev.data(), probe.motion.data(), 3);
  const GptOutputs y = loaded.forward(probe.bev.data(), probe.motion.data(), 3);
  EXPECT_EQ(x.waypoints, y.waypoints);
  EXPECT_EQ(x.next_dyn, y.next_dyn);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a bevsim::Error: ") + e.what();
  }
  return "no error";
}

TEST(GptCheckpoint, CorruptOrMismatchedFilesGiveClearErrors) {
  const GptConfig c = GptConfig::preset("tiny");
  GptTrainer trainer(c);
  const std::string good = tmp_path("good.ckpt");
  trainer.save(good);
  const std::string bytes = read_file(good);
  const std::string bad = tmp_path("bad.ckpt");
  auto load_bad = [&](const std::string& contents) {
    write_file_atomic(bad, contents);
    return error_of([&] { GptModel::load(bad); });
  };
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };

  std::string msg = error_of([&] { GptModel::load(tmp_path("missing.ckpt")); });
  EXPECT_TRUE(has(msg, "missing.ckpt")) << msg;

  msg = load_bad("hello, not a checkpoint");
  EXPECT_TRUE(has(msg, bad) && has(msg, "bad magic")) << msg;

  msg = load_bad(bytes.substr(0, bytes.size() / 2));
  EXPECT_TRUE(has(msg, bad) && has(msg, "truncated")) << msg;

  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5a;
  msg = load_bad(flipped);
  EXPECT_TRUE(has(msg, "checksum mismatch")) << msg;

  std::string version = bytes;
  version[8] = 9;
  msg = load_bad(version);
  EXPECT_TRUE(has(msg, "format version 9")) << msg;

  // A payload that torch cannot read, behind a valid checksum: torch's own error, caught.
  {
    std::uint64_t json_len;
    std::memcpy(&json_len, bytes.data() + 12, 8);
    const std::size_t payload_at = 12 + 8 + json_len + 8 + 8;
    std::string forged = bytes.substr(0, payload_at);
    std::uint64_t payload_len;
    std::memcpy(&payload_len, bytes.data() + payload_at - 8, 8);
    forged += std::string(payload_len, 'x');
    forged += fnv1a_hex(forged);
    msg = load_bad(forged);
    EXPECT_TRUE(has(msg, bad) && has(msg, "corrupt checkpoint")) << msg;
  }

  GptConfig other = c;
  other.n_layer = 3;
  msg = error_of([&] { GptModel::load(good, {}, &other); });
  EXPECT_TRUE(has(msg, good) && has(msg, "n_layer: 2 vs 3")) << msg;
  msg = error_of([&] { GptTrainer::resume(good, other); });
  EXPECT_TRUE(has(msg, good) && has(msg, "n_layer")) << msg;

  // Still fine after all that.
  EXPECT_NO_THROW(GptModel::load(good, {}, &c));
}

}  // namespace
}  // namespace bevsim::agent
