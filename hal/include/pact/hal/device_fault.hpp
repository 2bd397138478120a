// Per-device fault words: every sample (joint drive, force/torque sensor, IMU) carries the fault
// word its device last reported. Bits have stable numbers, as CAN EMCY classes map onto them;
// any nonzero word makes the firmware latch the safe state.
#pragma once

#include <cstdint>

namespace pact::hal {

enum DeviceFault : std::uint32_t {
  kDeviceOk = 0,
  kDeviceLost = 1u << 0,  // no answer within the configured number of ticks
  kDeviceOverCurrent = 1u << 1,
  kDeviceOverTemperature = 1u << 2,
  kDeviceOverVoltage = 1u << 3,
  kDeviceUnderVoltage = 1u << 4,
  kDeviceEncoder = 1u << 5,        // position sensor error
  kDeviceSensor = 1u << 6,         // strain gauges, IMU chip
  kDeviceCommunication = 1u << 7,  // bus error, bus-off, malformed traffic from the device
  kDeviceWatchdog = 1u << 8,       // the device stopped because commands stopped
  kDeviceLimit = 1u << 9,          // the drive hit a hardware limit switch
  kDeviceGeneric = 1u << 31,       // an emergency the backend could not classify
};

}  // namespace pact::hal
