// The interface every HAL backend implements (simulated plant, SocketCAN buses): the devices
// of both agents, read and written once per tick in one batch. The partner's joints are
// measured for the controller and commanded by the partner's own driver, so both are here.
//
// A backend maps joints and sensors to devices however it likes (one plant, or joint boards on
// several buses); the firmware sees only these frames, each sample with its validity, age and
// its device's fault word.
#pragma once

#include "pact/hal/clock.hpp"
#include "pact/hal/command_frame.hpp"
#include "pact/hal/sensor_frame.hpp"
#include "pact/hal/status.hpp"

namespace pact::hal {

template <int kPartnerJoints, int kRobotJoints>
class Backend {
 public:
  using Sensors = SensorFrame<kPartnerJoints, kRobotJoints>;
  using RobotCommands = CommandFrame<kRobotJoints>;
  using PartnerCommands = CommandFrame<kPartnerJoints>;

  virtual ~Backend() = default;
  // Opens and enables the devices (allowed to allocate and block: not in the tick).
  virtual Status start() noexcept = 0;
  // Disables the devices (drives to their safe mode) and releases them.
  virtual void stop() noexcept = 0;
  // The latest samples, stamped with the clock's time. Never blocks. A backend that could not
  // hear from some device still fills the frame, with that device's samples invalid.
  virtual Status read(Sensors& sensors) noexcept = 0;
  // Queue this tick's commands; they reach the devices no later than the next sleep.
  virtual Status write_robot(const RobotCommands& commands) noexcept = 0;
  virtual Status write_partner(const PartnerCommands& commands) noexcept = 0;
  virtual Clock& clock() noexcept = 0;
  // The operator's reset, before the controller re-initializes: devices latched in a fault of
  // their own (a drive after an EMCY) are asked to clear it. Their samples stay faulted until
  // they confirm, so a reset on such a tick is refused and the operator resends it.
  virtual void reset_devices() noexcept {}
};

}  // namespace pact::hal
