// Status codes shared by the HAL and the firmware: stable numbers, so a log or a status query
// from an older build still reads right. Faults latch the safe state; limits do not.
#pragma once

#include <cstdint>

namespace pact::hal {

enum class Status : std::uint16_t {
  kOk = 0,
  kNotInitialized = 1,
  kInvalidSensorValue = 2,  // NaN, infinity or out of range
  kDeviceTimeout = 3,
  kDeviceFault = 4,
  kDeadlineMissed = 5,
  kSingularConstraints = 6,
  kOsError = 7,  // a system call the backend depends on failed
};

}  // namespace pact::hal
