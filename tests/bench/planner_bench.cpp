// Planner benchmarks: the banded O(M) min-jerk solve against a dense KKT baseline.
//   BM_PlanMinJerk/M          solve() of the same problem again and again, as a replanning
//                             Planner does every tick: the factorisation is reused, so this is
//                             the right-hand side, the banded solve and the coefficients
//   BM_PlanMinJerkCold/M      solve() with a new matrix every call (the durations alternate):
//                             build + factorise + solve, what each rung of a fallback costs
//   BM_PlanMinJerkGradient/M  a cold solve plus the exact cost gradient (one adjoint solve)
//   BM_Plan/M                 Planner::plan() end to end on a feasible request (solve, knot
//                             checks, Trajectory), reusing the Planner as the closed loop does
//   BM_PlanJunctionTurn       Planner::plan() on a turn drawn as SUMO's 5-point polyline, which
//                             is `ok` only after smoothing (two rungs, two cold solves)
//   BM_PlanDenseKKT/M         the same problem through a dense KKT system
//   (tests/planner/dense_kkt.hpp)
// The M sweeps fit O(M) (the _BigO and _RMS rows). Run: planner_bench --benchmark_min_time=0.2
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

// 10 .. 640 pieces, doubling, for the O(M) fit, and M = 40 (4 s of 0.1 s waypoints: every
// decision of the closed loop).
void sweep(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(2)->Range(10, 640)->Arg(40)->Complexity(benchmark::oN)->Unit(benchmark::kMicrosecond);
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
BENCHMARK(BM_PlanMinJerk)->Apply(sweep);

void BM_PlanMinJerkCold(benchmark::State& state) {
  const MinJerkProblem a = make_problem(curve_request(static_cast<int>(state.range(0))));
  MinJerkProblem b = a;
  b.durations.back() *= 1.0 + 1e-12;  // another matrix, the same work
  MinJerkSolver solver;
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    const bool ok = solver.solve(flip ? a : b);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(solver.coeffs(0));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PlanMinJerkCold)->Apply(sweep);

void BM_PlanMinJerkGradient(benchmark::State& state) {
  const MinJerkProblem a = make_problem(curve_request(static_cast<int>(state.range(0))));
  MinJerkProblem b = a;
  b.durations.back() *= 1.0 + 1e-12;
  MinJerkSolver solver;
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    solver.solve(flip ? a : b);
    const MinJerkGradient grad = solver.objective_gradient();
    benchmark::DoNotOptimize(grad.durations.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PlanMinJerkGradient)->Apply(sweep);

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
BENCHMARK(BM_Plan)->Apply(sweep);

void BM_PlanJunctionTurn(benchmark::State& state) {
  // A left turn of radius 8 m at 7 m/s through 5 points on the arc (as in planner_test.cpp).
  std::vector<Eigen::Vector2d> vertices = {Eigen::Vector2d(-20.0, -8.0)};
  for (int k = 0; k <= 4; ++k) {
    const double angle = -M_PI / 2 + k * M_PI / 8;
    vertices.emplace_back(8.0 * std::cos(angle), 8.0 * std::sin(angle));
  }
  vertices.emplace_back(8.0, 40.0);
  PlanRequest request;
  request.p0 = vertices[0];
  request.v0 = Eigen::Vector2d(7.0, 0.0);
  size_t segment = 0;
  double into = 0.0;
  for (int i = 1; i <= 40; ++i) {
    into += 0.7;
    while (segment + 2 < vertices.size() &&
           into > (vertices[segment + 1] - vertices[segment]).norm()) {
      into -= (vertices[segment + 1] - vertices[segment]).norm();
      ++segment;
    }
    request.waypoints.push_back(vertices[segment] +
                                into * (vertices[segment + 1] - vertices[segment]).normalized());
  }
  Planner planner;
  const PlanResult first = planner.plan(request);
  if (first.status != PlanStatus::ok || first.soft_weight == 0.0)
    state.SkipWithError("the turn should be ok after smoothing");
  for (auto _ : state) {
    const PlanResult result = planner.plan(request);
    benchmark::DoNotOptimize(result.cost);
  }
  state.counters["solves"] = first.solves;
}
BENCHMARK(BM_PlanJunctionTurn)->Unit(benchmark::kMicrosecond);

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
