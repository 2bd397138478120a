// MinJerk against its closed form, its boundary conditions and finite differences, for several
// durations (a missing 1/T or 1/T^2 factor only hides when T = 1 s) and dimensions.
#include "trajectory/min_jerk.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace {

using pact::firmware::MinJerk;

constexpr double kStart_s = 1.25;
constexpr double kDurations_s[] = {0.5, 2.0, 7.0};
constexpr double kFiniteDifferenceTolerance = 1e-6;  // relative to the move's rate scale
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <int N>
struct Move {
  typename MinJerk<N>::Vector from;
  typename MinJerk<N>::Vector to;
};

// Distinct, signed components (some with zero displacement) so a mixed-up index shows.
template <int N>
Move<N> make_move() {
  Move<N> m;
  for (int i = 0; i < N; ++i) {
    m.from(i) = 0.3 * i - 1.1;
    m.to(i) = (i % 4 == 3) ? m.from(i) : m.from(i) + (i % 2 == 0 ? 1.0 : -0.7) * (1.0 + 0.25 * i);
  }
  return m;
}

template <typename T>
class MinJerkTest : public ::testing::Test {
 protected:
  static constexpr int N = T::value;
  using Trajectory = MinJerk<N>;
  using Vector = typename Trajectory::Vector;
};

using Dimensions =
    ::testing::Types<std::integral_constant<int, 3>, std::integral_constant<int, 23>>;
TYPED_TEST_SUITE(MinJerkTest, Dimensions);

TYPED_TEST(MinJerkTest, IsFixedSize) {
  static_assert(TestFixture::Vector::SizeAtCompileTime == TestFixture::N);
  static_assert(TestFixture::Vector::RowsAtCompileTime != Eigen::Dynamic);
}

TYPED_TEST(MinJerkTest, BoundaryValuesAreExact) {
  const auto m = make_move<TestFixture::N>();
  for (const double duration_s : kDurations_s) {
    SCOPED_TRACE(duration_s);
    typename TestFixture::Trajectory traj;
    ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, duration_s));
    const auto begin = traj.sample(kStart_s);
    EXPECT_EQ(begin.position, m.from);
    EXPECT_TRUE(begin.velocity.isZero(0.0));
    EXPECT_TRUE(begin.acceleration.isZero(0.0));
    const auto end = traj.sample(kStart_s + duration_s);
    EXPECT_EQ(end.position, m.to);
    EXPECT_TRUE(end.velocity.isZero(0.0));
    EXPECT_TRUE(end.acceleration.isZero(0.0));
    EXPECT_EQ(traj.target(), m.to);
  }
}

// The end value is `to` itself, not from + (to - from), which rounds differently here.
TYPED_TEST(MinJerkTest, EndValueIsTheTargetBitForBit) {
  const typename TestFixture::Vector from = TestFixture::Vector::Constant(1.0);
  const typename TestFixture::Vector to = TestFixture::Vector::Constant(1e-16);
  ASSERT_NE(from + (to - from), to);
  typename TestFixture::Trajectory traj;
  ASSERT_TRUE(traj.start(from, to, kStart_s, 2.0));
  EXPECT_EQ(traj.sample(kStart_s + 2.0).position, to);
  EXPECT_TRUE(traj.finished(kStart_s + 2.0));
}

// The rates also tend to zero approaching the ends (continuity, not only the clamped values).
TYPED_TEST(MinJerkTest, RatesVanishContinuouslyAtTheEnds) {
  const auto m = make_move<TestFixture::N>();
  for (const double duration_s : kDurations_s) {
    SCOPED_TRACE(duration_s);
    typename TestFixture::Trajectory traj;
    ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, duration_s));
    const double scale = (m.to - m.from).norm();
    const double eps_s = 1e-6 * duration_s;
    for (const double t_s : {kStart_s + eps_s, kStart_s + duration_s - eps_s}) {
      const auto s = traj.sample(t_s);
      EXPECT_LT(s.velocity.norm(), 1e-9 * scale / duration_s);
      EXPECT_LT(s.acceleration.norm(), 1e-4 * scale / (duration_s * duration_s));
    }
  }
}

TYPED_TEST(MinJerkTest, PositionMatchesClosedForm) {
  const auto m = make_move<TestFixture::N>();
  for (const double duration_s : kDurations_s) {
    SCOPED_TRACE(duration_s);
    typename TestFixture::Trajectory traj;
    ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, duration_s));
    // tau = 1/4: 10/64 - 15/256 + 6/1024 = 106/1024; tau = 1/2: exactly halfway.
    const auto quarter = traj.sample(kStart_s + 0.25 * duration_s);
    EXPECT_LT((quarter.position - (m.from + (106.0 / 1024.0) * (m.to - m.from))).norm(), 1e-12);
    const auto half = traj.sample(kStart_s + 0.5 * duration_s);
    EXPECT_LT((half.position - 0.5 * (m.from + m.to)).norm(), 1e-12);
  }
}

