// The banded min-jerk solver: closed-form cases, continuity and interpolation on random inputs,
// agreement with a dense KKT solve, and gradients against finite differences.
#include "planner/min_jerk.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/planner/dense_kkt.hpp"

namespace bevsim::planner {
namespace {

using Eigen::Vector2d;

// A random problem: M pieces of 0.05..0.5 s through waypoints of a noisy drive.
MinJerkProblem random_problem(std::mt19937& rng, int M, bool soft) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> dur(0.05, 0.5);
  MinJerkProblem p;
  p.p0 = Vector2d(u(rng), u(rng)) * 10.0;
  p.v0 = Vector2d(u(rng), u(rng)) * 8.0;
  if (rng() % 2) p.a0 = Vector2d(u(rng), u(rng)) * 3.0;
  if (rng() % 2) p.a_final = Vector2d(u(rng), u(rng)) * 3.0;
  Vector2d pos = p.p0;
  for (int i = 0; i < M; ++i) {
    p.durations.push_back(dur(rng));
    pos += Vector2d(5.0 + u(rng), u(rng)) * p.durations.back();
    p.waypoints.push_back(pos);
  }
  p.v_final = Vector2d(u(rng), u(rng)) * 8.0;
  if (soft) p.soft_weight = std::pow(10.0, 3.0 * u(rng));
  return p;
}

TEST(MinJerk, StraightLineAtConstantSpeedHasZeroJerk) {
  MinJerkProblem p;
  p.p0 = Vector2d(1.0, -2.0);
  p.v0 = Vector2d(3.0, 4.0);
  p.v_final = p.v0;
  for (int i = 1; i <= 40; ++i) {
    p.waypoints.push_back(p.p0 + p.v0 * (0.1 * i));
    p.durations.push_back(0.1);
  }
  MinJerkSolver solver;
  ASSERT_TRUE(solver.solve(p));
  EXPECT_LT(solver.jerk_cost(), 1e-18);
  const Trajectory traj = solver.trajectory(0.0, 2.7);
  for (const FlatState& s : traj.sample(0.01)) {
    EXPECT_LT(s.jerk, 1e-8);
    EXPECT_NEAR(s.v, 5.0, 1e-10);
    EXPECT_NEAR(s.a, 0.0, 1e-9);
    EXPECT_NEAR(s.theta, std::atan2(4.0, 3.0), 1e-12);
    EXPECT_NEAR(s.phi, 0.0, 1e-9);
  }
}

TEST(MinJerk, RestToRestWithFreeAccelerationIsThePapersQuintic) {
  MinJerkProblem p;  // from 0 at rest to (1, 2) at rest in 1 s, p'' free at both ends
  p.waypoints = {Vector2d(1.0, 2.0)};
  p.durations = {1.0};
  MinJerkSolver solver;
  ASSERT_TRUE(solver.solve(p));
  const double expected[6] = {0.0, 0.0, 2.5, 0.0, -2.5, 1.0};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(solver.coeffs(0)(0, k), expected[k], 1e-12) << "k=" << k;
    EXPECT_NEAR(solver.coeffs(0)(1, k), 2.0 * expected[k], 1e-12) << "k=" << k;
  }
}

TEST(MinJerk, RestToRestWithZeroAccelerationIsTheClassicQuintic) {
  MinJerkProblem p;
  p.waypoints = {Vector2d(1.0, 0.0)};
  p.durations = {1.0};
  p.a0 = Vector2d::Zero();
  p.a_final = Vector2d::Zero();
  MinJerkSolver solver;
  ASSERT_TRUE(solver.solve(p));
  const double expected[6] = {0.0, 0.0, 0.0, 10.0, -15.0, 6.0};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(solver.coeffs(0)(0, k), expected[k], 1e-12) << k;
  EXPECT_NEAR(solver.jerk_cost(), 720.0, 1e-9);  // int_0^1 (60 - 360 t + 360 t^2)^2 dt
}

