// L D L^T of Gamma = Q M^-1 Q^T (symmetric positive semi-definite, at most kMax rows), without
// pivoting, that skips the zeros of Gamma's block structure and drops vanishing pivots.
//
// Contacts of different agents do not interact: with the partner's environment contacts, the
// mutual ones and the robot's environment contacts in that order, Gamma is block tridiagonal
// and this factorization makes no fill outside the band, where a pivoted dense one would pay
// for all of it. For a positive semi-definite matrix a pivot below the floor comes with a
// vanishing column, so dropping it (its component of the solution set to zero) gives a
// solution of the consistent system: the truncated pseudo-solve the rank loss calls for.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace pact::firmware {

template <int kMax>
class ConstraintFactor {
 public:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMax, kMax>;

  // Factorizes A; pivots below relative_floor times A's largest diagonal entry are dropped.
  // Right-looking: eliminating pivot k updates each later row i with a contiguous stretch
  // L(i, k+1..i) -= l_ik * L(k+1..i, k), which vectorizes. The fill of an unpivoted
  // factorization stays inside the envelope of A (each row from its first non-zero on), so rows
  // that start after k are skipped whole.
  void compute(const Eigen::Ref<
                   const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>>& A,
               double relative_floor) noexcept {
    n_ = static_cast<int>(A.rows());
    L_ = A.transpose();  // A is symmetric: this is A, copied in memory order
    dropped_ = 0;
    double max_diag = 0.0;
    for (int i = 0; i < n_; ++i) max_diag = std::max(max_diag, A(i, i));
    const double floor = relative_floor * max_diag;
    for (int i = 0; i < n_; ++i) {
      int first = 0;
      while (first < i && L_(i, first) == 0.0) ++first;
      start_[i] = first;
    }
    // Plain loops over raw rows: at these sizes Eigen's per-expression overhead for dynamic
    // segments costs more than the arithmetic.
    double column[kMax];
    double* a = L_.data();
    const int stride = static_cast<int>(L_.outerStride());
    for (int k = 0; k < n_; ++k) {
      const double d = a[k * stride + k];
      const bool keep = d > floor;
      D_inv_[k] = keep ? 1.0 / d : 0.0;  // dropped: this row's component of solutions is zero
      if (!keep) ++dropped_;
      for (int i = k + 1; i < n_; ++i) column[i] = start_[i] <= k ? a[i * stride + k] : 0.0;
      for (int i = k + 1; i < n_; ++i) {
        if (start_[i] > k) continue;
        double* row = a + i * stride;
        const double l = keep ? column[i] * D_inv_[k] : 0.0;
        row[k] = l;
        if (l == 0.0) continue;
        for (int j = k + 1; j <= i; ++j) row[j] -= l * column[j];
      }
    }
  }

  // x <- A^-1 x (the truncated pseudo-solve if pivots were dropped), for every column of x.
  // Several columns are solved together, row by row, so the arithmetic runs across them.
  template <typename Derived>
  void solve_in_place(Eigen::MatrixBase<Derived>& x) const noexcept {
    constexpr int kCols = Derived::ColsAtCompileTime;
    if constexpr (kCols != Eigen::Dynamic && kCols > 1 && kCols <= 8) {
      solve_columns<kCols>(x);
      return;
    }
    for (int c = 0; c < x.cols(); ++c) {
      double* v = &x.coeffRef(0, c);  // a column of a column-major x is contiguous
      const double* a = L_.data();
      const int stride = static_cast<int>(L_.outerStride());
      for (int i = 0; i < n_; ++i) {  // L y = x
        const double* row = a + i * stride;
        double sum = v[i];
        for (int k = start_[i]; k < i; ++k) sum -= row[k] * v[k];
        v[i] = sum;
      }
      for (int i = 0; i < n_; ++i) v[i] *= D_inv_[i];
      for (int k = n_ - 1; k > 0; --k) {  // L^T z = y, a column of L^T at a time
        const double* row = a + k * stride;
        const double vk = v[k];
        for (int i = start_[k]; i < k; ++i) v[i] -= row[i] * vk;
      }
    }
  }

  template <int C, typename Derived>
  void solve_columns(Eigen::MatrixBase<Derived>& x) const noexcept {
    double y[kMax][C];
    for (int i = 0; i < n_; ++i) {
      for (int c = 0; c < C; ++c) y[i][c] = x(i, c);
    }
    const double* a = L_.data();
    const int stride = static_cast<int>(L_.outerStride());
    for (int i = 0; i < n_; ++i) {  // L y = x
      const double* row = a + i * stride;
      for (int k = start_[i]; k < i; ++k) {
        const double l = row[k];
        for (int c = 0; c < C; ++c) y[i][c] -= l * y[k][c];
      }
    }
    for (int i = 0; i < n_; ++i) {
      for (int c = 0; c < C; ++c) y[i][c] *= D_inv_[i];
    }
    for (int k = n_ - 1; k > 0; --k) {  // L^T z = y
      const double* row = a + k * stride;
      for (int i = start_[k]; i < k; ++i) {
        const double l = row[i];
        for (int c = 0; c < C; ++c) y[i][c] -= l * y[k][c];
      }
    }
    for (int i = 0; i < n_; ++i) {
      for (int c = 0; c < C; ++c) x(i, c) = y[i][c];
    }
  }

  // The solve's two halves, for a product Y^T A^-1 Y that needs only W = L^-1 Y: A^-1 =
  // L^-T D^+ L^-1, so Y^T A^-1 Y = W^T D^+ W, symmetric, with half the substitutions. x is
  // row-major with a fixed column count, so that each row operation runs across the columns.
  // forward_in_place: x <- L^-1 x, for x whose rows above `zero_above` are zero (they stay
  // so). backward_in_place: x <- L^-T D^+ x on the rows from `first` on, which need no other
  // rows (L^T is upper triangular); the rows above are left.
  template <int C>
  void forward_in_place(Eigen::Matrix<double, Eigen::Dynamic, C, Eigen::RowMajor, kMax, C>& x,
                        int zero_above = 0) const noexcept {
    const double* a = L_.data();
    const int stride = static_cast<int>(L_.outerStride());
    for (int i = zero_above; i < n_; ++i) {
      const double* row = a + i * stride;
      for (int k = std::max(start_[i], zero_above); k < i; ++k) {
        if (row[k] != 0.0) x.row(i).noalias() -= row[k] * x.row(k);
      }
    }
  }
  template <int C>
  void backward_in_place(Eigen::Matrix<double, Eigen::Dynamic, C, Eigen::RowMajor, kMax, C>& x,
                         int first = 0) const noexcept {
    for (int i = first; i < n_; ++i) x.row(i) *= D_inv_[i];
    const double* a = L_.data();
    const int stride = static_cast<int>(L_.outerStride());
    for (int k = n_ - 1; k > first; --k) {
      const double* row = a + k * stride;
      for (int i = std::max(start_[k], first); i < k; ++i) {
        if (row[i] != 0.0) x.row(i).noalias() -= row[i] * x.row(k);
      }
    }
  }
  // D^+ (zero where a pivot was dropped).
  double pivot_inverse(int i) const noexcept { return D_inv_[i]; }

  int dropped_pivots() const noexcept { return dropped_; }
  int rows() const noexcept { return n_; }

 private:
  Matrix L_;
  int start_[kMax] = {};  // first non-zero column of each row of A
  double D_inv_[kMax] = {};
  int n_ = 0;
  int dropped_ = 0;
};

}  // namespace pact::firmware