TYPED_TEST(MinJerkTest, RatesMatchCentralFiniteDifferences) {
  const auto m = make_move<TestFixture::N>();
  for (const double duration_s : kDurations_s) {
    SCOPED_TRACE(duration_s);
    typename TestFixture::Trajectory traj;
    ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, duration_s));
    const double h_s = 1e-5 * duration_s;
    const double velocity_scale = (m.to - m.from).norm() / duration_s;
    const double acceleration_scale = velocity_scale / duration_s;
    int checked = 0;
    for (int k = 1; k < 200; ++k) {
      const double t_s = kStart_s + duration_s * k / 200.0;
      const auto s = traj.sample(t_s);
      const auto before = traj.sample(t_s - h_s);
      const auto after = traj.sample(t_s + h_s);
      const auto fd_velocity = (after.position - before.position) / (2.0 * h_s);
      const auto fd_acceleration = (after.velocity - before.velocity) / (2.0 * h_s);
      ASSERT_LE((s.velocity - fd_velocity).norm(),
                kFiniteDifferenceTolerance * std::max(s.velocity.norm(), velocity_scale))
          << "t = " << t_s;
      ASSERT_LE((s.acceleration - fd_acceleration).norm(),
                kFiniteDifferenceTolerance * std::max(s.acceleration.norm(), acceleration_scale))
          << "t = " << t_s;
      ++checked;
    }
    EXPECT_EQ(checked, 199);
  }
}

TYPED_TEST(MinJerkTest, PeakVelocityAtMidTime) {
  const auto m = make_move<TestFixture::N>();
  for (const double duration_s : kDurations_s) {
    SCOPED_TRACE(duration_s);
    typename TestFixture::Trajectory traj;
    ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, duration_s));
    const auto mid = traj.sample(kStart_s + 0.5 * duration_s);
    const typename TestFixture::Vector expected = 1.875 * (m.to - m.from) / duration_s;
    EXPECT_LT((mid.velocity - expected).norm(), 1e-12 * expected.norm());
    EXPECT_LT(mid.acceleration.norm(), 1e-12);  // inflection point
    // And it is the peak: no sample is faster.
    for (int k = 0; k <= 1000; ++k) {
      const auto s = traj.sample(kStart_s + duration_s * k / 1000.0);
      EXPECT_LE(s.velocity.norm(), mid.velocity.norm() * (1.0 + 1e-12));
    }
  }
}

// Peak acceleration 10/sqrt(3) |dx| / T^2 at tau = 1/2 - sqrt(3)/6: pins the 1/T^2 factor.
TYPED_TEST(MinJerkTest, PeakAccelerationScalesWithInverseSquareDuration) {
  const auto m = make_move<TestFixture::N>();
  for (const double duration_s : kDurations_s) {
    SCOPED_TRACE(duration_s);
    typename TestFixture::Trajectory traj;
    ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, duration_s));
    const double tau = 0.5 - std::sqrt(3.0) / 6.0;
    const auto s = traj.sample(kStart_s + tau * duration_s);
    const typename TestFixture::Vector expected =
        (10.0 / std::sqrt(3.0)) * (m.to - m.from) / (duration_s * duration_s);
    EXPECT_LT((s.acceleration - expected).norm(), 1e-9 * expected.norm());
  }
}

TYPED_TEST(MinJerkTest, HoldsBeforeStartAndAfterEnd) {
  const auto m = make_move<TestFixture::N>();
  for (const double duration_s : kDurations_s) {
    SCOPED_TRACE(duration_s);
    typename TestFixture::Trajectory traj;
    ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, duration_s));
    for (const double t_s : {-kInf, -100.0, 0.0, kStart_s - 1e-3, std::nextafter(kStart_s, 0.0)}) {
      const auto s = traj.sample(t_s);
      EXPECT_EQ(s.position, m.from) << "t = " << t_s;
      EXPECT_TRUE(s.velocity.isZero(0.0));
      EXPECT_TRUE(s.acceleration.isZero(0.0));
      EXPECT_FALSE(traj.finished(t_s));
    }
    EXPECT_FALSE(traj.finished(kStart_s + 0.999 * duration_s));
    for (const double t_s : {kStart_s + duration_s, kStart_s + duration_s + 1e-3, 1e6, kInf}) {
      const auto s = traj.sample(t_s);
      EXPECT_EQ(s.position, m.to) << "t = " << t_s;
      EXPECT_TRUE(s.velocity.isZero(0.0));
      EXPECT_TRUE(s.acceleration.isZero(0.0));
      EXPECT_TRUE(traj.finished(t_s));
    }
  }
}

