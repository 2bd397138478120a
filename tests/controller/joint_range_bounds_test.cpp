// The QP's range rows: a joint inside its range may accelerate as far as it can still stop
// before the bound; one past the bound (or resting on its stop) is asked only to stop there.
#include "control/joint_range_bounds.hpp"

#include <gtest/gtest.h>

namespace {

using pact::firmware::joint_range_acceleration_bounds;

constexpr double kLower = -1.0, kUpper = 1.0, kH = 0.1;

// q + dq h + a h^2 / 2 for the constant acceleration a over the horizon.
double reached(double q, double dq, double a) {
  return q + dq * kH + 0.5 * a * kH * kH;
}

TEST(JointRangeBounds, InsideTheRangeEachBoundStopsTheJointExactlyAtItsLimit) {
  for (double q : {-0.6, 0.0, 0.7}) {
    for (double dq : {-2.0, 0.0, 1.5}) {
      const auto b = joint_range_acceleration_bounds(q, dq, kLower, kUpper, kH);
      EXPECT_NEAR(reached(q, dq, b.upper_rad_s2), kUpper, 1e-12) << q << " " << dq;
      EXPECT_NEAR(reached(q, dq, b.lower_rad_s2), kLower, 1e-12) << q << " " << dq;
      EXPECT_LT(b.lower_rad_s2, b.upper_rad_s2);
    }
  }
}

TEST(JointRangeBounds, AJointAtRestPastItsBoundIsNotPushedBackOut) {
  // 0.05 rad past the lower bound: the plain bound would demand +10 rad/s^2 out of it.
  const auto lo = joint_range_acceleration_bounds(kLower - 0.05, 0.0, kLower, kUpper, kH);
  EXPECT_DOUBLE_EQ(lo.lower_rad_s2, 0.0);
  EXPECT_GT(lo.upper_rad_s2, 0.0);  // moving back in is allowed
  const auto hi = joint_range_acceleration_bounds(kUpper + 0.05, 0.0, kLower, kUpper, kH);
  EXPECT_DOUBLE_EQ(hi.upper_rad_s2, 0.0);
  EXPECT_LT(hi.lower_rad_s2, 0.0);
}

TEST(JointRangeBounds, AJointMovingFurtherPastItsBoundMustStopWithinTheHorizon) {
  const double dq = -0.5;  // going further past the lower bound
  const auto b = joint_range_acceleration_bounds(kLower - 0.02, dq, kLower, kUpper, kH);
  EXPECT_DOUBLE_EQ(b.lower_rad_s2, -dq / kH);  // its velocity gone after h
  const auto u = joint_range_acceleration_bounds(kUpper + 0.02, -dq, kLower, kUpper, kH);
  EXPECT_DOUBLE_EQ(u.upper_rad_s2, dq / kH);
}

TEST(JointRangeBounds, AJointLeavingTheBandIsNotHeldBack) {
  // Past the lower bound but already moving back in fast: no bound beyond the plain one.
  const double q = kLower - 0.01, dq = 2.0;
  const auto b = joint_range_acceleration_bounds(q, dq, kLower, kUpper, kH);
  EXPECT_NEAR(reached(q, dq, b.lower_rad_s2), kLower, 1e-12);
  EXPECT_LT(b.lower_rad_s2, 0.0);
}

}  // namespace
