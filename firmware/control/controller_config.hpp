// Every parameter of the sit-to-stand controller in one plain struct, with the design note's
// values as defaults (section 5).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "control/contact_set.hpp"
#include "control/momentum_observer.hpp"
#include "control/momentum_task.hpp"
#include "control/partner_aware_law.hpp"
#include "statemachine/sit_to_stand.hpp"

namespace pact::firmware {

inline LawGains<6> default_momentum_gains() noexcept {
  LawGains<6> g;
  g.K_d.setIdentity();
  // CoM stiffness 50 on the linear part (its integral is m (x_com - x_com_d)), angular momentum
  // gains 2 and 2 sqrt(2); the linear damping is critical for the stiffness, 2 sqrt(50).
  g.K_p.diagonal() << 50.0, 50.0, 50.0, 2.0, 2.0, 2.0;
  g.K_D.diagonal() << 2.0 * std::sqrt(50.0), 2.0 * std::sqrt(50.0), 2.0 * std::sqrt(50.0),
      2.0 * std::sqrt(2.0), 2.0 * std::sqrt(2.0), 2.0 * std::sqrt(2.0);
  g.pinv_damping = 0.07;
  return g;
}

struct PosturalGains {
  std::array<double, 3> torso_Nm_rad{10.0, 40.0, 40.0};     // pitch, roll, yaw
  std::array<double, 4> arm_Nm_rad{30.0, 10.0, 10.0, 8.0};  // shoulder pitch, roll, yaw, elbow
  std::array<double, 6> leg_Nm_rad{30.0, 50.0, 30.0,
                                   60.0, 50.0, 50.0};  // hip p r y, knee, ankle p r
  // Damping zeta 2 sqrt(k M_jj), with M_jj the joint's own inertia this tick: critical for
  // every joint. (One nominal inertia for all joints over-damps the feet and hands past what a
  // 1 kHz loop can apply: k_d dt / M_jj > 2 is unstable.)
  double damping_ratio = 1.0;
};

struct SensorLimits {                // beyond these a finite value is still impossible: a fault
  double position_margin_rad = 0.2;  // outside the model's position limits
  double joint_velocity_rad_s = 30.0;
  double joint_torque_Nm = 500.0;
  double force_N = 5000.0;
  double moment_Nm = 500.0;
  double gyro_rad_s = 35.0;  // an iCub-class MEMS gyro's range, 2000 deg/s
};

// Where a sole's centre of pressure may lie, in its sole frame (design note, section 5).
struct CopBox {
  double x_min = -0.05, x_max = 0.05, y_min = -0.045, y_max = 0.05;
};

// The QP the law is solved as on the feet (see SitToStandController::solve_on_feet).
struct QpSettings {
  double friction_coefficient = 0.3;      // the controller's, under the plant's 1/3
  double min_normal_force_N = 5.0;        // per sole
  double range_horizon_s = 0.1;           // a joint must be able to stop within its range in this
  double range_margin_rad = 0.05;         // ... short of its stop
  double range_accel_cap_rad_s2 = 200.0;  // bounds beyond this are not near a stop: left out
  int max_iterations = 200;
};

// A task on the base's orientation, a term of the QP on the feet: the pelvis's roll and pitch
// accelerations toward -stiffness * angle - damping * rate (angles of the base's z axis from
// the world's, against the pelvis's reference). The posture alone does not bring the pelvis
// up: in the closed chain of feet, arms and bar its joint-space torques cancel.
//
// The stiffness is set by what the model misses of the standing robot at rest: its pelvis
// settles where k times its angle equals the acceleration the task plans and the plant does
// not do. Measured at k = 5 1/s^2 with nothing else on the pelvis (`tools/pact validate`,
// standing still): the pelvis 9 degrees forward, the QP planning 1.3 rad/s^2 of pitch back, the
// plant still. Part is the on-feet model's missing bar's share, the rest the boards' torque
// loop and friction (docs/controller.md, "The bar's share on the feet, and the pelvis's
// tilt"). k = 200 1/s^2 puts that equilibrium, 1.3 / k, at 6.5 mrad (0.37 degrees), inside
// the stand's 3 degree bound. The damping is critical, 2 sqrt(k): a 2.3 Hz loop, far below
// the 1 kHz tick and the boards' 2 ms torque lag.
struct BaseOrientationTask {
  bool enabled = true;
  double weight = 3.0;            // per (rad/s^2)^2, against the momentum rows' N^2 and (N m)^2
  double stiffness_1_s2 = 200.0;  // the equilibrium 1.3 / k: 0.37 degrees

