// The dual active-set QP against the optimality (KKT) conditions, which a wrong solver cannot
// meet by accident: feasibility, stationarity G x + g = sum u_i n_i with u >= 0, and
// complementarity u_i (n_i . x - b_i) = 0. Also against the closed form when nothing binds, and
// the infeasible case.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>
#include <vector>

#include "control/dual_active_set_qp.hpp"

namespace {

constexpr int kN = 23;
constexpr int kM = 80;
using Qp = pact::firmware::DualActiveSetQp<kN, kM>;
using VectorN = Qp::VectorN;
using MatrixN = Qp::MatrixN;

struct Problem {
  MatrixN G;
  VectorN g;
  Eigen::Matrix<double, kN, Eigen::Dynamic> N;
  Eigen::VectorXd b;
};

// A task of rank 6 plus a small regularization, as the controller's QP has: badly conditioned.
Problem random_problem(std::mt19937& rng, int rows) {
  std::normal_distribution<double> n;
  Problem p;
  Eigen::Matrix<double, 6, kN> D;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < kN; ++j) D(i, j) = 10.0 * n(rng);
  p.G = D.transpose() * D;
  p.G.diagonal().array() += 0.0049;
  for (int j = 0; j < kN; ++j) p.g(j) = 100.0 * n(rng);
  p.N.resize(kN, rows);
  p.b.resize(rows);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < kN; ++j) p.N(j, i) = n(rng);
    p.b(i) = -5.0 - std::abs(n(rng));  // x = 0 is feasible: the problem has a solution
  }
  return p;
}

// Multipliers from stationarity on the constraints that are active at x (least squares).
void expect_kkt(const Problem& p, const VectorN& x, double tol) {
  const Eigen::VectorXd slack = p.N.transpose() * x - p.b;
  EXPECT_GE(slack.minCoeff(), -tol) << "feasible";
  std::vector<int> active;
  for (int i = 0; i < slack.size(); ++i) {
    if (slack(i) < 1e-6 * (1.0 + std::abs(p.b(i)))) active.push_back(i);
  }
  const VectorN grad = p.G * x + p.g;
  Eigen::MatrixXd NA(kN, static_cast<int>(active.size()));
  for (std::size_t k = 0; k < active.size(); ++k) NA.col(static_cast<int>(k)) = p.N.col(active[k]);
  const Eigen::VectorXd u = NA.colPivHouseholderQr().solve(grad);
  EXPECT_LT((NA * u - grad).norm(), tol * (1.0 + grad.norm())) << "stationary";
  if (u.size() > 0) {
    EXPECT_GE(u.minCoeff(), -tol * (1.0 + u.cwiseAbs().maxCoeff())) << "u >= 0";
  }
}

// The next tick's problem, p's gradient moved, solved by `warm` (which solved p last) and by a
// fresh solver, both loaded by `load`: the same answer; their iterations are added to the
// totals. Returns the warm answer.
template <typename Load>
VectorN next_tick_warm_and_cold(Problem& p, std::mt19937& rng, Qp& warm, Load load, int& warm_total,
                                int& cold_total) {
  std::normal_distribution<double> n;
  for (int j = 0; j < kN; ++j) p.g(j) += 2.0 * n(rng);
  load(warm);
  VectorN x_warm, x_cold;
  const auto w = warm.solve(p.G, p.g, x_warm, 500);
  Qp cold;
  load(cold);
  const auto c = cold.solve(p.G, p.g, x_cold, 500);
  EXPECT_EQ(w.status, Qp::Status::kOptimal);
  EXPECT_EQ(c.status, Qp::Status::kOptimal);
  EXPECT_LT((x_warm - x_cold).norm(), 1e-7 * (1.0 + x_cold.norm()));
  warm_total += w.iterations;
  cold_total += c.iterations;
  return x_warm;
}

TEST(DualActiveSetQp, WithNothingBindingItIsTheUnconstrainedMinimizer) {
  std::mt19937 rng(3);
  Problem p = random_problem(rng, 0);
  Qp qp;
  qp.clear();
  qp.add(VectorN::Unit(0), -1e9);  // far from binding
  VectorN x;
  const auto r = qp.solve(p.G, p.g, x);
  EXPECT_EQ(r.status, Qp::Status::kOptimal);
  EXPECT_EQ(r.active, 0);
  EXPECT_LT((x + p.G.ldlt().solve(p.g)).norm(), 1e-9 * (1.0 + x.norm()));
}

