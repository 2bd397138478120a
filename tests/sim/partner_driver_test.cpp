// The partner's driver: the helping pull, then the release, in which the arms follow the
// robot and the torso keeps the pose the pull ended in.
#include "partner/partner_driver.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pact_icub_algorithms.hpp"

namespace {

using Model = pact::model::pact_icub::Model;
using J = Model::Joint;
using pact::partner::PartnerDriver;
using pact::partner::PartnerDriverConfig;
constexpr int kN = Model::kNumJoints;

int idx(J j) {
  return static_cast<int>(j);
}

struct Fixture {
  pact::hal::AgentSensors<kN> sensors{};
  pact::hal::CommandFrame<kN> cmd{};
  Fixture() {
    // Inside every range (the driver keeps references inside the stops).
    for (int j = 0; j < kN; ++j) {
      const auto& l = Model::kJointLimits[j];
      sensors.joints[j].position_rad = 0.5 * (l.lower_rad + l.upper_rad);
    }
  }
  double reference(J j) const { return cmd.joints[idx(j)].setpoint; }
};

TEST(PartnerDriver, AfterTheReleaseTheArmsFollowTheRobotAndTheTorsoHolds) {
  PartnerDriverConfig c;  // helping, pull over 2-4 s, release at 4.5 s
  PartnerDriver<Model> driver(c);
  Fixture f;
  driver.start(f.sensors);
  double t = 0.0;
  for (; t < c.release_s; t += 0.001) driver.command(f.sensors, t, f.cmd);
  const double torso_pulled = f.reference(J::torso_pitch);
  const double shoulder_pulled = f.reference(J::l_shoulder_pitch);
  const double knee_held = f.reference(J::l_knee);
  EXPECT_NE(torso_pulled, f.sensors.joints[idx(J::torso_pitch)].position_rad) << "it pulled";

  // The robot takes the bar 0.2 rad along every joint (as if it sagged there, too).
  for (int j = 0; j < kN; ++j) f.sensors.joints[j].position_rad += 0.2;
  const double shoulder_now = f.sensors.joints[idx(J::l_shoulder_pitch)].position_rad;
  for (const double end = t + 5.0 * c.release_time_constant_s; t < end; t += 0.001)
    driver.command(f.sensors, t, f.cmd);
  for (int j = 0; j < kN; ++j) EXPECT_EQ(f.cmd.joints[j].mode, pact::hal::JointMode::kPosition);
  // After five time constants the references are within e^-5 of the measured joints.
  EXPECT_NEAR(f.reference(J::l_shoulder_pitch), shoulder_now, 0.01);
  EXPECT_NE(f.reference(J::l_shoulder_pitch), shoulder_pulled);
  EXPECT_NEAR(f.reference(J::r_elbow), f.sensors.joints[idx(J::r_elbow)].position_rad, 0.01);
  EXPECT_DOUBLE_EQ(f.reference(J::torso_pitch), torso_pulled);
  EXPECT_DOUBLE_EQ(f.reference(J::l_knee), knee_held);  // the legs hold, as always
}

// With the boards' arm stiffness given, a yielding arm's reference leads its joint by the
// gravity torque over that stiffness: the position loop then holds the arm's own weight.
TEST(PartnerDriver, YieldingWithTheArmStiffnessTheArmsHoldTheirOwnWeight) {
  PartnerDriverConfig c;
  c.arm_position_kp_Nm_rad = 60.0;
  PartnerDriver<Model> driver(c);
  Fixture f;
  f.sensors.joints[idx(J::l_shoulder_pitch)].position_rad = -0.8;  // the upper arm forward
  f.sensors.joints[idx(J::l_elbow)].position_rad = 0.5;
  driver.start(f.sensors);
  double t = 0.0;
  for (; t < c.release_s + 10.0 * c.release_time_constant_s; t += 0.001)
    driver.command(f.sensors, t, f.cmd);

  // The model's gravity torques, the left sole level (as the driver assumes).
  Model::Configuration q;
  Model::Data d{};
  for (int j = 0; j < kN; ++j) q.joint_positions_rad(j) = f.sensors.joints[j].position_rad;
  Model::forward_kinematics(q, d);
  q.base_rotation = d.frame_rotation[static_cast<int>(Model::FrameId::l_sole)].transpose().eval();
  Model::forward_kinematics(q, d);
  Model::spatial_inertias(d);
  Model::gravity_forces(d);
  for (J j : {J::l_shoulder_pitch, J::l_elbow, J::r_shoulder_pitch}) {
    const double lead = f.reference(j) - f.sensors.joints[idx(j)].position_rad;
    EXPECT_NEAR(c.arm_position_kp_Nm_rad * lead, d.gravity_forces(6 + idx(j)), 1e-3) << idx(j);
  }
  // An arm held forward needs a real torque at the shoulder, so the lead is not zero.
  EXPECT_GT(std::abs(d.gravity_forces(6 + idx(J::l_shoulder_pitch))), 0.5);
}

TEST(PartnerDriver, APassivePartnerHoldsItsStartPoseAndNeverYields) {
  PartnerDriverConfig c;
  c.mode = pact::partner::PartnerMode::kPassive;
  PartnerDriver<Model> driver(c);
  Fixture f;
  driver.start(f.sensors);
  const double start = f.sensors.joints[idx(J::l_shoulder_pitch)].position_rad;
  for (int j = 0; j < kN; ++j) f.sensors.joints[j].position_rad += 0.2;
  for (double t = 0.0; t < 8.0; t += 0.001) driver.command(f.sensors, t, f.cmd);
  EXPECT_DOUBLE_EQ(f.reference(J::l_shoulder_pitch), start);
}

}  // namespace
