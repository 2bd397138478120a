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

// The helper's pull by feel: what its hand sensors miss of the asked pull it adds to its force
// lead, so that a hand whose sensor reads nothing gets a growing lead, and one that reads the
// whole pull keeps the feed-forward alone.
TEST(PartnerDriver, AHelperAddsWhatItsHandsDoNotFeelOfThePull) {
  PartnerDriverConfig c;
  c.pull_force_N = 20.0;
  c.arm_position_kp_Nm_rad = 60.0;
  c.position_kp_Nm_rad = 200.0;
  auto lead_at = [&](double felt_N) {
    PartnerDriver<Model> driver(c);
    Fixture f;
    driver.start(f.sensors);
    for (auto s : {pact::hal::WrenchSite::kLeftHand, pact::hal::WrenchSite::kRightHand}) {
      f.sensors.wrenches[static_cast<int>(s)].valid = true;
    }
    // The bar's pull along the sensor frames' axis that is the level sole's x at this pose.
    Model::Configuration q;
    for (int j = 0; j < kN; ++j) q.joint_positions_rad(j) = f.sensors.joints[j].position_rad;
    Model::Data d;
    Model::forward_kinematics(q, d);
    q.base_rotation = d.frame_rotation[static_cast<int>(Model::FrameId::l_sole)].transpose().eval();
    Model::forward_kinematics(q, d);
    for (auto [s, fr] :
         {std::pair{pact::hal::WrenchSite::kLeftHand, Model::FrameId::l_hand_contact},
          std::pair{pact::hal::WrenchSite::kRightHand, Model::FrameId::r_hand_contact}}) {
      const Eigen::Vector3d f_sensor =
          d.frame_rotation[static_cast<int>(fr)].transpose() * Eigen::Vector3d(felt_N, 0.0, 0.0);
      for (int k = 0; k < 3; ++k) f.sensors.wrenches[static_cast<int>(s)].wrench[k] = f_sensor(k);
    }
    for (double t = 0.0; t < c.start_s + 1.0; t += 1e-3) driver.command(f.sensors, t, f.cmd);
    return f.reference(J::l_shoulder_pitch);
  };
  const double felt_all = lead_at(c.pull_force_N), felt_none = lead_at(0.0);
  const double felt_more = lead_at(2.0 * c.pull_force_N);
  EXPECT_NE(felt_none, felt_all) << "a pull not felt changes the lead";
  EXPECT_DOUBLE_EQ(felt_more, felt_all) << "a pull felt in full (or more) adds nothing";
}

}  // namespace