TEST(DualActiveSetQp, RandomBadlyConditionedProblemsMeetTheKktConditions) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int rows = 10 + trial * 2;
    const Problem p = random_problem(rng, rows);
    Qp qp;
    qp.clear();
    for (int i = 0; i < rows; ++i) ASSERT_TRUE(qp.add(p.N.col(i), p.b(i)));
    VectorN x;
    const auto r = qp.solve(p.G, p.g, x, 500);
    ASSERT_EQ(r.status, Qp::Status::kOptimal) << "trial " << trial;
    EXPECT_GT(r.active, 0) << "the constraints bind (the unconstrained optimum is far out)";
    expect_kkt(p, x, 1e-7);
  }
}

// The next tick's problem is this one's, a little moved: the solve starts from the last active
// set, which is the answer's or close to it. The same answer as a cold solve, in fewer
// iterations.
TEST(DualActiveSetQp, AWarmStartBeginsFromTheLastActiveSet) {
  std::mt19937 rng(5);
  int warm_total = 0, cold_total = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int rows = 40;
    Problem p = random_problem(rng, rows);
    Qp warm;
    auto load = [&](Qp& qp) {
      qp.clear();
      for (int i = 0; i < rows; ++i) ASSERT_TRUE(qp.add(p.N.col(i), p.b(i), 1000 + i));
    };
    load(warm);
    VectorN x;
    const auto first = warm.solve(p.G, p.g, x, 500);
    ASSERT_EQ(first.status, Qp::Status::kOptimal);
    const VectorN x_warm = next_tick_warm_and_cold(p, rng, warm, load, warm_total, cold_total);
    expect_kkt(p, x_warm, 1e-7);
  }
  EXPECT_LT(warm_total, cold_total) << "warm " << warm_total << " cold " << cold_total;
}

// The same problem again: the last active set is its answer, so the warm solve starts there
// and has nothing left to do, where a cold one takes an iteration for each active constraint.
TEST(DualActiveSetQp, AWarmStartOnTheSameProblemTakesNoIteration) {
  std::mt19937 rng(17);
  const int rows = 40;
  const Problem p = random_problem(rng, rows);
  Qp qp;
  qp.clear();
  for (int i = 0; i < rows; ++i) ASSERT_TRUE(qp.add(p.N.col(i), p.b(i), i));
  VectorN x_cold, x_warm;
  const auto cold = qp.solve(p.G, p.g, x_cold, 500);
  ASSERT_EQ(cold.status, Qp::Status::kOptimal);
  ASSERT_GT(cold.active, 3);
  const auto warm = qp.solve(p.G, p.g, x_warm, 500);
  ASSERT_EQ(warm.status, Qp::Status::kOptimal);
  EXPECT_EQ(warm.warm, cold.active);
  EXPECT_EQ(warm.iterations, 0);
  EXPECT_EQ(warm.active, cold.active);
  EXPECT_LT((x_warm - x_cold).norm(), 1e-9 * (1.0 + x_cold.norm()));
}

// When the gradient turns so that the unconstrained minimizer (here x = 0) lies inside every
// constraint, the last active set's multipliers go negative: started from that set as it is,
// the method would stop at once on a point that is feasible but not optimal. Every one of them
// has to leave, and the answer is x = 0 with nothing active.
TEST(DualActiveSetQp, AWarmStartDropsTheConstraintsWhoseMultipliersTurnNegative) {
  std::mt19937 rng(19);
  const int rows = 40;
  Problem p = random_problem(rng, rows);
  Qp qp;
  qp.clear();
  for (int i = 0; i < rows; ++i) ASSERT_TRUE(qp.add(p.N.col(i), p.b(i), i));
  VectorN x;
  ASSERT_EQ(qp.solve(p.G, p.g, x, 500).status, Qp::Status::kOptimal);
  ASSERT_GT(qp.solve(p.G, p.g, x, 500).warm, 3);
  p.g.setZero();
  const auto r = qp.solve(p.G, p.g, x, 500);
  ASSERT_EQ(r.status, Qp::Status::kOptimal);
  EXPECT_EQ(r.warm, 0);
  EXPECT_EQ(r.active, 0);
  EXPECT_LT(x.norm(), 1e-9);
}

