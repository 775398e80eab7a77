// Benchmarks of the world loop: SUMO stepping alone, stepping plus the Frame snapshot, the
// closed-loop tick (hand-written, and through the real entry point run_scenario), its cost as
// the background grows, and the planner over a recorded mix of real decisions. They share one
// binary so that ratios come from one run.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include <deque>

#include "agent/baselines.hpp"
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

// The grid scenario, with SUMO's --scale multiplying its traffic when `scale` is not 1.
Scenario grid_scenario(double scale = 1.0) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  Scenario s = load_scenario(std::string(BEVSIM_SOURCE_DIR) + "/scenarios/grid3/grid3.yaml");
  s.duration_s = 3600;
  if (scale != 1.0) s.sumo_args = {"--scale", std::to_string(scale)};
  return s;
}

// The grid scenario warmed up until ~50 vehicles (times `scale`) are in the network.
std::unique_ptr<SumoWorld> warm_grid(EgoMode mode = EgoMode::expert, double scale = 1.0) {
  SumoOptions options;
  options.ego_mode = mode;
  return std::make_unique<SumoWorld>(grid_scenario(scale), 1, options);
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
// One closed-loop tick as the runner does it (rasterizer off): snapshot, decide with `policy`,
// plan (min-jerk), place the ego, step SUMO, score with Box2D.
class ClosedLoop {
 public:
  ClosedLoop(SumoWorld& world, Policy& policy)
      : world_(world),
        policy_(policy),
        route_(world.ego_route()),
        scorer_(world.road_map(), build_route_path(world.road_map(), route_, world.frame().ego.pose).points),
        limits_(limits_for(world.ego_dynamics())) {}

  // One tick; false (and nothing done) once the ego has left the network. With `requests`, the
  // plan request of the tick is appended to it.
  bool tick(std::vector<planner::PlanRequest>* requests = nullptr) {
    history_.push_back(world_.frame());
    if (history_.size() > 8) history_.pop_front();
    const Frame& now = history_.back();
    if (!world_.ego_present()) return false;
    PolicyInput input;
    input.history = &history_;
    input.map = &world_.road_map();
    input.ego_route = &route_;
    input.tick = tick_++;
    const Decision d = policy_.decide(input);
    planner::PlanRequest request;
    request.p0 = now.ego.pose.position();
    request.v0 = now.ego.speed * now.ego.pose.heading();
    request.theta0 = now.ego.pose.yaw;
    request.limits = limits_;
    for (const Vec2& w : d.waypoints_ego) request.waypoints.push_back(world_from_body(now.ego.pose, w));
    if (requests) requests->push_back(request);
    const planner::PlanResult plan = planner_.plan(request);
    const planner::FlatState next = plan.trajectory.evaluate(0.1);
    world_.place_ego({next.x, next.y, next.theta});
    world_.step();
    benchmark::DoNotOptimize(scorer_.score(now));
    return true;
  }

 private:
  SumoWorld& world_;
  Policy& policy_;
  std::vector<std::string> route_;
  Scorer scorer_;
  planner::Planner planner_;
  planner::Limits limits_;
  std::deque<Frame> history_;
  long tick_ = 0;
};

// Every benchmark here steps the same ticks from the same start, so the ratios compare like with
// like (SUMO gets slower as the grid fills up).
void closed_loop_ticks(benchmark::State& state, SumoWorld& world, Policy& policy) {
  ClosedLoop loop(world, policy);
  for (auto _ : state)
    if (!loop.tick()) {
      state.SkipWithError("the ego left the network");
      break;
    }
  state.counters["actors"] = static_cast<double>(world.frame().actors.size());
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

// The closed-loop tick as the background grows: SUMO's --scale 1, 2 and 4 on the 3x3 grid (the
// `actors` counter: about 90, 200 and 400 actors; from --scale 8 the grid jams and the ego never
// gets in, so 1000 actors need a bigger network). BigO fit over the actor count.
void BM_ClosedLoopTickBackground(benchmark::State& state) {
  std::unique_ptr<SumoWorld> world;
  try {
    world = warm_grid(EgoMode::external, static_cast<double>(state.range(0)));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    for (auto _ : state) {
    }
    return;
  }
  agent::IdmPolicy idm;
  idm.begin_run(world->road_map());
  closed_loop_ticks(state, *world, idm);
  state.SetComplexityN(static_cast<std::int64_t>(state.counters["actors"]));
  state.SetLabel("idm tick, SUMO --scale " + std::to_string(state.range(0)));
}
BENCHMARK(BM_ClosedLoopTickBackground)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Iterations(100)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);

// The real entry point: run_scenario, both passes (the reference pass, then the closed loop with
// the policy through the planner and moveToXY), scoring, per closed-loop tick. Arg 0: idm, 1:
// cv. Compare with BM_ClosedLoopTick and BM_SumoStep/0: the reference pass costs a second round
// of SUMO stepping.
void BM_RunScenarioPerTick(benchmark::State& state) {
  Scenario scenario = grid_scenario();
  scenario.duration_s = 25.0;
  RunOptions options;
  long ticks = 0;
  for (auto _ : state) {
    std::unique_ptr<Policy> policy;
    if (state.range(0) == 0)
      policy = std::make_unique<agent::IdmPolicy>();
    else
      policy = std::make_unique<agent::ConstantVelocityPolicy>();
    const ScenarioResult r = run_scenario(scenario, 1, *policy, options);
    if (r.status != "ok") {
      state.SkipWithError(r.error.c_str());
      break;
    }
    ticks += r.ticks;
  }
  // Seconds per tick, shown in us: the benchmark's time over the ticks it ran.
  state.counters["per_tick"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(state.range(0) == 0 ? "run_scenario, idm" : "run_scenario, cv");
}
BENCHMARK(BM_RunScenarioPerTick)->Arg(0)->Arg(1)->Iterations(3)->Unit(benchmark::kMillisecond);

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

// The planner over a recorded mix of real decisions: the requests of 250 ticks of the shipped
// GPT driving the grid closed loop (recorded once), so that the fallback rungs (soft, stretched,
// braking) count as often as they do in a real run; BM_Plan times only first-rung successes.
// The `ok_share` counter is the share of the mix the exact rung met.
void BM_PlanGptDecisionMix(benchmark::State& state) {
  static const std::vector<planner::PlanRequest> requests = [] {
    std::vector<planner::PlanRequest> out;
    auto world = warm_grid(EgoMode::external);
    agent::GptPolicy gpt(std::string(BEVSIM_SOURCE_DIR) + "/agent/models/bevgpt-small.pt", agent::GptRuntime{"cpu", 1});
    gpt.begin_run(world->road_map());
    ClosedLoop loop(*world, gpt);
    for (int i = 0; i < 250 && loop.tick(&out); ++i) {
    }
    return out;
  }();
  planner::Planner planner;
  std::size_t i = 0, ok = 0, planned = 0;
  for (auto _ : state) {
    const planner::PlanResult r = planner.plan(requests[i]);
    ok += r.status == planner::PlanStatus::ok;
    ++planned;
    benchmark::DoNotOptimize(r);
    i = (i + 1) % requests.size();
  }
  state.counters["requests"] = static_cast<double>(requests.size());
  state.counters["ok_share"] = planned ? static_cast<double>(ok) / static_cast<double>(planned) : 0.0;
}
BENCHMARK(BM_PlanGptDecisionMix)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace
}  // namespace bevsim