  // Critical: 2 sqrt(stiffness).
  double damping_1_s() const noexcept { return 2.0 * std::sqrt(stiffness_1_s2); }
};

// A joint-space posture task on the torso and legs, a term of the QP on the feet once standing:
// each joint's acceleration toward k_j (posture - q) - d_j dq, the residual of joint j weighted
// by its own inertia M_jj squared, so that the task is in torque units: M_jj k_j is the joint's
// stiffness in N m/rad. The postural torque alone, pulled toward tau_0 in torque space, does
// not move these joints: in the closed chain of feet, arms and bar its torques end as internal
// forces.
//
// k_j = stiffness_1_s2 (a correction over about a second), raised to min_stiffness_Nm_rad /
// M_jj where M_jj k_j would be under that floor. The floor is set by the boards' gearbox
// friction, which the model does not carry: near rest a board takes up to its Coulomb torque
// (0.3 N m on this bench's boards) out of what it is commanded, and a posture torque below
// that moves nothing. At the stand's bound (3 degrees, 0.05 rad) the task's torque is to be
// twice that: 2 x 0.3 / 0.05 = 12 N m/rad, which on this robot raises every torso and leg joint
// (their M_jj are 0.002-0.51 kg m^2 standing). At k = 10 1/s^2 alone the torso's yaw (M_jj
// 0.11 kg m^2) has 1.1 N m/rad, the hips' yaw (0.006) 0.06 and the ankles (0.002-0.003)
// 0.02-0.03: three mass-error seeds twisted and fell after 33-36 s standing (docs/controller.md,
// "Standing tasks"). The damping is critical for each joint's own inertia, 2 sqrt(k_j).
struct StandingPostureTask {
  bool enabled = true;
  double weight = 1.0;                 // per (N m)^2, as the momentum rows' N^2 and (N m)^2
  double stiffness_1_s2 = 10.0;        // k_j where M_jj k_j is above the floor
  double min_stiffness_Nm_rad = 12.0;  // M_jj k_j at least this: twice the boards' friction

