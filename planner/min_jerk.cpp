#include "planner/min_jerk.hpp"

#include <cmath>
#include <sstream>

namespace bevsim::planner {
namespace {

bool finite(const Eigen::Vector2d& v) { return v.allFinite(); }

std::string field_error(const char* field, size_t index, const char* why) {
  std::ostringstream out;
  out << field << "[" << index << "]: " << why;
  return out.str();
}

// Fills the matrix of one coordinate; `lateral_departure` selects the lateral system of a
// departure (see the header). row_scale (6M values, or null) gets, per row, the factor that maps
// the adjoint of the scaled row back to the physical one.
//
// Unknown 6i+k is piece i's normalised coefficient c~_{i,k} = c_{i,k} T_i^k. A physical
// equation on the m-th derivative at piece i's end is multiplied by T_i^m, so every entry is
// O(1) whatever the durations.
template <class LU>
void fill_matrix(const MinJerkProblem& problem, bool lateral_departure, LU& lu,
                 double* row_scale) {
  const int M = static_cast<int>(problem.waypoints.size());
  const int n = 6 * M;
  const bool soft = problem.soft_weight > 0.0;
  const std::vector<double>& T = problem.durations;
  const double w = problem.soft_weight;
  lu.reset(n);
  auto scale = [row_scale](int row, double value) {
    if (row_scale) row_scale[row] = value;
  };
  if (row_scale) std::fill(row_scale, row_scale + n, 1.0);

  // 1. Head: p(0), p'(0), then p''(0) = a0 or the natural p'''(0) = 0; a lateral departure
  //    fixes both p''(0) = 0 and p'''(0) = 0.
  lu(0, 0) = 1.0;
  lu(1, 1) = 1.0;
  scale(1, T[0]);
  if (lateral_departure) {
    lu(2, 2) = 2.0;
    scale(2, T[0] * T[0]);
    lu(3, 3) = 6.0;
    scale(3, T[0] * T[0] * T[0]);
  } else if (problem.a0) {
    lu(2, 2) = 2.0;
    scale(2, T[0] * T[0]);
  } else {
    lu(2, 3) = 6.0;
    scale(2, T[0] * T[0] * T[0]);
  }
  // 2. Knot i (between piece i and i+1), rows 6i+3 .. 6i+8.
  for (int i = 0; i + 1 < M; ++i) {
    const int r = 6 * i + 3;
    const int ci = 6 * i;
    const int cn = ci + 6;
    const double rho = T[i] / T[i + 1];
    const double rho2 = rho * rho, rho3 = rho2 * rho, rho4 = rho3 * rho, rho5 = rho4 * rho;
    const double T1 = T[i], T2 = T1 * T1, T3 = T2 * T1, T4 = T3 * T1, T5 = T4 * T1;
    if (lateral_departure && i == 0) {
      // Rows 4 .. 8 (row 3 is the head's p'''(0) = 0). c~_{0,2} = c~_{0,3} = 0 are pinned by
      // rows 2 and 3, so their columns are left out here: that keeps row 8 in the band.
      // Row 4: piece 0 ends at the waypoint (hard) or where piece 1 starts (soft).
      for (int j : {0, 1, 4, 5}) lu(4, j) = 1.0;
      if (soft) lu(4, 6) = -1.0;
      // Rows 5, 6: p' and p'' continuous.
      lu(5, 1) = kFalling[1][1];
      for (int j : {4, 5}) lu(5, j) = kFalling[1][j];
      lu(5, 7) = -kFalling[1][1] * rho;
      scale(5, T1);
      for (int j : {4, 5}) lu(6, j) = kFalling[2][j];
      lu(6, 8) = -kFalling[2][2] * rho2;
      scale(6, T2);
      // Row 7: (8/T_0) [p'''] - [p''''] = 0, times T_0^4.
      for (int j : {4, 5}) lu(7, j) = 8.0 * kFalling[3][j] - kFalling[4][j];
      lu(7, 9) = -8.0 * kFalling[3][3] * rho3;
      lu(7, 10) = kFalling[4][4] * rho4;
      scale(7, T4);
      // Row 8: piece 1 starts at the waypoint (hard), or
      // [p'''''] + w (p_1(0) - waypoint) - (20/T_0^2) [p'''] = 0, times T_0^5 (soft).
      if (soft) {
        for (int j : {4, 5}) lu(8, j) = kFalling[5][j] - 20.0 * kFalling[3][j];
        lu(8, 6) = w * T5;
        lu(8, 9) = 20.0 * kFalling[3][3] * rho3;
        lu(8, 11) = -kFalling[5][5] * rho5;
        scale(8, T5);
      } else {
        lu(8, 6) = 1.0;
      }
      continue;
    }
    // Row r: piece i ends at the waypoint (hard) or where piece i+1 starts (soft).
    for (int j = 0; j < 6; ++j) lu(r, ci + j) = 1.0;
    if (soft) lu(r, cn) = -1.0;
    // Rows r+1 .. r+4: continuity of derivatives 1..4 (1 and 2 are constraints, 3 and 4 are
    // optimality conditions), each multiplied by T_i^m.
    const double rho_m[5] = {1.0, rho, rho2, rho3, rho4};
    const double T_m[5] = {1.0, T1, T2, T3, T4};
    for (int m = 1; m <= 4; ++m) {
      for (int j = m; j < 6; ++j) lu(r + m, ci + j) = kFalling[m][j];
      lu(r + m, cn + m) = -kFalling[m][m] * rho_m[m];
      scale(r + m, T_m[m]);
    }
    // Row r+5: piece i+1 starts at the waypoint (hard), or the 5th-derivative jump balances the
    // penalty: p_i^(5)(T_i) - p_{i+1}^(5)(0) + w (p_{i+1}(0) - waypoint) = 0, times T_i^5.
    if (soft) {
      lu(r + 5, ci + 5) = 120.0;
      lu(r + 5, cn + 5) = -120.0 * rho5;
      lu(r + 5, cn) = w * T5;
      scale(r + 5, T5);
    } else {
      lu(r + 5, cn) = 1.0;
    }
  }
  // 3. Tail: p(end), p'(end) = v_final or (free) the natural p''''(end) = 0, then
  //    p''(end) = a_final or the natural p'''(end) = 0.
  {
    const int r = n - 3;
    const int ci = n - 6;
    const double Tl = T[M - 1];
    for (int j = 0; j < 6; ++j) lu(r, ci + j) = 1.0;
    const int v_row = problem.free_v_final ? 4 : 1;
    for (int j = v_row; j < 6; ++j) lu(r + 1, ci + j) = kFalling[v_row][j];
    scale(r + 1, problem.free_v_final ? Tl * Tl * Tl * Tl : Tl);
    const int m = problem.a_final ? 2 : 3;
    for (int j = m; j < 6; ++j) lu(r + 2, ci + j) = kFalling[m][j];
    scale(r + 2, m == 2 ? Tl * Tl : Tl * Tl * Tl);
  }
}

// Fills the right-hand side of the coordinate `coord` of fill_matrix's system: the projection
// of every vector input on `axis` (the identity's rows for the plain x and y). `b` has `stride`
// doubles per row. It must be zero on entry: only the non-zero entries are written.
void fill_rhs(const MinJerkProblem& problem, bool lateral_departure, const Eigen::Vector2d& axis,
              double* b, int stride) {
  const int M = static_cast<int>(problem.waypoints.size());
  const int n = 6 * M;
  const bool soft = problem.soft_weight > 0.0;
  const std::vector<double>& T = problem.durations;
  const double w = problem.soft_weight;
  auto set = [&](int row, double value) { b[row * stride] = value; };
  auto along = [&](const Eigen::Vector2d& v) { return axis.dot(v); };

  set(0, along(problem.p0));
  set(1, along(problem.v0) * T[0]);
  if (!lateral_departure && problem.a0) set(2, along(*problem.a0) * (T[0] * T[0]));
  for (int i = 0; i + 1 < M; ++i) {
    const double wp = along(problem.waypoints[i]);
    const double T5 = T[i] * T[i] * T[i] * T[i] * T[i];
    if (lateral_departure && i == 0) {
      if (soft) {
        set(8, wp * (w * T5));
      } else {
        set(4, wp);
        set(8, wp);
      }
      continue;
    }
    const int r = 6 * i + 3;
    if (soft) {
      set(r + 5, wp * (w * T5));
    } else {
      set(r, wp);
      set(r + 5, wp);
    }
  }
  const double Tl = T[M - 1];
  set(n - 3, along(problem.waypoints[M - 1]));
  if (!problem.free_v_final) set(n - 2, along(problem.v_final) * Tl);
  if (problem.a_final) set(n - 1, along(*problem.a_final) * (Tl * Tl));
}

}  // namespace

std::string validate(const MinJerkProblem& problem) {
  const size_t m = problem.waypoints.size();
  if (m < 1) return "waypoints: need at least 1 waypoint";
  if (problem.durations.size() != m) {
    std::ostringstream out;
    out << "durations: " << problem.durations.size() << " values for " << m << " waypoints";
    return out.str();
  }
  if (!finite(problem.p0)) return "p0: not finite";
  if (!finite(problem.v0)) return "v0: not finite";
  if (problem.a0 && !finite(*problem.a0)) return "a0: not finite";
  if (!problem.free_v_final && !finite(problem.v_final)) return "v_final: not finite";
  if (problem.a_final && !finite(*problem.a_final)) return "a_final: not finite";
  if (!std::isfinite(problem.soft_weight) || problem.soft_weight < 0.0)
    return "soft_weight: must be finite and >= 0";
  if (problem.depart_heading) {
    const double h = *problem.depart_heading;
    if (!std::isfinite(h)) return "depart_heading: not finite";
    if (m < 2) return "depart_heading: needs at least 2 waypoints";
    if (problem.a0) {
      const Eigen::Vector2d& a = *problem.a0;
      const double across = -std::sin(h) * a.x() + std::cos(h) * a.y();
      if (std::abs(across) > 1e-9 * (1.0 + a.norm()))
        return "a0: must lie along depart_heading (a departure has no lateral acceleration)";
    }
  }
  for (size_t i = 0; i < m; ++i) {
    if (!finite(problem.waypoints[i])) return field_error("waypoints", i, "not finite");
    const double T = problem.durations[i];
    if (!std::isfinite(T) || !(T > 0.0))
      return field_error("durations", i, "must be finite and > 0");
  }
  return "";
}

bool MinJerkSolver::same_matrix(const MinJerkProblem& problem) const {
  return factors_valid_ && problem.durations == problem_.durations &&
         problem.soft_weight == problem_.soft_weight &&
         problem.a0.has_value() == problem_.a0.has_value() &&
         problem.a_final.has_value() == problem_.a_final.has_value() &&
         problem.free_v_final == problem_.free_v_final &&
         problem.depart_heading.has_value() == problem_.depart_heading.has_value();
}

bool MinJerkSolver::solve(const MinJerkProblem& problem) {
  solved_ = false;
  if (!validate(problem).empty()) return false;
  const bool reuse_factors = same_matrix(problem);
  problem_ = problem;  // copy-assignment reuses the vectors' capacity
  const int M = static_cast<int>(problem.waypoints.size());
  const int n = 6 * M;
  const bool departure = problem.depart_heading.has_value();

  // 1. The matrices and their factors, unless the last solve left the same ones.
  if (!reuse_factors) {
    factors_valid_ = false;
    row_scale_.resize(n);
    fill_matrix(problem, /*lateral_departure=*/false, lu_, row_scale_.data());
    if (!lu_.factorize()) return false;
    if (departure) {
      // No row scales: gradients are not offered for departures.
      fill_matrix(problem, /*lateral_departure=*/true, lu_lateral_, nullptr);
      if (!lu_lateral_.factorize()) return false;
    }
    factors_valid_ = true;
  }

  // 2. Right-hand sides and solves: x and y together (n x 2), or, for a departure, the
  //    longitudinal and the lateral coordinate of the heading frame one after the other.
  rhs_.resize(2 * n);
  std::fill(rhs_.begin(), rhs_.end(), 0.0);
  Eigen::Vector2d heading(1.0, 0.0);
  if (departure) {
    heading = Eigen::Vector2d(std::cos(*problem.depart_heading), std::sin(*problem.depart_heading));
    const Eigen::Vector2d left(-heading.y(), heading.x());
    fill_rhs(problem, false, heading, rhs_.data(), 1);
    fill_rhs(problem, true, left, rhs_.data() + n, 1);
    lu_.solve<1>(rhs_.data());
    lu_lateral_.solve<1>(rhs_.data() + n);
  } else {
    fill_rhs(problem, false, Eigen::Vector2d(1.0, 0.0), rhs_.data(), 2);
    fill_rhs(problem, false, Eigen::Vector2d(0.0, 1.0), rhs_.data() + 1, 2);
    lu_.solve<2>(rhs_.data());
  }

  // 3. Physical coefficients: c_{i,k} = c~_{i,k} / T_i^k (rotated back for a departure).
  coeffs_.resize(M);
  const std::vector<double>& T = problem.durations;
  for (int i = 0; i < M; ++i) {
    const double inv_T = 1.0 / T[i];
    double inv_T_k = 1.0;
    Coeffs& c = coeffs_[i];
    for (int k = 0; k < 6; ++k) {
      const int row = 6 * i + k;
      if (departure) {
        const double lon = rhs_[row], lat = rhs_[n + row];
        c(0, k) = (heading.x() * lon - heading.y() * lat) * inv_T_k;
        c(1, k) = (heading.y() * lon + heading.x() * lat) * inv_T_k;
      } else {
        c(0, k) = rhs_[2 * row] * inv_T_k;
        c(1, k) = rhs_[2 * row + 1] * inv_T_k;
      }
      inv_T_k *= inv_T;
    }
    if (!c.allFinite()) return false;
  }
  solved_ = true;
  return true;
}

double MinJerkSolver::jerk_cost() const {
  double cost = 0.0;
  for (int i = 0; i < num_pieces(); ++i)
    cost += Piece{problem_.durations[i], coeffs_[i]}.jerk_cost();
  return cost;
}

double MinJerkSolver::objective() const {
  double cost = jerk_cost();
  if (problem_.soft_weight > 0.0) {
    for (int i = 0; i + 1 < num_pieces(); ++i) {
      cost += problem_.soft_weight * (coeffs_[i + 1].col(0) - problem_.waypoints[i]).squaredNorm();
    }
  }
  return cost;
}

Trajectory MinJerkSolver::trajectory(double initial_theta, double wheelbase_m) const {
  std::vector<Piece> pieces(num_pieces());
  for (int i = 0; i < num_pieces(); ++i) pieces[i] = Piece{problem_.durations[i], coeffs_[i]};
  return Trajectory(std::move(pieces), initial_theta, wheelbase_m);
}

MinJerkGradient MinJerkSolver::propagate(const std::vector<Coeffs>& grad_coeffs,
                                         const std::vector<double>& grad_durations) const {
  MinJerkGradient grad;
  const int M = num_pieces();
  assert(!problem_.depart_heading && "gradients are not offered for departures");
  if (!solved_ || problem_.depart_heading || static_cast<int>(grad_coeffs.size()) != M ||
      static_cast<int>(grad_durations.size()) != M) {
    return grad;
  }
  const int n = 6 * M;
  const std::vector<double>& T = problem_.durations;
  const bool soft = problem_.soft_weight > 0.0;

  // A(T) c = b(inputs) in physical form is R A~ S^-1 with S = diag(T_i^-k) and R the row
  // scaling, so A^T lambda = dF/dc becomes A~^T (R lambda) = S dF/dc, solved with A~'s factors.
  adjoint_.resize(2 * n);
  for (int i = 0; i < M; ++i) {
    double inv_T_k = 1.0;
    for (int k = 0; k < 6; ++k) {
      adjoint_[2 * (6 * i + k)] = grad_coeffs[i](0, k) * inv_T_k;
      adjoint_[2 * (6 * i + k) + 1] = grad_coeffs[i](1, k) * inv_T_k;
      inv_T_k /= T[i];
    }
  }
  lu_.solve_transposed<2>(adjoint_.data());
  auto lambda = [&](int row) -> Eigen::Vector2d {
    return Eigen::Vector2d(adjoint_[2 * row], adjoint_[2 * row + 1]) * row_scale_[row];
  };

  // dF/d(input) = lambda^T db/d(input).
  grad.p0 = lambda(0);
  grad.v0 = lambda(1);
  if (problem_.a0) grad.a0 = lambda(2);
  if (!problem_.free_v_final) grad.v_final = lambda(n - 2);
  if (problem_.a_final) grad.a_final = lambda(n - 1);
  grad.waypoints.resize(M);
  for (int i = 0; i + 1 < M; ++i) {
    const int r = 6 * i + 3;
    grad.waypoints[i] = soft ? Eigen::Vector2d(problem_.soft_weight * lambda(r + 5))
                             : Eigen::Vector2d(lambda(r) + lambda(r + 5));
  }
  grad.waypoints[M - 1] = lambda(n - 3);

  // dF/dT_i = explicit - lambda^T (dA/dT_i) c. Only the rows that evaluate p_i^(m) at the end
  // of piece i depend on T_i, and d/dT_i of p_i^(m)(T_i) is p_i^(m+1)(T_i).
  grad.durations.resize(M);
  for (int i = 0; i < M; ++i) {
    const Piece piece{T[i], coeffs_[i]};
    double g = grad_durations[i];
    const bool last = i + 1 == M;
    const int r = last ? n - 3 : 6 * i + 3;
    const int orders = last ? 1 : 5;  // rows r .. r+orders-1 hold derivatives 0 .. orders-1
    for (int m = 0; m < orders; ++m) g -= lambda(r + m).dot(piece.derivative(m + 1, T[i]));
    if (last) {
      const int v_order = problem_.free_v_final ? 4 : 1;
      g -= lambda(n - 2).dot(piece.derivative(v_order + 1, T[i]));
      const int m = problem_.a_final ? 2 : 3;
      g -= lambda(n - 1).dot(piece.derivative(m + 1, T[i]));
    }
    grad.durations[i] = g;
  }
  return grad;
}

MinJerkGradient MinJerkSolver::objective_gradient() const {
  const int M = num_pieces();
  if (!solved_) return MinJerkGradient{};
  std::vector<Coeffs> grad_coeffs(M);
  std::vector<double> grad_durations(M);
  for (int i = 0; i < M; ++i) {
    // dJ/dc_k = 2 int_0^T p'''(s) * k(k-1)(k-2) s^(k-3) ds, with p''' = j0 + j1 s + j2 s^2.
    const double Ti = problem_.durations[i];
    const Coeffs& c = coeffs_[i];
    const Eigen::Vector2d j0 = 6.0 * c.col(3), j1 = 24.0 * c.col(4), j2 = 60.0 * c.col(5);
    grad_coeffs[i].setZero();
    double Tq = Ti;  // T^(q+1)
    for (int q = 0; q < 3; ++q) {
      const Eigen::Vector2d moment =
          j0 * (Tq / (q + 1)) + j1 * (Tq * Ti / (q + 2)) + j2 * (Tq * Ti * Ti / (q + 3));
      grad_coeffs[i].col(q + 3) = 2.0 * kFalling[3][q + 3] * moment;
      Tq *= Ti;
    }
    grad_durations[i] = Piece{Ti, c}.jerk(Ti).squaredNorm();
  }
  const double w = problem_.soft_weight;
  if (w > 0.0) {
    // The penalty reads the knot as p_{i+1}(0) = c_{i+1,0}, which does not depend on T.
    for (int i = 0; i + 1 < M; ++i) {
      grad_coeffs[i + 1].col(0) += 2.0 * w * (coeffs_[i + 1].col(0) - problem_.waypoints[i]);
    }
  }
  MinJerkGradient grad = propagate(grad_coeffs, grad_durations);
  if (w > 0.0 && !grad.waypoints.empty()) {
    for (int i = 0; i + 1 < M; ++i) {
      grad.waypoints[i] -= 2.0 * w * (coeffs_[i + 1].col(0) - problem_.waypoints[i]);
    }
  }
  return grad;
}

}  // namespace bevsim::planner
