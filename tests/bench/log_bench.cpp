// Recording to and reading from SQLite driving logs. Target (docs/DESIGN.md): recording
// >= 10,000 frames/s with 50 actors a frame, on one core.
//
//   log_bench --benchmark_filter=BM_Log
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <random>
#include <string>

#include "sim/log/log.hpp"

namespace bevsim {
namespace {

constexpr int kActors = 50;   // per frame, the ego included
constexpr int kSignals = 16;  // signalized lanes per frame

std::string bench_path(const char* name) {
  const std::string path =
      "/tmp/bevsim_log_bench_" + std::to_string(::getpid()) + "_" + name + ".db";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  return path;
}

void remove_log(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
}

// `n` ticks of an intersection: 50 vehicles moving along random headings, SUMO-like ids.
std::vector<Frame> make_frames(int n) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-200.0, 200.0), ang(-M_PI, M_PI), spd(0.0, 15.0);
  std::vector<Actor> actors(kActors);
  for (int k = 0; k < kActors; ++k) {
    actors[k].id = k == 0 ? "ego" : "flow_" + std::to_string(k / 10) + "." + std::to_string(k);
    actors[k].pose = {pos(rng), pos(rng), ang(rng)};
    actors[k].speed = spd(rng);
  }
  std::vector<Frame> frames(n);
  for (int i = 0; i < n; ++i) {
    Frame& f = frames[i];
    f.t = i * 0.1;
    for (Actor& a : actors) {
      a.pose.x += 0.1 * a.speed * std::cos(a.pose.yaw);
      a.pose.y += 0.1 * a.speed * std::sin(a.pose.yaw);
      a.accel = spd(rng) / 10.0 - 0.7;
    }
    f.ego = actors[0];
    f.actors.assign(actors.begin() + 1, actors.end());
    for (int s = 0; s < kSignals; ++s)
      f.signals.push_back(
          {"J0_in_" + std::to_string(s), static_cast<SignalColor>((i / 30 + s) % 3)});
  }
  return frames;
}

// One iteration records one run of `frames_per_run` frames and commits it (one transaction).
void BM_LogWrite(benchmark::State& state) {
  const int frames_per_run = static_cast<int>(state.range(0));
  const std::vector<Frame> frames = make_frames(frames_per_run);
  const std::string path = bench_path("write");
  std::optional<LogWriter> writer = LogWriter::open(path);
  const RunInfo run{"bench-01", 1, "bench.net.xml", "0000000000000000", 0.1};
  std::int64_t written = 0;
  for (auto _ : state) {
    writer->begin_run(run);
    for (const Frame& f : frames) writer->add_frame(f);
    writer->add_scene({"ego", 0, frames_per_run - 1});
    writer->commit_run();
    written += frames_per_run;
  }
  writer.reset();  // closing checkpoints the WAL into the file and removes it
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(written), benchmark::Counter::kIsRate);
  state.counters["bytes_per_frame"] =
      static_cast<double>(std::filesystem::file_size(path)) / static_cast<double>(written);
  remove_log(path);
}
BENCHMARK(BM_LogWrite)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

// One iteration streams every frame of a scene through a FrameCursor.
void BM_LogRead(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string path = bench_path("read");
  {
    LogWriter writer = LogWriter::open(path);
    writer.begin_run({"bench-01", 1, "bench.net.xml", "0000000000000000", 0.1});
    for (const Frame& f : make_frames(n)) writer.add_frame(f);
    writer.add_scene({"ego", 0, n - 1});
    writer.add_scene({"flow_2.25", 0, n - 1});
    writer.commit_run();
  }
  const LogReader reader = LogReader::open(path);
  const std::int64_t scene = reader.scenes().at(1).id;
  std::int64_t read = 0;
  Frame frame;
  for (auto _ : state) {
    FrameCursor cursor = reader.frames(scene);
    while (cursor.next(frame)) {
      benchmark::DoNotOptimize(frame.actors.data());
      ++read;
    }
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(read), benchmark::Counter::kIsRate);
  remove_log(path);
}
BENCHMARK(BM_LogRead)->Arg(2000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace bevsim