  // k_j for a joint whose own inertia is inertia_kg_m2 (> 0); its damping is 2 sqrt(k_j).
  double stiffness_1_s2_for(double inertia_kg_m2) const noexcept {
    return std::max(stiffness_1_s2, min_stiffness_Nm_rad / inertia_kg_m2);
  }
};

// How the robot's contacts give over a tick (ContactCompliance). The grips are compliant: a
// hand's grip gives about a millimetre under 30 N, and over a 1 ms tick its damping alone is
// E = 5.6 per kg of give against Gamma's 0.1-0.5 per kg for the arm behind it, so the grip's
// force is mostly what the hand's sensor reads, not what the torques make of a weld (seated,
// the hands' RMS error drops from 17 N to 2 N: docs/controller.md, "The model of the scene").
// The soles and thighs are rigid: modelled compliant too, with the bench's material, they
// predict the soles' forces better open loop, but the law's momentum map A then loses most of
// its authority over one tick (the forces follow the torques only in part) and its
// pseudo-inverse asks for torques that lifted the robot off the seat within 1.3 s. Their rigid
// rows still take the sensors' reading where the rigid model leaves a force undetermined
// (CoupledDynamics::kRigidGive). Zero stiffness and damping: rigid.
struct ContactModel {
  // Each point where a sole or a thigh touches: a spring and a damper along the normal.
  double point_stiffness_N_m = 0.0;
  double point_damping_N_s_m = 0.0;
  // Where a sole touches the floor, in the sole frame: the corners of the foot's collision box.
  std::array<Eigen::Vector3d, 4> sole_points_m{
      Eigen::Vector3d(0.085, 0.035, 0.0), Eigen::Vector3d(0.085, -0.035, 0.0),
      Eigen::Vector3d(-0.055, 0.035, 0.0), Eigen::Vector3d(-0.055, -0.035, 0.0)};
  // Where a thigh rests on the seat's front edge, in its contact frame: a line along the thigh.
  std::array<Eigen::Vector3d, 2> thigh_points_m{Eigen::Vector3d(0.0, 0.0, 0.0),
                                                Eigen::Vector3d(-0.028, 0.0, 0.0)};
  // Each hand's grip on the bar.
  double grip_stiffness_N_m = 3e4;
  double grip_damping_N_s_m = 150.0;
  double grip_stiffness_Nm_rad = 30.0;
  double grip_damping_Nm_s_rad = 0.3;
  // Seated, the feet rest on the floor beside the thighs on the seat.
  bool seated_on_feet_too = true;
  // On the feet the model is the design note's: every contact rigid, none starting from its
  // sensor's reading (the interaction then follows from the partner's measured torques, as in
  // the paper). There the readings close a loop through the law within the tick: a compliant
  // grip's force is its one-tick-old reading plus (K h^2 + C h) = 0.18 kg times the hand's
  // acceleration, and a rigid row's undetermined part (the closed chain's internal force, feet
  // to hands to bar) is the reading itself; the law answers each reading at once, and with the
  // arms driven from the feet the torques rang at 250-500 Hz (ankle rolls 1.3 N m from tick to
  // tick with compliant grips; 1-5 N m once standing with rigid grips read, growing with sensor
  // noise until a sensor limit tripped at 13-15 s). Open loop the readings predict the hands
  // better on the feet (docs/simulation.md); over the law's time scale the grips, whose spring
  // and damper settle a forearm within 5 ms, are rigid. Seated the loop is calm (the arms hang
  // from a body the seat holds) and the readings carry the seat's squeeze, so they stay.
  bool design_note_on_feet = true;
  // The contacts start from their sensors' readings (CoupledDynamics::update). Off: the design
  // note's rigid model, for a bench whose wrench readings are mostly solver error.
  bool from_sensors = true;
  // With rigid grips, also hold the robot's two hands to each other (ContactKind::kRobotLoop),
  // as one rigid bar holds all four hands; off, the two hand-to-hand pairs link the robot's
  // hands only through the partner's arms. Off in the controller, a model the model check
  // (`tools/pact validate`) reports beside it: on the feet the loop takes the hands' squeeze
  // bias out (-2.9 to 0.0 N on the left hand's y in the lift) and predicts the momentum rate
  // and the accelerations better, but it makes the squeeze an instantaneous function of the
  // torques where the plant's grips give (30 N m/rad about each axis), and closed loop the QP
  // used that free squeeze until the hands turned against each other at 12 rad/s and it went
  // infeasible 6 ms into state 3 (docs/controller.md, "The bar's loop").
  bool rigid_bar_loop = false;

  bool rigid_grips() const noexcept {
    return !(grip_stiffness_N_m > 0.0 || grip_damping_N_s_m > 0.0 || grip_stiffness_Nm_rad > 0.0 ||
             grip_damping_Nm_s_rad > 0.0);
  }

  // This model with the grips rigid.
  ContactModel with_rigid_grips() const noexcept {
    ContactModel m = *this;
    m.grip_stiffness_N_m = m.grip_damping_N_s_m = 0.0;
    m.grip_stiffness_Nm_rad = m.grip_damping_Nm_s_rad = 0.0;
    return m;
  }

  // The model on the feet: this one, or with design_note_on_feet rigid and without readings.
  ContactModel on_feet() const noexcept {
    if (!design_note_on_feet) return *this;
    ContactModel m = with_rigid_grips();
    m.from_sensors = false;
    return m;
  }

  // Every contact rigid (the design note's model), the feet seated too.
  static ContactModel rigid() noexcept {
    ContactModel m = ContactModel{}.with_rigid_grips();
    m.point_stiffness_N_m = m.point_damping_N_s_m = 0.0;
    return m;
  }

  // The design note's model: rigid contacts, seated on the thighs alone, no readings.
  static ContactModel design_note() noexcept {
    ContactModel m = rigid();
    m.seated_on_feet_too = false;
    m.from_sensors = false;
    return m;
  }

