// BEV rasterizer benchmarks: 224x224 at 0.5 m/px, one thread, on a signalized 4-way
// intersection with 3 lanes per direction, crosswalks and 160 actors, 50 to 60 of them in view
// (target: <= 100 us for a full frame; L5Kit's Python rasterizer takes about 2.2 ms).
//
// BM_BevFull, BM_BevEnv and BM_BevDyn use make_demo_intersection() (synthetic), so that at
// least 50 actors are in view; BM_*Centre put the ego in the middle of its junction, where the
// most map elements are in view. BM_*Intersection replay the frames of the expert run of the
// real scenario scenarios/intersection (SUMO, 2 lanes each way, fewer actors), recorded once
// before timing.
//
// BM_WarpAffineAlternative measures the design not taken: pre-render the static map once at
// raster resolution and take each ego's view with cv::warpAffine (bilinear). It only times the
// warp of ch0, without the float conversion, for comparison with BM_BevEnv.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <memory>

#include "sim/bev/rasterizer.hpp"
#include "tests/support/demo_intersection.hpp"
#include "sim/loop/runner.hpp"
#include "sim/world/scenario.hpp"

namespace {

using namespace bevsim;

// Benchmarks run single-threaded: OpenCV's own thread pool is switched off before main().
const bool kSingleThread = [] {
  cv::setNumThreads(0);
  return true;
}();

// With --benchmark_repetitions=N, the minimum over repetitions is reported too: on a shared
// machine it is the most repeatable of the statistics.
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

const BevDemoScene& scene() {
  static const BevDemoScene s = make_demo_intersection(3, 160, 1);
  return s;
}

Frame centre_frame() {
  Frame f = scene().frame;
  f.ego.pose = Pose{500.0, 300.0, 0.3};
  return f;
}

// Ego poses along the west approach, so that the views differ between iterations.
std::vector<Pose> approach_poses() {
  std::vector<Pose> poses;
  const Pose start = scene().frame.ego.pose;
  for (int i = 0; i < 64; ++i) poses.push_back({start.x + 0.3 * i, start.y + 0.01 * i, 0.002 * i});
  return poses;
}

void report(benchmark::State& state, const BevRasterizer& r) {
  state.counters["actors"] = static_cast<double>(scene().frame.actors.size());
  state.counters["map_elems"] = r.last_stats().map_elements_drawn;
  state.counters["drawn_actors"] = r.last_stats().actors_drawn;
  state.counters["signals"] = r.last_stats().signals_drawn;
}

void BM_BevFull(benchmark::State& state) {
  BevRasterizer r(scene().map);
  Frame f = scene().frame;
  const std::vector<Pose> poses = approach_poses();
  Bev out;
  std::size_t i = 0;
  for (auto _ : state) {
    f.ego.pose = poses[i++ % poses.size()];
    r.full(f, f.ego.pose, out);
    benchmark::DoNotOptimize(out.data.data());
  }
  report(state, r);
}
BENCHMARK(BM_BevFull)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

void BM_BevEnv(benchmark::State& state) {
  BevRasterizer r(scene().map);
  const std::vector<Pose> poses = approach_poses();
  Bev out;
  std::size_t i = 0;
  for (auto _ : state) {
    r.env(poses[i++ % poses.size()], out);
    benchmark::DoNotOptimize(out.data.data());
  }
  report(state, r);
}
BENCHMARK(BM_BevEnv)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

void BM_BevDyn(benchmark::State& state) {
  BevRasterizer r(scene().map);
  Frame f = scene().frame;
  const std::vector<Pose> poses = approach_poses();
  Bev out;
  std::size_t i = 0;
  for (auto _ : state) {
    f.ego.pose = poses[i++ % poses.size()];
    r.dyn(f, f.ego.pose, out);
    benchmark::DoNotOptimize(out.data.data());
  }
  report(state, r);
}
BENCHMARK(BM_BevDyn)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

void BM_BevFullU8(benchmark::State& state) {
  BevRasterizer r(scene().map);
  const Frame f = scene().frame;
  std::vector<std::uint8_t> out;
  for (auto _ : state) {
    r.full_u8(f, f.ego.pose, out);
    benchmark::DoNotOptimize(out.data());
  }
  report(state, r);
}
BENCHMARK(BM_BevFullU8)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

void BM_BevFullCentre(benchmark::State& state) {
  BevRasterizer r(scene().map);
  const Frame f = centre_frame();
  Bev out;
  for (auto _ : state) {
    r.full(f, f.ego.pose, out);
    benchmark::DoNotOptimize(out.data.data());
  }
  report(state, r);
}
BENCHMARK(BM_BevFullCentre)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

void BM_BevEnvCentre(benchmark::State& state) {
  BevRasterizer r(scene().map);
  const Pose pose = centre_frame().ego.pose;
  Bev out;
  for (auto _ : state) {
    r.env(pose, out);
    benchmark::DoNotOptimize(out.data.data());
  }
  report(state, r);
}
BENCHMARK(BM_BevEnvCentre)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

// The expert run of scenarios/intersection, or nullptr when SUMO cannot run it here.
const ReferenceRun* intersection_run() {
  static const std::unique_ptr<ReferenceRun> run = []() -> std::unique_ptr<ReferenceRun> {
    setenv("SUMO_HOME", "/usr/share/sumo", 0);
    try {
      const Scenario s =
          load_scenario(BEVSIM_SOURCE_DIR "/scenarios/intersection/intersection.yaml");
      return std::make_unique<ReferenceRun>(run_reference(s, s.seed, RunOptions{}));
    } catch (const std::exception&) {
      return nullptr;
    }
  }();
  return run.get();
}

template <int kLayers>  // 1 env, 2 dyn, 3 full
void BM_BevIntersection(benchmark::State& state) {
  const ReferenceRun* run = intersection_run();
  if (!run || run->frames.empty()) {
    state.SkipWithError("scenarios/intersection could not be run (SUMO)");
    return;
  }
  BevRasterizer r(run->map);
  Bev out;
  std::size_t i = 0;
  double actors = 0, frames = 0;
  for (auto _ : state) {
    const Frame& f = run->frames[i++ % run->frames.size()];
    if (kLayers == 1) r.env(f.ego.pose, out);
    if (kLayers == 2) r.dyn(f, f.ego.pose, out);
    if (kLayers == 3) r.full(f, f.ego.pose, out);
    benchmark::DoNotOptimize(out.data.data());
    actors += r.last_stats().actors_drawn;
    frames += 1;
  }
  state.counters["frames"] = static_cast<double>(run->frames.size());
  state.counters["mean_drawn_actors"] = frames > 0 ? actors / frames : 0.0;
}
BENCHMARK_TEMPLATE(BM_BevIntersection, 3)
    ->Name("BM_BevFullIntersection")
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_BevIntersection, 1)
    ->Name("BM_BevEnvIntersection")
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_BevIntersection, 2)
    ->Name("BM_BevDynIntersection")
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);

