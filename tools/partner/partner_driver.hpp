// The partner's driver: a user program, not part of the robot's controller, that commands the
// partner's joints through the HAL in position mode, as the paper's position-controlled iCub
// was. It holds the posture it finds at start, then after a delay moves torso pitch, shoulder
// pitch and elbows along minimum-jerk references: pulling the robot up (helping), staying
// put (passive), or pushing it back into the chair (opposing). A helper's arms let go after
// the pull, so that the bar follows the rising robot; its torso holds.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstring>

#include "pact/hal/command_frame.hpp"
#include "pact/hal/sensor_frame.hpp"
#include "trajectory/min_jerk.hpp"

namespace pact::partner {

enum class PartnerMode { kHelping, kPassive, kOpposing };

inline const char* to_string(PartnerMode m) {
  switch (m) {
    case PartnerMode::kHelping:
      return "helping";
    case PartnerMode::kPassive:
      return "passive";
    case PartnerMode::kOpposing:
      return "opposing";
  }
  return "?";
}

inline bool parse_partner_mode(const char* s, PartnerMode& out) {
  for (PartnerMode m : {PartnerMode::kHelping, PartnerMode::kPassive, PartnerMode::kOpposing}) {
    if (std::strcmp(s, to_string(m)) == 0) {
      out = m;
      return true;
    }
  }
  return false;
}

struct PartnerDriverConfig {
  PartnerMode mode = PartnerMode::kHelping;
  double start_s = 2.0;     // the pull starts after 2 s (design note)
  double duration_s = 2.0;  // and settles in 2 s
  // Joint offsets of the helping pull (rad); opposing uses the opposite signs. In the scene's
  // grasp the partner's upper arms hang at the shoulder-pitch stop and its hands are below its
  // torso joint, so the hands come toward the partner when the torso pitches forward and the
  // elbows open (the elbows stop at their limit, -0.52 rad of the -0.70). The first version
  // (torso back, shoulders back, elbows bent) pushed the robot's hands away from the partner:
  // -22 N of world x on each hand by 3.5 s, -45 N in state 2.
  double torso_pitch_rad = 0.35;
  double shoulder_pitch_rad = 0.0;
  double elbow_rad = -0.70;
  // A helper pulls, then yields: from release_s on (helping only; < 0: never) its arm
  // references follow the measured joints with this time constant, so that the bar goes where
  // the rising robot takes it. Held stiffly where the pull ended, the bar is ahead of where
  // the standing robot's hands must be, and the robot's straight arms are pulled forward. The
  // torso keeps the pose the pull ended in: a torso whose references followed it would sink
  // under its own weight onto the bar, for the robot to carry.
  double release_s = 4.5;
  double release_time_constant_s = 0.5;
  // Yielding, each arm reference leads the measured joint by the arm's gravity torque over its
  // position loop's stiffness, so that the loop holds the arm's own weight (> 0: the boards' arm
  // kp; 0: plain follow). Plain, the references follow the arms' sag under gravity, as the
  // torso's did: a helper carries its own arms.
  double arm_position_kp_Nm_rad = 0.0;
  // The helper pulls with a force, not only with a motion: its position references lead the
  // pull's posture by tau / kp, tau = J^T f the torques that make each hand pull the bar with
  // f toward the partner (-x of its level left sole: it faces the robot). A position-controlled
  // helper that only moves pulls with whatever its loops' tracking error gives, which the
  // robot's yielding arms keep near zero. f is pull_force_N, ramped in over pull_force_ramp_s
  // from start_s (minimum jerk), plus an integral of the pull its own hand sensors miss (time
  // constant pull_force_integral_s, kept within 0..pull_force_N more), as a person regulates a
  // pull by feel; held until the arms yield. Needs both boards' stiffnesses (> 0); 0 N: none.
  double pull_force_N = 0.0;
  double pull_force_ramp_s = 0.5;
  double pull_force_integral_s = 0.1;
  double position_kp_Nm_rad = 0.0;  // the boards' kp of the non-arm joints (torso)
};

template <typename Model>
class PartnerDriver {
 public:
  static constexpr int kJoints = Model::kNumJoints;
  using Vector = Eigen::Matrix<double, kJoints, 1>;

