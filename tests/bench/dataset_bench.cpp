// The pre-training dataset: the cost of one sample (K = 8 frames at 224 x 224: K + 40 frames read
// from SQLite, K + 1 full BEVs rendered, labels computed), and the loader's throughput.
//
//   dataset_bench --benchmark_filter=BM_Dataset
//
// The setup records the reference pass of scenarios/intersection/intersection.yaml into a log (as
// `bevsim record` does, one scene per vehicle that stays long enough) and opens it as a dataset.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "agent/dataset.hpp"
#include "sim/world/io.hpp"
#include "sim/log/log.hpp"
#include "sim/loop/runner.hpp"
#include "sim/world/scenario.hpp"

namespace bevsim::agent {
namespace {

constexpr int kContext = 8;
constexpr int kBevPx = 224;

struct Fixture {
  std::string log_path;
  std::unique_ptr<Dataset> dataset;
  long frames = 0;
};

Fixture& fixture() {
  static Fixture* f = [] {
    setenv("SUMO_HOME", "/usr/share/sumo", 0);
    auto* fx = new Fixture;
    fx->log_path = "/tmp/bevsim_dataset_bench_" + std::to_string(::getpid()) + ".db";
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(fx->log_path + suffix);
    const Scenario scenario =
        load_scenario(BEVSIM_SOURCE_DIR "/scenarios/intersection/intersection.yaml");
    const ReferenceRun run = run_reference(scenario, scenario.seed, RunOptions{});
    LogWriter writer = LogWriter::open(fx->log_path);
    writer.begin_run({scenario.name, scenario.seed, scenario.network, file_hash(scenario.network),
                      scenario.step_length_s});
    std::map<std::string, std::pair<std::int64_t, std::int64_t>> stay;  // vehicle -> [first, last]
    for (const Frame& frame : run.frames) {
      const std::int64_t i = writer.add_frame(frame);
      auto seen = [&](const Actor& a) {
        if (a.kind != ActorKind::vehicle) return;
        auto [it, added] = stay.emplace(a.id, std::make_pair(i, i));
        if (!added) it->second.second = i;
      };
      seen(frame.ego);
      for (const Actor& a : frame.actors) seen(a);
    }
    for (const auto& [id, range] : stay)
      if (range.second - range.first + 1 >= kContext + 41)
        writer.add_scene({id, range.first, range.second});
    writer.commit_run();
    fx->frames = static_cast<long>(run.frames.size());
    DatasetConfig config;
    config.context_steps = kContext;
    config.bev_size = kBevPx;
    config.val_fraction = 0.0;
    fx->dataset = std::make_unique<Dataset>(Dataset::open({fx->log_path}, config));
    std::atexit([] {
      for (const char* suffix : {"", "-wal", "-shm"})
        std::filesystem::remove(fixture().log_path + suffix);
    });
    return fx;
  }();
  return *f;
}

// One sample, built on the calling thread (what each loader worker does per sample).
void BM_DatasetSample(benchmark::State& state) {
  Fixture& fx = fixture();
  const std::vector<SampleRef> order = shuffled(fx.dataset->samples(Split::train), 1);
  if (order.empty()) {
    state.SkipWithError("no samples in the recorded log");
    return;
  }
  SampleBuilder builder(*fx.dataset);
  GptSample sample;
  std::size_t i = 0;
  for (auto _ : state) {
    builder.build(order[i++ % order.size()], sample);
    benchmark::DoNotOptimize(sample.bev.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["scenes"] = static_cast<double>(fx.dataset->scenes().size());
  state.counters["samples"] = static_cast<double>(order.size());
  state.counters["MB_per_sample"] =
      static_cast<double>((sample.bev.size() + sample.next_bev.size() + sample.next_env.size()) *
                          sizeof(float)) /
      1e6;
}
BENCHMARK(BM_DatasetSample)->Unit(benchmark::kMillisecond);

// A sample built into fresh memory every time: what allocation costs on top of BM_DatasetSample.
void BM_DatasetSampleFresh(benchmark::State& state) {
  Fixture& fx = fixture();
  const std::vector<SampleRef> order = shuffled(fx.dataset->samples(Split::train), 1);
  SampleBuilder builder(*fx.dataset);
  std::size_t i = 0;
  for (auto _ : state) {
    GptSample sample;
    builder.build(order[i++ % order.size()], sample);
    benchmark::DoNotOptimize(sample.bev.data());
  }
}
BENCHMARK(BM_DatasetSampleFresh)->Unit(benchmark::kMillisecond);

// Only the SQLite part of a sample: reading its K + 40 frames.
void BM_DatasetSampleFrames(benchmark::State& state) {
  Fixture& fx = fixture();
  const std::vector<SampleRef> order = shuffled(fx.dataset->samples(Split::train), 1);
  if (order.empty()) {
    state.SkipWithError("no samples in the recorded log");
    return;
  }
  SampleBuilder builder(*fx.dataset);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(builder.window(order[i++ % order.size()]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DatasetSampleFrames)->Unit(benchmark::kMillisecond);

// The loader with N worker threads: samples handed out per second of wall time.
void BM_DatasetLoader(benchmark::State& state) {
  Fixture& fx = fixture();
  const std::vector<SampleRef> order = shuffled(fx.dataset->samples(Split::train), 2);
  const std::size_t n = std::min<std::size_t>(order.size(), 64);
  const std::vector<SampleRef> part(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n));
  for (auto _ : state) {
    DatasetLoader loader(*fx.dataset, part, LoaderOptions{static_cast<int>(state.range(0)), 0});
    while (std::optional<GptSample> s = loader.next()) benchmark::DoNotOptimize(s->bev.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_DatasetLoader)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with every sample handed back (DatasetLoader::recycle), as a trainer that copies each
// batch into tensors would do: workers then build into memory that is already mapped.
void BM_DatasetLoaderRecycled(benchmark::State& state) {
  Fixture& fx = fixture();
  const std::vector<SampleRef> order = shuffled(fx.dataset->samples(Split::train), 2);
  const std::size_t n = std::min<std::size_t>(order.size(), 64);
  const std::vector<SampleRef> part(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n));
  for (auto _ : state) {
    DatasetLoader loader(*fx.dataset, part, LoaderOptions{static_cast<int>(state.range(0)), 0});
    while (std::optional<GptSample> s = loader.next()) {
      benchmark::DoNotOptimize(s->bev.data());
      loader.recycle(std::move(*s));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_DatasetLoaderRecycled)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace bevsim::agent
