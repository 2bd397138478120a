// M^-1 of a floating-base tree, from the L^T D L factor its generated factorize_mass_matrix
// leaves in the data, by its blocks: base (b, 6 DoFs) and joints (j).
//
// The factor eliminates the joints first, leaves to root, then the base. So its joint block is
// the factor of M_jj alone, its base block the factor of the Schur complement
// S = M_bb - M_bj M_jj^-1 M_jb (the composite inertia with the joints free), and
//   M^-1 = [ S^-1   B^T               ]     B = -M_jj^-1 M_jb S^-1,
//          [ B      M_jj^-1 + B S B^T ]
// because B S B^T = M_jj^-1 M_jb S^-1 M_bj M_jj^-1. The first six columns are one six-column
// solve. M_jj^-1 = sum_k (1/D_k) z_k z_k^T, z_k = L_jj^-1 e_k, and z_k is nonzero only on
// joint k's subtree, which is joints k..end_k - 1 when they are numbered depth first: on a
// humanoid a leg's joint reaches its own leg only, so that sum is a few hundred products, and
// B S B^T is six rank-one updates. Against the five six-column solves on the identity (4.1 us)
// this takes 1.4 us off the standing tick (docs/benchmarks.md).
//
// Models whose joints are not numbered depth first (each joint's subtree contiguous after it)
// take the five solves instead.
#pragma once

#include <Eigen/Core>
#include <array>

namespace pact::firmware {

template <typename Model>
class MassMatrixInverse {
 public:
  static constexpr int kNj = Model::kNumJoints;
  static constexpr int kNv = Model::kNumDofs;
  using Matrix = Eigen::Matrix<double, kNv, kNv>;

  // M^-1 from the factor in d (after Model::factorize_mass_matrix).
  static void compute(const typename Model::Data& d, Matrix& Minv) noexcept {
    if constexpr (kTree.depth_first) {
      by_blocks(d, Minv);
    } else {
      by_solves(d, Minv);
    }
  }

  // The five six-column solves on the identity, for models numbered otherwise (and as the
  // reference in tests).
  static void by_solves(const typename Model::Data& d, Matrix& Minv) noexcept {
    for (int j0 = 0; j0 < kNv; j0 += 6) {
      const int n = j0 + 6 <= kNv ? 6 : kNv - j0;
      Eigen::Matrix<double, kNv, 6, Eigen::RowMajor> block =
          Eigen::Matrix<double, kNv, 6, Eigen::RowMajor>::Zero();
      for (int c = 0; c < n; ++c) block(j0 + c, c) = 1.0;
      Model::solve_mass_matrix6(d, block.data());
      Minv.middleCols(j0, n) = block.leftCols(n);
    }
  }

  static constexpr bool depth_first() noexcept { return kTree.depth_first; }

 private:
  // Joint j's parent joint (-1 where its body hangs from the base), and the end of its subtree.
  // Body k > 0 turns by joint k - 1 (the generated tables' convention).
  struct Tree {
    std::array<int, kNj> parent{};
    std::array<int, kNj> end{};
    bool depth_first = true;
  };
  static constexpr Tree make_tree() noexcept {
    Tree t;
    for (int j = 0; j < kNj; ++j) t.parent[j] = Model::kBodies[j + 1].parent - 1;
    auto descends = [&t](int i, int k) {  // i in k's subtree, k excluded
      for (int a = t.parent[i]; a >= 0; a = t.parent[a]) {
        if (a == k) return true;
      }
      return false;
    };
    for (int k = 0; k < kNj; ++k) {
      if (t.parent[k] >= k) t.depth_first = false;  // the factor needs parents first
      int end = k + 1;
      while (end < kNj && descends(end, k)) ++end;
      for (int i = end; i < kNj; ++i) {
        if (descends(i, k)) t.depth_first = false;
      }
      t.end[k] = end;
    }
    return t;
  }
  static constexpr Tree kTree = make_tree();

  static void by_blocks(const typename Model::Data& d, Matrix& Minv) noexcept {
    const auto& L = d.mass_factor;
    const auto& inv_D = d.mass_factor_inv_diagonal;
    // The first six columns: [S^-1; B].
    Eigen::Matrix<double, kNv, 6, Eigen::RowMajor> first =
        Eigen::Matrix<double, kNv, 6, Eigen::RowMajor>::Zero();
    first.template topRows<6>().setIdentity();
    Model::solve_mass_matrix6(d, first.data());
    const Eigen::Matrix<double, kNj, 6> B = first.template bottomRows<kNj>();
    // S = L_bb^T D_b L_bb = sum_k D_k l_k^T l_k over the base block's rows l_k.
    Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<double, 6, 1> l = Eigen::Matrix<double, 6, 1>::Zero();
      for (int c = 0; c < k; ++c) l(c) = L(k, c);
      l(k) = 1.0;
      S.noalias() += (1.0 / inv_D(k)) * l * l.transpose();
    }
    // M_jj^-1, one subtree block at a time.
    Eigen::Matrix<double, kNj, kNj> C = Eigen::Matrix<double, kNj, kNj>::Zero();
    for (int k = 0; k < kNj; ++k) {
      const int size = kTree.end[k] - k;
      Eigen::Matrix<double, kNj, 1> z;  // z_k on joints k..end - 1
      z(0) = 1.0;
      for (int i = k + 1; i < kTree.end[k]; ++i) {
        double v = 0.0;  // row i of L_jj z_k = 0: over i's ancestors down to k
        for (int a = kTree.parent[i]; a >= k; a = kTree.parent[a]) v -= L(6 + i, 6 + a) * z(a - k);
        z(i - k) = v;
      }
      const double dk = inv_D(6 + k);
      for (int c = 0; c < size; ++c) {
        C.col(k + c).segment(k, size) += (dk * z(c)) * z.head(size);
      }
    }
    // + B S B^T, six rank-one updates.
    const Eigen::Matrix<double, kNj, 6> BS = B * S;
    for (int c = 0; c < 6; ++c) C.noalias() += BS.col(c) * B.col(c).transpose();
    Minv.template topLeftCorner<6, 6>() = first.template topRows<6>();
    Minv.template bottomLeftCorner<kNj, 6>() = B;
    Minv.template topRightCorner<6, kNj>() = B.transpose();
    Minv.template bottomRightCorner<kNj, kNj>() = C;
  }
};

}  // namespace pact::firmware