  explicit PartnerDriver(const PartnerDriverConfig& config) : config_(config) {}

  // The posture measured at start is the one held; the move is planned from it.
  void start(const hal::AgentSensors<kJoints>& partner) {
    Vector q0;
    for (int j = 0; j < kJoints; ++j) q0(j) = partner.joints[j].position_rad;
    Vector target = q0;
    const double sign = config_.mode == PartnerMode::kHelping    ? 1.0
                        : config_.mode == PartnerMode::kOpposing ? -1.0
                                                                 : 0.0;
    using J = typename Model::Joint;
    target(static_cast<int>(J::torso_pitch)) += sign * config_.torso_pitch_rad;
    for (J j : {J::l_shoulder_pitch, J::r_shoulder_pitch}) {
      target(static_cast<int>(j)) += sign * config_.shoulder_pitch_rad;
    }
    for (J j : {J::l_elbow, J::r_elbow}) target(static_cast<int>(j)) += sign * config_.elbow_rad;
    // A driver never asks a joint past its end stops.
    for (int j = 0; j < kJoints; ++j) {
      const auto& l = Model::kJointLimits[j];
      const double lo = std::min(q0(j), l.lower_rad + kLimitMargin_rad);
      const double hi = std::max(q0(j), l.upper_rad - kLimitMargin_rad);
      target(j) = std::clamp(target(j), lo, hi);
    }
    reference_.start(q0, target, config_.start_s, config_.duration_s);
    held_ = q0;
    last_time_s_ = 0.0;
    yields_.fill(false);
    pull_integral_N_.fill(0.0);
    for (J j : {J::l_shoulder_pitch, J::l_shoulder_roll, J::l_shoulder_yaw, J::l_elbow,
                J::r_shoulder_pitch, J::r_shoulder_roll, J::r_shoulder_yaw, J::r_elbow}) {
      yields_[static_cast<int>(j)] = true;
    }
  }

  // The position references of time t_s; once yielding they follow `partner`'s encoders.
  void command(const hal::AgentSensors<kJoints>& partner, double t_s,
               hal::CommandFrame<kJoints>& out) {
    const bool yielding = config_.mode == PartnerMode::kHelping && config_.release_s >= 0.0 &&
                          t_s >= config_.release_s;
    if (!yielding) {
      held_ = reference_.sample(t_s).position;
      if (config_.mode == PartnerMode::kHelping && config_.pull_force_N > 0.0) {
        const double ramp = std::clamp(
            (t_s - config_.start_s) / std::max(config_.pull_force_ramp_s, 1e-3), 0.0, 1.0);
        const double s = ramp * ramp * ramp * (10.0 - 15.0 * ramp + 6.0 * ramp * ramp);
        pull_lead(partner, s * config_.pull_force_N, t_s);
      }
    } else {
      const double dt_s = std::clamp(t_s - last_time_s_, 0.0, 0.01);
      const double a = std::min(1.0, dt_s / std::max(config_.release_time_constant_s, 1e-3));
      if (config_.arm_position_kp_Nm_rad > 0.0) arm_gravity_lead(partner);
      for (int j = 0; j < kJoints; ++j) {
        if (yields_[j]) held_(j) += a * (partner.joints[j].position_rad + lead_(j) - held_(j));
      }
    }
    last_time_s_ = t_s;
    for (int j = 0; j < kJoints; ++j) {
      const double q = yielding ? held_(j) : held_(j) + pull_lead_(j);
      out.joints[j] = {hal::JointMode::kPosition, q, 0.0};
    }
  }

  const PartnerDriverConfig& config() const { return config_; }

