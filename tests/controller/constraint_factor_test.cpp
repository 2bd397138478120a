// Gamma's L D L^T by 6 x 6 blocks (ConstraintFactor) against two independent answers: an
// entry-at-a-time elimination written here from the definition (the same L and D to round-off,
// the same pivots dropped), and Eigen's dense solve on the determined part when Gamma is singular.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "control/constraint_factor.hpp"

namespace {

constexpr int kMax = 48;
using Factor = pact::firmware::ConstraintFactor<kMax>;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>;

// A symmetric positive semi-definite matrix of `contacts` 6-row blocks with the coupled model's
// shape: the first `partner` contacts and the last `robot` ones share no row, so their blocks
// are zero (the envelope the factorization skips); `rank` below the full size makes it singular.
Matrix scene_like(int partner, int mutual, int robot, int rank, std::mt19937& rng) {
  const int n = 6 * (partner + mutual + robot);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, rank);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < rank; ++k) {
      // Columns of the partner's DoFs touch its contacts and the mutual ones, the robot's its
      // contacts and the mutual ones: the partner's and the robot's own rows share none.
      const bool partner_column = k < rank / 2;
      const bool robot_row = i >= 6 * (partner + mutual);
      const bool partner_row = i < 6 * partner;
      if ((partner_column && robot_row) || (!partner_column && partner_row)) continue;
      B(i, k) = normal(rng);
    }
  }
  return B * B.transpose();
}

// L D L^T an entry at a time (no pivoting), pivots under floor dropped with their column.
void reference_ldlt(const Eigen::MatrixXd& A, double floor, Eigen::MatrixXd& L,
                    Eigen::VectorXd& d) {
  const int n = static_cast<int>(A.rows());
  L = Eigen::MatrixXd::Identity(n, n);
  d = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    double djj = A(j, j);
    for (int k = 0; k < j; ++k) djj -= L(j, k) * L(j, k) * d(k);
    d(j) = djj > floor ? djj : 0.0;
    for (int i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k) * d(k);
      L(i, j) = d(j) == 0.0 ? 0.0 : s / d(j);
    }
  }
}

TEST(ConstraintFactor, ByBlocksSolvesAsTheEntryAtATimeEliminationDoes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix A = scene_like(2, 2, 4, 60, rng);  // full rank, the seated scene's shape
    const int n = static_cast<int>(A.rows());
    Factor factor;
    factor.compute(A, 1e-10);
    EXPECT_EQ(factor.dropped_pivots(), 0);
    Eigen::MatrixXd L;
    Eigen::VectorXd d;
    reference_ldlt(A, 1e-10 * A.diagonal().maxCoeff(), L, d);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(factor.pivot_inverse(i), 1.0 / d(i), 1e-9 / d(i)) << "trial " << trial;
    }
    Vector x = Vector::Random(n);
    const Vector b = x;
    factor.solve_in_place(x);
    const Eigen::VectorXd reference = L.transpose().triangularView<Eigen::UnitUpper>().solve(
        (L.triangularView<Eigen::UnitLower>().solve(Eigen::VectorXd(b))).cwiseQuotient(d));
    EXPECT_LT((x - reference).norm(), 1e-9 * reference.norm()) << "trial " << trial;
    EXPECT_LT((A * x - b).norm(), 1e-9 * b.norm()) << "trial " << trial;
  }
}

// Singular (rank 30 of 48), as Gamma is with the robot on both thighs: the pivots the
// elimination drops are dropped, and for a right-hand side in Gamma's range the solve is a
// solution (A x = b), as the pseudo-inverse's is.
TEST(ConstraintFactor, SingularItDropsTheVanishingPivotsAndStillSolves) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix A = scene_like(2, 2, 4, 30, rng);
    const int n = static_cast<int>(A.rows());
    Factor factor;
    factor.compute(A, 1e-10);
    Eigen::MatrixXd L;
    Eigen::VectorXd d;
    reference_ldlt(A, 1e-10 * A.diagonal().maxCoeff(), L, d);
    int reference_dropped = 0;
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(factor.pivot_inverse(i) == 0.0, d(i) == 0.0) << "trial " << trial << " row " << i;
      reference_dropped += d(i) == 0.0 ? 1 : 0;
    }
    EXPECT_EQ(factor.dropped_pivots(), reference_dropped);
    EXPECT_EQ(reference_dropped, n - 30) << "trial " << trial;
    const Vector b = A * Vector::Random(n);
    Vector x = b;
    factor.solve_in_place(x);
    EXPECT_LT((A * x - b).norm(), 1e-8 * b.norm()) << "trial " << trial;
  }
}

// The half solves: W = L^-1 Y from the first row of Y that is not zero, then Y^T A^-1 v =
// W^T (D^+ L^-1 v), and the backward half from that row gives A^-1 Y there; L^-T after
// D^+ L^-1 is the whole solve.
TEST(ConstraintFactor, TheHalfSolvesFromARowGiveTheFullSolvesThere) {
  std::mt19937 rng(5);
  const Matrix A = scene_like(2, 2, 4, 60, rng);
  const int n = static_cast<int>(A.rows());
  Factor factor;
  factor.compute(A, 1e-10);
  constexpr int kFrom = 12;  // the partner's two contacts: zero in the robot's task rows
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor, kMax, 6> Y =
      Eigen::MatrixXd::Random(n, 6);
  Y.topRows(kFrom).setZero();
  const Vector v = Vector::Random(n);
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMax, 6> full = Y;
  factor.solve_in_place(full);  // A^-1 Y
  const Eigen::Matrix<double, 6, 1> product = full.transpose() * v;
  Vector z = v;
  factor.scaled_forward_in_place(z);
  factor.forward_in_place(Y, kFrom);
  const Eigen::Matrix<double, 6, 1> halves = Y.transpose() * z;
  EXPECT_LT((halves - product).norm(), 1e-10 * product.norm());
  Vector solved = v;
  factor.solve_in_place(solved);
  factor.transpose_solve_in_place(z);  // the second half after the first
  EXPECT_LT((z - solved).norm(), 1e-12 * solved.norm());
  factor.backward_in_place(Y, kFrom);
  EXPECT_LT((Y.bottomRows(n - kFrom) - full.bottomRows(n - kFrom)).norm(), 1e-10 * full.norm());
}

}  // namespace
