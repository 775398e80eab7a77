// Benchmarks of the BEVGPT model (docs/DESIGN.md target: a `small` decision with the KV cache
// <= 5 ms on one core).
//   BM_GptDecide        small, one decision with the KV cache at full context (K steps cached,
//                       the window sliding every call), one torch thread, process CPU time
//   BM_GptDecideNoCache the same decision by the full recompute over the last K frames
//   BM_GptTrainStep     small, one optimizer step on a batch of `batch_size` sequences of K steps;
//                       the argument is the torch thread count; reports samples/s
#include <benchmark/benchmark.h>

#include <random>

#include "agent/gpt.hpp"

namespace bevsim::agent {
namespace {

std::vector<float> uniform(std::size_t n, unsigned seed, float lo = 0.0f, float hi = 1.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

std::vector<float> motions(int steps) {
  std::vector<float> m;
  for (int t = 0; t < steps; ++t) m.insert(m.end(), {1.2f, 0.01f, 0.002f, 12.0f});
  return m;
}

void BM_GptDecide(benchmark::State& state) {
  const GptConfig c = GptConfig::preset("small");
  GptModel model = GptModel::create(c, GptRuntime{"cpu", 1});
  const int K = c.context_steps;
  const auto bev = uniform(c.input_floats(), 1);
  const auto motion = motions(1);
  model.decide(bev.data(), nullptr);
  for (int t = 1; t < K; ++t) model.decide(bev.data(), motion.data());
  for (auto _ : state) {
    auto plan = model.decide(bev.data(), motion.data());
    benchmark::DoNotOptimize(plan);
  }
  state.counters["cached_steps"] = model.cached_steps();
}
// Process CPU time, so that BLAS or OpenMP workers spinning beside the caller show up (the
// thread policy of GptRuntime must leave none).
BENCHMARK(BM_GptDecide)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_GptDecideNoCache(benchmark::State& state) {
  const GptConfig c = GptConfig::preset("small");
  GptModel model = GptModel::create(c, GptRuntime{"cpu", 1});
  const int K = c.context_steps;
  const auto bev = uniform(c.input_floats() * K, 2);
  const auto motion = motions(K);
  for (auto _ : state) {
    auto out = model.forward(bev.data(), motion.data(), K);
    benchmark::DoNotOptimize(out.waypoints.back());
  }
}
BENCHMARK(BM_GptDecideNoCache)->Unit(benchmark::kMillisecond);

void BM_GptTrainStep(benchmark::State& state) {
  const GptConfig c = GptConfig::preset("small");
  GptTrainer trainer(c, GptRuntime{"cpu", static_cast<int>(state.range(0))});
  const int K = c.context_steps;
  std::vector<GptSample> batch;
  for (int i = 0; i < c.batch_size; ++i) {
    GptSample s;
    s.bev = uniform(c.input_floats() * K, 10 + i);
    s.next_bev = uniform(c.bev_floats() * K, 20 + i);
    s.next_env = uniform(c.bev_floats() / 3 * K, 30 + i);
    s.motion = motions(K);
    s.waypoints = uniform(2 * kGptWaypoints * K, 40 + i, -5.0f, 40.0f);
    batch.push_back(std::move(s));
  }
  trainer.train_step(batch);  // first-touch allocations
  for (auto _ : state) {
    auto losses = trainer.train_step(batch);
    benchmark::DoNotOptimize(losses.total);
  }
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(c.batch_size),
                                                   benchmark::Counter::kIsIterationInvariantRate);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(c.batch_size) * K,
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_GptTrainStep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace bevsim::agent
