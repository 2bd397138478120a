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
#include <cassert>
#include <cmath>

namespace pact::firmware {

template <int kMax>
class ConstraintFactor {
 public:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMax, kMax>;

  // Factorizes A; pivots below relative_floor times A's largest diagonal entry are dropped.
  // A's rows come in contacts of kBlock (every contact is 6-D), and the factorization goes by
  // those blocks, up-looking: block row i is L_ij D_j = (A_ij - sum_k W_ik L_jk^T) L_jj^-T for
  // j < i, with W_ik = L_ik D_k kept for the row, then its diagonal block A_ii - sum_k W_ik L_ik^T
  // is factorized entry by entry. The same L and D as eliminating an entry at a time, in
  // fixed-size 6 x 6 products that the compiler unrolls instead of a store per entry updated.
  // The fill of an unpivoted factorization stays inside the envelope of A (each row from its
  // first non-zero on), so the blocks before a block row's first non-zero are skipped whole.
  // A is taken as the matrix type it is, not as an Eigen::Ref<const>: such a Ref holds room
  // for a copy of a fixed-capacity matrix (18 KB here), which stayed on the tick's stack.
  void compute(const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax>& A,
               double relative_floor) noexcept {
    begin(static_cast<int>(A.rows()));
    L_ = A.transpose();  // A is symmetric: this is A, copied in memory order
    compute(relative_floor);
  }

