// The simulated plant against the generated model: the encoders it reports put the model's
// frames where ODE has the bodies; a positive torque command turns a joint positively; the end
// stops hold; wrench sensors see the weight the chair and the ground carry.
#include "pact/sim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pact/sim/agent_model.hpp"
#include "pact/sim/sit_to_stand_scene.hpp"
#include "pact_icub_algorithms.hpp"

namespace {

using Model = pact::model::pact_icub::Model;
namespace m = pact::model::pact_icub;
using pact::sim::Agent;
constexpr int kN = Model::kNumJoints;

pact::sim::Scene experiment_scene() {
  return pact::sim::make_sit_to_stand_scene(pact::sim::describe_agent<Model>(),
                                            pact::sim::describe_agent<Model>());
}

struct Readout {
  std::array<pact::hal::JointSample, kN> joints{};
  std::array<pact::hal::WrenchSample, pact::hal::kNumWrenchSites> wrenches{};
  pact::hal::ImuSample imu{};
};
Readout read(const pact::sim::Plant& p, Agent a) {
  Readout r;
  p.read(a, r.joints.data(), kN, r.wrenches.data(), r.imu);
  return r;
}

void hold_damped(pact::sim::Plant& p, Agent a, double damping) {
  std::array<pact::hal::JointCommand, kN> c;
  for (auto& x : c) x = {pact::hal::JointMode::kDamping, 0.0, damping};
  p.set_commands(a, c.data(), kN);
}

TEST(Plant, EncodersPutTheModelsFramesWhereTheBodiesAre) {
  const pact::sim::Scene scene = experiment_scene();
  pact::sim::Plant plant(scene, {});
  hold_damped(plant, Agent::kRobot, 0.2);
  // The partner stands held by its boards: damped only, it collapses onto the ground, and its
  // hinges drift apart by millimetres in the fall at a 1 ms step (the drift goes with the
  // step's square), which says nothing about the encoders.
  std::array<pact::hal::JointCommand, kN> hold;
  for (int j = 0; j < kN; ++j)
    hold[j] = {pact::hal::JointMode::kPosition, scene.partner.pose.joints_rad[j], 0.0};
  plant.set_commands(Agent::kPartner, hold.data(), kN);
  for (int k = 0; k < 300; ++k) plant.step();  // let both settle and move a little
  for (Agent a : {Agent::kRobot, Agent::kPartner}) {
    const Readout r = read(plant, a);
    m::Configuration q;
    const Eigen::Isometry3d base = plant.base_pose(a);
    q.base_rotation = base.linear();
    q.base_position_m = base.translation();
    for (int j = 0; j < kN; ++j) q.joint_positions_rad(j) = r.joints[j].position_rad;
    static m::Data d;
    m::forward_kinematics(q, d);
    for (int f = 0; f < Model::kNumFrames; ++f) {
      const Eigen::Isometry3d truth = plant.frame_pose(a, f);
      // ODE lets hinges separate by a fraction of a millimetre; a wrong sign or offset anywhere
      // in the chain would be off by centimetres.
      EXPECT_LT((d.frame_position_m[f] - truth.translation()).norm(), 2e-3)
          << Model::kFrameNames[f] << " agent " << static_cast<int>(a);
      EXPECT_LT((d.frame_rotation[f] - truth.linear()).norm(), 1e-2)
          << Model::kFrameNames[f] << " agent " << static_cast<int>(a);
    }
  }
}

// Ideal boards (no torque lag, no friction) and fresh samples: the plant's own response.
pact::sim::PlantConfig ideal_devices() {
  pact::sim::PlantConfig c;
  c.one_tick_delay = false;
  c.boards.torque_lag_time_constant_s = 0.0;
  c.boards.coulomb_friction_Nm = 0.0;
  c.boards.viscous_friction_Nm_s_rad = 0.0;
  return c;
}

TEST(Plant, APositiveTorqueTurnsTheJointPositively) {
  for (int sign : {-1, 1}) {
    pact::sim::Plant plant(experiment_scene(), ideal_devices());
    hold_damped(plant, Agent::kPartner, 1.0);
    std::array<pact::hal::JointCommand, kN> c;
    for (auto& x : c) x = {pact::hal::JointMode::kDamping, 0.0, 1.0};
    const int elbow = static_cast<int>(Model::Joint::l_elbow);
    c[elbow] = {pact::hal::JointMode::kTorque, 0.0, 0.0};
    plant.set_commands(Agent::kRobot, c.data(), kN);
    plant.step();
    const double v0 = read(plant, Agent::kRobot).joints[elbow].velocity_rad_s;
    c[elbow].setpoint = sign * 10.0;
    plant.set_commands(Agent::kRobot, c.data(), kN);
    plant.step();
    const double v1 = read(plant, Agent::kRobot).joints[elbow].velocity_rad_s;
    EXPECT_GT(sign * (v1 - v0), 0.0) << "sign " << sign;
    EXPECT_NEAR(plant.applied_torque_Nm(Agent::kRobot, elbow), sign * 10.0, 1e-12);
  }
}
TEST(Plant, FootSensorsCarryTheWeightOfAStandingPositionHeldPartner) {
  pact::sim::SceneOptions no_bar;
  no_bar.bar = false;
  const pact::sim::Scene scene = pact::sim::make_sit_to_stand_scene(
      pact::sim::describe_agent<Model>(), pact::sim::describe_agent<Model>(), no_bar);
  pact::sim::Plant plant(scene, {});
  std::array<pact::hal::JointCommand, kN> hold;
  for (int j = 0; j < kN; ++j)
    hold[j] = {pact::hal::JointMode::kPosition, scene.partner.pose.joints_rad[j], 0.0};
  plant.set_commands(Agent::kPartner, hold.data(), kN);
  hold_damped(plant, Agent::kRobot, 1.0);
  for (int k = 0; k < 1000; ++k) plant.step();
  const Readout r = read(plant, Agent::kPartner);
  double fz = 0.0;
  for (auto site : {pact::hal::WrenchSite::kLeftFoot, pact::hal::WrenchSite::kRightFoot}) {
    const auto& w = r.wrenches[static_cast<int>(site)].wrench;
    const int frame = scene.partner.sites.wrench_frame[static_cast<int>(site)];
    fz +=
        (plant.frame_pose(Agent::kPartner, frame).linear() * Eigen::Vector3d(w[0], w[1], w[2])).z();
  }
  EXPECT_NEAR(fz, Model::kTotalMass_kg * 9.81, 0.03 * Model::kTotalMass_kg * 9.81);
  // Standing, the boards' PD sags under gravity by a few degrees; it must not fall.
  EXPECT_LT(std::acos(plant.base_pose(Agent::kPartner).linear()(2, 2)), 0.2) << "stays upright";
  for (int j = 0; j < kN; ++j) EXPECT_NEAR(r.joints[j].position_rad, hold[j].setpoint, 0.1) << j;
}

TEST(Plant, SameInputsGiveTheSameRunBitForBit) {
  auto run = []() {
    pact::sim::PlantConfig c;
    c.noise.enabled = true;
    pact::sim::Plant plant(experiment_scene(), c);
    hold_damped(plant, Agent::kRobot, 0.5);
    hold_damped(plant, Agent::kPartner, 0.5);
    for (int k = 0; k < 200; ++k) plant.step();
    return read(plant, Agent::kRobot);
  };
  const Readout a = run(), b = run();
  for (int j = 0; j < kN; ++j) {
    EXPECT_EQ(a.joints[j].position_rad, b.joints[j].position_rad);
    EXPECT_EQ(a.joints[j].torque_Nm, b.joints[j].torque_Nm);
  }
  for (int s = 0; s < pact::hal::kNumWrenchSites; ++s)
    EXPECT_EQ(a.wrenches[s].wrench, b.wrenches[s].wrench);
}

// A plant restored from a saved state goes on as the saved one does: the state holds
// everything that evolves (the replays of the convergence study rest on it). To round-off, not
// bit for bit: ODE normalizes a quaternion when it is set.
TEST(Plant, ARestoredStateGoesOnAsTheSavedOne) {
  const pact::sim::Scene scene = experiment_scene();
  pact::sim::Plant a(scene, {});
  hold_damped(a, Agent::kRobot, 0.5);
  hold_damped(a, Agent::kPartner, 0.5);
  std::array<pact::hal::JointCommand, kN> c;
  for (auto& x : c) x = {pact::hal::JointMode::kTorque, 1.0, 0.0};
  a.set_commands(Agent::kRobot, c.data(), kN);
  for (int k = 0; k < 100; ++k) a.step();
  const pact::sim::PlantState saved = a.save_state();
  pact::sim::Plant b(scene, {});
  hold_damped(b, Agent::kPartner, 0.5);
  b.set_commands(Agent::kRobot, c.data(), kN);
  b.restore_state(saved);
  EXPECT_EQ(b.time_s(), a.time_s());
  for (int k = 0; k < 50; ++k) {
    a.step();
    b.step();
  }
  const Readout ra = read(a, Agent::kRobot), rb = read(b, Agent::kRobot);
  for (int j = 0; j < kN; ++j) {
    EXPECT_NEAR(ra.joints[j].position_rad, rb.joints[j].position_rad, 1e-9) << j;
    EXPECT_NEAR(ra.joints[j].torque_Nm, rb.joints[j].torque_Nm, 1e-9) << j;
  }
  for (int s = 0; s < pact::hal::kNumWrenchSites; ++s) {
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(ra.wrenches[s].wrench[k], rb.wrenches[s].wrench[k], 1e-6) << s << " " << k;
    }
  }
  pact::sim::PlantState wrong = saved;
  wrong.bodies.pop_back();
  EXPECT_THROW(b.restore_state(wrong), std::invalid_argument);
}