void BM_WarpAffineAlternative(benchmark::State& state) {
  // The whole demo map (about 350 m square) pre-rendered at 0.5 m/px, as ch0 levels.
  const RoadMap& map = scene().map;
  BevConfig big;
  big.pixel_size_m = 0.5;
  big.width_px = static_cast<int>((map.max_corner.x() - map.min_corner.x()) / 0.5) + 8;
  big.height_px = static_cast<int>((map.max_corner.y() - map.min_corner.y()) / 0.5) + 8;
  big.ego_u_frac = 0.5;
  big.ego_v_frac = 0.5;
  BevRasterizer whole(map, big);
  const Vec2 mid = 0.5 * (map.min_corner + map.max_corner);
  const Bev pre = whole.env(Pose{mid.x(), mid.y(), 0.0});
  cv::Mat pre_u8;
  cv::Mat(pre.height, pre.width, CV_32F, const_cast<float*>(pre.channel(0)))
      .convertTo(pre_u8, CV_8U, 250.0);
  const std::vector<Pose> poses = approach_poses();
  cv::Mat view(224, 224, CV_8UC1);
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose& p = poses[i++ % poses.size()];
    // raster_from_big: rotate about the ego by -yaw (v points down), then move the ego to
    // (56, 112). The big image's pixel of world (x, y) is (W/2 + (x - mid.x)/ps, H/2 - (y -
    // mid.y)/ps).
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    const double eu = 0.5 * big.width_px + (p.x - mid.x()) / 0.5;
    const double ev = 0.5 * big.height_px - (p.y - mid.y()) / 0.5;
    const cv::Matx23d m(c, -s, 56.0 - (c * eu - s * ev), s, c, 112.0 - (s * eu + c * ev));
    cv::warpAffine(pre_u8, view, m, view.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    benchmark::DoNotOptimize(view.data);
  }
}
BENCHMARK(BM_WarpAffineAlternative)
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);

}  // namespace
