// Banded LU with partial pivoting, the O(n) solver behind the min-jerk planner.
//
// An n x n matrix with `Lower` sub-diagonals and `Upper` super-diagonals (compile-time, so the
// inner loops unroll) is stored row by row in a std::vector: the object copies and moves
// safely (no raw new[] as in GCOPTER's BandedSystem). Factorisation is Gaussian elimination
// with row pivoting restricted to the band (LAPACK dgbtf2's scheme): U gets Lower + Upper
// super-diagonals, L is kept as `Lower` multipliers per step. Cost: O(n Lower (Lower + Upper))
// to factor and O(n (2 Lower + Upper)) per right-hand-side column to solve, with A or A^T.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>
#include <vector>

namespace bevsim::planner {

template <int Lower, int Upper>
class BandedLU {
  static_assert(Lower >= 0 && Upper >= 0, "bandwidths must be >= 0");

 public:
  // Row i stores columns i - Lower .. i + Lower + Upper: the extra Lower columns are the
  // fill-in that row swaps bring into U.
  static constexpr int kReach = Lower + Upper;  // U's upper bandwidth
  static constexpr int kWidth = 2 * Lower + Upper + 1;

  BandedLU() = default;

  // Makes this an n x n zero matrix. Keeps the allocated storage when it is large enough, so
  // a reused object does not allocate in a loop.
  void reset(int n) {
    assert(n >= 0);
    n_ = n;
    factorized_ = false;
    band_.assign(static_cast<size_t>(n) * kWidth, 0.0);
    multipliers_.assign(static_cast<size_t>(n) * Lower, 0.0);
    pivots_.assign(static_cast<size_t>(n), 0);
  }

  int size() const { return n_; }

  // Entry (i, j) before factorize(); requires i - Lower <= j <= i + Upper (asserted).
  double& operator()(int i, int j) {
    assert(!factorized_);
    assert(i >= 0 && i < n_ && j >= 0 && j < n_ && j >= i - Lower && j <= i + Upper);
    return band_[index(i, j)];
  }

  // Factorises in place. Returns false when a pivot is zero or not finite (a singular or
  // non-finite matrix); solve() and solve_transposed() must not be called then.
  bool factorize() {
    constexpr int kRowStep = kWidth - 1;
    for (int k = 0; k < n_; ++k) {
      double* pk = diagonal(k);  // (k + di, k + dj) is pk[di * kRowStep + dj]
      // Partial pivoting within the band keeps the elimination stable whatever the row order
      // of the caller's equations (the free-acceleration rows have a zero on the diagonal).
      int p = 0;
      double best = std::abs(pk[0]);
      for (int di = 1; di <= Lower; ++di) {
        if (k + di >= n_) break;
        const double v = std::abs(pk[di * kRowStep]);
        if (v > best) {
          best = v;
          p = di;
        }
      }
      pivots_[k] = k + p;
      if (!(best > 0.0) || !std::isfinite(best)) return false;
      if (p != 0) {
        for (int dj = 0; dj <= kReach; ++dj) {
          if (k + dj >= n_) break;
          std::swap(pk[dj], pk[p * kRowStep + dj]);
        }
      }
      const double inv_pivot = 1.0 / pk[0];
      for (int di = 1; di <= Lower; ++di) {
        if (k + di >= n_) break;
        double* row_i = pk + di * kRowStep;
        const double l = row_i[0] * inv_pivot;
        multipliers_[k * Lower + di - 1] = l;
        row_i[0] = 0.0;
        for (int dj = 1; dj <= kReach; ++dj) {
          if (k + dj >= n_) break;
          row_i[dj] -= l * pk[dj];
        }
      }
    }
    factorized_ = true;
    return true;
  }

  // Solves A X = B in place for every column of `b` (n rows; row-major storage is fastest).
  template <typename Derived>
  void solve(Eigen::MatrixBase<Derived>& b) const {
    assert(factorized_ && b.rows() == n_);
    // Forward: the row swaps and L^-1, in the order they were made.
    for (int k = 0; k < n_; ++k) {
      if (pivots_[k] != k) b.row(k).swap(b.row(pivots_[k]));
      for (int di = 1; di <= Lower; ++di) {
        if (k + di >= n_) break;
        b.row(k + di) -= multipliers_[k * Lower + di - 1] * b.row(k);
      }
    }
    // Backward: U X = Y.
    for (int k = n_ - 1; k >= 0; --k) {
      const double* pk = diagonal(k);
      typename Derived::RowXpr row = b.row(k);
      for (int dj = 1; dj <= kReach; ++dj) {
        if (k + dj >= n_) break;
        row -= pk[dj] * b.row(k + dj);
      }
      row /= pk[0];
    }
  }

  // Solves A^T X = B in place, with the same factors (the adjoint solve of the gradients).
  template <typename Derived>
  void solve_transposed(Eigen::MatrixBase<Derived>& b) const {
    assert(factorized_ && b.rows() == n_);
    constexpr int kRowStep = kWidth - 1;
    // A = M_0^-1 ... M_{n-1}^-1 U with M_k = L_k^-1 P_k, so A^T X = B is U^T Z = B followed
    // by X = M_0^T ... M_{n-1}^T Z: the forward steps undone in reverse order.
    for (int k = 0; k < n_; ++k) {
      const double* pk = diagonal(k);  // (k - dj, k) is pk[-dj * kRowStep]
      typename Derived::RowXpr row = b.row(k);
      for (int dj = 1; dj <= kReach; ++dj) {
        if (k - dj < 0) break;
        row -= pk[-dj * kRowStep] * b.row(k - dj);
      }
      row /= pk[0];
    }
    for (int k = n_ - 1; k >= 0; --k) {
      for (int di = 1; di <= Lower; ++di) {
        if (k + di >= n_) break;
        b.row(k) -= multipliers_[k * Lower + di - 1] * b.row(k + di);
      }
      if (pivots_[k] != k) b.row(k).swap(b.row(pivots_[k]));
    }
  }

 private:
  // Storage index of (i, j): row-major, row i starting at column i - Lower. Moving one row
  // down and one column right advances by kWidth, so (i + di, j) is di * (kWidth - 1) away.
  static int index(int i, int j) { return i * kWidth + (j - i + Lower); }
  double* diagonal(int k) { return band_.data() + index(k, k); }
  const double* diagonal(int k) const { return band_.data() + index(k, k); }

  int n_ = 0;
  bool factorized_ = false;
  std::vector<double> band_;         // n * kWidth: the band of A, then of U
  std::vector<double> multipliers_;  // n * Lower: step k's multipliers of rows k+1 .. k+Lower
  std::vector<int> pivots_;          // the row swapped with row k at step k
};

}  // namespace bevsim::planner
