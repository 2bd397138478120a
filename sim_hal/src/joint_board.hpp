// A simulated joint board: turns the command it was sent (mode and setpoint) into the motor
// torque, as the drive's own loop would, and the gearbox's friction. Private to sim_hal.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "pact/hal/command_frame.hpp"
#include "pact/sim/agent_model.hpp"
#include "pact/sim/plant_config.hpp"

namespace pact::sim {

class JointBoard {
 public:
  static JointBoard for_joint(const JointSpec& joint, const BoardConfig& c) {
    JointBoard b;
    const bool arm = joint.name.find("shoulder") != std::string::npos ||
                     joint.name.find("elbow") != std::string::npos;
    b.kp_ = arm ? c.arm_position_kp_Nm_rad : c.position_kp_Nm_rad;
    b.kd_ = arm ? c.arm_position_kd_Nm_s_rad : c.position_kd_Nm_s_rad;
    b.effort_Nm_ = joint.effort_Nm > 0.0 ? joint.effort_Nm : 1e9;
    b.lag_s_ = c.torque_lag_time_constant_s;
    b.viscous_Nm_s_rad_ = c.viscous_friction_Nm_s_rad;
    b.coulomb_Nm_ = c.coulomb_friction_Nm;
    b.coulomb_velocity_rad_s_ = c.coulomb_velocity_rad_s;
    return b;
  }

  // Advances the torque loop by h: the torque on the link follows the commanded motor torque
  // with a first-order lag (exact for a command held over h). Returns the torque the board
  // applies, which its torque sensor reports.
  double step_torque_Nm(const hal::JointCommand& cmd, double q_rad, double dq_rad_s, double h_s) {
    const double target = motor_torque_Nm(cmd, q_rad, dq_rad_s);
    if (lag_s_ <= 0.0) {
      torque_Nm_ = target;
    } else {
      torque_Nm_ += (target - torque_Nm_) * (1.0 - std::exp(-h_s / lag_s_));
    }
    return torque_Nm_;
  }
  // The gearbox's friction torque on the link at joint velocity dq: viscous, and Coulomb
  // regularized by tanh (BoardConfig says why).
  double friction_Nm(double dq_rad_s) const {
    const double coulomb =
        coulomb_velocity_rad_s_ > 0.0 ? std::tanh(dq_rad_s / coulomb_velocity_rad_s_) : 0.0;
    return -viscous_Nm_s_rad_ * dq_rad_s - coulomb_Nm_ * coulomb;
  }
  double torque_Nm() const { return torque_Nm_; }
  void set_torque_Nm(double tau) { torque_Nm_ = tau; }

  double motor_torque_Nm(const hal::JointCommand& cmd, double q_rad, double dq_rad_s) const {
    double tau = 0.0;
    switch (cmd.mode) {
      case hal::JointMode::kIdle:
        break;
      case hal::JointMode::kTorque:
        tau = cmd.setpoint;
        break;
      case hal::JointMode::kPosition:
        tau = kp_ * (cmd.setpoint - q_rad) - kd_ * dq_rad_s;
        break;
      case hal::JointMode::kDamping:
        tau = -cmd.damping_Nm_s_rad * dq_rad_s;
        break;
    }
    if (!std::isfinite(tau)) return 0.0;  // a board never drives a NaN
    return std::clamp(tau, -effort_Nm_, effort_Nm_);
  }

 private:
  double kp_ = 0.0, kd_ = 0.0, effort_Nm_ = 0.0;
  double lag_s_ = 0.0, viscous_Nm_s_rad_ = 0.0, coulomb_Nm_ = 0.0, coulomb_velocity_rad_s_ = 0.0;
  double torque_Nm_ = 0.0;  // the torque loop's state
};

}  // namespace pact::sim