// A solve cut by its iteration cap leaves its active set for the next: solved again and again
// with a cap of two, the problem reaches the cold solve's answer after about half as many
// solves as that one took iterations, each reported unfinished until then.
TEST(DualActiveSetQp, ASolveCutByTheCapGoesOnFromWhereItStopped) {
  std::mt19937 rng(29);
  const int rows = 40;
  const Problem p = random_problem(rng, rows);
  auto load = [&](Qp& qp) {
    qp.clear();
    for (int i = 0; i < rows; ++i) ASSERT_TRUE(qp.add(p.N.col(i), p.b(i), i));
  };
  Qp cold;
  load(cold);
  VectorN x_cold, x;
  const auto reference = cold.solve(p.G, p.g, x_cold, 500);
  ASSERT_EQ(reference.status, Qp::Status::kOptimal);
  ASSERT_GT(reference.iterations, 6);
  Qp capped;
  int solves = 0;
  Qp::Result r;
  do {
    load(capped);
    r = capped.solve(p.G, p.g, x, 2);
    ++solves;
    if (r.status != Qp::Status::kOptimal) {
      EXPECT_EQ(r.status, Qp::Status::kIterationLimit);
    }
  } while (r.status != Qp::Status::kOptimal && solves < reference.iterations);
  ASSERT_EQ(r.status, Qp::Status::kOptimal);
  EXPECT_GT(solves, 1);
  EXPECT_LT(solves, reference.iterations);
  EXPECT_LT((x - x_cold).norm(), 1e-7 * (1.0 + x_cold.norm()));
}

// Bounds on the variables are bounds (set_bounds), not rows: the same answer as the same bounds
// given as rows, which meets the KKT conditions; with bounds binding on many variables, as the
// torque limits do on the feet. Warm-started, the next solve keeps that answer in fewer
// iterations: the active bounds are tried first too.
TEST(DualActiveSetQp, BoundsAsBoundsGiveTheAnswerOfTheSameBoundsAsRows) {
  std::mt19937 rng(13);
  std::normal_distribution<double> n;
  int bound_active = 0, warm_total = 0, cold_total = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int rows = 20;
    Problem p = random_problem(rng, rows);
    VectorN lower, upper;
    for (int j = 0; j < kN; ++j) {
      lower(j) = -1.0 - std::abs(n(rng));  // x = 0 stays feasible
      upper(j) = 1.0 + std::abs(n(rng));
    }
    // The same problem with the bounds as rows: x_j >= l_j and -x_j >= -u_j.
    Problem as_rows = p;
    as_rows.N.conservativeResize(kN, rows + 2 * kN);
    as_rows.b.conservativeResize(rows + 2 * kN);
    for (int j = 0; j < kN; ++j) {
      as_rows.N.col(rows + 2 * j) = VectorN::Unit(j);
      as_rows.b(rows + 2 * j) = lower(j);
      as_rows.N.col(rows + 2 * j + 1) = -VectorN::Unit(j);
      as_rows.b(rows + 2 * j + 1) = -upper(j);
    }
    Qp bounds, reference;
    auto load = [&](Qp& qp) {
      qp.clear();
      for (int i = 0; i < rows; ++i) ASSERT_TRUE(qp.add(p.N.col(i), p.b(i), i));
      qp.set_bounds(lower, upper);
    };
    load(bounds);
    reference.clear();
    for (int i = 0; i < rows + 2 * kN; ++i)
      ASSERT_TRUE(reference.add(as_rows.N.col(i), as_rows.b(i)));
    VectorN x, x_ref;
    const auto r = bounds.solve(p.G, p.g, x, 500);
    const auto r_ref = reference.solve(p.G, p.g, x_ref, 500);
    ASSERT_EQ(r.status, Qp::Status::kOptimal) << "trial " << trial;
    ASSERT_EQ(r_ref.status, Qp::Status::kOptimal) << "trial " << trial;
    expect_kkt(as_rows, x, 1e-7);
    EXPECT_LT((x - x_ref).norm(), 1e-7 * (1.0 + x_ref.norm())) << "trial " << trial;
    EXPECT_EQ(r.active, r_ref.active);
    for (int j = 0; j < kN; ++j) {
      bound_active += std::abs(x(j) - lower(j)) < 1e-9 || std::abs(x(j) - upper(j)) < 1e-9;
    }
    next_tick_warm_and_cold(p, rng, bounds, load, warm_total, cold_total);
  }
  EXPECT_GT(bound_active, 20) << "the bounds bind";
  EXPECT_LT(warm_total, cold_total) << "warm " << warm_total << " cold " << cold_total;
}

