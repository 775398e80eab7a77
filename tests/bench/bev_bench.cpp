// BEV rasterizer benchmarks: 224x224 at 0.5 m/px, one thread (docs/DESIGN.md target: a full
// frame of the real intersection <= 30 us, later <= 15 us; L5Kit's rasterizer takes 1.4-2.1 ms).
//
// BM_BevFull, BM_BevEnv and BM_BevDyn use make_demo_intersection() (synthetic: 3 lanes per
// direction, crosswalks, 160 actors, 50 to 60 of them in view), so that at least 50 actors are
// in view; BM_*Centre put the ego in the middle of its junction, where the most map elements are
// in view. BM_*Intersection replay the frames of the expert run of the real scenario
// scenarios/intersection (SUMO, 2 lanes each way, about 27 actors drawn), recorded once before
// timing. The static layer comes from the map tiles (BevEnvSource::tiles, the default); the
// *Polygons variants draw it from the polygons every frame (the reference, and the design before
// the tiles), for a same-run comparison.
//
// The static-layer designs measured (BM_BevEnvIntersection*, BM_WarpAffine/*): drawing the
// polygons every frame; one pre-rendered picture of the whole map warped with cv::warpAffine,
// bilinear or nearest (slower than drawing: OpenCV's warp is general-purpose); and the chosen
// one, world-aligned tiles sampled at the nearest pixel by an AVX-512/AVX2 gather from a mosaic
// of 8x8-pixel blocks, skipping 16-pixel runs that lie in uniform (mostly empty) areas.
//
// Cost curves, with a BigO fit: BM_BevActors/N (N actors in view: the dynamic layer's cost per
// actor) and BM_BevNetworkSize/km2 (generated grids of 1, 10 and 100 km^2: flat, thanks to the
// element grid and the tiles).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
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

// Renders `frame` with the ego at each of `poses` in turn, one full BEV per iteration.
void full_at_poses(benchmark::State& state, BevRasterizer& r, Frame f, const std::vector<Pose>& poses) {
  Bev out;
  std::size_t i = 0;
  for (auto _ : state) {
    f.ego.pose = poses[i++ % poses.size()];
    r.full(f, f.ego.pose, out);
    benchmark::DoNotOptimize(out.data.data());
  }
}

void report(benchmark::State& state, const BevRasterizer& r) {
  state.counters["actors"] = static_cast<double>(scene().frame.actors.size());
  state.counters["map_elems"] = r.last_stats().map_elements_drawn;
  state.counters["drawn_actors"] = r.last_stats().actors_drawn;
  state.counters["signals"] = r.last_stats().signals_drawn;
}

void BM_BevFull(benchmark::State& state) {
  BevRasterizer r(scene().map);
  full_at_poses(state, r, scene().frame, approach_poses());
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

template <int kLayers, BevEnvSource kSource = BevEnvSource::tiles>  // 1 env, 2 dyn, 3 full
void BM_BevIntersection(benchmark::State& state) {
  const ReferenceRun* run = intersection_run();
  if (!run || run->frames.empty()) {
    state.SkipWithError("scenarios/intersection could not be run (SUMO)");
    return;
  }
  BevConfig config;
  config.env_source = kSource;
  BevRasterizer r(run->map, config);
  Bev out;
  std::size_t i = 0;
  double actors = 0, frames = 0, dyn_pixels = 0;
  for (auto _ : state) {
    const Frame& f = run->frames[i++ % run->frames.size()];
    if (kLayers == 1) r.env(f.ego.pose, out);
    if (kLayers == 2) r.dyn(f, f.ego.pose, out);
    if (kLayers == 3) r.full(f, f.ego.pose, out);
    benchmark::DoNotOptimize(out.data.data());
    actors += r.last_stats().actors_drawn;
    dyn_pixels += r.last_stats().dyn_pixels;
    frames += 1;
  }
  state.counters["frames"] = static_cast<double>(run->frames.size());
  state.counters["mean_drawn_actors"] = frames > 0 ? actors / frames : 0.0;
  state.counters["mean_dyn_px"] = frames > 0 ? dyn_pixels / frames : 0.0;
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
BENCHMARK_TEMPLATE(BM_BevIntersection, 3, BevEnvSource::polygons)
    ->Name("BM_BevFullIntersectionPolygons")
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_BevIntersection, 1, BevEnvSource::polygons)
    ->Name("BM_BevEnvIntersectionPolygons")
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);

// The design not taken: pre-render the static map once at raster resolution and take each ego's
// view with cv::warpAffine (/0 nearest, /1 bilinear). It only times the warp of ch0, without the
// float conversion, for comparison with BM_BevEnv.
void BM_WarpAffine(benchmark::State& state) {
  const int interpolation = state.range(0) == 0 ? cv::INTER_NEAREST : cv::INTER_LINEAR;
  // The whole demo map (about 350 m square) pre-rendered at 0.5 m/px, as ch0 levels.
  const RoadMap& map = scene().map;
  BevConfig big;
  big.pixel_size_m = 0.5;
  big.width_px = static_cast<int>((map.max_corner.x() - map.min_corner.x()) / 0.5) + 8;
  big.height_px = static_cast<int>((map.max_corner.y() - map.min_corner.y()) / 0.5) + 8;
  big.ego_u_frac = 0.5;
  big.ego_v_frac = 0.5;
  big.env_source = BevEnvSource::polygons;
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
    cv::warpAffine(pre_u8, view, m, view.size(), interpolation, cv::BORDER_CONSTANT, 0);
    benchmark::DoNotOptimize(view.data);
  }
}
BENCHMARK(BM_WarpAffine)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);

// ---- cost curves ----

