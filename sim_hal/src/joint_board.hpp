// A simulated joint board: turns the command it was sent (mode and setpoint) into the motor
// torque, as the drive's own loop would. Private to sim_hal.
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
    return b;
  }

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
};

}  // namespace pact::sim