TEST(Plant, NoiseIsThereOnlyWhenAskedForAndDelayShowsTheLastTick) {
  pact::sim::PlantConfig quiet, noisy, delayed;
  quiet.one_tick_delay = false;
  noisy.one_tick_delay = false;
  noisy.noise.enabled = true;
  delayed.one_tick_delay = true;
  pact::sim::Plant a(experiment_scene(), quiet), b(experiment_scene(), noisy),
      c(experiment_scene(), delayed);
  for (auto* p : {&a, &b, &c}) {
    hold_damped(*p, Agent::kRobot, 0.5);
    hold_damped(*p, Agent::kPartner, 0.5);
  }
  Readout previous;
  for (int k = 0; k < 50; ++k) {
    previous = read(a, Agent::kRobot);
    for (auto* p : {&a, &b, &c}) p->step();
  }
  const Readout ra = read(a, Agent::kRobot), rb = read(b, Agent::kRobot),
                rc = read(c, Agent::kRobot);
  double diff = 0.0;
  for (int j = 0; j < kN; ++j) {
    diff = std::max(diff, std::abs(ra.joints[j].position_rad - rb.joints[j].position_rad));
    EXPECT_EQ(rc.joints[j].position_rad, previous.joints[j].position_rad) << "delayed by one tick";
    EXPECT_EQ(rc.joints[j].age_us, 1000u);
    EXPECT_EQ(ra.joints[j].age_us, 0u);
  }
  EXPECT_GT(diff, 1e-5);
  EXPECT_LT(diff, 5e-3);
}

