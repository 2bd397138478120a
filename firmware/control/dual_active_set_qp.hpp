// A small dense strictly convex QP, solved exactly by Goldfarb and Idnani's dual active-set
// method (the one quadprog and eiquadprog implement):
//   minimize 1/2 x^T G x + g^T x  subject to  n_i^T x >= b_i,  i = 1..m
// It starts from the unconstrained minimizer and adds a violated constraint at a time, dropping
// active ones whose multiplier would turn negative, so every iterate is dual feasible and the
// first primal feasible one is the optimum. N variables and at most M constraints, fixed at
// compile time: no allocation, and an iteration cap that bounds a tick's cost.
//
// The active set is kept as Goldfarb and Idnani do, in J = L^-T Q (G = L L^T) and the upper
// triangular R of the QR factorization of L^-1 N_A, updated as constraints enter (a Householder
// reflection) and leave (Givens rotations): O(N^2) an iteration, where refactorizing the active
// set's Schur complement would be O(q^3) on top.
//
// Warm start: rows may carry a key. The solve starts from the last answer's active set (the
// keyed rows and the bounds of it that this solve has): they enter as equalities at once, and
// with x the minimizer on them and u its multipliers, the method needs only u >= 0 (dual
// feasibility) to go on from there. A constraint whose multiplier is negative leaves, most
// negative first, until u >= 0 (at worst the empty set, the cold start). From one tick to the
// next the set barely changes, so a solve costs the set's factorization and the few
// constraints that enter or leave, where a cold start takes an iteration, with a scan of every
// constraint, for each active one; and when the set is still the answer, the solve sees that
// on the variables the set's bounds leave free, before J and before any factor of the whole G
// (optimal_on_last_active_set). A solve stopped by its iteration cap stops between additions,
// at an active set the method went through, and the next solve starts from that.
//
// G is read in its lower triangle only (its Cholesky factorization reads no more): a caller
// may build just that.
//
// Bounds on the variables (l_j <= x_j <= u_j) are bounds, not rows: a bound's slack is one
// entry of x, its J^T n is a row of J, and its z . n one entry of z, where a row costs a
// product with its normal for each. They keep their identity across solves (the warm start
// knows them without keys).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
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
    int active = 0;          // constraints active at the answer
    int warm = 0;            // of the last answer's active set, those it started from
    bool first_try = false;  // the last answer's active set was the answer (no factor of G)
  };

  // The constraints of the next solve: clear(), then add() each row (at most M). A key (>= 0)
  // names the row across solves for the warm start.
  void clear() noexcept {
    m_ = 0;
    lower_.setConstant(-kInf);
    upper_.setConstant(kInf);
    bound_scale_.setZero();
  }
  bool add(const VectorN& n, double b, int key = -1) noexcept {
    if (m_ >= M) return false;
    N_.col(m_) = n;
    b_(m_) = b;
    row_scale_(m_) = 1.0 / (1.0 + std::abs(b));
    key_[m_] = key >= 0 ? key : kNoKey;
    ++m_;
    return true;
  }
  // Bounds on x for the next solve (after clear(); infinite where there is none).
  void set_bounds(const VectorN& lower, const VectorN& upper) noexcept {
    lower_ = lower;
    upper_ = upper;
    for (int j = 0; j < N; ++j) {  // zero for an infinite bound, never violated
      bound_scale_(2 * j) = 1.0 / (1.0 + std::abs(lower(j)));
      bound_scale_(2 * j + 1) = 1.0 / (1.0 + std::abs(upper(j)));
    }
  }
  int count() const noexcept { return m_; }
  // Forgets the last answer's active set (when the problem changes its meaning).
  void forget_warm_start() noexcept { warm_count_ = 0; }

  // G symmetric positive definite. An iteration adds one constraint, with the partial steps
  // that drop others on the way (at most N): the work of a solve is bounded by
  // max_iterations (N + 1) updates of the factorization. On kInfeasible or kIterationLimit x
  // is the last iterate (dual feasible, the constraints not yet satisfied as well as
  // possible); a cut one stops between additions, at an active set the method went through,
  // which the next solve starts from.
  Result solve(const MatrixN& G, const VectorN& g, VectorN& x, int max_iterations = 200,
               double tolerance = 1e-9) noexcept {
    Result res;
    q_ = 0;
    active_flag_.fill(false);
    full_factor_ = false;  // whether llt_ holds this G's factor
    auto finish = [&](Status st, int it) {
      res.status = st;
      res.iterations = it;
      res.active = q_;
      // A solve cut between additions leaves an active set the method went through: the next
      // solve starts from it, so a problem that needs more iterations than the cap is solved
      // over a few solves, each adding max_iterations constraints.
      if (st == Status::kOptimal || st == Status::kIterationLimit) {
        warm_count_ = 0;
        for (int k = 0; k < q_; ++k) {
          const int key = key_of(active_[k]);
          if (key != kNoKey) warm_keys_[warm_count_++] = key;
        }
      }
      return res;
    };
    const int last = last_active_set();
    if (last > 0 && optimal_on_last_active_set(last, G, g, x, tolerance)) {
      res.warm = q_;
      res.first_try = true;
      return finish(Status::kOptimal, 0);
    }
    if (!full_factor_) llt_.compute(G);
    if (llt_.info() != Eigen::Success) {
      res.status = Status::kNotPositiveDefinite;
      return res;
    }
    x = -llt_.solve(g);
    inverse_transpose_of_factor();
    if (last > 0) res.warm = start_from_last_active_set(last, g, x);
    for (int it = 0;; ++it) {
      const int p = next_constraint(x, tolerance);
      if (p < 0) return finish(Status::kOptimal, it);
      if (it >= max_iterations) return finish(Status::kIterationLimit, it);
      double u_p = 0.0;  // the added constraint's multiplier
      // Step toward satisfying p, dropping blocking constraints, until p becomes active: each
      // partial step drops one, so at most q + 1 steps.
      for (;;) {
        // d = J^T n_p; z = J2 d2 (the primal direction in the active set's null space) and
        // r = R^-1 d1 (the multipliers' change).
        normal_times_J(p);
        VectorN z = VectorN::Zero();
        for (int k = q_; k < N; ++k) z.noalias() += d_(k) * J_.col(k);
        VectorN r;
        for (int a = q_ - 1; a >= 0; --a) {
          double v = d_(a);
          for (int b = a + 1; b < q_; ++b) v -= R_(a, b) * r(b);
          r(a) = v / R_(a, a);
        }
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
        const double zn = normal_dot(p, z);
        const double s_p = slack(p, x);
        const double t2 = std::abs(zn) > kZero ? -s_p / zn : kInf;
        const double t = std::min(t1, t2);
        if (t >= kInf) return finish(Status::kInfeasible, it);
        if (t2 < kInf) x += t * z;
        for (int k = 0; k < q_; ++k) u_(k) -= t * r(k);
        u_p += t;
        if (t2 <= t1) {  // p is active now
          if (!append(p, u_p)) return finish(Status::kInfeasible, it);
          break;
        }
        remove(drop);
      }
    }
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr double kZero = 1e-12;

  // Constraint indices: the rows 0..m-1, then the bounds, M + 2 j (x_j >= l_j) and
  // M + 2 j + 1 (x_j <= u_j). Keys: a row's own (kNoKey if it has none); a bound's is
  // kBoundKey - (2 j + side), below every key add() takes.
  static constexpr int kNoKey = -1;
  static constexpr int kBoundKey = -2;
  static constexpr int kCount = M + 2 * N;
  static bool is_bound(int i) noexcept { return i >= M; }
  static int bound_variable(int i) noexcept { return (i - M) / 2; }
  static bool is_upper(int i) noexcept { return ((i - M) & 1) != 0; }
  int key_of(int i) const noexcept { return is_bound(i) ? kBoundKey - (i - M) : key_[i]; }

  // n_i . v, and n_i . x - b_i.
  double normal_dot(int i, const VectorN& v) const noexcept {
    if (!is_bound(i)) return N_.col(i).dot(v);
    const double vj = v(bound_variable(i));
    return is_upper(i) ? -vj : vj;
  }
  double slack(int i, const VectorN& x) const noexcept {
    if (!is_bound(i)) return N_.col(i).dot(x) - b_(i);
    const int j = bound_variable(i);
    return is_upper(i) ? upper_(j) - x(j) : x(j) - lower_(j);
  }
  double bound_value(int i) const noexcept {
    if (!is_bound(i)) return b_(i);
    const int j = bound_variable(i);
    return is_upper(i) ? -upper_(j) : lower_(j);
  }
  // Whether constraint i is in this solve: every row, and the finite bounds.
  bool present(int i) const noexcept { return !is_bound(i) || std::abs(bound_value(i)) < kInf; }
  // d_ = J^T n_p: for a bound, +-row j of J.
  void normal_times_J(int p) noexcept {
    if (!is_bound(p)) {
      d_.noalias() = J_.transpose() * N_.col(p);
    } else if (is_upper(p)) {
      d_ = -J_.row(bound_variable(p)).transpose();
    } else {
      d_ = J_.row(bound_variable(p)).transpose();
    }
  }

  // The constraint a key names this solve, or -1.
  int find_key(int key) const noexcept {
    if (key <= kBoundKey) {
      const int i = M + (kBoundKey - key);
      return present(i) ? i : -1;
    }
    for (int i = 0; i < m_; ++i) {
      if (key_[i] == key) return i;
    }
    return -1;
  }

  // J = L^-T (G = L L^T), upper triangular: row j of J is column j of L^-1, which solving
  // L y = e_j gives from entry j down, each step an update along one contiguous column of L
  // (a sixth of the products of a general triangular solve on the identity).
  void inverse_transpose_of_factor() noexcept {
    const MatrixN& L = llt_.matrixLLT();  // L in the lower triangle
    J_.setZero();
    for (int j = 0; j < N; ++j) {
      VectorN y = VectorN::Zero();
      y(j) = 1.0;
      for (int k = j; k < N; ++k) {
        y(k) /= L(k, k);
        const int below = N - 1 - k;
        if (below > 0) y.tail(below) -= y(k) * L.col(k).tail(below);
      }
      J_.row(j).tail(N - j) = y.tail(N - j).transpose();
    }
  }

  // The constraints the last answer's keys name in this solve, once each, into last_set_; how
  // many.
  int last_active_set() noexcept {
    int q = 0;
    for (int w = 0; w < warm_count_; ++w) {
      const int i = find_key(warm_keys_[w]);
      if (i >= 0 && std::find(last_set_.begin(), last_set_.begin() + q, i) == last_set_.begin() + q)
        last_set_[q++] = i;
    }
    return q;
  }

  // The warm start's first try, before any factor of G: if the last answer's active set (those
  // of it this solve has) is this problem's too, the minimizer with them as equalities meets
  // every other constraint and its multipliers are >= 0, which the KKT conditions make the
  // optimum. The set's bounds fix their variables, so the minimizer is that of the problem
  // in the free ones F alone, with the set's rows r: G_FF x_F + g'_F = N_rF u, N_rF^T x_F = b'_r
  // (g' and b' with the fixed variables' terms moved over). With G_FF = L L^T and
  // V = L^-1 N_rF: V^T V u = b' + V^T L^-1 g' and x_F = L^-T (V u - L^-1 g'); V^T V = R^T R, R
  // the method's own factor of the set, so a pivot at the method's floor is a dependent
  // constraint. A bound's multiplier is the gradient's component along its normal, G x + g -
  // N_r u. Then, or with a negative multiplier or a violated constraint, false: the solve goes
  // the method's way, which drops and adds. On the feet this holds on almost every tick, and
  // such a tick forms neither J nor a reflection, and with bounds in the set factorizes G only
  // on its free variables (14 of 23 where 9 torques are at their limits).
  bool optimal_on_last_active_set(int q, const MatrixN& G, const VectorN& g, VectorN& x,
                                  double tolerance) noexcept {
    auto reject = [&] {
      for (int k = 0; k < q; ++k) active_flag_[active_[k]] = false;
      return false;
    };
    std::array<bool, N> fixed{};
    std::array<int, N> rows;  // positions in last_set_ of its rows
    int nr = 0;
    for (int k = 0; k < q; ++k) {
      const int i = last_set_[k];
      active_[k] = i;
      active_flag_[i] = true;
      if (!is_bound(i)) {
        rows[nr++] = k;
        continue;
      }
      const int j = bound_variable(i);
      if (fixed[j]) return reject();  // both bounds of one variable: the method decides
      fixed[j] = true;
      x(j) = is_upper(i) ? upper_(j) : lower_(j);
    }
    std::array<int, N> free;
    int nf = 0;
    for (int j = 0; j < N; ++j) {
      if (!fixed[j]) free[nf++] = j;
    }
    if (nr > nf) return reject();
    SmallMatrix V(nf, nr);
    SmallVector u(nr), gF(nf);
    for (int c = 0; c < nr; ++c) {
      const int i = active_[rows[c]];
      double bc = b_(i);
      for (int j = 0; j < N; ++j) {
        if (fixed[j]) bc -= N_(j, i) * x(j);
      }
      u(c) = bc;
      for (int a = 0; a < nf; ++a) V(a, c) = N_(free[a], i);
    }
    // The minimizer on the set, with G_FF's factor: G's own when no bound is in the set (kept
    // for the method's way if this try fails), else that of the free variables' block.
    auto solve_with = [&](const auto& llt) {
      const auto L = llt.matrixL();
      L.solveInPlace(V);
      L.solveInPlace(gF);  // now L^-1 g'
      if (nr > 0) {
        SmallMatrix S(nr, nr);
        S.noalias() = V.transpose() * V;
        small_llt_.compute(S);
        if (small_llt_.info() != Eigen::Success) return false;
        for (int a = 0; a < nr; ++a) {
          if (small_llt_.matrixLLT()(a, a) <= kZero * (1.0 + V.col(a).norm())) return false;
        }
        u.noalias() += V.transpose() * gF;
        small_llt_.solveInPlace(u);
        if (u.minCoeff() < 0.0) return false;
      }
      SmallVector y = -gF;
      if (nr > 0) y.noalias() += V * u;
      llt.matrixU().solveInPlace(y);
      for (int a = 0; a < nf; ++a) x(free[a]) = y(a);
      return true;
    };
    if (nf == N) {
      gF = g;
      llt_.compute(G);
      full_factor_ = true;
      if (llt_.info() != Eigen::Success || !solve_with(llt_)) return reject();
    } else {
      // G is read in its lower triangle only, as its LLT reads it (the caller may leave the
      // upper one empty), and so is G_FF.
      SmallMatrix& GF = reduced_;
      GF.resize(nf, nf);
      for (int a = 0; a < nf; ++a) {
        const int ja = free[a];
        for (int c = a; c < nf; ++c) GF(c, a) = G(free[c], ja);
        double v = g(ja);
        for (int j = 0; j < N; ++j) {
          if (fixed[j]) v += (j > ja ? G(j, ja) : G(ja, j)) * x(j);
        }
        gF(a) = v;
      }
      reduced_llt_.compute(GF);
      if (reduced_llt_.info() != Eigen::Success || !solve_with(reduced_llt_)) return reject();
      // The bounds' multipliers, from the gradient less the rows' part: along a lower bound's
      // normal e_j, along an upper one's -e_j.
      VectorN r = g;
      r.noalias() += G.template selfadjointView<Eigen::Lower>() * x;
      for (int c = 0; c < nr; ++c) r.noalias() -= u(c) * N_.col(active_[rows[c]]);
      for (int k = 0; k < q; ++k) {
        const int i = active_[k];
        if (!is_bound(i)) continue;
        const double mu = is_upper(i) ? -r(bound_variable(i)) : r(bound_variable(i));
        if (mu < 0.0) return reject();
        u_(k) = mu;
      }
    }
    for (int c = 0; c < nr; ++c) u_(rows[c]) = u(c);
    if (next_constraint(x, tolerance) >= 0) return reject();
    q_ = q;
    return true;
  }
  VectorN normal(int i) const noexcept {
    if (!is_bound(i)) return N_.col(i);
    return (is_upper(i) ? -1.0 : 1.0) * VectorN::Unit(bound_variable(i));
  }

  // The warm start: the last answer's active constraints that this solve has enter as
  // equalities, then x and u are the minimizer and multipliers on them. In J's coordinates
  // (x = J y, where the objective is 1/2 |y|^2 + (J^T g) . y and the active normals are
  // [R; 0]): y1 = R^-T b_A, y2 = -J2^T g, and R u = y1 + J1^T g. While some u < 0 the most
  // negative leaves. Returns how many it kept.
  int start_from_last_active_set(int count, const VectorN& g, VectorN& x) noexcept {
    for (int k = 0; k < count; ++k) {
      normal_times_J(last_set_[k]);
      append(last_set_[k], 0.0);  // dependent on the ones before: it stays out
    }
    while (q_ > 0) {
      const VectorN Jg = J_.transpose() * g;  // anew after a removal, which turns J's columns
      VectorN y;
      for (int a = 0; a < q_; ++a) {  // R^T y1 = b_A, forward
        double v = bound_value(active_[a]);
        for (int b = 0; b < a; ++b) v -= R_(b, a) * y(b);
        y(a) = v / R_(a, a);
      }
      int most_negative = -1;
      double lowest = 0.0;
      for (int a = q_ - 1; a >= 0; --a) {  // R u = y1 + J1^T g, backward
        double v = y(a) + Jg(a);
        for (int b = a + 1; b < q_; ++b) v -= R_(a, b) * u_(b);
        u_(a) = v / R_(a, a);
        if (u_(a) < lowest) {
          lowest = u_(a);
          most_negative = a;
        }
      }
      if (most_negative < 0) {
        y.tail(N - q_) = -Jg.tail(N - q_);
        x.noalias() = J_ * y;
        return q_;
      }
      remove(most_negative);
    }
    return 0;  // x is still the unconstrained minimizer
  }

  // The next constraint to add: the most violated one (by its slack relative to its bound's
  // size); -1 when none is violated. The rows' n . x all at once, one product with N^T, where
  // a dot product a row ran its own short loop.
  int next_constraint(const VectorN& x, double tolerance) const noexcept {
    int p = -1;
    double worst = -tolerance;
    auto consider = [&](int i, double scaled_slack) {
      if (scaled_slack < worst) {
        worst = scaled_slack;
        p = i;
      }
    };
    Eigen::Matrix<double, M, 1> nx;
    nx.head(m_).noalias() = N_.leftCols(m_).transpose() * x;
    for (int i = 0; i < m_; ++i) {
      if (!active_flag_[i]) consider(i, (nx(i) - b_(i)) * row_scale_(i));
    }
    // An infinite bound's scale is zero: its slack, infinite, is never counted (0 * inf would
    // be NaN, so such a bound is skipped, as present() says).
    for (int j = 0; j < N; ++j) {
      const int lo = M + 2 * j, up = lo + 1;
      if (!active_flag_[lo] && bound_scale_(2 * j) > 0.0)
        consider(lo, (x(j) - lower_(j)) * bound_scale_(2 * j));
      if (!active_flag_[up] && bound_scale_(2 * j + 1) > 0.0)
        consider(up, (upper_(j) - x(j)) * bound_scale_(2 * j + 1));
    }
    return p;
  }

  // Givens rotation of (a, b) to (h, 0): c, s with c a + s b = h, -s a + c b = 0. h as
  // sqrt(a^2 + b^2), not std::hypot, which guards against overflow at several times the cost
  // (5 % of the standing tick, perf): the entries are J^T n with J = L^-T, far inside double's
  // range, and a pair so small that its squares underflow is left unrotated (h = 0).
  static void givens(double a, double b, double& c, double& s, double& h) noexcept {
    h = std::sqrt(a * a + b * b);
    if (h == 0.0) {
      c = 1.0;
      s = 0.0;
      return;
    }
    c = a / h;
    s = b / h;
  }

  // Constraint i enters with its d = J^T n_i (in d_): one Householder reflection of J's
  // columns q..N-1 zeroes d below position q, and R gains d's first q + 1 entries as one more
  // column. False when n_i depends on the active set's normals (then it cannot enter). A
  // reflection, where Goldfarb and Idnani rotate pair by pair: the N - q - 1 rotations are a
  // chain of square roots and divisions, each waiting for the last (a third of the solve's
  // time, perf); the reflection is one square root and a product and a rank-one update of J's
  // columns, which run across them.
  bool append(int i, double multiplier) noexcept {
    if (q_ >= N) return false;
    const int n = N - q_;
    const double below = d_.tail(n - 1).squaredNorm();
    if (below > 0.0) {
      // H = 1 - 2 v v^T / v^T v with v = d_q.. - alpha e_1 takes d_q.. to alpha e_1.
      const double dq = d_(q_);
      const double alpha = dq > 0.0 ? -std::sqrt(dq * dq + below) : std::sqrt(dq * dq + below);
      VectorN v;
      v.head(n) = d_.tail(n);
      v(0) -= alpha;
      const double vv = v.head(n).squaredNorm();
      VectorN Jv;
      Jv.noalias() = J_.rightCols(n) * v.head(n);
      J_.rightCols(n).noalias() -= (2.0 / vv) * Jv * v.head(n).transpose();
      d_(q_) = alpha;
      d_.tail(n - 1).setZero();
    }
    if (std::abs(d_(q_)) <= kZero * (1.0 + d_.norm())) return false;
    for (int a = 0; a <= q_; ++a) R_(a, q_) = d_(a);
    active_[q_] = i;
    active_flag_[i] = true;
    u_(q_) = multiplier;
    ++q_;
    return true;
  }

  // The active constraint at position k leaves: R loses its column k, and rotations of rows
  // (and of J's matching columns) bring it back to upper triangular.
  void remove(int k) noexcept {
    active_flag_[active_[k]] = false;
    for (int a = k; a + 1 < q_; ++a) {
      active_[a] = active_[a + 1];
      u_(a) = u_(a + 1);
      for (int row = 0; row <= a + 1; ++row) R_(row, a) = R_(row, a + 1);
    }
    --q_;
    for (int a = k; a < q_; ++a) {
      double c, s, h;
      givens(R_(a, a), R_(a + 1, a), c, s, h);
      R_(a, a) = h;
      R_(a + 1, a) = 0.0;
      for (int col = a + 1; col < q_; ++col) {
        const double x1 = R_(a, col), x2 = R_(a + 1, col);
        R_(a, col) = c * x1 + s * x2;
        R_(a + 1, col) = -s * x1 + c * x2;
      }
      for (int row = 0; row < N; ++row) {
        const double x1 = J_(row, a), x2 = J_(row, a + 1);
        J_(row, a) = c * x1 + s * x2;
        J_(row, a + 1) = -s * x1 + c * x2;
      }
    }
  }

  Eigen::Matrix<double, N, M> N_;
  Eigen::Matrix<double, M, 1> b_;
  // 1 / (1 + |bound|) of each row and bound (zero for an infinite bound): next_constraint
  // weighs a slack by its bound's size.
  Eigen::Matrix<double, M, 1> row_scale_;
  Eigen::Matrix<double, 2 * N, 1> bound_scale_ = Eigen::Matrix<double, 2 * N, 1>::Zero();
  std::array<int, M> key_{};
  int m_ = 0;
  VectorN lower_ = VectorN::Constant(-kInf);
  VectorN upper_ = VectorN::Constant(kInf);
  std::array<bool, kCount> active_flag_{};
  Eigen::LLT<MatrixN> llt_;
  bool full_factor_ = false;  // llt_ factorizes this solve's G (its first try made it)
  // The warm start's first try (optimal_on_last_active_set): G on the free variables and its
  // factor, and V^T V's.
  using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, N, N>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, N, 1>;
  SmallMatrix reduced_;
  Eigen::LLT<SmallMatrix> reduced_llt_;
  Eigen::LLT<SmallMatrix> small_llt_;
  MatrixN J_;                    // L^-T Q
  MatrixN R_ = MatrixN::Zero();  // upper triangular, q x q in use
  VectorN d_;                    // J^T n of the constraint being added
  std::array<int, N> active_{};
  VectorN u_ = VectorN::Zero();  // the active constraints' multipliers
  int q_ = 0;
  std::array<int, N> warm_keys_{};  // keys active at the last answer (optimal or cut by the cap)
  int warm_count_ = 0;
  std::array<int, N> last_set_{};  // the constraints those keys name this solve
};

}  // namespace pact::firmware
