#include "planner/min_jerk.hpp"

#include <cmath>
#include <sstream>

namespace bevsim::planner {
namespace {

// kFalling[m][j] = j! / (j - m)!: the coefficient that the m-th derivative puts on tau^j's
// coefficient at tau = 1 (and, for j = m, at tau = 0).
constexpr double kFalling[6][6] = {
    {1, 1, 1, 1, 1, 1},   {0, 1, 2, 3, 4, 5},    {0, 0, 2, 6, 12, 20},
    {0, 0, 0, 6, 24, 60}, {0, 0, 0, 0, 24, 120}, {0, 0, 0, 0, 0, 120},
};

bool finite(const Eigen::Vector2d& v) { return v.allFinite(); }

std::string field_error(const char* field, size_t index, const char* why) {
  std::ostringstream out;
  out << field << "[" << index << "]: " << why;
  return out.str();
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
  if (!finite(problem.v_final)) return "v_final: not finite";
  if (problem.a_final && !finite(*problem.a_final)) return "a_final: not finite";
  if (!std::isfinite(problem.soft_weight) || problem.soft_weight < 0.0)
    return "soft_weight: must be finite and >= 0";
  for (size_t i = 0; i < m; ++i) {
    if (!finite(problem.waypoints[i])) return field_error("waypoints", i, "not finite");
    const double T = problem.durations[i];
    if (!std::isfinite(T) || !(T > 0.0))
      return field_error("durations", i, "must be finite and > 0");
  }
  return "";
}

bool MinJerkSolver::solve(const MinJerkProblem& problem) {
  solved_ = false;
  if (!validate(problem).empty()) return false;
  problem_ = problem;  // copy-assignment reuses the vectors' capacity
  const int M = static_cast<int>(problem.waypoints.size());
  const int n = 6 * M;
  const bool soft = problem.soft_weight > 0.0;
  const std::vector<double>& T = problem.durations;
  const double w = problem.soft_weight;

  lu_.reset(n);
  solution_.setZero(n, 2);
  row_scale_.assign(n, 1.0);
  auto set_rhs = [&](int row, const Eigen::Vector2d& value) {
    solution_.row(row) = value.transpose();
  };

  // Unknown 6i+k is piece i's normalised coefficient c~_{i,k} = c_{i,k} T_i^k. A physical
  // equation on the m-th derivative at piece i's end is multiplied by T_i^m; row_scale keeps
  // T_i^m, the factor that maps the adjoint of the scaled row back to the physical one.
  // 1. Head: p(0), p'(0), then p''(0) = a0 or the natural p'''(0) = 0.
  lu_(0, 0) = 1.0;
  set_rhs(0, problem.p0);
  lu_(1, 1) = 1.0;
  set_rhs(1, problem.v0 * T[0]);
  row_scale_[1] = T[0];
  if (problem.a0) {
    lu_(2, 2) = 2.0;
    set_rhs(2, *problem.a0 * (T[0] * T[0]));
    row_scale_[2] = T[0] * T[0];
  } else {
    lu_(2, 3) = 6.0;
    row_scale_[2] = T[0] * T[0] * T[0];
  }
  // 2. Knot i (between piece i and i+1), rows 6i+3 .. 6i+8.
  for (int i = 0; i + 1 < M; ++i) {
    const int r = 6 * i + 3;
    const int ci = 6 * i;
    const int cn = ci + 6;
    const double rho = T[i] / T[i + 1];
    // Row r: piece i ends at the waypoint (hard) or where piece i+1 starts (soft).
    for (int j = 0; j < 6; ++j) lu_(r, ci + j) = 1.0;
    if (soft) {
      lu_(r, cn) = -1.0;
    } else {
      set_rhs(r, problem.waypoints[i]);
    }
    // Rows r+1 .. r+4: continuity of derivatives 1..4 (2 and 3 are constraints, 3 and 4 are
    // optimality conditions), each multiplied by T_i^m.
    double rho_m = 1.0, T_m = 1.0;
    for (int m = 1; m <= 4; ++m) {
      rho_m *= rho;
      T_m *= T[i];
      for (int j = m; j < 6; ++j) lu_(r + m, ci + j) = kFalling[m][j];
      lu_(r + m, cn + m) = -kFalling[m][m] * rho_m;
      row_scale_[r + m] = T_m;
    }
    // Row r+5: piece i+1 starts at the waypoint (hard), or the 5th-derivative jump balances the
    // penalty: p_i^(5)(T_i) - p_{i+1}^(5)(0) + w (p_{i+1}(0) - waypoint) = 0, times T_i^5.
    if (soft) {
      const double T5 = T_m * T[i];
      lu_(r + 5, ci + 5) = 120.0;
      lu_(r + 5, cn + 5) = -120.0 * rho_m * rho;
      lu_(r + 5, cn) = w * T5;
      set_rhs(r + 5, problem.waypoints[i] * (w * T5));
      row_scale_[r + 5] = T5;
    } else {
      lu_(r + 5, cn) = 1.0;
      set_rhs(r + 5, problem.waypoints[i]);
    }
  }
  // 3. Tail: p(end), p'(end), then p''(end) = a_final or the natural p'''(end) = 0.
  {
    const int r = n - 3;
    const int ci = n - 6;
    const double Tl = T[M - 1];
    for (int j = 0; j < 6; ++j) lu_(r, ci + j) = 1.0;
    set_rhs(r, problem.waypoints[M - 1]);
    for (int j = 1; j < 6; ++j) lu_(r + 1, ci + j) = kFalling[1][j];
    set_rhs(r + 1, problem.v_final * Tl);
    row_scale_[r + 1] = Tl;
    const int m = problem.a_final ? 2 : 3;
    for (int j = m; j < 6; ++j) lu_(r + 2, ci + j) = kFalling[m][j];
    if (problem.a_final) set_rhs(r + 2, *problem.a_final * (Tl * Tl));
    row_scale_[r + 2] = m == 2 ? Tl * Tl : Tl * Tl * Tl;
  }

  if (!lu_.factorize()) return false;
  lu_.solve(solution_);
  if (!solution_.allFinite()) return false;

  coeffs_.resize(M);
  for (int i = 0; i < M; ++i) {
    double inv_T_k = 1.0;
    for (int k = 0; k < 6; ++k) {
      coeffs_[i].col(k) = solution_.row(6 * i + k).transpose() * inv_T_k;
      inv_T_k /= T[i];
    }
    if (!coeffs_[i].allFinite()) return false;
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
  if (!solved_ || static_cast<int>(grad_coeffs.size()) != M ||
      static_cast<int>(grad_durations.size()) != M) {
    return grad;
  }
  const int n = 6 * M;
  const std::vector<double>& T = problem_.durations;
  const bool soft = problem_.soft_weight > 0.0;

  // A(T) c = b(inputs) in physical form is R A~ S^-1 with S = diag(T_i^-k) and R the row
  // scaling, so A^T lambda = dF/dc becomes A~^T (R lambda) = S dF/dc, solved with A~'s factors.
  adjoint_.resize(n, 2);
  for (int i = 0; i < M; ++i) {
    double inv_T_k = 1.0;
    for (int k = 0; k < 6; ++k) {
      adjoint_.row(6 * i + k) = grad_coeffs[i].col(k).transpose() * inv_T_k;
      inv_T_k /= T[i];
    }
  }
  lu_.solve_transposed(adjoint_);
  auto lambda = [&](int row) -> Eigen::Vector2d {
    return adjoint_.row(row).transpose() * row_scale_[row];
  };

  // dF/d(input) = lambda^T db/d(input).
  grad.p0 = lambda(0);
  grad.v0 = lambda(1);
  if (problem_.a0) grad.a0 = lambda(2);
  grad.v_final = lambda(n - 2);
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
    const int orders = last ? 2 : 5;  // rows r .. r+orders-1 hold derivatives 0 .. orders-1
    for (int m = 0; m < orders; ++m) g -= lambda(r + m).dot(piece.derivative(m + 1, T[i]));
    if (last) {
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
  if (w > 0.0) {
    for (int i = 0; i + 1 < M; ++i) {
      grad.waypoints[i] -= 2.0 * w * (coeffs_[i + 1].col(0) - problem_.waypoints[i]);
    }
  }
  return grad;
}

}  // namespace bevsim::planner
