// Reference solver for tests and benchmarks only: the min-jerk problem of planner/min_jerk.hpp
// posed as a generic equality-constrained quadratic program and solved through its dense KKT
// system, O(M^3). It assumes nothing about the optimal structure (no natural boundary or
// C^3/C^4 conditions): those must come out of the optimisation, which is what makes it an
// independent check of the banded solver.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "planner/min_jerk.hpp"

namespace bevsim::planner::testing {

// Returns the physical coefficients of every piece, ignoring depart_heading (see
// dense_kkt_solve below). Scalar = long double gives a high-accuracy reference; double is the
// fair baseline for timing. `lateral_start` adds p''(0) = 0 (when a0 is free) and p'''(0) = 0
// for both coordinates: the start constraints that a departure puts on its lateral coordinate.
template <typename Scalar>
std::vector<Coeffs> dense_kkt_solve_plain(const MinJerkProblem& problem, bool lateral_start) {
  using Mat = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const int M = static_cast<int>(problem.waypoints.size());
  const int n = 6 * M;  // normalised coefficients c~_{i,k} = c_{i,k} T_i^k, per dimension
  const bool soft = problem.soft_weight > 0.0;
  const Scalar w = problem.soft_weight;
  auto T = [&](int i) { return static_cast<Scalar>(problem.durations[i]); };
  auto falling = [](int j, int m) {  // j! / (j - m)!
    Scalar f = 1;
    for (int q = j - m + 1; q <= j; ++q) f *= q;
    return f;
  };

  // Constraint rows A c = b, one b column per dimension.
  std::vector<Eigen::Matrix<Scalar, 1, Eigen::Dynamic>> rows;
  std::vector<Eigen::Matrix<Scalar, 1, 2>> rhs;
  auto add = [&](auto fill, const Eigen::Vector2d& value) {
    Eigen::Matrix<Scalar, 1, Eigen::Dynamic> row =
        Eigen::Matrix<Scalar, 1, Eigen::Dynamic>::Zero(n);
    fill(row);
    rows.push_back(row);
    rhs.push_back(value.transpose().cast<Scalar>());
  };
  // m-th physical derivative of piece i at tau (0 or 1), added with a sign.
  auto derivative = [&](Eigen::Matrix<Scalar, 1, Eigen::Dynamic>& row, int i, int m, int tau,
                        Scalar sign) {
    Scalar inv_T_m = 1;
    for (int q = 0; q < m; ++q) inv_T_m /= T(i);
    for (int j = m; j < 6; ++j) {
      if (tau == 0 && j != m) continue;
      row(6 * i + j) += sign * falling(j, m) * inv_T_m;
    }
  };
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  add([&](auto& r) { derivative(r, 0, 0, 0, 1); }, problem.p0);
  add([&](auto& r) { derivative(r, 0, 1, 0, 1); }, problem.v0);
  if (problem.a0) add([&](auto& r) { derivative(r, 0, 2, 0, 1); }, *problem.a0);
  if (lateral_start) {
    if (!problem.a0) add([&](auto& r) { derivative(r, 0, 2, 0, 1); }, zero);
    add([&](auto& r) { derivative(r, 0, 3, 0, 1); }, zero);
  }
  for (int i = 0; i + 1 < M; ++i) {
    if (soft) {
      add(
          [&](auto& r) {
            derivative(r, i, 0, 1, 1);
            derivative(r, i + 1, 0, 0, -1);
          },
          zero);
    } else {
      add([&](auto& r) { derivative(r, i, 0, 1, 1); }, problem.waypoints[i]);
      add([&](auto& r) { derivative(r, i + 1, 0, 0, 1); }, problem.waypoints[i]);
    }
    for (int m = 1; m <= 2; ++m) {
      add(
          [&](auto& r) {
            derivative(r, i, m, 1, 1);
            derivative(r, i + 1, m, 0, -1);
          },
          zero);
    }
  }
  add([&](auto& r) { derivative(r, M - 1, 0, 1, 1); }, problem.waypoints[M - 1]);
  if (!problem.free_v_final) add([&](auto& r) { derivative(r, M - 1, 1, 1, 1); }, problem.v_final);
  if (problem.a_final) add([&](auto& r) { derivative(r, M - 1, 2, 1, 1); }, *problem.a_final);
  const int c = static_cast<int>(rows.size());

  // Objective c^T H c + g^T c: H from int_0^1 (D^3 p~)^2 dtau / T^5, plus the soft penalty.
  Mat kkt = Mat::Zero(n + c, n + c);
  Mat b = Mat::Zero(n + c, 2);
  for (int i = 0; i < M; ++i) {
    const Scalar inv_T5 = 1 / (T(i) * T(i) * T(i) * T(i) * T(i));
    for (int j = 3; j < 6; ++j) {
      for (int k = 3; k < 6; ++k) {
        kkt(6 * i + j, 6 * i + k) = 2 * inv_T5 * falling(j, 3) * falling(k, 3) / (j + k - 5);
      }
    }
  }
  if (soft) {
    for (int i = 0; i + 1 < M; ++i) {
      const int col = 6 * (i + 1);  // p_{i+1}(0) = c~_{i+1,0}
      kkt(col, col) += 2 * w;
      b.row(col) += 2 * w * problem.waypoints[i].transpose().cast<Scalar>();
    }
  }
  for (int r = 0; r < c; ++r) {
    kkt.block(n + r, 0, 1, n) = rows[r];
    kkt.block(0, n + r, n, 1) = rows[r].transpose();
    b.row(n + r) = rhs[r];
  }
  const Mat x = kkt.partialPivLu().solve(b);

  std::vector<Coeffs> coeffs(M);
  for (int i = 0; i < M; ++i) {
    Scalar inv_T_k = 1;
    for (int k = 0; k < 6; ++k) {
      for (int d = 0; d < 2; ++d) coeffs[i](d, k) = static_cast<double>(x(6 * i + k, d) * inv_T_k);
      inv_T_k /= T(i);
    }
  }
  return coeffs;
}

// The reference for any problem. A departure is posed in the frame of its heading as two
// problems: the longitudinal coordinate without and the lateral one with the start constraints
// (a given a0 lies along the heading, so its lateral part is the 0 that the constraint asks).
template <typename Scalar>
std::vector<Coeffs> dense_kkt_solve(const MinJerkProblem& problem) {
  if (!problem.depart_heading) return dense_kkt_solve_plain<Scalar>(problem, false);
  const double h = *problem.depart_heading;
  Eigen::Matrix2d world_from_heading;
  world_from_heading << std::cos(h), -std::sin(h), std::sin(h), std::cos(h);
  const Eigen::Matrix2d heading_from_world = world_from_heading.transpose();
  MinJerkProblem local = problem;
  local.depart_heading.reset();
  local.p0 = heading_from_world * problem.p0;
  local.v0 = heading_from_world * problem.v0;
  if (problem.a0) local.a0 = Eigen::Vector2d((heading_from_world * *problem.a0).x(), 0.0);
  for (Eigen::Vector2d& w : local.waypoints) w = heading_from_world * w;
  local.v_final = heading_from_world * problem.v_final;
  if (problem.a_final) local.a_final = heading_from_world * *problem.a_final;
  const std::vector<Coeffs> lon = dense_kkt_solve_plain<Scalar>(local, false);
  const std::vector<Coeffs> lat = dense_kkt_solve_plain<Scalar>(local, true);
  std::vector<Coeffs> coeffs(lon.size());
  for (size_t i = 0; i < lon.size(); ++i) {
    Coeffs both;
    both.row(0) = lon[i].row(0);
    both.row(1) = lat[i].row(1);
    coeffs[i] = world_from_heading * both;
  }
  return coeffs;
}

}  // namespace bevsim::planner::testing
