// A small dense strictly convex QP, solved exactly by Goldfarb and Idnani's dual active-set
// method (the one quadprog and eiquadprog implement):
//   minimize 1/2 x^T G x + g^T x  subject to  n_i^T x >= b_i,  i = 1..m
// It starts from the unconstrained minimizer and adds the most violated constraint, dropping
// active ones whose multiplier would turn negative, so every iterate is dual feasible and the
// first primal feasible one is the optimum. N variables and at most M constraints, fixed at
// compile time: no allocation, and an iteration cap that bounds a tick's cost.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

namespace pact::firmware {

template <int N, int M>
class DualActiveSetQp {
 public:
  using VectorN = Eigen::Matrix<double, N, 1>;
  using MatrixN = Eigen::Matrix<double, N, N>;

  enum class Status { kOptimal, kInfeasible, kIterationLimit, kNotPositiveDefinite };
  struct Result {
    Status status = Status::kOptimal;
    int iterations = 0;
    int active = 0;  // constraints active at the answer
  };

  // The constraints of the next solve: clear(), then add() each row (at most M).
  void clear() noexcept { m_ = 0; }
  bool add(const VectorN& n, double b) noexcept {
    if (m_ >= M) return false;
    N_.col(m_) = n;
    b_(m_) = b;
    ++m_;
    return true;
  }
  int count() const noexcept { return m_; }

  // G symmetric positive definite. On kInfeasible or kIterationLimit x is the last iterate
  // (dual feasible, the constraints not yet satisfied as well as possible).
  Result solve(const MatrixN& G, const VectorN& g, VectorN& x, int max_iterations = 200,
               double tolerance = 1e-9) noexcept {
    Result res;
    llt_.compute(G);
    if (llt_.info() != Eigen::Success) {
      res.status = Status::kNotPositiveDefinite;
      return res;
    }
    x = -llt_.solve(g);
    q_ = 0;
    for (int it = 0; it < max_iterations; ++it) {
      // The most violated constraint not in the active set.
      int p = -1;
      double worst = -tolerance;
      for (int i = 0; i < m_; ++i) {
        if (is_active(i)) continue;
        const double s = N_.col(i).dot(x) - b_(i);
        const double scale = 1.0 + std::abs(b_(i));
        if (s / scale < worst) {
          worst = s / scale;
          p = i;
        }
      }
      if (p < 0) {
        res.iterations = it;
        res.active = q_;
        return res;
      }
      double u_p = 0.0;  // the added constraint's multiplier
      // Step toward satisfying p, dropping blocking constraints, until p becomes active.
      for (;; ++it) {
        if (it >= max_iterations) {
          res.status = Status::kIterationLimit;
          res.iterations = it;
          res.active = q_;
          return res;
        }
        VectorN z;
        Eigen::Matrix<double, N, 1> r;
        directions(N_.col(p), z, r);
        // Partial (dual) step: the largest before an active multiplier reaches zero.
        double t1 = kInf;
        int drop = -1;
        for (int k = 0; k < q_; ++k) {
          if (r(k) > kZero && u_(k) / r(k) < t1) {
            t1 = u_(k) / r(k);
            drop = k;
          }
        }
        // Full (primal) step: the one that makes p active.
        const double zn = z.dot(N_.col(p));
        const double s_p = N_.col(p).dot(x) - b_(p);
        const double t2 = std::abs(zn) > kZero ? -s_p / zn : kInf;
        const double t = std::min(t1, t2);
        if (t >= kInf) {
          res.status = Status::kInfeasible;
          res.iterations = it;
          res.active = q_;
          return res;
        }
        if (t2 < kInf) x += t * z;
        for (int k = 0; k < q_; ++k) u_(k) -= t * r(k);
        u_p += t;
        if (t2 <= t1) {  // p is active now
          append(p, u_p);
          break;
        }
        remove(drop);
      }
    }
    res.status = Status::kIterationLimit;
    res.iterations = max_iterations;
    res.active = q_;
    return res;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kZero = 1e-12;

  bool is_active(int i) const noexcept {
    for (int k = 0; k < q_; ++k) {
      if (active_[k] == i) return true;
    }
    return false;
  }

  // z = H n (the primal direction in the active constraints' null space) and r = N* n (the
  // multipliers' change), from G z + N_A r = n, N_A^T z = 0, through the Schur complement
  // S = N_A^T G^-1 N_A.
  void directions(const VectorN& n, VectorN& z, VectorN& r) noexcept {
    const VectorN Ginv_n = llt_.solve(n);
    if (q_ == 0) {
      z = Ginv_n;
      return;
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N, N> S(q_, q_);
    for (int a = 0; a < q_; ++a) {
      for (int b = 0; b <= a; ++b) {
        S(a, b) = S(b, a) = N_.col(active_[a]).dot(Ginv_NA_.col(b));
      }
    }
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1> rhs(q_);
    for (int a = 0; a < q_; ++a) rhs(a) = N_.col(active_[a]).dot(Ginv_n);
    schur_.compute(S);
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1> ra = schur_.solve(rhs);
    z = Ginv_n;
    for (int a = 0; a < q_; ++a) {
      z.noalias() -= ra(a) * Ginv_NA_.col(a);
      r(a) = ra(a);
    }
  }

  void append(int i, double multiplier) noexcept {
    if (q_ >= N) return;  // at most N independent active constraints
    active_[q_] = i;
    u_(q_) = multiplier;
    Ginv_NA_.col(q_) = llt_.solve(N_.col(i));
    ++q_;
  }

  void remove(int k) noexcept {
    for (int a = k; a + 1 < q_; ++a) {
      active_[a] = active_[a + 1];
      u_(a) = u_(a + 1);
      Ginv_NA_.col(a) = Ginv_NA_.col(a + 1);
    }
    --q_;
  }

  Eigen::Matrix<double, N, M> N_;
  Eigen::Matrix<double, M, 1> b_;
  int m_ = 0;
  Eigen::LLT<MatrixN> llt_;
  std::array<int, N> active_{};
  VectorN u_ = VectorN::Zero();  // the active constraints' multipliers
  MatrixN Ginv_NA_;              // G^-1 n_i of the active constraints, in their order
  Eigen::LDLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N, N>> schur_;
  int q_ = 0;
};

}  // namespace pact::firmware
