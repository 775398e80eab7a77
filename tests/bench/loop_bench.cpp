// Benchmarks of the world loop: SUMO stepping alone, stepping plus the Frame snapshot, and
// (later) the closed-loop tick. They share one binary so that ratios come from one run.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include <deque>

#include "agent/idm_policy.hpp"
#ifdef BEVSIM_HAVE_GPT
#include "agent/gpt_policy.hpp"
#endif
#include "planner/planner.hpp"
#include "sim/loop/runner.hpp"
#include "sim/world/scenario.hpp"
#include "sim/score/scorer.hpp"
#include "sim/sumo/sumo_world.hpp"

namespace bevsim {
namespace {

// The grid scenario warmed up until ~50 vehicles are in the network.
std::unique_ptr<SumoWorld> warm_grid(EgoMode mode = EgoMode::expert) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  static const Scenario scenario = [] {
    Scenario s = load_scenario(std::string(BEVSIM_SOURCE_DIR) + "/scenarios/grid3/grid3.yaml");
    s.duration_s = 3600;
    return s;
  }();
  SumoOptions options;
  options.ego_mode = mode;
  return std::make_unique<SumoWorld>(scenario, 1, options);
}

void BM_SumoStep(benchmark::State& state) {
  const bool snapshot = state.range(0) != 0;
  auto world = warm_grid();
  std::size_t actors = 0;
  for (auto _ : state) {
    world->step();
    if (snapshot) {
      Frame f = world->frame();
      actors = f.actors.size();
      benchmark::DoNotOptimize(f);
    }
  }
  if (!snapshot) actors = world->frame().actors.size();
  state.counters["actors"] = static_cast<double>(actors);
  state.SetLabel(snapshot ? "SUMO step + Frame snapshot" : "SUMO step alone");
}
BENCHMARK(BM_SumoStep)->Arg(0)->Arg(1)->Iterations(250)->Unit(benchmark::kMicrosecond);

// Every benchmark here steps the same 250 ticks from the same start, so the ratios compare
// like with like (SUMO gets slower as the grid fills up).
// One closed-loop tick per iteration, as the runner does it (rasterizer off): snapshot, decide
// with `policy`, plan (min-jerk), place the ego, step SUMO, score with Box2D.
void closed_loop_ticks(benchmark::State& state, SumoWorld& world, Policy& policy) {
  const std::vector<std::string> route = world.ego_route();
  const RoutePath path = build_route_path(world.road_map(), route, world.frame().ego.pose);
  Scorer scorer(world.road_map(), path.points);
  planner::Planner planner;
  const planner::Limits limits = limits_for(world.ego_dynamics());
  std::deque<Frame> history;
  long tick = 0;
  for (auto _ : state) {
    history.push_back(world.frame());
    if (history.size() > 8) history.pop_front();
    const Frame& now = history.back();
    if (!world.ego_present()) {
      state.SkipWithError("the ego left the network");
      break;
    }
    PolicyInput input;
    input.history = &history;
    input.map = &world.road_map();
    input.ego_route = &route;
    input.tick = tick++;
    const Decision d = policy.decide(input);
    planner::PlanRequest request;
    request.p0 = now.ego.pose.position();
    request.v0 = now.ego.speed * now.ego.pose.heading();
    request.theta0 = now.ego.pose.yaw;
    request.limits = limits;
    for (const Vec2& w : d.waypoints_ego) request.waypoints.push_back(world_from_body(now.ego.pose, w));
    const planner::PlanResult plan = planner.plan(request);
    const planner::FlatState next = plan.trajectory.evaluate(0.1);
    world.place_ego({next.x, next.y, next.theta});
    world.step();
    benchmark::DoNotOptimize(scorer.score(now));
  }
}

// The idm policy's tick. Compare with BM_SumoStep/0 (DESIGN.md target: <= 1.3x).
void BM_ClosedLoopTick(benchmark::State& state) {
  auto world = warm_grid(EgoMode::external);
  agent::IdmPolicy idm;
  idm.begin_run(world->road_map());
  closed_loop_ticks(state, *world, idm);
  state.SetLabel("idm + planner + Box2D scoring + SUMO step + snapshot");
}
BENCHMARK(BM_ClosedLoopTick)->Iterations(250)->Unit(benchmark::kMicrosecond);

#ifdef BEVSIM_HAVE_GPT
// BM_ClosedLoopTick with the shipped GPT model deciding every tick (BEV raster, KV-cached
// decision, cubic fit), in process CPU time so that any BLAS or OpenMP worker spinning beside
// the loop counts. DESIGN.md target: <= 1.2x (BM_GptDecide + BM_ClosedLoopTick).
void BM_ClosedLoopTickGpt(benchmark::State& state) {
  auto world = warm_grid(EgoMode::external);
  agent::GptPolicy gpt(std::string(BEVSIM_SOURCE_DIR) + "/agent/models/bevgpt-small.pt",
                       agent::GptRuntime{"cpu", 1});
  gpt.begin_run(world->road_map());
  closed_loop_ticks(state, *world, gpt);
  state.SetLabel("gpt (bevgpt-small) + planner + Box2D scoring + SUMO step + snapshot");
}
BENCHMARK(BM_ClosedLoopTickGpt)
    ->Iterations(250)
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime();
#endif

}  // namespace
}  // namespace bevsim
