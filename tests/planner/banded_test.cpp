// BandedLU against Eigen's dense LU on random banded matrices, including ones that need
// pivoting (zeros on the diagonal), with A and with A^T.
#include "planner/banded.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <random>

namespace bevsim::planner {
namespace {

// Fills `lu` and returns the same matrix densely. The diagonal is strong (random triangular
// matrices are exponentially ill-conditioned) except that every third entry is zero, so the
// factorisation only succeeds if it pivots.
template <int lower, int upper>
Eigen::MatrixXd random_banded(int n, std::mt19937& rng, BandedLU<lower, upper>* lu) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  lu->reset(n);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - lower); j <= std::min(n - 1, i + upper); ++j) {
      const bool zero_pivot = i == j && i % 3 == 0 && lower > 0 && i + 1 < n;
      const double v = zero_pivot ? 0.0 : (i == j ? 2.0 : 0.0) + u(rng);
      (*lu)(i, j) = v;
      dense(i, j) = v;
    }
  }
  return dense;
}

template <int lower, int upper>
void expect_solves_like_dense_lu(std::mt19937& rng) {
  for (int n : {1, 2, 5, 12, 40, 101}) {
    BandedLU<lower, upper> lu;
    const Eigen::MatrixXd dense = random_banded(n, rng, &lu);
    ASSERT_TRUE(lu.factorize());
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 3);
    Eigen::MatrixXd x = b;
    lu.solve(x);
    Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> xt = b.leftCols(2);
    lu.solve_transposed(xt);
    const Eigen::MatrixXd x_ref = dense.fullPivLu().solve(b);
    const Eigen::MatrixXd xt_ref = dense.transpose().fullPivLu().solve(b.leftCols(2));
    EXPECT_LT((x - x_ref).norm(), 1e-9 * (1.0 + x_ref.norm())) << "n=" << n << " bands " << lower << "," << upper;
    EXPECT_LT((xt - xt_ref).norm(), 1e-9 * (1.0 + xt_ref.norm())) << "n=" << n;
    // Backward stability: the residual is small relative to |A| |x|.
    EXPECT_LT((dense * x - b).norm(), 1e-13 * dense.norm() * x.norm());
    EXPECT_LT((dense.transpose() * xt - b.leftCols(2)).norm(), 1e-13 * dense.norm() * xt.norm());
  }
}

TEST(BandedLU, SolvesLikeDenseLuWithPivoting) {
  std::mt19937 rng(7);
  expect_solves_like_dense_lu<1, 1>(rng);
  expect_solves_like_dense_lu<2, 3>(rng);
  expect_solves_like_dense_lu<3, 3>(rng);
  expect_solves_like_dense_lu<4, 1>(rng);
  expect_solves_like_dense_lu<0, 2>(rng);
  expect_solves_like_dense_lu<4, 3>(rng);  // the lateral system of a departure
}

TEST(BandedLU, ReportsSingularAndNonFiniteMatrices) {
  BandedLU<1, 1> lu;
  lu.reset(4);
  EXPECT_FALSE(lu.factorize());  // all zero
  lu.reset(3);
  lu(0, 0) = 1.0;
  lu(1, 1) = std::numeric_limits<double>::quiet_NaN();
  lu(2, 2) = 1.0;
  EXPECT_FALSE(lu.factorize());
}

TEST(BandedLU, CopiesAreIndependent) {
  std::mt19937 rng(3);
  auto original = std::make_unique<BandedLU<3, 3>>();
  const Eigen::MatrixXd dense = random_banded(30, rng, original.get());
  ASSERT_TRUE(original->factorize());
  const BandedLU<3, 3> copy = *original;
  original.reset();  // the copy must own its storage
  Eigen::VectorXd x = Eigen::VectorXd::Ones(30);
  copy.solve(x);
  EXPECT_LT((dense * x - Eigen::VectorXd::Ones(30)).norm(), 1e-10);
}

}  // namespace
}  // namespace bevsim::planner