TEST(MinJerk, FixedInitialAccelerationIsHonouredAndEndJerkIsZero) {
  MinJerkProblem p;
  p.v0 = Vector2d(2.0, 0.0);
  p.a0 = Vector2d(1.5, -0.5);
  p.waypoints = {Vector2d(0.3, 0.0), Vector2d(0.7, 0.1), Vector2d(1.0, 0.1)};
  p.durations = {0.2, 0.1, 0.3};
  p.v_final = Vector2d(1.0, 0.0);
  MinJerkSolver solver;
  ASSERT_TRUE(solver.solve(p));
  const Trajectory traj = solver.trajectory(0.0, 2.7);
  EXPECT_LT((traj.derivative(2, 0.0) - *p.a0).norm(), 1e-10);
  EXPECT_LT(traj.derivative(3, traj.duration()).norm(), 1e-8);  // natural end condition
}

TEST(MinJerk, RandomInputsAreC2AndInterpolate) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const int M = 1 + static_cast<int>(rng() % 60);
    const MinJerkProblem p = random_problem(rng, M, /*soft=*/false);
    MinJerkSolver solver;
    ASSERT_TRUE(solver.solve(p));
    const Trajectory traj = solver.trajectory(0.0, 2.7);
    EXPECT_LT((traj.piece(0).position(0.0) - p.p0).norm(), 1e-9);
    EXPECT_LT((traj.piece(0).velocity(0.0) - p.v0).norm(), 1e-9);
    if (p.a0) {
      EXPECT_LT((traj.piece(0).acceleration(0.0) - *p.a0).norm(), 1e-9);
    }
    for (int i = 0; i < M; ++i) {
      const Piece& piece = traj.piece(i);
      EXPECT_LT((piece.position(piece.duration) - p.waypoints[i]).norm(), 1e-9)
          << "trial " << trial;
      if (i + 1 == M) break;
      const Piece& next = traj.piece(i + 1);
      for (int m = 0; m <= 2; ++m) {
        const Vector2d end = piece.derivative(m, piece.duration);
        const Vector2d start = next.derivative(m, 0.0);
        EXPECT_LT((end - start).norm(), 1e-9 * (1.0 + end.norm()))
            << "trial " << trial << " m=" << m;
      }
    }
    const Piece& last = traj.piece(M - 1);
    EXPECT_LT((last.velocity(last.duration) - p.v_final).norm(), 1e-9);
    if (p.a_final) {
      EXPECT_LT((last.acceleration(last.duration) - *p.a_final).norm(), 1e-8);
    }
  }
}

// Compares two solutions through the states they produce, at the knots and mid-pieces.
void expect_same_trajectory(const MinJerkProblem& p, const std::vector<Coeffs>& a,
                            const std::vector<Coeffs>& b, double tol, int trial) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const Piece pa{p.durations[i], a[i]}, pb{p.durations[i], b[i]};
    for (double frac : {0.0, 0.5, 1.0}) {
      const double s = frac * p.durations[i];
      for (int m = 0; m <= 3; ++m) {
        const Vector2d da = pa.derivative(m, s), db = pb.derivative(m, s);
        EXPECT_LT((da - db).norm(), tol * (1.0 + db.norm()))
            << "trial " << trial << " piece " << i << " m=" << m;
      }
    }
  }
}

