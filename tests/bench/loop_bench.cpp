// Benchmarks of the world loop: SUMO stepping alone, stepping plus the Frame snapshot, and
// (later) the closed-loop tick. They share one binary so that ratios come from one run.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "sim/scenario.hpp"
#include "sim/sumo_world.hpp"

namespace bevsim {
namespace {

// The grid scenario warmed up until ~50 vehicles are in the network.
std::unique_ptr<SumoWorld> warm_grid() {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  static const Scenario scenario = [] {
    Scenario s = load_scenario(std::string(BEVSIM_SOURCE_DIR) + "/scenarios/grid3/grid3.yaml");
    s.duration_s = 3600;
    return s;
  }();
  auto world = std::make_unique<SumoWorld>(scenario, 1);
  return world;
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
BENCHMARK(BM_SumoStep)->Arg(0)->Arg(1)->Iterations(1500)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace bevsim
