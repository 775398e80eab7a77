// Planner benchmarks: the banded O(M) min-jerk solve against a dense KKT baseline.
//   BM_PlanMinJerk/M          build + factorise + solve the banded system, physical coefficients
//   BM_PlanMinJerkGradient/M  the same plus the exact cost gradient (one adjoint solve)
//   BM_Plan/M                 Planner::plan() end to end on a feasible request (solve, Trajectory,
//                             knot checks), reusing the Planner as the closed loop does
//   BM_PlanDenseKKT/M         the same problem through a dense KKT system
//   (tests/planner/dense_kkt.hpp)
// Run: planner_bench --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <cmath>

#include "planner/planner.hpp"
#include "tests/planner/dense_kkt.hpp"

namespace bevsim::planner {
namespace {

// A gentle left curve at 10 m/s with M pieces of 0.1 s, within the default limits.
PlanRequest curve_request(int M) {
  PlanRequest r;
  r.v0 = Eigen::Vector2d(10.0, 0.0);
  const double radius = 200.0;
  for (int i = 1; i <= M; ++i) {
    const double angle = 10.0 * 0.1 * i / radius;
    r.waypoints.emplace_back(radius * std::sin(angle), radius * (1.0 - std::cos(angle)));
  }
  return r;
}

void BM_PlanMinJerk(benchmark::State& state) {
  const MinJerkProblem problem = make_problem(curve_request(static_cast<int>(state.range(0))));
  MinJerkSolver solver;
  for (auto _ : state) {
    const bool ok = solver.solve(problem);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(solver.coeffs(0));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PlanMinJerk)
    ->Arg(10)
    ->Arg(40)
    ->Arg(160)
    ->Arg(640)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMicrosecond);

void BM_PlanMinJerkGradient(benchmark::State& state) {
  const MinJerkProblem problem = make_problem(curve_request(static_cast<int>(state.range(0))));
  MinJerkSolver solver;
  for (auto _ : state) {
    solver.solve(problem);
    const MinJerkGradient grad = solver.objective_gradient();
    benchmark::DoNotOptimize(grad.durations.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PlanMinJerkGradient)
    ->Arg(10)
    ->Arg(40)
    ->Arg(160)
    ->Arg(640)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMicrosecond);

void BM_Plan(benchmark::State& state) {
  const PlanRequest request = curve_request(static_cast<int>(state.range(0)));
  Planner planner;
  if (planner.plan(request).status != PlanStatus::ok)
    state.SkipWithError("request is not feasible");
  for (auto _ : state) {
    const PlanResult result = planner.plan(request);
    benchmark::DoNotOptimize(result.cost);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_Plan)
    ->Arg(10)
    ->Arg(40)
    ->Arg(160)
    ->Arg(640)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMicrosecond);

void BM_PlanDenseKKT(benchmark::State& state) {
  const MinJerkProblem problem = make_problem(curve_request(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    const std::vector<Coeffs> coeffs = testing::dense_kkt_solve<double>(problem);
    benchmark::DoNotOptimize(coeffs.data());
  }
}
// M = 640 is a 6400 x 6400 dense system (330 MB, tens of seconds): one iteration only.
BENCHMARK(BM_PlanDenseKKT)->Arg(10)->Arg(40)->Arg(160)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanDenseKKT)->Arg(640)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bevsim::planner