// BM_BevActors/N: a full frame with N actors, all in view (uniform over the raster's footprint,
// random headings, 1 in 8 a pedestrian), on the demo intersection. The static layer costs the
// same at every N, so the slope is the cost of an actor.
void BM_BevActors(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  BevRasterizer r(scene().map);
  Frame f = scene().frame;
  f.actors.clear();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-26.0, 82.0), uy(-54.0, 54.0), uyaw(-M_PI, M_PI);
  for (int i = 0; i < n; ++i) {
    Actor a;
    a.id = "a" + std::to_string(i);
    a.kind = i % 8 == 7 ? ActorKind::pedestrian : ActorKind::vehicle;
    a.length = a.kind == ActorKind::vehicle ? 4.5 : 0.5;
    a.width = a.kind == ActorKind::vehicle ? 1.9 : 0.5;
    const Vec2 p = world_from_body(f.ego.pose, {ux(rng), uy(rng)});
    a.pose = Pose{p.x(), p.y(), uyaw(rng)};
    f.actors.push_back(a);
  }
  Bev out;
  for (auto _ : state) {
    r.full(f, f.ego.pose, out);
    benchmark::DoNotOptimize(out.data.data());
  }
  state.counters["drawn_actors"] = r.last_stats().actors_drawn;
  state.counters["dyn_px"] = r.last_stats().dyn_pixels;
  state.SetComplexityN(n);
}
BENCHMARK(BM_BevActors)
    ->Arg(10)
    ->Arg(50)
    ->Arg(200)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);

// A generated grid network of `km2` square kilometres: two-way roads every 200 m in both
// directions, 2 lanes each way (3.2 m), a square junction at every crossing, so 1, 10 and 100
// km^2 hold 240, 1,920 and 20,400 lanes. Built once per size.
const RoadMap& grid_map(int km2) {
  static std::map<int, RoadMap> maps;
  auto it = maps.find(km2);
  if (it != maps.end()) return it->second;
  RoadMap map;
  constexpr double kSpacing = 200.0, kLane = 3.2, kHalf = 2 * kLane + 2.0;  // junction half side
  const double side = std::sqrt(km2) * 1000.0;
  const int roads = static_cast<int>(side / kSpacing) + 1;
  auto add = [&](const std::string& edge, int k, Vec2 a, Vec2 b) {
    Lane lane;
    lane.edge_id = edge;
    lane.id = edge + "_" + std::to_string(k);
    lane.centreline = {a, b};
    lane.width = kLane;
    map.lanes.push_back(std::move(lane));
  };
  for (int i = 0; i < roads; ++i)
    for (int j = 0; j + 1 < roads; ++j) {
      const double c = i * kSpacing, a0 = j * kSpacing + kHalf, a1 = (j + 1) * kSpacing - kHalf;
      const std::string id = std::to_string(i) + "_" + std::to_string(j);
      for (int k = 0; k < 2; ++k) {
        const double off = (k + 0.5) * kLane;
        add("E" + id, k, {a0, c - off}, {a1, c - off});  // eastbound, right of the centre line
        add("W" + id, k, {a1, c + off}, {a0, c + off});
        add("N" + id, k, {c + off, a0}, {c + off, a1});
        add("S" + id, k, {c - off, a1}, {c - off, a0});
      }
    }
  for (int i = 0; i < roads; ++i)
    for (int j = 0; j < roads; ++j) {
      Junction jn;
      jn.id = "J" + std::to_string(i) + "_" + std::to_string(j);
      const Vec2 c(i * kSpacing, j * kSpacing);
      jn.polygon = {c + Vec2(kHalf, kHalf), c + Vec2(-kHalf, kHalf), c + Vec2(-kHalf, -kHalf),
                    c + Vec2(kHalf, -kHalf)};
      map.junctions.push_back(std::move(jn));
    }
  map.finalize();
  return maps.emplace(km2, std::move(map)).first->second;
}

// BM_BevNetworkSize/km2: a full frame (50 actors in view) at the middle of a generated grid of
// 1, 10 or 100 km^2, the ego driving east along a road. Culling (the element grid) and the tiles
// keep the cost flat in the network's size.
void BM_BevNetworkSize(benchmark::State& state) {
  const int km2 = static_cast<int>(state.range(0));
  const RoadMap& map = grid_map(km2);
  BevRasterizer r(map);
  const double mid = std::floor(std::sqrt(km2) * 1000.0 / 400.0) * 200.0;  // a road near the middle
  Frame f;
  f.ego.id = "ego";
  f.ego.length = 4.8;
  f.ego.width = 1.9;
  f.ego.pose = Pose{mid + 20.0, mid - 1.6, 0.0};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-26.0, 82.0), uy(-54.0, 54.0), uyaw(-M_PI, M_PI);
  for (int i = 0; i < 50; ++i) {
    Actor a;
    a.id = "a" + std::to_string(i);
    a.length = 4.5;
    a.width = 1.9;
    const Vec2 p = world_from_body(f.ego.pose, {ux(rng), uy(rng)});
    a.pose = Pose{p.x(), p.y(), uyaw(rng)};
    f.actors.push_back(a);
  }
  std::vector<Pose> poses;
  for (int i = 0; i < 64; ++i) poses.push_back({f.ego.pose.x + 1.5 * i, f.ego.pose.y, 0.0});
  full_at_poses(state, r, f, poses);
  state.counters["lanes"] = static_cast<double>(map.lanes.size());
  state.counters["map_elems"] = r.last_stats().map_elements_drawn;
  state.SetComplexityN(km2);
}
BENCHMARK(BM_BevNetworkSize)
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::o1);

}  // namespace