TYPED_TEST(MinJerkTest, NonPositiveOrNonFiniteDurationStepsImmediately) {
  const auto m = make_move<TestFixture::N>();
  for (const double duration_s : {0.0, -0.0, -1.0, kNaN, kInf, -kInf, 1e-200}) {
    SCOPED_TRACE(duration_s);
    typename TestFixture::Trajectory traj;
    EXPECT_FALSE(traj.start(m.from, m.to, kStart_s, duration_s));
    EXPECT_EQ(traj.target(), m.to);
    for (const double t_s : {0.0, kStart_s, kStart_s + 1.0}) {
      const auto s = traj.sample(t_s);
      EXPECT_EQ(s.position, m.to);
      EXPECT_TRUE(s.velocity.isZero(0.0));
      EXPECT_TRUE(s.acceleration.isZero(0.0));
      EXPECT_TRUE(traj.finished(t_s));
    }
  }
}

TYPED_TEST(MinJerkTest, NonFiniteStartTimeStepsImmediately) {
  const auto m = make_move<TestFixture::N>();
  typename TestFixture::Trajectory traj;
  EXPECT_FALSE(traj.start(m.from, m.to, kNaN, 1.0));
  EXPECT_EQ(traj.sample(0.0).position, m.to);
  EXPECT_TRUE(traj.finished(0.0));
}

TYPED_TEST(MinJerkTest, NonFiniteEndpointsAreRejectedAndTheCurrentMoveKept) {
  const auto m = make_move<TestFixture::N>();
  typename TestFixture::Trajectory traj;
  ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, 2.0));
  typename TestFixture::Vector bad = m.to;
  bad(TestFixture::N - 1) = kNaN;
  EXPECT_FALSE(traj.start(m.from, bad, kStart_s, 2.0));
  EXPECT_FALSE(traj.start(bad, m.to, kStart_s, 2.0));
  EXPECT_EQ(traj.target(), m.to);
  EXPECT_TRUE(traj.sample(kStart_s + 1.0).position.allFinite());
  EXPECT_EQ(traj.sample(kStart_s + 2.0).position, m.to);
  EXPECT_FALSE(traj.finished(kStart_s + 1.0));
}

TYPED_TEST(MinJerkTest, HoldIsStationaryEverywhere) {
  const auto m = make_move<TestFixture::N>();
  typename TestFixture::Trajectory traj;
  ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, 2.0));
  traj.hold(m.from);
  EXPECT_EQ(traj.target(), m.from);
  for (const double t_s : {-1.0, kStart_s, kStart_s + 1.0, 100.0, kNaN}) {
    const auto s = traj.sample(t_s);
    EXPECT_EQ(s.position, m.from);
    EXPECT_TRUE(s.velocity.isZero(0.0));
    EXPECT_TRUE(s.acceleration.isZero(0.0));
    EXPECT_TRUE(traj.finished(t_s));
  }
}

TYPED_TEST(MinJerkTest, DefaultHoldsZero) {
  const typename TestFixture::Trajectory traj;
  EXPECT_TRUE(traj.sample(3.0).position.isZero(0.0));
  EXPECT_TRUE(traj.target().isZero(0.0));
  EXPECT_TRUE(traj.finished(0.0));
}

TYPED_TEST(MinJerkTest, NaNTimeGivesAFiniteSample) {
  const auto m = make_move<TestFixture::N>();
  typename TestFixture::Trajectory traj;
  ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, 2.0));
  const auto s = traj.sample(kNaN);
  EXPECT_TRUE(s.position.allFinite());
  EXPECT_TRUE(s.velocity.allFinite());
  EXPECT_TRUE(s.acceleration.allFinite());
  EXPECT_FALSE(traj.finished(kNaN));
}

// A move that starts where another is still going: each one is independent of the last.
TYPED_TEST(MinJerkTest, RestartFromTheCurrentSample) {
  const auto m = make_move<TestFixture::N>();
  typename TestFixture::Trajectory traj;
  ASSERT_TRUE(traj.start(m.from, m.to, kStart_s, 2.0));
  const typename TestFixture::Vector mid = traj.sample(kStart_s + 1.0).position;
  ASSERT_TRUE(traj.start(mid, m.from, kStart_s + 1.0, 0.5));
  EXPECT_EQ(traj.sample(kStart_s + 1.0).position, mid);
  EXPECT_EQ(traj.sample(kStart_s + 1.5).position, m.from);
  EXPECT_EQ(traj.target(), m.from);
}

}  // namespace