TEST(MinJerk, MatchesDenseKktReference) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 24; ++trial) {
    const int M = trial < 4 ? 1 + trial : 5 + static_cast<int>(rng() % 56);  // 1 .. 60
    const MinJerkProblem p = random_problem(rng, M, /*soft=*/trial % 3 == 2);
    MinJerkSolver solver;
    ASSERT_TRUE(solver.solve(p));
    std::vector<Coeffs> banded(M);
    for (int i = 0; i < M; ++i) banded[i] = solver.coeffs(i);
    const std::vector<Coeffs> dense = testing::dense_kkt_solve<long double>(p);
    expect_same_trajectory(p, banded, dense, 1e-8, trial);
    double dense_cost = 0.0;
    for (int i = 0; i < M; ++i) dense_cost += Piece{p.durations[i], dense[i]}.jerk_cost();
    EXPECT_NEAR(solver.jerk_cost(), dense_cost, 1e-8 * (1.0 + dense_cost)) << "trial " << trial;
  }
  // The exact M = 60 case with the default 0.1 s pieces.
  MinJerkProblem p = random_problem(rng, 60, false);
  p.durations.assign(60, 0.1);
  MinJerkSolver solver;
  ASSERT_TRUE(solver.solve(p));
  std::vector<Coeffs> banded(60);
  for (int i = 0; i < 60; ++i) banded[i] = solver.coeffs(i);
  expect_same_trajectory(p, banded, testing::dense_kkt_solve<long double>(p), 1e-8, -1);
}

TEST(MinJerk, FreeEndVelocityMatchesDenseKktReference) {
  // The natural condition p''''(end) = 0 of a free end velocity is derived by hand; the dense
  // KKT system only leaves the constraint out.
  std::mt19937 rng(23);
  for (int trial = 0; trial < 16; ++trial) {
    const int M = trial < 4 ? 1 + trial : 5 + static_cast<int>(rng() % 40);
    MinJerkProblem p = random_problem(rng, M, /*soft=*/trial % 2 == 1);
    p.free_v_final = true;
    MinJerkSolver solver;
    ASSERT_TRUE(solver.solve(p)) << trial;
    expect_same_trajectory(p, solver.all_coeffs(), testing::dense_kkt_solve<long double>(p), 1e-8, trial);
  }
  // Along a line at constant speed the free end needs no jerk; a zero end velocity does.
  MinJerkProblem line;
  line.v0 = Vector2d(2.0, 1.0);
  for (int i = 1; i <= 5; ++i) line.waypoints.push_back(line.v0 * (0.2 * i));
  line.durations.assign(5, 0.2);
  line.free_v_final = true;
  MinJerkSolver solver;
  ASSERT_TRUE(solver.solve(line));
  EXPECT_LT(solver.jerk_cost(), 1e-18);
  EXPECT_LT((solver.trajectory(0.0, 3.0).derivative(1, 1.0) - line.v0).norm(), 1e-9);
  line.free_v_final = false;  // v_final = 0
  ASSERT_TRUE(solver.solve(line));
  EXPECT_GT(solver.jerk_cost(), 1.0);
}

// A departure: the problem of random_problem() started from (nearly) rest along a random heading.
MinJerkProblem random_departure(std::mt19937& rng, int M, bool soft) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MinJerkProblem p = random_problem(rng, M, soft);
  const double heading = M_PI * u(rng);
  const Vector2d h(std::cos(heading), std::sin(heading));
  p.depart_heading = heading;
  p.v0 = h * (0.5 + 0.5 * u(rng));  // 0 .. 1 m/s along the heading
  if (p.a0) p.a0 = h * (2.0 * u(rng));
  return p;
}

TEST(MinJerk, DepartureMatchesDenseKktReference) {
  // The first-knot conditions of a departure, (8/T) [p'''] - [p''''] = 0 and the soft balance
  // with (20/T^2) [p'''], are derived by hand; the dense KKT system only states the constraints.
  std::mt19937 rng(41);
  for (int trial = 0; trial < 24; ++trial) {
    const int M = trial < 4 ? 2 + trial : 2 + static_cast<int>(rng() % 45);
    const MinJerkProblem p = random_departure(rng, M, /*soft=*/trial % 2 == 1);
    ASSERT_EQ(validate(p), "");
    MinJerkSolver solver;
    ASSERT_TRUE(solver.solve(p)) << trial;
    const std::vector<Coeffs> dense = testing::dense_kkt_solve<long double>(p);
    expect_same_trajectory(p, solver.all_coeffs(), dense, 1e-8, trial);
  }
}

