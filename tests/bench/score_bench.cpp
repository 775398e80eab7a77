// Scoring cost per tick (target: <= 10 us with 100 actors, docs/DESIGN.md).
//
// The scene: a four-way intersection of two 4-lane roads (lanes split every 20 m, as SUMO
// lanes with shape points would be), a junction polygon and four signalized stop lines. The ego
// drives in a lane near the junction; N vehicles are spread uniformly over the 120 m square
// around it (roughly the BEV's view), each oscillating along its heading so that the scene is
// periodic (64 precomputed frames) and the broadphase sees real motion every tick.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "sim/score/scorer.hpp"

namespace {

using bevsim::Actor;
using bevsim::Frame;
using bevsim::RoadMap;
using bevsim::Vec2;

constexpr int kCycle = 64;

RoadMap intersection() {
  RoadMap map;
  auto add_lane = [&](const std::string& id, Vec2 from, Vec2 to) {
    bevsim::Lane lane;
    lane.id = id;
    lane.edge_id = id.substr(0, id.find('_'));
    const int pieces = static_cast<int>(std::ceil((to - from).norm() / 20.0));
    for (int i = 0; i <= pieces; ++i)
      lane.centreline.push_back(from + (to - from) * (double(i) / pieces));
    lane.width = 3.5;
    map.lanes.push_back(lane);
  };
  for (int k = 0; k < 2; ++k) {
    const double off = 1.75 + 3.5 * k;
    add_lane("wi_" + std::to_string(k), {-300.0, -off}, {-14.0, -off});  // eastbound, west arm
    add_lane("eo_" + std::to_string(k), {14.0, -off}, {300.0, -off});
    add_lane("ei_" + std::to_string(k), {300.0, off}, {14.0, off});  // westbound, east arm
    add_lane("wo_" + std::to_string(k), {-14.0, off}, {-300.0, off});
    add_lane("si_" + std::to_string(k), {off, -300.0}, {off, -14.0});  // northbound, south arm
    add_lane("no_" + std::to_string(k), {off, 14.0}, {off, 300.0});
    add_lane("ni_" + std::to_string(k), {-off, 300.0}, {-off, 14.0});
    add_lane("so_" + std::to_string(k), {-off, -14.0}, {-off, -300.0});
  }
  bevsim::Junction j;
  j.id = "C";
  j.polygon = {{-14.0, -7.0}, {-7.0, -14.0}, {7.0, -14.0}, {14.0, -7.0},
               {14.0, 7.0},   {7.0, 14.0},   {-7.0, 14.0}, {-14.0, 7.0}};
  map.junctions.push_back(j);
  for (const char* arm : {"wi_0", "ei_0", "si_0", "ni_0"}) {
    bevsim::StopLine s;
    s.lane_id = arm;
    s.signalized = true;
    map.stop_lines.push_back(s);
  }
  map.finalize();
  for (bevsim::StopLine& s : map.stop_lines) {
    const bevsim::Lane& lane = map.lanes[*map.lane_index(s.lane_id)];
    s.left = lane.left_boundary.back();
    s.right = lane.right_boundary.back();
  }
  return map;
}

// The ego eastbound at x ~ -40 (oscillating by 4 m), N actors around it.
std::vector<Frame> frames(int n_actors) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-60.0, 60.0), yaw(-M_PI, M_PI), speed(0.0, 15.0);
  struct Base {
    Vec2 p;
    double yaw, speed;
  };
  std::vector<Base> base;
  for (int i = 0; i < n_actors; ++i)
    base.push_back({Vec2(-40.0 + pos(rng), pos(rng)), yaw(rng), speed(rng)});
  std::vector<Frame> out(kCycle);
  for (int k = 0; k < kCycle; ++k) {
    const double phase = 2.0 * M_PI * k / kCycle;
    Frame& f = out[k];
    f.ego.id = "ego";
    f.ego.pose = {-40.0 + 4.0 * std::sin(phase), -1.75, 0.0};
    f.ego.speed = 8.0;
    for (int i = 0; i < n_actors; ++i) {
      Actor a;
      char id[16];
      std::snprintf(id, sizeof id, "veh%04d", i);
      a.id = id;
      const double along = base[i].speed * 6.4 / (2.0 * M_PI) * std::sin(phase);
      a.pose = {base[i].p.x() + along * std::cos(base[i].yaw),
                base[i].p.y() + along * std::sin(base[i].yaw), base[i].yaw};
      a.speed = base[i].speed;
      a.length = 4.5;
      a.width = 1.9;
      f.actors.push_back(a);
    }
    f.signals = {{"ei_0", bevsim::SignalColor::green},
                 {"ni_0", bevsim::SignalColor::red},
                 {"si_0", bevsim::SignalColor::red},
                 {"wi_0", bevsim::SignalColor::green}};
  }
  return out;
}

bevsim::Polyline reference() {
  bevsim::Polyline r;
  for (int i = 0; i <= 60; ++i) r.push_back({-300.0 + 10.0 * i, -1.75});
  return r;
}

// One Scorer::score call: broadphase update, narrow phase, events, off-road (a) and (b),
// progress, red lights, comfort sample.
void BM_Score(benchmark::State& state) {
  const auto map = std::make_shared<const bevsim::ScoringMap>(intersection());
  std::vector<Frame> scene = frames(static_cast<int>(state.range(0)));
  auto scorer = std::make_unique<bevsim::Scorer>(map, reference());
  double t = 0.0;
  std::size_t k = 0, ticks = 0, contacts = 0;
  for (auto _ : state) {
    Frame& f = scene[k];
    f.t = t;
    const bevsim::TickScore s = scorer->score(f);
    benchmark::DoNotOptimize(s);
    contacts += s.collisions.size();
    t += 0.1;
    k = (k + 1) % kCycle;
    // A scenario is a few hundred ticks; start a new one now and then so the comfort samples
    // do not grow without bound.
    if (++ticks % 4096 == 0) {
      state.PauseTiming();
      scorer = std::make_unique<bevsim::Scorer>(map, reference());
      t = 0.0;
      state.ResumeTiming();
    }
  }
  state.counters["overlaps/tick"] =
      benchmark::Counter(static_cast<double>(contacts) / static_cast<double>(ticks));
}
BENCHMARK(BM_Score)->Arg(10)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

// The Box2D part alone: tree update and narrow phase.
void BM_ActorContacts(benchmark::State& state) {
  std::vector<Frame> scene = frames(static_cast<int>(state.range(0)));
  bevsim::ActorContacts contacts{bevsim::ScoreConfig{}};
  std::vector<bevsim::ActorContact> out;
  std::size_t k = 0, found = 0, ticks = 0;
  for (auto _ : state) {
    contacts.find(scene[k], out);
    found += out.size();
    ++ticks;
    k = (k + 1) % kCycle;
  }
  state.counters["contacts/tick"] =
      benchmark::Counter(static_cast<double>(found) / static_cast<double>(ticks));
}
BENCHMARK(BM_ActorContacts)->Arg(100)->Unit(benchmark::kMicrosecond);

// Off-road (b) alone: four corner queries against the drivable-area grid.
void BM_DrivableArea(benchmark::State& state) {
  const bevsim::DrivableArea area(intersection(), 5.0, 0.3);
  std::vector<Frame> scene = frames(0);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(area.footprint_excess_m(scene[k].ego));
    k = (k + 1) % kCycle;
  }
}
BENCHMARK(BM_DrivableArea)->Unit(benchmark::kNanosecond);

}  // namespace