 private:
  // Forward kinematics at the measured joints, the base turned so that the left sole is level
  // (the partner stands on it): the model's world axes are then the sole's.
  void level_sole_kinematics(const hal::AgentSensors<kJoints>& partner) {
    typename Model::Configuration q;
    for (int j = 0; j < kJoints; ++j) q.joint_positions_rad(j) = partner.joints[j].position_rad;
    Model::forward_kinematics(q, data_);
    q.base_rotation =
        data_.frame_rotation[static_cast<int>(Model::FrameId::l_sole)].transpose().eval();
    Model::forward_kinematics(q, data_);
  }

  // lead_ = g(q) / kp on the yielding joints, g the model's gravity torques at the measured
  // joints with the base turned so that the left sole is level (the partner stands on it).
  void arm_gravity_lead(const hal::AgentSensors<kJoints>& partner) {
    level_sole_kinematics(partner);
    Model::spatial_inertias(data_);
    Model::gravity_forces(data_);
    for (int j = 0; j < kJoints; ++j) {
      lead_(j) = yields_[j] ? data_.gravity_forces(6 + j) / config_.arm_position_kp_Nm_rad : 0.0;
    }
  }

  // pull_lead_ = J^T f / kp over both hands, f = (-pull, 0, 0) in the axes of the partner's
  // left sole (its base turned so that the sole is level and faces +x), the pose measured; the
  // pull is `force_N` plus each hand's integral of what its sensor misses of `force_N`.
  void pull_lead(const hal::AgentSensors<kJoints>& partner, double force_N, double t_s) {
    level_sole_kinematics(partner);
    Model::frame_jacobians(data_);
    pull_lead_.setZero();
    using FR = typename Model::FrameId;
    const double dt_s = std::clamp(t_s - last_time_s_, 0.0, 0.01);
    const FR hands[2] = {FR::l_hand_contact, FR::r_hand_contact};
    const hal::WrenchSite sites[2] = {hal::WrenchSite::kLeftHand, hal::WrenchSite::kRightHand};
    for (int h = 0; h < 2; ++h) {
      const int frame = static_cast<int>(hands[h]);
      const hal::WrenchSample& w = partner.wrench(sites[h]);
      if (w.valid && config_.pull_force_integral_s > 0.0) {
        // The bar's force on the hand, in the level sole's axes: +x is the pull it answers.
        const Eigen::Vector3d f_sensor(w.wrench[0], w.wrench[1], w.wrench[2]);
        const double pulled_N = (data_.frame_rotation[frame] * f_sensor).x();
        pull_integral_N_[h] = std::clamp(
            pull_integral_N_[h] + (force_N - pulled_N) * dt_s / config_.pull_force_integral_s, 0.0,
            config_.pull_force_N);
      }
      const auto& J = data_.frame_jacobian[frame];
      pull_lead_ -= (force_N + pull_integral_N_[h]) * J.row(0).template tail<kJoints>().transpose();
    }
    for (int j = 0; j < kJoints; ++j) {
      const double kp = yields_[j] ? config_.arm_position_kp_Nm_rad : config_.position_kp_Nm_rad;
      const bool leg = j >= static_cast<int>(Model::Joint::l_hip_pitch);
      pull_lead_(j) = kp > 0.0 && !leg ? pull_lead_(j) / kp : 0.0;
    }
  }

  static constexpr double kLimitMargin_rad = 0.05;
  PartnerDriverConfig config_;
  firmware::MinJerk<kJoints> reference_;
  Vector held_ = Vector::Zero();        // the references sent last (rad)
  std::array<bool, kJoints> yields_{};  // the arm joints
  double last_time_s_ = 0.0;
  Vector lead_ = Vector::Zero();             // rad, added to the measured joints while yielding
  Vector pull_lead_ = Vector::Zero();        // rad, added to the pull's references while pulling
  std::array<double, 2> pull_integral_N_{};  // per hand, what the sensors missed, integrated
  typename Model::Data data_{};
};

}  // namespace pact::partner