TEST(MinJerk, DepartureLeavesAlongTheHeadingAndInterpolates) {
  std::mt19937 rng(43);
  for (int trial = 0; trial < 20; ++trial) {
    const int M = 2 + static_cast<int>(rng() % 40);
    MinJerkProblem p = random_departure(rng, M, /*soft=*/false);
    p.v0.setZero();
    MinJerkSolver solver;
    ASSERT_TRUE(solver.solve(p));
    const Vector2d h(std::cos(*p.depart_heading), std::sin(*p.depart_heading));
    const Vector2d left(-h.y(), h.x());
    const Piece first{p.durations[0], solver.coeffs(0)};
    // No acceleration and no jerk across the heading at the start...
    EXPECT_NEAR(left.dot(first.acceleration(0.0)), 0.0, 1e-9) << trial;
    EXPECT_NEAR(left.dot(first.jerk(0.0)), 0.0, 1e-8) << trial;
    if (p.a0) {
      EXPECT_NEAR(h.dot(first.acceleration(0.0)), h.dot(*p.a0), 1e-9);
    }
    // ...so the motion starts along it (or against it, when the waypoints lie behind).
    const Vector2d v = first.velocity(1e-4 * p.durations[0]);
    if (v.norm() > 1e-12) {
      EXPECT_GT(std::abs(v.normalized().dot(h)), 0.999) << trial;
    }
    // And the waypoints stay hard, C2 through every knot.
    for (int i = 0; i < M; ++i) {
      const Piece piece{p.durations[i], solver.coeffs(i)};
      EXPECT_LT((piece.position(piece.duration) - p.waypoints[i]).norm(), 1e-9);
      if (i + 1 == M) break;
      const Piece next{p.durations[i + 1], solver.coeffs(i + 1)};
      for (int m = 0; m <= 2; ++m) {
        const Vector2d end = piece.derivative(m, piece.duration);
        EXPECT_LT((end - next.derivative(m, 0.0)).norm(), 1e-9 * (1.0 + end.norm())) << m;
      }
    }
  }
}

TEST(MinJerk, ReusedFactorsGiveBitIdenticalResults) {
  // A solver keeps its factorisation while the matrix does not change; what it returns must not
  // depend on whether it did.
  std::mt19937 rng(47);
  const MinJerkProblem a = random_problem(rng, 30, false);
  MinJerkProblem b = a;  // other durations: another matrix
  b.durations[7] *= 1.5;
  MinJerkProblem a_moved = a;  // the same matrix, another right-hand side
  for (Vector2d& w : a_moved.waypoints) w += Vector2d(0.3, -0.2);
  a_moved.v0 *= 0.5;
  MinJerkProblem a_soft = a;
  a_soft.soft_weight = 10.0;
  const MinJerkProblem a_departure = random_departure(rng, 30, false);
  const std::vector<const MinJerkProblem*> sequence = {&a, &a_moved, &b, &a, &a_soft, &a,
                                                       &a_departure, &a_departure, &a_moved};
  MinJerkSolver reused;
  for (size_t k = 0; k < sequence.size(); ++k) {
    ASSERT_TRUE(reused.solve(*sequence[k]));
    MinJerkSolver fresh;
    ASSERT_TRUE(fresh.solve(*sequence[k]));
    for (int i = 0; i < fresh.num_pieces(); ++i) {
      for (int j = 0; j < 12; ++j) {
        ASSERT_EQ(reused.coeffs(i)(j), fresh.coeffs(i)(j)) << "step " << k << " piece " << i;
      }
    }
  }
}

// Central finite difference of f at x along one input, with a step relative to its size.
template <typename F>
double central_difference(F&& f, double* x) {
  const double h = 1e-6 * std::max(1.0, std::abs(*x));
  const double x0 = *x;
  *x = x0 + h;
  const double up = f();
  *x = x0 - h;
  const double down = f();
  *x = x0;
  return (up - down) / (2.0 * h);
}