  // The same for A written in place, its lower triangle only (the factorization reads nothing
  // above it): begin(n), then every block (bi, bj) with bi >= bj through lower_block, all of
  // each diagonal block's lower triangle included, zeros too, then compute(relative_floor).
  // A caller that makes A by blocks saves the copy and the upper triangle's writes.
  void begin(int n) noexcept {
    assert(n % kBlock == 0 && "rows come in contacts of six");
    n_ = n;
    L_.resize(n, n);
  }
  auto lower_block(int bi, int bj) noexcept {
    assert(bi >= bj);
    return block(bi, bj);
  }
  void compute(double relative_floor) noexcept {
    dropped_ = 0;
    double max_diag = 0.0;
    for (int i = 0; i < n_; ++i) max_diag = std::max(max_diag, L_(i, i));
    const double floor = relative_floor * max_diag;
    for (int i = 0; i < n_; ++i) {
      int first = 0;
      while (first < i && L_(i, first) == 0.0) ++first;
      start_[i] = first;
    }
    const int blocks = n_ / kBlock;
    Block W[kMax / kBlock];  // W_ik = L_ik D_k of the block row being made
    for (int bi = 0; bi < blocks; ++bi) {
      int first = bi;  // the row's first block with a non-zero
      for (int r = 0; r < kBlock; ++r) first = std::min(first, start_[kBlock * bi + r] / kBlock);
      for (int bj = first; bj < bi; ++bj) {
        Block S = block(bi, bj);
        for (int bk = std::max(first, block_start_[bj]); bk < bj; ++bk) {
          const Block Ljk = block(bj, bk);  // fixed strides for the product's kernel
          S.noalias() -= W[bk] * Ljk.transpose();
        }
        // W_ij = S L_jj^-T, then L_ij = W_ij D_j^+: a dropped pivot's column of L is zero,
        // so W's column there never enters a product (each multiplies a column of L).
        W[bj].noalias() = S * inverse_transpose_[bj];
        block(bi, bj) =
            W[bj] *
            Eigen::Map<const Eigen::Matrix<double, kBlock, 1>>(D_inv_ + kBlock * bj).asDiagonal();
      }
      Block S = block(bi, bi);
      for (int bk = first; bk < bi; ++bk) {
        const Block Lik = block(bi, bk);
        S.noalias() -= W[bk] * Lik.transpose();
      }
      factorize_diagonal_block(bi, S, floor);
      block(bi, bi) = S;
      // (L_ii^-1)^T for the block rows below; the inverse of a unit lower triangle is one.
      Block inverse = Block::Identity();
      for (int c = 0; c < kBlock; ++c) {
        for (int r = c + 1; r < kBlock; ++r) inverse.row(r) -= S(r, c) * inverse.row(c);
      }
      inverse_transpose_[bi] = inverse.transpose();
      block_start_[bi] = first;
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
      auto v = x.col(c);
      scaled_forward_in_place(v);
      transpose_solve_in_place(v);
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
  template <typename Derived>
  void forward_in_place(Eigen::MatrixBase<Derived>& x, int zero_above = 0) const noexcept {
    if constexpr (Derived::ColsAtCompileTime == 1) {
      for (int i = zero_above; i < n_; ++i) {
        const int k0 = std::max(start_[i], zero_above);
        x(i) -= dot(i, k0, x);
      }
      return;
    }
    // Row i is x(i) less a sum over the rows above: summed in two chains, so that the adds
    // of one do not wait on the other's (the sum is latency-bound at six columns).
    using Row = Eigen::Matrix<double, 1, Derived::ColsAtCompileTime, Eigen::RowMajor, 1,
                              Derived::MaxColsAtCompileTime>;
    const double* a = L_.data();
    const int stride = static_cast<int>(L_.outerStride());
    for (int i = zero_above; i < n_; ++i) {
      const double* row = a + i * stride;
      Row even = x.row(i);
      Row odd = Row::Zero(x.cols());
      int k = std::max(start_[i], zero_above);
      for (; k + 1 < i; k += 2) {
        even.noalias() -= row[k] * x.row(k);
        odd.noalias() -= row[k + 1] * x.row(k + 1);
      }
      if (k < i) even.noalias() -= row[k] * x.row(k);
      x.row(i) = even + odd;
    }
  }
  template <typename Derived>
  void backward_in_place(Eigen::MatrixBase<Derived>& x, int first = 0) const noexcept {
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
  // v <- D^+ L^-1 v, the first half of a solve with the pivots applied: for a product
  // Y^T A^-1 v = (L^-1 Y)^T (D^+ L^-1 v).
  template <typename Derived>
  void scaled_forward_in_place(Eigen::MatrixBase<Derived>& v) const noexcept {
    for (int i = 0; i < n_; ++i) v(i) -= dot(i, start_[i], v);
    for (int i = 0; i < n_; ++i) v(i) *= D_inv_[i];
  }

  // v <- L^-T v, the second half of a solve after scaled_forward_in_place.
  template <typename Derived>
  void transpose_solve_in_place(Eigen::MatrixBase<Derived>& v) const noexcept {
    for (int k = n_ - 1; k > 0; --k) {  // a column of L^T at a time: row k of L, contiguous
      const int i0 = start_[k];
      v.segment(i0, k - i0) -= v(k) * L_.row(k).segment(i0, k - i0).transpose();
    }
  }

  // D^+ (zero where a pivot was dropped).
  double pivot_inverse(int i) const noexcept { return D_inv_[i]; }

  int dropped_pivots() const noexcept { return dropped_; }
  int rows() const noexcept { return n_; }

 private:
  static constexpr int kBlock = 6;
  static_assert(kMax % kBlock == 0, "rows come in contacts of six");
  using Block = Eigen::Matrix<double, kBlock, kBlock, Eigen::RowMajor>;

  // L(i, k0..i-1) v(k0..i-1): a row of L is contiguous, so the dot runs in vector registers.
  template <typename Derived>
  double dot(int i, int k0, const Eigen::MatrixBase<Derived>& v) const noexcept {
    return L_.row(i).segment(k0, i - k0).dot(v.segment(k0, i - k0).transpose());
  }

  auto block(int bi, int bj) noexcept {
    return L_.template block<kBlock, kBlock>(kBlock * bi, kBlock * bj);
  }

  // L D L^T of a diagonal block S (its lower triangle, with the earlier blocks' updates),
  // an entry at a time: L into S's strict lower triangle, the pivots' inverses into D_inv_.
  // A pivot under the floor is dropped: its inverse and its column of L are zero.
  void factorize_diagonal_block(int bi, Block& S, double floor) noexcept {
    for (int k = 0; k < kBlock; ++k) {
      const double d = S(k, k);
      const bool keep = d > floor;
      D_inv_[kBlock * bi + k] = keep ? 1.0 / d : 0.0;
      if (!keep) ++dropped_;
      const Eigen::Matrix<double, kBlock, 1> column = S.col(k);  // before it becomes L's
      for (int i = k + 1; i < kBlock; ++i) {
        const double l = column(i) * D_inv_[kBlock * bi + k];
        S(i, k) = l;
        if (l == 0.0) continue;
        for (int j = k + 1; j <= i; ++j) S(i, j) -= l * column(j);
      }
    }
  }

  Matrix L_;
  int start_[kMax] = {};                    // first non-zero column of each row of A
  int block_start_[kMax / kBlock] = {};     // first block with a non-zero in each block row
  Block inverse_transpose_[kMax / kBlock];  // (L_ii^-1)^T of each diagonal block
  double D_inv_[kMax] = {};
  int n_ = 0;
  int dropped_ = 0;
};

}  // namespace pact::firmware
