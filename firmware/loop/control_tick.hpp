// One tick of the firmware against any HAL backend: read every device, run the controller,
// write the robot's commands. A backend that cannot read latches the safe state, as does any
// device that reports a fault word (through the controller's sensor check). The caller owns
// the timing (sleep_until on the backend's clock): the simulated plant steps there, a real
// loop sleeps there.
#pragma once

#include "control/tick_status.hpp"
#include "pact/hal/backend.hpp"

namespace pact::firmware {

template <typename Controller, int kPartnerJoints, int kRobotJoints>
hal::Status control_tick(
    hal::Backend<kPartnerJoints, kRobotJoints>& backend, Controller& controller,
    typename hal::Backend<kPartnerJoints, kRobotJoints>::Sensors& sensors,
    typename hal::Backend<kPartnerJoints, kRobotJoints>::RobotCommands& commands,
    TickStatus& status) noexcept {
  const hal::Status read = backend.read(sensors);
  if (read != hal::Status::kOk) controller.raise_fault(kFaultExternal);
  controller.tick(sensors, commands, status);
  const hal::Status written = backend.write_robot(commands);
  return read != hal::Status::kOk ? read : written;
}

}  // namespace pact::firmware
