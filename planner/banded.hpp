// Banded LU with partial pivoting, the O(n) solver behind the min-jerk planner.
//
// An n x n matrix with `Lower` sub-diagonals and `Upper` super-diagonals (compile-time, so the
// inner loops unroll) is stored row by row in a std::vector: the object copies and moves
// safely (no raw new[] as in GCOPTER's BandedSystem). Factorisation is Gaussian elimination
// with row pivoting restricted to the band (LAPACK dgbtf2's scheme): U gets Lower + Upper
// super-diagonals, L is kept as `Lower` multipliers per step. Cost: O(n Lower (Lower + Upper))
// to factor and O(n (2 Lower + Upper)) per right-hand-side column to solve, with A or A^T.
//
// Speed: the steps whose band lies wholly inside the matrix (all but the last Lower + Upper)
// run loops of compile-time length with no bounds tests; only the tail checks them. The raw
// solves take a row-major n x Cols array, Cols a compile-time count, and allocate nothing;
// the Eigen overloads are for tests and callers that hold an Eigen matrix.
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
    band_.resize(static_cast<size_t>(n) * kWidth);
    std::fill(band_.begin(), band_.end(), 0.0);
    multipliers_.resize(static_cast<size_t>(n) * Lower);
    pivots_.resize(static_cast<size_t>(n));
    inv_diagonal_.resize(static_cast<size_t>(n));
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
    // Steps whose rows k .. k+Lower and columns k .. k+kReach all exist take the unchecked path.
    const int full = std::max(0, n_ - kReach - Lower);
    int k = 0;
    for (; k < full; ++k) {
      if (!eliminate<true>(k)) return false;
    }
    for (; k < n_; ++k) {
      if (!eliminate<false>(k)) return false;
    }
    factorized_ = true;
    return true;
  }

  // Solves A X = B in place; `b` is n x Cols, row-major (b[i * Cols + c]).
  template <int Cols>
  void solve(double* b) const {
    assert(factorized_);
    const int full = std::max(0, n_ - kReach - Lower);
    // Forward: the row swaps and L^-1, in the order they were made.
    for (int k = 0; k < n_; ++k) {
      double* bk = b + k * Cols;
      if (pivots_[k] != k) {
        double* bp = b + pivots_[k] * Cols;
        for (int c = 0; c < Cols; ++c) std::swap(bk[c], bp[c]);
      }
      const double* l = multipliers_.data() + k * Lower;
      if (k < full) {
#pragma GCC unroll 8
        for (int di = 1; di <= Lower; ++di) {
          double* bi = bk + di * Cols;
          for (int c = 0; c < Cols; ++c) bi[c] -= l[di - 1] * bk[c];
        }
      } else {
        const int rows = std::min(Lower, n_ - 1 - k);
        for (int di = 1; di <= rows; ++di) {
          double* bi = bk + di * Cols;
          for (int c = 0; c < Cols; ++c) bi[c] -= l[di - 1] * bk[c];
        }
      }
    }
    // Backward: U X = Y. The row sums run as a tree with the freshest unknown (k + 1) last, so
    // that each row waits on the previous one for one multiply-subtract only, not for a chain of
    // kReach of them.
    for (int k = n_ - 1; k >= 0; --k) {
      const double* pk = diagonal(k);
      double* bk = b + k * Cols;
      const double inv = inv_diagonal_[k];
      if (k < full) {
        for (int c = 0; c < Cols; ++c) {
          const double* x = bk + c;
          double far = 0.0;
#pragma GCC unroll 16
          for (int dj = 2; dj <= kReach; ++dj) far += pk[dj] * x[dj * Cols];
          if (kReach >= 1) {
            bk[c] = ((bk[c] - far) - pk[1] * x[Cols]) * inv;
          } else {
            bk[c] = (bk[c] - far) * inv;
          }
        }
      } else {
        const int reach = std::min(kReach, n_ - 1 - k);
        for (int c = 0; c < Cols; ++c) {
          const double* x = bk + c;
          double far = 0.0;
          for (int dj = 2; dj <= reach; ++dj) far += pk[dj] * x[dj * Cols];
          const double near = reach >= 1 ? pk[1] * x[Cols] : 0.0;
          bk[c] = ((bk[c] - far) - near) * inv;
        }
      }
    }
  }

  // Solves A^T X = B in place with the same factors (the adjoint solve of the gradients);
  // `b` as in solve().
  template <int Cols>
  void solve_transposed(double* b) const {
    assert(factorized_);
    constexpr int kRowStep = kWidth - 1;
    // A = M_0^-1 ... M_{n-1}^-1 U with M_k = L_k^-1 P_k, so A^T X = B is U^T Z = B followed
    // by X = M_0^T ... M_{n-1}^T Z: the forward steps undone in reverse order.
    for (int k = 0; k < n_; ++k) {
      const double* pk = diagonal(k);  // (k - dj, k) is pk[-dj * kRowStep]
      double* bk = b + k * Cols;
      const int reach = std::min(kReach, k);
      for (int dj = 1; dj <= reach; ++dj) {
        const double u = pk[-dj * kRowStep];
        const double* bj = bk - dj * Cols;
        for (int c = 0; c < Cols; ++c) bk[c] -= u * bj[c];
      }
      const double inv = inv_diagonal_[k];
      for (int c = 0; c < Cols; ++c) bk[c] *= inv;
    }
    for (int k = n_ - 1; k >= 0; --k) {
      double* bk = b + k * Cols;
      const double* l = multipliers_.data() + k * Lower;
      const int rows = std::min(Lower, n_ - 1 - k);
      for (int di = 1; di <= rows; ++di) {
        const double* bi = bk + di * Cols;
        for (int c = 0; c < Cols; ++c) bk[c] -= l[di - 1] * bi[c];
      }
      if (pivots_[k] != k) {
        double* bp = b + pivots_[k] * Cols;
        for (int c = 0; c < Cols; ++c) std::swap(bk[c], bp[c]);
      }
    }
  }

  // Eigen versions of the two solves, for any n-row matrix `b` (copied through a row-major
  // buffer, so they allocate; the raw versions above do not).
  template <typename Derived>
  void solve(Eigen::MatrixBase<Derived>& b) const {
    solve_eigen<false>(b);
  }
  template <typename Derived>
  void solve_transposed(Eigen::MatrixBase<Derived>& b) const {
    solve_eigen<true>(b);
  }

 private:
  // Storage index of (i, j): row-major, row i starting at column i - Lower. Moving one row
  // down and one column right advances by kWidth, so (i + di, j) is di * (kWidth - 1) away.
  static int index(int i, int j) { return i * kWidth + (j - i + Lower); }
  double* diagonal(int k) { return band_.data() + index(k, k); }
  const double* diagonal(int k) const { return band_.data() + index(k, k); }

  // Step k of the elimination: pivot among rows k .. k+Lower, swap, eliminate below.
  // kFull: rows k+1 .. k+Lower and columns up to k+kReach all exist (no bounds tests).
  template <bool kFull>
  bool eliminate(int k) {
    constexpr int kRowStep = kWidth - 1;
    double* pk = diagonal(k);  // (k + di, k + dj) is pk[di * kRowStep + dj]
    const int rows = kFull ? Lower : std::min(Lower, n_ - 1 - k);
    const int reach = kFull ? kReach : std::min(kReach, n_ - 1 - k);
    // Partial pivoting within the band keeps the elimination stable whatever the row order
    // of the caller's equations (the free-acceleration rows have a zero on the diagonal).
    int p = 0;
    double best = std::abs(pk[0]);
#pragma GCC unroll 8
    for (int di = 1; di <= rows; ++di) {
      const double v = std::abs(pk[di * kRowStep]);
      if (v > best) {
        best = v;
        p = di;
      }
    }
    pivots_[k] = k + p;
    if (!(best > 0.0) || !std::isfinite(best)) return false;
    if (p != 0) {
      double* pp = pk + p * kRowStep;
#pragma GCC unroll 16
      for (int dj = 0; dj <= reach; ++dj) std::swap(pk[dj], pp[dj]);
    }
    const double inv_pivot = 1.0 / pk[0];
    inv_diagonal_[k] = inv_pivot;
    double* l = multipliers_.data() + k * Lower;
    for (int di = 1; di <= rows; ++di) {
      double* row_i = pk + di * kRowStep;
      const double m = row_i[0] * inv_pivot;
      l[di - 1] = m;
      row_i[0] = 0.0;
      if (m == 0.0) continue;  // the band is sparse: most of the structural entries are zero
#pragma GCC unroll 16
      for (int dj = 1; dj <= reach; ++dj) row_i[dj] -= m * pk[dj];
    }
    for (int di = rows + 1; di <= Lower; ++di) l[di - 1] = 0.0;
    return true;
  }

  template <bool kTransposed, typename Derived>
  void solve_eigen(Eigen::MatrixBase<Derived>& b) const {
    assert(factorized_ && b.rows() == n_);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> buffer = b;
    for (int c = 0; c < buffer.cols(); ++c) {
      Eigen::VectorXd column = buffer.col(c);
      if (kTransposed) {
        solve_transposed<1>(column.data());
      } else {
        solve<1>(column.data());
      }
      buffer.col(c) = column;
    }
    b = buffer;
  }

  int n_ = 0;
  bool factorized_ = false;
  std::vector<double> band_;         // n * kWidth: the band of A, then of U
  std::vector<double> multipliers_;  // n * Lower: step k's multipliers of rows k+1 .. k+Lower
  std::vector<int> pivots_;          // the row swapped with row k at step k
  std::vector<double> inv_diagonal_;  // 1 / U(k, k)
};

}  // namespace bevsim::planner
