// The demo's lean of the pelvis: tilt and signed pitch from a world pose.
#include "base_lean.hpp"

#include <gtest/gtest.h>

namespace pact::demo {
namespace {

Eigen::Isometry3d turned(double angle_rad, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -0.2, 0.5);  // position plays no part
  return T;
}

TEST(BaseLean, UprightIsZero) {
  EXPECT_NEAR(tilt_of(Eigen::Isometry3d::Identity()), 0.0, 1e-12);
  EXPECT_NEAR(pitch_of(Eigen::Isometry3d::Identity()), 0.0, 1e-12);
}

TEST(BaseLean, TurnedAboutWorldYThePitchHasTheSignOfTheTurn) {
  // +0.2 rad about y takes the z axis toward +x: forward, toward the partner.
  EXPECT_NEAR(pitch_of(turned(0.2, Eigen::Vector3d::UnitY())), 0.2, 1e-12);
  EXPECT_NEAR(pitch_of(turned(-0.3, Eigen::Vector3d::UnitY())), -0.3, 1e-12);
  EXPECT_NEAR(tilt_of(turned(-0.3, Eigen::Vector3d::UnitY())), 0.3, 1e-12);
}

TEST(BaseLean, ARollTiltsWithoutPitch) {
  const Eigen::Isometry3d T = turned(0.25, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(tilt_of(T), 0.25, 1e-12);
  EXPECT_NEAR(pitch_of(T), 0.0, 1e-12);
}

TEST(BaseLean, AYawAloneIsUpright) {
  const Eigen::Isometry3d T = turned(1.0, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(tilt_of(T), 0.0, 1e-7);
  EXPECT_NEAR(pitch_of(T), 0.0, 1e-12);
}

}  // namespace
}  // namespace pact::demo