// The board's torque loop: a commanded step reaches the link as a first-order lag, exact over
// each step, and its gearbox's friction is on the link, not in the reported torque.
TEST(Plant, TheBoardsTorqueFollowsItsCommandWithTheTorqueLoopsLag) {
  pact::sim::PlantConfig cfg;
  pact::sim::Plant plant(experiment_scene(), cfg);
  hold_damped(plant, Agent::kPartner, 0.5);
  std::array<pact::hal::JointCommand, kN> c;
  for (auto& x : c) x = {pact::hal::JointMode::kTorque, 0.0, 0.0};
  const int elbow = static_cast<int>(Model::Joint::l_elbow);
  c[elbow].setpoint = 4.0;
  plant.set_commands(Agent::kRobot, c.data(), kN);
  const double tau_s = cfg.boards.torque_lag_time_constant_s;
  ASSERT_GT(tau_s, 0.0);
  for (int k = 1; k <= 5; ++k) {
    plant.step();
    const double expected = 4.0 * (1.0 - std::exp(-k * cfg.period_s / tau_s));
    EXPECT_NEAR(plant.applied_torque_Nm(Agent::kRobot, elbow), expected, 1e-9) << "tick " << k;
  }
}

TEST(Plant, ASilencedBoardReportsItselfLostAndStopsDriving) {
  pact::sim::Plant plant(experiment_scene(), ideal_devices());
  hold_damped(plant, Agent::kPartner, 0.5);
  std::array<pact::hal::JointCommand, kN> c;
  for (auto& x : c) x = {pact::hal::JointMode::kTorque, 5.0, 0.0};
  plant.set_commands(Agent::kRobot, c.data(), kN);
  plant.silence_joint(Agent::kRobot, 3, true);
  plant.step();
  const Readout r = read(plant, Agent::kRobot);
  EXPECT_FALSE(r.joints[3].valid);
  EXPECT_EQ(r.joints[3].fault_word, pact::hal::kDeviceLost);
  EXPECT_TRUE(r.joints[4].valid);
  EXPECT_EQ(plant.applied_torque_Nm(Agent::kRobot, 4), 5.0);
  EXPECT_NE(plant.applied_torque_Nm(Agent::kRobot, 3), 5.0);
}

