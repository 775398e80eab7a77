// The minimum-jerk piecewise-quintic problem for fixed waypoints and times, solved MINCO-style
// as one banded linear system in O(M), with exact gradients through the same LU factors.
//
// Problem (each of x and y, independently): M quintic pieces of durations T_0..T_{M-1};
// minimise J = sum_i int_0^{T_i} |p_i'''(s)|^2 ds subject to
//   - p(0) = p0, p'(0) = v0, and p''(0) = a0 when a0 is given;
//   - p(end) = waypoints[M-1], p'(end) = v_final (unless free_v_final), and p''(end) = a_final
//     when given;
//   - piece i ends at waypoints[i] and piece i+1 starts there (hard mode), or, with
//     soft_weight w > 0, the interior knots are free and J + w sum_i |p(t_i) - waypoints[i]|^2
//     is minimised instead (the final waypoint stays hard);
//   - p, p', p'' continuous at every knot;
//   - with depart_heading h: across h, p''(0) = 0 and p'''(0) = 0 (a departure, below).
// A free end acceleration gives the natural condition p''' = 0 there (so rest to rest on one
// piece is 2.5 t^2 - 2.5 t^4 + t^5); optimality adds p''' and p'''' continuity at the knots
// (and, soft, the jump of p''''' that balances the penalty). That makes 6M equations in the
// 6M coefficients, banded with 3 sub- and 3 super-diagonals; no dense KKT system is formed.
//
// Departure. A vehicle that starts (nearly) at rest can only leave along its heading: with a
// free (or zero) start acceleration, the first motion of a min-jerk solution follows p''(0)
// (or p'''(0)), which noisy waypoints point anywhere, so the ego would start sideways. With
// depart_heading set, the problem is solved in the frame of h: the longitudinal coordinate as
// above, the lateral one with p''(0) = p'''(0) = 0, so the path leaves tangent to h with finite
// curvature. The extra start condition removes one optimality condition at the first knot,
// which becomes (8/T_0) [p'''] - [p''''] = 0 there (and, soft, [p'''''] + w (p - waypoint)
// - (20/T_0^2) [p'''] = 0), [.] being the jump across the knot: the variations of a quintic
// piece that starts with four zero derivatives satisfy T^2 d'' - 8 T d' + 20 d = 0 at its end.
// The lateral system has 4 sub-diagonals.
//
// Internally piece i is written in normalised time tau = s / T_i and every equation is scaled
// to O(1) entries, so the factorisation does not care whether T is 0.01 s or 10 s. Results and
// gradients are in physical units.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "planner/banded.hpp"
#include "planner/trajectory.hpp"