// The warm start's first try solves the last active set's problem on the variables its bounds
// leave free, and reads G in its lower triangle only, as the controller gives it: with many
// torques at their bounds, the same problem again is solved in no iteration, and a moved
// gradient too, each to the cold answer with the full G.
TEST(DualActiveSetQp, AWarmStartOnBoundsReadsGsLowerTriangleAndGivesTheColdAnswer) {
  std::mt19937 rng(31);
  std::normal_distribution<double> n;
  int bounds_at_answer = 0, first_try = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const int rows = 20;
    Problem p = random_problem(rng, rows);
    VectorN lower, upper;
    for (int j = 0; j < kN; ++j) {
      lower(j) = -0.2 - 0.2 * std::abs(n(rng));  // x = 0 stays feasible
      upper(j) = 0.2 + 0.2 * std::abs(n(rng));
    }
    auto load = [&](Qp& qp) {
      qp.clear();
      for (int i = 0; i < rows; ++i) ASSERT_TRUE(qp.add(p.N.col(i), p.b(i), i));
      qp.set_bounds(lower, upper);
    };
    const MatrixN G_lower = p.G.triangularView<Eigen::Lower>();
    auto cold_answer = [&] {
      Qp cold;
      load(cold);
      VectorN x;
      EXPECT_EQ(cold.solve(p.G, p.g, x, 500).status, Qp::Status::kOptimal);
      return x;
    };
    Qp qp;
    load(qp);
    VectorN x, x_again;
    const auto first = qp.solve(G_lower, p.g, x, 500);
    ASSERT_EQ(first.status, Qp::Status::kOptimal) << "trial " << trial;
    const VectorN x_cold = cold_answer();
    EXPECT_LT((x - x_cold).norm(), 1e-9 * (1.0 + x_cold.norm())) << "trial " << trial;
    for (int j = 0; j < kN; ++j) {
      bounds_at_answer += std::abs(x(j) - lower(j)) < 1e-9 || std::abs(x(j) - upper(j)) < 1e-9;
    }
    load(qp);
    const auto again = qp.solve(G_lower, p.g, x_again, 500);
    ASSERT_EQ(again.status, Qp::Status::kOptimal);
    EXPECT_TRUE(again.first_try);
    EXPECT_EQ(again.iterations, 0);
    EXPECT_EQ(again.warm, first.active);
    EXPECT_LT((x_again - x_cold).norm(), 1e-9 * (1.0 + x_cold.norm())) << "trial " << trial;
    for (int j = 0; j < kN; ++j) p.g(j) += 0.01 * n(rng);
    load(qp);
    VectorN x_moved;
    const auto moved = qp.solve(G_lower, p.g, x_moved, 500);
    ASSERT_EQ(moved.status, Qp::Status::kOptimal);
    first_try += moved.first_try;
    const VectorN x_moved_cold = cold_answer();
    EXPECT_LT((x_moved - x_moved_cold).norm(), 1e-7 * (1.0 + x_moved_cold.norm()))
        << "trial " << trial;
  }
  EXPECT_GT(bounds_at_answer, 30) << "the bounds bind";
  EXPECT_GT(first_try, 0) << "the moved problems kept their active set";
}

TEST(DualActiveSetQp, ContradictoryBoundsAreReportedInfeasible) {
  std::mt19937 rng(11);
  const Problem p = random_problem(rng, 0);
  Qp qp;
  qp.clear();
  qp.add(VectorN::Unit(4), 1.0);   // x_4 >= 1
  qp.add(-VectorN::Unit(4), 1.0);  // x_4 <= -1
  VectorN x;
  EXPECT_EQ(qp.solve(p.G, p.g, x).status, Qp::Status::kInfeasible);
}

TEST(DualActiveSetQp, RefusesRowsBeyondItsCapacity) {
  pact::firmware::DualActiveSetQp<2, 3> qp;
  qp.clear();
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(qp.add(Eigen::Vector2d(1.0, 0.0), 0.0));
  EXPECT_FALSE(qp.add(Eigen::Vector2d(1.0, 0.0), 0.0));
  EXPECT_EQ(qp.count(), 3);
}

}  // namespace