void expect_gradient_matches(MinJerkProblem p, int trial) {
  MinJerkSolver solver;
  ASSERT_TRUE(solver.solve(p));
  const MinJerkGradient grad = solver.objective_gradient();
  MinJerkSolver probe;
  auto objective = [&] {
    EXPECT_TRUE(probe.solve(p));
    return probe.objective();
  };
  auto near = [&](double analytic, double numeric, const char* what, int index) {
    EXPECT_NEAR(analytic, numeric, 1e-5 * (1.0 + std::abs(numeric)))
        << what << "[" << index << "] trial " << trial;
  };
  const int M = static_cast<int>(p.waypoints.size());
  for (int i = 0; i < M; ++i) {
    for (int d = 0; d < 2; ++d) {
      near(grad.waypoints[i](d), central_difference(objective, &p.waypoints[i](d)), "waypoint", i);
    }
    near(grad.durations[i], central_difference(objective, &p.durations[i]), "duration", i);
  }
  for (int d = 0; d < 2; ++d) {
    near(grad.p0(d), central_difference(objective, &p.p0(d)), "p0", d);
    near(grad.v0(d), central_difference(objective, &p.v0(d)), "v0", d);
    if (!p.free_v_final) near(grad.v_final(d), central_difference(objective, &p.v_final(d)), "v_final", d);
    if (p.a0) near(grad.a0(d), central_difference(objective, &(*p.a0)(d)), "a0", d);
    if (p.a_final)
      near(grad.a_final(d), central_difference(objective, &(*p.a_final)(d)), "a_final", d);
  }
}

TEST(MinJerk, CostGradientMatchesFiniteDifferences) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 16; ++trial) {
    const int M = 1 + trial % 8;
    MinJerkProblem p = random_problem(rng, M, /*soft=*/trial % 2 == 1);
    // Keep the objective O(1..1e4) so that finite differences stay accurate.
    for (double& T : p.durations) T = 0.3 + T;
    p.free_v_final = trial % 4 == 3;
    expect_gradient_matches(p, trial);
  }
}

TEST(MinJerk, PropagateMatchesFiniteDifferencesForAnotherFunction) {
  // F = sum_i |p_i'(T_i / 2)|^2, the squared speed at mid-piece: a penalty of the kind soft
  // constraints add, whose dF/dc and explicit dF/dT are given to propagate().
  std::mt19937 rng(23);
  for (int trial = 0; trial < 6; ++trial) {
    MinJerkProblem p = random_problem(rng, 2 + trial, trial % 2 == 1);
    for (double& T : p.durations) T += 0.2;
    MinJerkSolver solver;
    ASSERT_TRUE(solver.solve(p));
    const int M = solver.num_pieces();
    std::vector<Coeffs> grad_c(M);
    std::vector<double> grad_T(M);
    for (int i = 0; i < M; ++i) {
      const Piece piece{p.durations[i], solver.coeffs(i)};
      const double s = 0.5 * piece.duration;
      const Vector2d v = piece.velocity(s);
      grad_c[i].setZero();
      for (int k = 1; k < 6; ++k) grad_c[i].col(k) = 2.0 * v * (k * std::pow(s, k - 1));
      grad_T[i] = 2.0 * v.dot(piece.acceleration(s)) * 0.5;
    }
    const MinJerkGradient grad = solver.propagate(grad_c, grad_T);
    MinJerkSolver probe;
    auto F = [&] {
      EXPECT_TRUE(probe.solve(p));
      double f = 0.0;
      for (int i = 0; i < M; ++i) {
        f += Piece{p.durations[i], probe.coeffs(i)}.velocity(0.5 * p.durations[i]).squaredNorm();
      }
      return f;
    };
    for (int i = 0; i < M; ++i) {
      for (int d = 0; d < 2; ++d) {
        const double fd = central_difference(F, &p.waypoints[i](d));
        EXPECT_NEAR(grad.waypoints[i](d), fd, 1e-5 * (1.0 + std::abs(fd))) << trial;
      }
      const double fd = central_difference(F, &p.durations[i]);
      EXPECT_NEAR(grad.durations[i], fd, 1e-5 * (1.0 + std::abs(fd))) << trial;
    }
  }
}

