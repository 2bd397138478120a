// What the firmware writes once per tick: a command per joint of the robot it controls.
#pragma once

#include <array>
#include <cstdint>

namespace pact::hal {

enum class JointMode : std::uint8_t {
  kIdle = 0,      // no torque, no damping: the board's own idea of safe
  kTorque = 1,    // setpoint in N m
  kPosition = 2,  // setpoint in rad (the board runs its position loop)
  kDamping = 3,   // tau = -damping * velocity on the board: the safe state
};

struct JointCommand {
  JointMode mode = JointMode::kIdle;
  double setpoint = 0.0;          // N m (torque) or rad (position)
  double damping_Nm_s_rad = 0.0;  // used in kDamping
};

template <int kJoints>
struct CommandFrame {
  std::array<JointCommand, kJoints> joints{};
};

}  // namespace pact::hal