  ContactCompliance sole() const noexcept {
    return ContactCompliance::resting_on_points(sole_points_m.data(), 4, point_stiffness_N_m,
                                                point_damping_N_s_m);
  }
  // The thigh touches the seat's edge along a line (its two points): compliant with the
  // material, or rigid, it is free to roll about that line either way.
  ContactCompliance thigh() const noexcept {
    if (!(point_stiffness_N_m > 0.0 || point_damping_N_s_m > 0.0))
      return ContactCompliance::line_along_x();
    return ContactCompliance::resting_on_points(thigh_points_m.data(), 2, point_stiffness_N_m,
                                                point_damping_N_s_m);
  }
  ContactCompliance grip() const noexcept {
    return ContactCompliance::isotropic(grip_stiffness_N_m, grip_damping_N_s_m,
                                        grip_stiffness_Nm_rad, grip_damping_Nm_s_rad);
  }
};

struct ControllerConfig {
  double period_s = 0.001;
  ControlMode mode = ControlMode::kPartnerAware;
  LawGains<6> law = default_momentum_gains();
  MomentumTaskConfig momentum{};
  SitToStandConfig sit_to_stand{};
  PosturalGains postural{};
  double posture_transition_s = 1.0;  // min-jerk time from one state's posture to the next
  // A posture reference is kept this far inside each joint's stops (more than the QP's range
  // margin, so that the posture never pulls a joint into the band the QP pushes it out of).
  double posture_limit_margin_rad = 0.1;
  // Weight of the angular-momentum rows of the task in state 2 (0: not regulated there). Held
  // at zero while the CoM moves forward, the centroidal angular momentum allows only
  // counter-rotations (pelvis forward, chest back) and the CoM stayed 10 cm behind its target.
  double lean_angular_weight = 0.0;
  // On the feet the law is solved as a QP with the soles' friction and CoP limits (within
  // cop_box_m), the torque limits and the joint ranges (SitToStandController::solve_on_feet).
  QpSettings qp{};
  CopBox cop_box_m{};
  // Seated, rounds of re-solving the law with the saturated joints held at their limits (0: clip
  // only).
  int saturation_resolves = 2;
  double torque_limit_Nm = 60.0;       // saturation; the model's effort limit if lower
  double safe_damping_Nm_s_rad = 1.0;  // joint damping in the safe state
  SensorLimits sensor_limits{};
  ContactModel contact_model{};
  // The standing tasks: these three act only in the final state once its CoM move has ended.
  // On by default, as a set (off: `--no-standing-tasks`, a case of the robustness table).
  MomentumObserverConfig momentum_observer{};
  BaseOrientationTask base_orientation{};
  StandingPostureTask standing_posture{};
  // The pelvis and posture tasks' weights rise linearly over this long once standing (0: at
  // once): switched on in one tick they are a step in the QP's objective while the pelvis still
  // leans 15-25 degrees.
  double standing_tasks_ramp_s = 1.0;
  // Once standing, the arms' postural weight in the QP times this (1: as the other joints).
  // At 1 the QP holds 8-14 N m on each shoulder roll, squeezing the bar: in the coupled model
  // (two hand-to-hand welds, not one rigid bar) that squeeze moves the robot, in the plant it
  // is an internal force of the bar. At 30 the shoulders' roll takes 1-6 N m; at 1 the
  // nominal run falls at 8.1 s (docs/simulation.md, "The arms' standing weight").
  double standing_arm_posture_weight = 30.0;

  // Where the agents are at start: the world pose of each one's anchor contact frame (the
  // robot's left thigh contact on the chair, the partner's left sole on the ground).
  Eigen::Matrix3d robot_anchor_R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d robot_anchor_p_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d partner_anchor_R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d partner_anchor_p_m = Eigen::Vector3d(0.6, 0.07, 0.0);
  // The agents face each other: the partner's left hand holds the bar at the robot's right.
  bool facing = true;
  bool bar_held = true;  // mutual hand contacts are modelled (ignored in kRobotOnly)
};

}  // namespace pact::firmware