TEST(MinJerk, SoftWaypointsTradeAccuracyForSmoothness) {
  std::mt19937 rng(29);
  MinJerkProblem p = random_problem(rng, 20, false);
  MinJerkSolver hard;
  ASSERT_TRUE(hard.solve(p));
  double previous_cost = hard.jerk_cost();
  for (double w : {1e4, 1e2, 1.0, 1e-2}) {
    p.soft_weight = w;
    MinJerkSolver soft;
    ASSERT_TRUE(soft.solve(p));
    EXPECT_LT(soft.jerk_cost(), previous_cost) << "w=" << w;
    previous_cost = soft.jerk_cost();
    // The end stays hard.
    const Piece last{p.durations[19], soft.coeffs(19)};
    EXPECT_LT((last.position(last.duration) - p.waypoints[19]).norm(), 1e-9);
  }
}

TEST(MinJerk, RejectsBadProblems) {
  MinJerkProblem good;
  good.waypoints = {Vector2d(1.0, 0.0), Vector2d(2.0, 0.0)};
  good.durations = {0.1, 0.1};
  MinJerkSolver solver;
  ASSERT_TRUE(solver.solve(good));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto expect_rejected = [&](const MinJerkProblem& bad, const std::string& field) {
    EXPECT_NE(validate(bad).find(field), std::string::npos) << validate(bad);
    EXPECT_FALSE(solver.solve(bad));
    EXPECT_FALSE(solver.solved());
  };
  MinJerkProblem bad = good;
  bad.waypoints.clear();
  bad.durations.clear();
  expect_rejected(bad, "waypoints");
  bad = good;
  bad.durations[1] = 0.0;
  expect_rejected(bad, "durations[1]");
  bad = good;
  bad.durations[0] = -0.1;
  expect_rejected(bad, "durations[0]");
  bad = good;
  bad.durations[0] = nan;
  expect_rejected(bad, "durations[0]");
  bad = good;
  bad.durations.pop_back();
  expect_rejected(bad, "durations");
  bad = good;
  bad.waypoints[1].y() = inf;
  expect_rejected(bad, "waypoints[1]");
  bad = good;
  bad.v0.x() = nan;
  expect_rejected(bad, "v0");
  bad = good;
  bad.a0 = Vector2d(nan, 0.0);
  expect_rejected(bad, "a0");
  bad = good;
  bad.soft_weight = -1.0;
  expect_rejected(bad, "soft_weight");
  bad = good;
  bad.depart_heading = nan;
  expect_rejected(bad, "depart_heading");
  bad = good;
  bad.waypoints.resize(1);
  bad.durations.resize(1);
  bad.depart_heading = 0.0;
  expect_rejected(bad, "depart_heading");
  bad = good;
  bad.depart_heading = 0.0;
  bad.a0 = Vector2d(1.0, 0.5);  // a departure along +x has no lateral acceleration
  expect_rejected(bad, "a0");
  bad.a0 = Vector2d(1.0, 0.0);
  EXPECT_EQ(validate(bad), "");
  // Durations so extreme that the powers overflow: either rejected or finite, never inf/NaN.
  bad = good;
  bad.durations = {1e-80, 1e80};
  if (solver.solve(bad)) {
    for (int i = 0; i < solver.num_pieces(); ++i) EXPECT_TRUE(solver.coeffs(i).allFinite());
  }
}

}  // namespace
}  // namespace bevsim::planner