namespace bevsim::planner {

using Coeffs = Eigen::Matrix<double, 2, 6>;  // one piece, row = (x, y), column k = s^k coefficient

struct MinJerkProblem {
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();  // m, position at t = 0
  Eigen::Vector2d v0 = Eigen::Vector2d::Zero();  // m/s, velocity at t = 0
  std::optional<Eigen::Vector2d> a0;             // m/s^2 at t = 0; free when empty
  std::vector<Eigen::Vector2d> waypoints;  // m, M >= 1; [i] is the position at the end of piece i
  std::vector<double> durations;           // s, M values, each finite and > 0
  Eigen::Vector2d v_final = Eigen::Vector2d::Zero();  // m/s at the end (unless free_v_final)
  // When true, v_final is ignored and the end velocity is free: the natural condition
  // p''''(end) = 0 replaces p'(end) = v_final (the end position stays hard).
  bool free_v_final = false;
  std::optional<Eigen::Vector2d> a_final;             // m/s^2 at the end; free when empty
  double soft_weight = 0.0;  // 1/s^5; 0: interior waypoints hard; > 0: their penalty weight
  // rad (counter-clockwise from +x): when set, a departure along this heading (see the top of
  // the file): no acceleration or jerk across it at t = 0. Needs M >= 2, and a0 (when given)
  // must lie along the heading.
  std::optional<double> depart_heading;
};

// Empty when `problem` is well-formed, else a message naming the first bad field.
std::string validate(const MinJerkProblem& problem);

// d(objective)/d(inputs) of a solved problem. Boundary values are held fixed for the
// duration gradient (in particular v_final is not re-estimated when a duration changes).
struct MinJerkGradient {
  std::vector<Eigen::Vector2d> waypoints;  // d/d waypoints[i], per m
  std::vector<double> durations;           // d/d T_i, per s
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();
  Eigen::Vector2d v0 = Eigen::Vector2d::Zero();
  Eigen::Vector2d a0 = Eigen::Vector2d::Zero();  // zero when a0 is free
  Eigen::Vector2d v_final = Eigen::Vector2d::Zero();
  Eigen::Vector2d a_final = Eigen::Vector2d::Zero();  // zero when a_final is free
};

// Solves MinJerkProblem instances. Keep one around to solve many problems: its buffers are
// reused, so a solve of the same size does not allocate, and when the matrix of a problem is
// the one already factorised (the same durations, soft weight and kinds of boundary
// condition, bit for bit, as when a planner replans every tick), only the right-hand side is
// rebuilt and solved. The result is bit-identical either way.
class MinJerkSolver {
 public:
  // Builds, factorises and solves the system. Returns false (and holds no solution) when the
  // problem fails validate() or the result is not finite.
  bool solve(const MinJerkProblem& problem);

  bool solved() const { return solved_; }
  const MinJerkProblem& problem() const { return problem_; }
  int num_pieces() const { return static_cast<int>(coeffs_.size()); }
  // Physical coefficients of piece i on its local time (s^k, m / s^k).
  const Coeffs& coeffs(int i) const { return coeffs_[i]; }
  const std::vector<Coeffs>& all_coeffs() const { return coeffs_; }

  // J = the integral of |p'''|^2 (m^2/s^5), without the soft penalty.
  double jerk_cost() const;
  // The minimised objective: jerk_cost() plus, in soft mode, w sum |p(t_i) - waypoints[i]|^2.
  double objective() const;

  // The solution as a Trajectory (see Trajectory's constructor for the two arguments).
  Trajectory trajectory(double initial_theta, double wheelbase_m) const;

  // Exact gradient of the objective through the same LU factors (one adjoint solve).
  // Not available for departures (depart_heading set): returns an empty gradient (asserted).
  MinJerkGradient objective_gradient() const;

  // Chain rule for any F(c, T) of the coefficients and durations (for soft constraints and
  // learning, as in MINCO): given dF/dc per piece (physical coefficients, Coeffs layout) and
  // the explicit dF/dT_i at fixed c, returns the total dF/d(inputs) with c = c(inputs).
  // Not available for departures, as objective_gradient().
  MinJerkGradient propagate(const std::vector<Coeffs>& grad_coeffs,
                            const std::vector<double>& grad_durations) const;

 private:
  // What the matrix of a problem depends on; the right-hand side holds everything else.
  bool same_matrix(const MinJerkProblem& problem) const;

  MinJerkProblem problem_;
  bool solved_ = false;
  bool factors_valid_ = false;  // lu_ (and lu_lateral_ for a departure) factor problem_'s matrix
  // 3 sub- and 3 super-diagonals: each equation touches at most its own piece and the next.
  // Both coordinates share it, or, for a departure, it holds the longitudinal one.
  BandedLU<3, 3> lu_;
  BandedLU<4, 3> lu_lateral_;      // a departure's lateral coordinate
  std::vector<double> rhs_;        // 6M x 2 row-major: right-hand sides, then the solution
  std::vector<double> row_scale_;  // 6M: physical multiplier = normalised multiplier * row_scale
  std::vector<Coeffs> coeffs_;     // M physical coefficient blocks
  mutable std::vector<double> adjoint_;  // 6M x 2 scratch of the adjoint solve
};

}  // namespace bevsim::planner