// The chair's top touches the thighs over its own extent and no other link goes into it. The
// first scene took the top at the knees, where an inclined thigh is lowest, and ran the chair
// under the shanks: at the first step ODE threw the robot off the chair (421 N on the feet, no
// load on the chair, CoM 7.6 mm and soles 31 mm moved in 0.2 s, all measured with this test).
// Held in position by its boards, the robot now starts on the chair: 154 N on it at once, 18 N
// on the feet, 3.2 mm and 7.9 mm.
TEST(Plant, TheSeatedRobotStartsOnTheChairWithoutADrop) {
  const pact::sim::Scene scene = experiment_scene();
  pact::sim::Plant plant(scene, {});
  std::array<pact::hal::JointCommand, kN> hold;
  for (int j = 0; j < kN; ++j) {
    hold[j] = {pact::hal::JointMode::kPosition, scene.robot.pose.joints_rad[j], 0.0};
  }
  plant.set_commands(Agent::kRobot, hold.data(), kN);
  for (int j = 0; j < kN; ++j) hold[j].setpoint = scene.partner.pose.joints_rad[j];
  plant.set_commands(Agent::kPartner, hold.data(), kN);
  const double weight_N = Model::kTotalMass_kg * 9.81;
  const Eigen::Vector3d com0 = plant.center_of_mass_m(Agent::kRobot);
  const Eigen::Vector3d sole0 =
      plant.frame_pose(Agent::kRobot, scene.robot.sites.wrench_frame[2]).translation();
  double first_feet_N = 0.0;
  const int kContactLoaded = 20;  // ticks
  for (int k = 0; k < 200; ++k) {
    plant.step();
    const Readout r = read(plant, Agent::kRobot);
    double feet = 0.0;
    for (auto site : {pact::hal::WrenchSite::kLeftFoot, pact::hal::WrenchSite::kRightFoot}) {
      feet += std::abs(r.wrenches[static_cast<int>(site)].wrench[2]);
    }
    if (k == 0) first_feet_N = feet;
    // The soft contact takes a few of its c / k = 10 ms to load.
    if (k == kContactLoaded) {
      const auto c = plant.contacts(Agent::kRobot);
      EXPECT_GT(c.chair_normal_force_N, 0.3 * weight_N)
          << "the chair carries the robot from its first few milliseconds";
      // The whole force's magnitude: at least its vertical part, and on a flat seat not much more.
      EXPECT_GE(c.chair_force_magnitude_N, c.chair_normal_force_N - 1e-9);
      EXPECT_LT(c.chair_force_magnitude_N, 1.2 * c.chair_normal_force_N);
    }
  }
  EXPECT_LT(first_feet_N, 0.3 * weight_N) << "no impact on the feet";
  EXPECT_LT((plant.center_of_mass_m(Agent::kRobot) - com0).norm(), 0.005) << "no drop";
  const Eigen::Vector3d sole =
      plant.frame_pose(Agent::kRobot, scene.robot.sites.wrench_frame[2]).translation();
  EXPECT_LT((sole - sole0).norm(), 0.015) << "the soles stay where they were put";
}

TEST(Scene, TheRobotSitsOnTheChairWithFlatSolesAndThePartnerHoldsTheBar) {
  const pact::sim::Scene s = experiment_scene();
  for (const char* sole : {"l_sole", "r_sole"}) {
    const Eigen::Isometry3d T = pact::sim::start_pose(s, Agent::kRobot, sole);
    EXPECT_NEAR(T.linear()(2, 2), 1.0, 1e-9) << sole;
  }
  EXPECT_NEAR(s.chair_center_m.z() * 2.0, s.chair_size_m.z(), 1e-12);  // standing on the ground
  ASSERT_EQ(s.grasps.size(), 2u);
  for (const auto& g : s.grasps) {
    const Eigen::Vector3d r =
        pact::sim::start_pose(s, Agent::kRobot, s.robot.model.frames[g.robot_frame].name)
            .translation();
    const Eigen::Vector3d h =
        pact::sim::start_pose(s, Agent::kPartner, s.partner.model.frames[g.partner_frame].name)
            .translation();
    EXPECT_LT((r - h).norm(), 1e-3) << "the partner's hand is on the robot's";
  }
}

TEST(Scene, AModelWithoutTheExperimentsFramesIsRefusedByName) {
  pact::sim::AgentModel broken = pact::sim::describe_agent<Model>();
  broken.frames.pop_back();  // r_hand_contact
  try {
    pact::sim::make_sit_to_stand_scene(pact::sim::describe_agent<Model>(), broken);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("r_hand_contact"), std::string::npos) << e.what();
  }
}

}  // namespace
